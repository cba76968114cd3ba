-- scripts/rigs.lua: third-party rigs on the plaza. The girl walks with her own
-- clips, the robot and the rigged figure with the built-in clip library
-- retargeted onto them (the figure's file names no hands or feet: a rig
-- profile gives them), the fox trots with its own; each crosses the plaza
-- and back. The rigs come from ../shared/thirdparty (ADAPT_THIRDPARTY to
-- look elsewhere); a missing one is said and left out.
local adapt = require "adapt"

local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
local T = (os.getenv("ADAPT_THIRDPARTY") or (here .. "/../../shared/thirdparty")) .. "/"

local world = adapt.world{ scene = "plaza", seed = 4 }
world:build_navmesh{}

-- RiggedFigure's joints are called arm_joint_L_3, leg_joint_R_5...: its profile says which are hands and feet
local figure_profile = os.tmpname()
local f = assert(io.open(figure_profile, "w"))
f:write('{"hands": {"left": "arm_joint_L_3", "right": "arm_joint_R_3"}, "feet": {"left": "leg_joint_L_5", "right": "leg_joint_R_5"}}')
f:close()

local cast = {
  { name = "girl",   model = T .. "gltf-cc0-characters/girl.glb",            lane = -3 },
  { name = "robot",  model = T .. "gltf-cc0-characters/RobotExpressive.glb", lane = -1, clips = "humanoid" },
  { name = "figure", model = T .. "gltf-khronos/RiggedFigure.glb",          lane = 1,  clips = "humanoid", rig = figure_profile },
  { name = "fox",    model = T .. "gltf-khronos/Fox.glb",                   lane = 3 },
}

local walkers = {}
for _, who in ipairs(cast) do
  local c, why = world:spawn{ name = who.name, model = who.model, clips = who.clips, rig = who.rig, at = { who.lane, 0, -6 } }
  if c then
    walkers[#walkers + 1] = { c = c, lane = who.lane, there = false }
    c:go_to{ who.lane, 0, 6 }
  else
    print("rigs.lua: " .. who.name .. " left out: " .. why)
  end
end
os.remove(figure_profile)

-- each turns back at the end of its lane
world:on_step(function()
  for _, w in ipairs(walkers) do
    if w.c:has_arrived() then
      w.there = not w.there
      w.c:go_to{ w.lane, 0, w.there and -6 or 6 }
    end
  end
end)

world:camera{ eye = { 3.5, 2.0, 10.5 }, target = { 0, 0.6, 0 } }
world:run{ seconds = 20 }
for _, w in ipairs(walkers) do
  local _, _, z = w.c:position()
  print(("rigs.lua: %s at z %.1f, turned back %s"):format(w.c.name, z, w.there and "at the far end" or "home"))
end
