-- Chapter 5: smart objects and triggers. (docs/tutorial/05_objects_triggers.md)
local adapt = require "adapt"

local world = adapt.world{ scene = "plaza", seed = 4 }
world:use_local_navigation()
local chair = adapt.chair{ name = "the chair", at = { 3, 0, 4 }, heading = math.pi, world = world }
local ann = world:spawn{ name = "ann", at = { -3, 0, 0 } }

local director = adapt.scheduler(world)
local rest = adapt.event{ name = "rest", roles = { "who" }, tree = function(who) return chair:use("sit", who) end }
-- when anyone walks into the circle round the chair, they sit in it
director:trigger{ event = rest, region = { center = { 3, 0, 2.5 }, radius = 2 }, on = "enter", once = true }
ann:go_to{ 3, 0, 2 }
world:run{ seconds = 16 }
print(("ann is %s; the chair's occupant: %s"):format(ann:flag("is_seated") > 0.5 and "seated" or "standing",
                                                     chair.occupant and chair.occupant.name or "nobody"))
-- expect: ann is seated; the chair's occupant: ann
