-- Third-party rigs, with their own clips and with the built-in clip library
-- retargeted onto them (clips = "humanoid"): each stands facing +z in
-- metres, walks to a point facing where it goes with its feet lifting, gazes
-- at a point 45 degrees aside and reaches a point in front of its shoulder
-- -- by inference alone (girl.glb, RobotExpressive.glb, Fox.glb), or with a
-- rig profile where the file's names say too little (RiggedFigure.glb); with
-- the library they also wave and sit.
local adapt = require "adapt"

local T = "../shared/thirdparty/"
local function have(path) local f = io.open(path) if f then f:close() end return f ~= nil end

local rigs = {
  { file = T .. "gltf-cc0-characters/girl.glb", head = "Head", shoulder = "UpperArm.L", hand = "Palm.L", foot = "Foot.L", walks = true },
  { file = T .. "gltf-cc0-characters/RobotExpressive.glb", head = "Head", shoulder = "UpperArm.L", hand = "Palm2.L", foot = "Foot.L", walks = true },
  { file = T .. "gltf-khronos/RiggedFigure.glb", head = "neck_joint_2", shoulder = "arm_joint_L_1", hand = "arm_joint_L_3", walks = false,
    profile = [[{"hands": {"left": "arm_joint_L_3", "right": "arm_joint_R_3"}, "feet": {"left": "leg_joint_L_5", "right": "leg_joint_R_5"}}]] },
}

local function angle_between(a, b) return math.abs((a - b + math.pi) % (2 * math.pi) - math.pi) end

