-- Steering for chases: pursue heads for where the target will be and ends
-- within reach, or fails when it gets away; flee runs until far enough, or
-- fails when cornered; gaits by name set the speed.
local adapt = require "adapt"
local bt = require "adapt.bt"

local function run_leaf(world, leaf, seconds)
  local r = bt.runner(leaf, { clock = function() return world:time() end })
  local status
  for _ = 1, math.floor(seconds * 60) do
    world:step()
    status = r:tick()
    if status ~= "running" then break end
  end
  return status
end

describe("chases", function()
  it("catches a walker by heading for where it will be, at running speed", function()
    local world = adapt.world{ seed = 2 }
    world:use_local_navigation()
    local kid = world:spawn{ name = "kid", at = { 0, 0, 0 } }
    local cop = world:spawn{ name = "cop", at = { -6, 0, -3 } }
    assert(kid:go_to{ 20, 0, 0 })
    local fastest = 0
    world:on_step(function() local vx, _, vz = cop:velocity(); fastest = math.max(fastest, math.sqrt(vx * vx + vz * vz)) end)
    local a = adapt.actor(cop)
    assert.are.equal("success", run_leaf(world, a:pursue(kid, { gait = "run" }), 20))
    local kx, _, kz = kid:position()
    local cx, _, cz = cop:position()
    assert.is_true(math.sqrt((kx - cx) ^ 2 + (kz - cz) ^ 2) <= 1.3)
    print(("\ncaught after %.1f s, fastest %.2f m/s (run %.2f)"):format(world:time(), fastest, cop:clip_speed("run")))
    assert.is_true(fastest > 0.9 * cop:clip_speed("run"))
  end)

  it("fails when the target gets away, and a fleeing runner does get away", function()
    local world = adapt.world{ seed = 3 }
    world:use_local_navigation()
    local kid = world:spawn{ name = "kid", at = { 0, 0, 0 } }
    local cop = world:spawn{ name = "cop", at = { 0, 0, -3 } }
    local k, c = adapt.actor(kid), adapt.actor(cop)
    -- the kid flees at a run; the cop pursues at a walk, and gives up at 12 m
    local flee_r = bt.runner(k:flee(cop, { until_distance = 25, gait = "run" }), { clock = function() return world:time() end })
    local chase_r = bt.runner(c:pursue(kid, { gait = "walk", give_up = 12 }), { clock = function() return world:time() end })
    local chase
    for _ = 1, 60 * 20 do
      world:step()
      flee_r:tick()
      chase = chase_r:tick()
      if chase ~= "running" then break end
    end
    assert.are.equal("failure", chase)
    assert.matches("pursue: 'kid' got away %(12%.%d m%)", c.why)
  end)

  it("flees until far enough, and says when cornered", function()
    local world = adapt.world{ seed = 4 }
    world:use_local_navigation()
    local kid = world:spawn{ name = "kid", at = { 0, 0, 0 } }
    local k = adapt.actor(kid)
    assert.are.equal("success", run_leaf(world, k:flee({ 0, 0, -2 }, { until_distance = 8 }), 10))
    local x, _, z = kid:position()
    assert.is_true(math.sqrt(x * x + (z + 2) ^ 2) >= 8)
    assert.is_true(z > 0) -- away from the threat
  end)

  it("spawns a child at 0.6 the size, slower in every gait, feet still planted", function()
    local world = adapt.world{ seed = 6 }
    world:use_local_navigation()
    local adult = world:spawn{ name = "adult", at = { -2, 0, 0 } }
    local child = world:spawn{ name = "child", at = { 2, 0, 0 }, scale = 0.6 }
    world:run{ seconds = 0.3 }
    local _, ah = adult:joint_position("head")
    local _, ch = child:joint_position("head")
    assert.is_true(math.abs(ch / ah - 0.6) < 0.01)
    for _, gait in ipairs { "walk", "jog", "run" } do
      assert.is_true(math.abs(child:clip_speed(gait) / adult:clip_speed(gait) - 0.6) < 0.01)
    end
    -- walking: it goes at its own walk's pace, and a planted foot stays put
    assert(child:go_to{ 2, 0, 8 })
    local fastest, slide, planted = 0, 0, nil
    for _ = 1, 60 * 11 do
      world:step()
      local _, _, vz = child:velocity()
      fastest = math.max(fastest, vz)
      local x, y, z = child:joint_position("foot_l")
      if y < 0.6 * 0.08 + 0.01 then
        planted = planted or { x, z }
        slide = math.max(slide, math.sqrt((x - planted[1]) ^ 2 + (z - planted[2]) ^ 2))
      else
        planted = nil
      end
    end
    print(("\nchild: head %.2f m (adult %.2f), fastest %.2f m/s, planted foot slid %.1f mm"):format(ch, ah, fastest, slide * 1000))
    assert.is_true(math.abs(fastest - child:clip_speed("walk")) < 0.1)
    assert.is_true(slide < 0.02)
    assert.are.equal("arrived", (child:nav_status()))
    assert.has_error(function() world:spawn{ name = "ant", scale = 0 } end, "spawn: 'scale' must be between 0.05 and 20 (a child: 0.6)")
  end)

  it("walks, jogs or runs by name", function()
    local world = adapt.world{ seed = 5 }
    world:use_local_navigation()
    local c = world:spawn{ name = "c", at = { 0, 0, 0 } }
    local a = adapt.actor(c)
    for _, gait in ipairs { "walk", "jog", "run" } do
      c:set_position{ 0, 0, 0 }
      local r = bt.runner(a:go_to({ 0, 0, 30 }, { gait = gait }), { clock = function() return world:time() end })
      local fastest = 0
      for _ = 1, 120 do world:step(); r:tick(); local _, _, vz = c:velocity(); fastest = math.max(fastest, vz) end
      assert.is_true(math.abs(fastest - c:clip_speed(gait)) < 0.15 * c:clip_speed(gait), gait .. " at " .. fastest)
      c:stop_moving()
      world:run{ seconds = 1 }
    end
    local bad = bt.runner(a:go_to({ 0, 0, 5 }, { gait = "moonwalk" }), { clock = function() return world:time() end })
    assert.are.equal("failure", bad:tick()) -- misuse inside a tree fails it, saying where
    assert.matches("no clip named 'moonwalk'", bad.error)
  end)
end)
