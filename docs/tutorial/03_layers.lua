-- Chapter 3: Body, Actor, Behavior. (docs/tutorial/03_layers.md)
local adapt = require "adapt"
local bt = adapt.bt

local world = adapt.world{ scene = "plaza", seed = 2 }
world:use_local_navigation()
local ann = world:spawn{ name = "ann", at = { 0, 0, 0 } }
local post = { 3, 0, 3 }

-- Actor leaves block until their task ends; a tree strings them together
local a = adapt.actor(ann)
local errand = bt.sequence {
  a:go_to(post),
  a:face(0),
  a:gesture "point",
  bt.wait(1),
  a:go_to{ 0, 0, 0 },
}

local director = adapt.scheduler(world)       -- ticks trees at 30 Hz of simulation time
director:set_personal(ann, function() return errand end)
world:run{ seconds = 14 }
print(("ann: %s, back at the start: %s"):format(director:doing(ann), ann:nav_status()))
-- expect: back at the start: arrived
