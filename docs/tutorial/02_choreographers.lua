-- Chapter 2: choreographers share one body. (docs/tutorial/02_choreographers.md)
local adapt = require "adapt"

local world = adapt.world{ seed = 1 }
local bo = world:spawn{ name = "bo", at = { 0, 0, 0 } }
local cy = world:spawn{ name = "cy", at = { 2, 0, 2 }, heading = math.pi }

bo:set_velocity{ 0, 0, 0.8 }   -- locomotion: the legs walk (and the arms swing)
bo:gaze_at(cy)                 -- gaze: the head and spine turn to cy
bo:gesture "wave"              -- gesture: the arm waves, over the walk
world:run{ seconds = 1 }

local g = bo:graph_state()
print(("weights: locomotion %.1f, gaze %.1f, gesture %.1f"):format(g.weights.locomotion, g.weights.gaze, g.weights.gesture))
world:run{ seconds = 3 }
print(("after the wave: gesture %.1f"):format(bo:weight("gesture")))
-- expect: weights: locomotion 1.0, gaze 1.0, gesture 1.0
-- expect: after the wave: gesture 0.0
