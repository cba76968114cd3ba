-- scripts/procedural.lua: the procedural choreographers at work.
-- Ada follows Boris with her eyes as he walks past; Carl reaches for a
-- point in front of him; Dana is hit by a ball every two seconds; Mia walks
-- with her upper body played from motion capture (the paper's Kinect demo,
-- with a recording in place of the live sensor).
local adapt = require "adapt"

local world = adapt.world{ scene = "plaza", seed = 1 }

local ada = world:spawn{ name = "ada", at = { -2, 0, 1 }, heading = adapt.degrees(0) }
local boris = world:spawn{ name = "boris", at = { -6, 0, 4 }, heading = adapt.degrees(90) }
boris:set_velocity{ 1.2, 0, 0 }
ada:send("gaze", "set_target", boris)

local carl = world:spawn{ name = "carl", at = { 1, 0, 1 }, heading = adapt.degrees(-20) }
local x, _, z = carl:position()
carl:send("reach", "set_target", { x - 0.45, 1.3, z + 0.45 })
carl:on("reached", function(c) print(c.name .. " reached the point") end)

local dana = world:spawn{ name = "dana", at = { 3.5, 0, 0 }, heading = adapt.degrees(-90) }
dana:on("prop_hit", function(c) print(c.name .. " was hit by the ball") end)

-- the recording: a CMU capture from the shared third-party data, when present
local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
local capture = (os.getenv("ADAPT_THIRDPARTY") or (here .. "/../../shared/thirdparty")) .. "/bvh-cmu/01_01.bvh"
if io.open(capture) then
  local mia = world:spawn{ name = "mia", at = { 0, 0, -3 }, heading = adapt.degrees(90), graph = {
    output = "mix", weights = { mocap = 1 },
    nodes = {
      { name = "locomotion", choreographer = "locomotion" },                  -- the legs walk
      { name = "mocap", choreographer = "recording", params = { file = capture },
        shadow = { below = "spine1" } },                                      -- the recording has the upper body
      { name = "mix", blend = { { from = "locomotion" }, { from = "mocap", weight = "mocap" } } },
    } } }
  mia:set_velocity{ 1.0, 0, 0 }
else
  print("no motion capture at " .. capture .. ": Mia stays home (set ADAPT_THIRDPARTY)")
end

local next_throw = 0.5
world:on_step(function(w, t)
  if t >= next_throw then -- from 4 m in front of Dana, at chest height
    local dx, _, dz = dana:position()
    w:throw{ from = { dx - 4, 1.5, dz }, velocity = { 9, 1, 0 } }
    next_throw = next_throw + 2
  end
end)

world:run{ seconds = 3.3 }
