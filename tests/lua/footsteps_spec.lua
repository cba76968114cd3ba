-- Walking on footprints: every foot lands within 3 cm and 10 degrees of its
-- footprint and stays put while it bears weight (1 cm), on straight, turning
-- and random sequences within the gait's limits and over the stepping-stones
-- course (no foot ever down in the water); steps out of reach are refused
-- with their number and the limit; the planner crosses the stones, walks the
-- beam with the feet in line, reports courses it cannot cross, and go_to
-- walks a planned way; the Actor leaf ends when the last foot lands.
package.path = "./?.lua;" .. package.path
local adapt = require "adapt"
local course = require "scripts.footsteps"

local function angle_between(a, b) return math.abs((a - b + math.pi) % (2 * math.pi) - math.pi) end

local JOINT = { l = "foot_l", r = "foot_r" }
local TOES = { l = "toes_l", r = "toes_r" }

-- Follows footprints to the end, measuring each landing (distance and angle
-- from its footprint) and how far each foot moved while it bore the body
-- (from its landing to the next footprint's). `watch(world)` runs each step.
local function walk(world, c, steps, watch)
  local result = { worst = 0, worst_angle = 0, slide = 0, landed = 0 }
  assert(c:follow_footsteps(steps))
  local planted -- { foot, x, z } of the last landing
  for _ = 1, 60 * 60 do
    world:step()
    if watch then watch(world) end
    local b = c:body()
    if planted then
      local x, _, z = c:joint_position(JOINT[planted.foot])
      result.slide = math.max(result.slide, math.sqrt((x - planted.x) ^ 2 + (z - planted.z) ^ 2))
    end
    if b.footsteps_landed > result.landed then
      result.landed = b.footsteps_landed
      local s = steps[result.landed]
      local x, _, z = c:joint_position(JOINT[s.foot])
      local tx, _, tz = c:joint_position(TOES[s.foot])
      local sx, sz = s.x or s[1], s.z or s[2]
      result.worst = math.max(result.worst, math.sqrt((x - sx) ^ 2 + (z - sz) ^ 2))
      result.worst_angle = math.max(result.worst_angle, math.deg(angle_between(math.atan(tx - x, tz - z), s.heading or s[3])))
      planted = { foot = s.foot, x = x, z = z }
    end
    if not b.stepping then break end
  end
  return result
end

-- Footprints along a path turning `turn` degrees per step, `length` apart.
local function path(c, n, length, turn, width)
  local feet = c:feet()
  local x, z, h = 0.5 * (feet[1].x + feet[2].x), 0.5 * (feet[1].z + feet[2].z), c:heading()
  local steps = {}
  for i = 1, n do
    local foot = i % 2 == 1 and "l" or "r"
    h = h + math.rad(turn)
    x, z = x + length * math.sin(h), z + length * math.cos(h)
    local side = foot == "l" and 1 or -1
    steps[i] = { x + side * width * math.cos(h), z - side * width * math.sin(h), h, foot = foot }
  end
  return steps
end

describe("footsteps", function()
  it("land on given footprints, straight and turning, and stay put while they bear weight", function()
    for _, case in ipairs { { 0.55, 0 }, { 0.4, 12 }, { 0.3, -15 }, { 0.6, 5 } } do
      local world = adapt.world{ seed = 1 }
      local c = world:spawn{ name = "walker", at = { 0, 0, 0 } }
      world:run{ seconds = 0.3 }
      local steps = path(c, 10, case[1], case[2], 0.09)
      local r = walk(world, c, steps)
      print(("\nfootsteps %.2f m, %d deg a step: %d landed, worst %.1f mm and %.1f deg off, slide %.1f mm")
        :format(case[1], case[2], r.landed, r.worst * 1000, r.worst_angle, r.slide * 1000))
      assert.are.equal(#steps, r.landed)
      assert.is_true(r.worst < 0.03)
      assert.is_true(r.worst_angle < 10)
      assert.is_true(r.slide < 0.01)
      -- it ends on its feet where the last two footprints are
      local x, _, z = c:position()
      local a, b = steps[#steps], steps[#steps - 1]
      assert.is_true(math.sqrt((x - 0.5 * (a[1] + b[1])) ^ 2 + (z - 0.5 * (a[2] + b[2])) ^ 2) < 0.05)
      -- and comes to rest in its stride: a foot that moves after is lifted
      -- (it gathers its feet with a step), never dragged along the ground
      local drag = 0
      local at = {}
      for _, fp in ipairs { a, b } do local px, py, pz = c:joint_position(JOINT[fp.foot]); at[fp.foot] = { px, py, pz, down = true } end
      for _ = 1, 90 do
        world:step()
        for foot, p in pairs(at) do
          local px, py, pz = c:joint_position(JOINT[foot])
          local down = py < p[2] + 0.01
          if down and not p.down then p[1], p[3] = px, pz end -- landed again: held from here
          if down then drag = math.max(drag, math.sqrt((px - p[1]) ^ 2 + (pz - p[3]) ^ 2)) end
          p.down = down
        end
      end
      print(("  at rest in its stride: a foot on the ground moved %.1f mm"):format(drag * 1000))
      assert.is_true(drag < 0.01)
    end
  end)

  it("land on a random sequence within the gait's limits", function()
    local world = adapt.world{ seed = 11 }
    local c = world:spawn{ name = "walker", at = { 0, 0, 0 } }
    world:run{ seconds = 0.3 }
    local lim = c:gait_limits()
    local feet = c:feet()
    local support = feet[2] -- the left foot steps first
    local steps = {}
    for i = 1, 16 do
      local foot = i % 2 == 1 and "l" or "r"
      local side = foot == "l" and 1 or -1
      local length = 0.1 + world:random() * 0.5
      local width = 0.05 + world:random() * 0.25
      local turn = math.rad(-15 + world:random() * 35) -- outward up to 20, inward up to 15
      local sh = support.heading or support[3]
      local sx, sz = support.x or support[1], support.z or support[2]
      local fx, fz, lx, lz = math.sin(sh), math.cos(sh), math.cos(sh), -math.sin(sh)
      local s = { sx + length * fx + side * width * lx, sz + length * fz + side * width * lz, sh + side * turn, foot = foot }
      assert.is_true(math.sqrt(length ^ 2 + width ^ 2) < lim.max_reach)
      steps[i], support = s, s
    end
    local r = walk(world, c, steps)
    print(("\nrandom footsteps: %d landed, worst %.1f mm and %.1f deg off, slide %.1f mm"):format(r.landed, r.worst * 1000, r.worst_angle, r.slide * 1000))
    assert.are.equal(#steps, r.landed)
    assert.is_true(r.worst < 0.03 and r.worst_angle < 10 and r.slide < 0.01)
  end)

  it("cross the stepping stones without a foot in the water, around the turn and up the step", function()
    local world = adapt.world{ seed = 7 }
    local stones, beam = course.build(world)
    local c = world:spawn{ name = "walker", at = { 0, 0, -0.6 } }
    world:run{ seconds = 0.2 }
    local across = assert(c:plan_footsteps({ 3.0, 0.35, 3.9 }, { surface = stones, radius = 0.2 }))
    -- every sole inside a stone (the planner's promise), checked here on its own
    local lim = c:gait_limits()
    local function inside(p, x, z)
      local dx, dz = x - p.at[1], z - p.at[3]
      local h = p.heading or 0
      local u, v = math.cos(h) * dx - math.sin(h) * dz, math.sin(h) * dx + math.cos(h) * dz
      return math.abs(u) <= p.size[1] / 2 + 1e-4 and math.abs(v) <= p.size[3] / 2 + 1e-4
    end
    local function on_a_stone(x, z) for _, p in ipairs(stones) do if inside(p, x, z) then return p end end end
    local rose = false
    for _, fp in ipairs(across) do
      for _, s in ipairs{ { lim.foot_front, 1 }, { lim.foot_front, -1 }, { -lim.foot_back, -1 }, { -lim.foot_back, 1 } } do
        local x = fp.x + s[1] * math.sin(fp.heading) + s[2] * lim.foot_half_width * math.cos(fp.heading)
        local z = fp.z + s[1] * math.cos(fp.heading) - s[2] * lim.foot_half_width * math.sin(fp.heading)
        assert.is_truthy(on_a_stone(x, z))
      end
      if fp.y > 0.3 then rose = true end
    end
    assert.is_true(rose) -- up onto the platform
    -- over the water a foot is never lower than a stone's top
    local lowest = math.huge
    local function watch()
      for _, foot in ipairs { "l", "r" } do
        local x, y, z = c:joint_position(JOINT[foot])
        if not on_a_stone(x, z) then lowest = math.min(lowest, y) end
      end
    end
    local r = walk(world, c, across, watch)
    print(("\nstepping stones: %d footprints (%d placements searched), worst %.1f mm and %.1f deg off, slide %.1f mm, lowest ankle over water %.3f m")
      :format(#across, across.expanded, r.worst * 1000, r.worst_angle, r.slide * 1000, lowest))
    assert.are.equal(#across, r.landed)
    assert.is_true(r.worst < 0.03 and r.worst_angle < 10 and r.slide < 0.01)
    assert.is_true(lowest > 0.15 + 0.05) -- the stones' top and then some (the ankle stands 8 cm over the sole)
    local _, hy = c:joint_position("hips")
    assert.is_true(hy > 0.35 + 0.8) -- the body went up with the feet
    -- come to rest: the walk fades to standing with both feet where they landed
    local rest = 0
    for _ = 1, 90 do
      world:step()
      for k = 0, 1 do
        local fp = across[#across - k]
        local x, _, z = c:joint_position(JOINT[fp.foot])
        rest = math.max(rest, math.sqrt((x - fp.x) ^ 2 + (z - fp.z) ^ 2))
      end
    end
    print(("at rest: feet within %.1f mm of the last two footprints over 1.5 s"):format(rest * 1000))
    assert.is_true(rest < 0.01)

    -- the beam: feet one in front of the other, never off it
    local along = assert(c:plan_footsteps({ 7.2, 0.2, 3.9 }, { surface = beam, radius = 0.2 }))
    local narrowest = math.huge
    for i = 2, #along - 1 do
      if along[i].x > 3.8 and along[i].x < 6.6 then
        narrowest = math.min(narrowest, math.abs(along[i].z - 3.9))
        assert.is_true(math.abs(along[i].z - 3.9) <= 0.08 - lim.foot_half_width + 1e-3)
      end
    end
    assert.is_true(math.abs(along[#along].y - 0.2) < 1e-3) -- and down off its end
    local rb = walk(world, c, along)
    print(("beam: %d footprints, worst %.1f mm off"):format(#along, rb.worst * 1000))
    assert.are.equal(#along, rb.landed)
    assert.is_true(rb.worst < 0.03)
  end)

  it("refuses steps out of reach, naming the step and the limit", function()
    local world = adapt.world{ seed = 1 }
    local c = world:spawn{ name = "walker", at = { 0, 0, 0 } }
    world:run{ seconds = 0.3 }
    local steps = path(c, 5, 0.5, 0, 0.09)
    steps[3] = { steps[2][1] - 0.18, steps[2][2] + 1.0, 0, foot = "l" }
    local ok, why = c:follow_footsteps(steps)
    assert.is_nil(ok)
    assert.matches("footstep 3: a step 1.00 m long is beyond the gait's 0.%d+ m", why)
    steps = path(c, 4, 0.4, 0, 0.09)
    steps[2].foot = "l"
    ok, why = c:follow_footsteps(steps)
    assert.is_nil(ok)
    assert.matches("footstep 2: the left foot steps twice", why)
    steps = path(c, 4, 0.4, 0, 0.09)
    steps[4][3] = steps[3][3] + math.rad(80)
    ok, why = c:follow_footsteps(steps)
    assert.matches("footstep 4: a turn of 80 degrees", why)
    assert.has_error(function() c:follow_footsteps{ { 0, "far", 0, foot = "l" } } end, "footstep 1: 'z' must be a number")
    assert.has_error(function() c:follow_footsteps{ { 0, 1, 0, foot = "x" } } end, "footstep 1: foot must be \"l\" or \"r\"")
    -- nothing was started by the refusals
    assert.is_false(c:body().stepping)
  end)

  it("says so when no footholds lead to the goal", function()
    local world = adapt.world{ seed = 1 }
    local c = world:spawn{ name = "walker", at = { 0, 0, 0 } }
    world:run{ seconds = 0.2 }
    local surface = { { at = { 0, 0, 0 }, size = { 1, 0, 1 } }, { at = { 0, 0, 3 }, size = { 1, 0, 1 } } } -- 2 m of nothing between
    local plan, why = c:plan_footsteps({ 0, 0, 3 }, { surface = surface })
    assert.is_nil(plan)
    assert.matches("the closest stance is 2%.%d%d m from it", why) -- the first patch's far edge
    -- a small island: every foothold is searched, and that is said
    plan, why = c:plan_footsteps({ 0, 0, 3 }, { surface = { { at = { 0, 0, 0 }, size = { 0.5, 0, 0.4 } } } })
    assert.is_nil(plan)
    assert.matches("no footholds lead to the goal %(the closest stance is 2%.%d%d m from it", why)
  end)

  it("plan over the navigation mesh, around what stands in the way", function()
    local world = adapt.world{ scene = "plaza", seed = 5 }
    assert(world:build_navmesh{})
    local c = world:spawn{ name = "walker", at = { 6, 0, 3.2 } }
    assert(c:go_to{ 6, 0, 3.5 }) -- it has a navigation agent
    world:run{ seconds = 2 }
    -- the plaza's pillar at (6, 6), 0.6 m square, stands on the straight way
    local plan = assert(c:plan_footsteps({ 6, 0, 8.5 }, { surface = "navmesh", radius = 0.2 }))
    local nearest = math.huge
    for _, fp in ipairs(plan) do
      nearest = math.min(nearest, math.max(math.abs(fp.x - 6), math.abs(fp.z - 6)) - 0.3)
    end
    print(("\nround the pillar: %d footprints (%d placements searched), the nearest %.2f m from it"):format(#plan, plan.expanded, nearest))
    assert.is_true(nearest > 0.1)
    local r = walk(world, c, plan)
    assert.are.equal(#plan, r.landed)
    local x, _, z = c:position()
    assert.is_true(math.sqrt((x - 6) ^ 2 + (z - 8.5) ^ 2) < 0.25)
    -- its agent came along: navigating again starts from where the feet took it
    assert(c:go_to{ 6, 0, 10 })
    world:step()
    local x2, _, z2 = c:position()
    assert.is_true(math.sqrt((x2 - x) ^ 2 + (z2 - z) ^ 2) < 0.05)
  end)

  it("walk a planned way with go_to and the Actor leaf", function()
    local world = adapt.world{ seed = 3 }
    local c = world:spawn{ name = "walker", at = { 0, 0, 0 } }
    world:add_block{ at = { 0, 0, 2 }, size = { 2, 0.12, 1 } } -- a low step on the way: stood on, heights from the ground
    world:run{ seconds = 0.2 }
    assert(c:go_to({ 0.5, 0, 3.5 }, { footsteps = true, radius = 0.15 }))
    local highest = 0
    for _ = 1, 60 * 15 do
      world:step()
      local _, y = c:joint_position("foot_l")
      highest = math.max(highest, y)
      if not c:body().stepping then break end
    end
    local x, _, z = c:position()
    assert.is_true(math.sqrt((x - 0.5) ^ 2 + (z - 3.5) ^ 2) < 0.2)
    assert.is_true(highest > 0.12) -- it stepped up onto the block and down off it

    local bt = adapt.bt
    local a = adapt.actor(c)
    local steps = path(c, 6, 0.5, 0, 0.09)
    local tree = bt.sequence{ a:follow_footsteps(steps), a:follow_footsteps(function() return path(c, 4, 0.4, 10, 0.09) end) }
    local runner = bt.runner(tree, { clock = function() return world:time() end })
    local status
    for _ = 1, 60 * 20 do
      world:step()
      status = runner:tick()
      if status ~= "running" then break end
    end
    assert.are.equal("success", status)
    assert.are.equal(4, c:body().footsteps_landed)
    -- terminated, the leaf lets the step under way land and stops there, standing
    local long = path(c, 12, 0.5, 0, 0.09)
    local walker = bt.runner(a:follow_footsteps(long), { clock = function() return world:time() end })
    for _ = 1, 60 do world:step(); walker:tick() end
    assert.matches("on footprints: %d landed", require("adapt.inspect").text(world)) -- the overlay says so
    local landed_then = c:body().footsteps_landed
    for _ = 1, 60 * 3 do
      world:step()
      if walker:terminate() then break end -- asked every tick until the last foot is down
    end
    assert.is_false(c:body().stepping)
    assert.is_true(c:body().footsteps_landed <= landed_then + 1 and c:body().footsteps_landed < #long)
    local far = { { 5, 5, 0, foot = "l" } }
    local fail = bt.runner(a:follow_footsteps(far), { clock = function() return world:time() end })
    assert.are.equal("failure", fail:tick())
    assert.matches("footstep 1:", a.why)
  end)
end)
