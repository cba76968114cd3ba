-- Chapter 1: one character walks. (docs/tutorial/01_walk.md)
local adapt = require "adapt"

local world = adapt.world{ scene = "plaza", seed = 1 } -- a square with pillars, benches, a wall
world:use_local_navigation()                          -- steering without a navigation mesh

local ann = world:spawn{ name = "ann", at = { 0, 0, 0 } }
ann:go_to{ 4, 0, 3 }                                  -- returns at once: the walk happens as the world steps

world:camera{ eye = { -3, 2.5, -4 }, target = { 2, 1, 1.5 } }
world:run{ seconds = 5 }

local x, _, z = ann:position()
print(("ann is at (%.1f, %.1f): %s"):format(x, z, ann:nav_status()))
-- expect: arrived