-- the humanoids again, moving with the clip library
local library = {}
for _, rig in ipairs(rigs) do
  local copy = {}
  for k, v in pairs(rig) do copy[k] = v end
  copy.clips, copy.walks = "humanoid", true
  copy.foot = copy.foot or "leg_joint_L_5"
  library[#library + 1] = copy
end
for _, rig in ipairs(library) do rigs[#rigs + 1] = rig end

local function spawn(world, rig, name, at)
  local profile
  if rig.profile then
    profile = os.tmpname()
    local f = assert(io.open(profile, "w"))
    f:write(rig.profile)
    f:close()
  end
  local c, err = world:spawn{ name = name, model = rig.file, rig = profile, clips = rig.clips, at = at }
  if profile then os.remove(profile) end
  return assert(c, err)
end

describe("a third-party rig", function()
  for _, rig in ipairs(rigs) do
    local short = rig.file:match("[^/]+$") .. (rig.clips and " with the clip library" or "")
    it("walks to a point facing its travel, on " .. short, function()
      if not have(rig.file) then pending("third-party data not found: " .. rig.file) return end
      local world = adapt.world{ scene = "plaza", seed = 3 }
      world:build_navmesh{}
      local c = spawn(world, rig, "w", { -3, 0, -3 })
      assert(c:go_to{ 3, 0, 2 })
      local worst, lo, hi = 0, math.huge, -math.huge
      world:on_step(function(_, now)
        local vx, _, vz = c:velocity()
        if now > 2 and math.sqrt(vx * vx + vz * vz) > 0.5 then
          worst = math.max(worst, angle_between(c:heading(), math.atan(vx, vz)))
          if rig.foot then local _, y = c:joint_position(rig.foot); lo, hi = math.min(lo, y), math.max(hi, y) end
        end
      end)
      world:run{ seconds = 14 }
      local x, _, z = c:position()
      local off = math.sqrt((x - 3) ^ 2 + (z - 2) ^ 2)
      print(("%s: %s %.2f m from the goal, heading at worst %.1f degrees off its travel, foot lifted %.3f m"):format(short, tostring(c:nav_status()), off,
        math.deg(worst), rig.foot and hi - lo or 0))
      assert.are.equal("arrived", c:nav_status())
      assert.is_true(off < 0.5)
      assert.is_true(worst < math.rad(15))
      if rig.walks then assert.is_true(hi - lo > 0.05, "the feet did not lift: the rig glided") end
    end)

    it("gazes within 15 degrees of a point 45 degrees aside and reaches within 2 cm, on " .. short, function()
      if not have(rig.file) then pending("third-party data not found: " .. rig.file) return end
      local world = adapt.world{ scene = "plaza", seed = 3 }
      local c = spawn(world, rig, "g", { 0, 0, 0 })
      world:step()
      local hx, hy, hz = c:joint_position(rig.head)
      local a = math.rad(45)
      c:gaze_at{ hx + 3 * math.sin(a), hy, hz + 3 * math.cos(a) }
      world:run{ seconds = 2 }
      local gaze = c:flag("gaze_error")
      c:gaze_at(nil)
      -- in front of the left shoulder, 0.7 of the arm out and a little down
      local sx, sy, sz = c:joint_position(rig.shoulder)
      local ex, ey, ez = c:joint_position(rig.hand)
      local arm = math.sqrt((ex - sx) ^ 2 + (ey - sy) ^ 2 + (ez - sz) ^ 2)
      local target = { sx, sy - 0.2 * arm, sz + 0.7 * arm }
      assert.is_true(c:can_reach(target))
      c:reach_for(target, "left")
      world:run{ seconds = 2.5 }
      local reach = c:flag("reach_error_l")
      print(("%s: gaze %.1f degrees off, hand %.1f mm from the target"):format(short, math.deg(gaze), reach * 1000))
      assert.is_true(gaze < math.rad(15))
      assert.is_true(reach < 0.02)
    end)
  end

  for _, rig in ipairs(library) do
    local short = rig.file:match("[^/]+$")
    it("waves and sits on a chair with the clip library, on " .. short, function()
      if not have(rig.file) then pending("third-party data not found: " .. rig.file) return end
      local world = adapt.world{ seed = 3 }
      world:use_local_navigation()
      local chair = adapt.chair{ name = "chair", at = { 0, 0, 0 }, heading = 0, world = world }
      local c = spawn(world, rig, "s", { 0, 0, 2.5 })
      world:step()
      local _, standing = c:joint_position(rig.shoulder)
      assert(c:gesture("wave"))
      local waved = 0
      world:on_step(function() waved = math.max(waved, c:weight("gesture") or 0) end)
      world:run{ seconds = 1 }
      local director = adapt.scheduler(world) -- kept: a scheduler nothing holds is collected
      local run = director:start(adapt.event{ name = "sit", roles = { "who" }, tree = function(me) return chair:use("sit", me) end }, { c })
      for _ = 1, 30 do
        if run.state == "success" or run.state == "failure" then break end
        world:run{ seconds = 0.5 }
      end
      world:run{ seconds = 1.5 }
      local x, y, z = c:joint_position(rig.shoulder)
      print(("%s with the clip library: gesture weight %.2f; sat %s, shoulders %.2f m lower, %.2f m from the chair"):format(short, waved, run.state,
        standing - y, math.sqrt(x * x + z * z)))
      assert.is_true(waved > 0.9)
      assert.are.equal("success", run.state)
      assert.is_true(standing - y > 0.15, "the shoulders did not come down: it did not sit")
    end)
  end

  it("stands in metres whatever its file's units: the fox is 0.79 m, not 79", function()
    local fox = T .. "gltf-khronos/Fox.glb"
    if not have(fox) then pending("third-party data not found") return end
    local world = adapt.world{ scene = "plaza", seed = 3 }
    local f = assert(world:spawn{ name = "fox", model = fox })
    world:step()
    local _, y = f:joint_position("b_Head_05")
    assert.is_true(y > 0.2 and y < 1.0, ("its head at %.2f m"):format(y))
    -- and the humanoid clips are not for it
    local g, err = world:spawn{ name = "fox2", model = fox, clips = "humanoid" }
    assert.is_nil(g)
    assert.matches("longer than it is tall", err)
  end)

  it("refuses a profile that is wrong, naming the key", function()
    local fig = T .. "gltf-khronos/RiggedFigure.glb"
    if not have(fig) then pending("third-party data not found") return end
    local world = adapt.world{ seed = 3 }
    local bad = os.tmpname()
    local f = assert(io.open(bad, "w"))
    f:write('{"feet": {"left": "leg_joint_L_9"}}')
    f:close()
    local c, err = world:spawn{ name = "x", model = fig, rig = bad }
    os.remove(bad)
    assert.is_nil(c)
    assert.matches('"feet": no joint \'leg_joint_L_9\'', err)
    local c2, err2 = world:spawn{ name = "y", model = fig, rig = "/no/such/profile.rig.json" }
    assert.is_nil(c2)
    assert.matches("cannot open", err2)
  end)
end)
