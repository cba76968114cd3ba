-- scripts/footsteps.lua: walking on footprints (the paper's section 7.1).
--
-- A walker crosses a pool on stepping stones: the footstep planner finds
-- where each foot may go (only on the stones, never in the water), around
-- a turn and up onto a platform; then she walks a narrow beam to the far
-- side, her feet one in front of the other. Every footprint is drawn on the
-- ground before she starts: blue for the left foot, red for the right.
local adapt = require "adapt"

local course = {}

-- Where a foot may stand: the floor before the pool, the stones, the
-- platforms and the beam (their tops; see world:add_block).
course.start = { at = { 0, 0, -1 }, size = { 2.4, 0, 2.4 } }
course.stones = {
  { at = { 0.15, 0, 0.85 } }, { at = { -0.15, 0, 1.45 } }, { at = { 0.2, 0, 2.05 } },
  { at = { -0.1, 0, 2.7 } }, { at = { 0.25, 0, 3.3 } },
  -- the course turns to the left (+x) here
  { at = { 0.85, 0, 3.75 } }, { at = { 1.5, 0, 3.95 } }, { at = { 2.1, 0, 3.8 } },
}
course.platform = { at = { 3.1, 0, 3.9 }, size = { 1.2, 0.35, 1.4 } }
course.beam = { at = { 5.2, 0, 3.9 }, size = { 3.0, 0.35, 0.16 } }
course.landing = { at = { 7.3, 0, 3.9 }, size = { 1.2, 0.2, 1.4 } } -- a step down off the beam
for _, s in ipairs(course.stones) do s.size = { 0.42, 0.15, 0.42 } end

local STONE, WATER, WOOD = { 0.55, 0.53, 0.50 }, { 0.16, 0.32, 0.55 }, { 0.55, 0.38, 0.22 }

--- Builds the course in a world; returns the patches feet may stand on.
function course.build(world)
  world:add_block{ at = { 1.3, 0, 2.35 }, size = { 4.6, 0.02, 3.7 }, color = WATER } -- the pool: a gap everywhere
  for _, s in ipairs(course.stones) do world:add_block{ at = s.at, size = s.size, color = STONE } end
  world:add_block{ at = course.platform.at, size = course.platform.size, color = STONE }
  world:add_block{ at = course.beam.at, size = course.beam.size, color = WOOD }
  world:add_block{ at = course.landing.at, size = course.landing.size, color = STONE }
  local stones = { course.start, course.platform }
  for _, s in ipairs(course.stones) do stones[#stones + 1] = s end
  return stones, { course.platform, course.beam, course.landing }
end

--- Draws a footprint's sole outline on the ground (blue left, red right).
function course.draw(world, walker, fp)
  local lim = walker:gait_limits()
  local h = fp.heading
  local fx, fz, lx, lz = math.sin(h), math.cos(h), math.cos(h), -math.sin(h)
  local corners = {}
  for i, c in ipairs{ { lim.foot_front, lim.foot_half_width }, { lim.foot_front, -lim.foot_half_width },
                      { -lim.foot_back, -lim.foot_half_width }, { -lim.foot_back, lim.foot_half_width } } do
    corners[i] = { fp.x + c[1] * fx + c[2] * lx, fp.y + 0.006, fp.z + c[1] * fz + c[2] * lz }
  end
  local colour = fp.foot == "l" and { 0.2, 0.45, 1 } or { 1, 0.3, 0.2 }
  for i = 1, 4 do world:draw_line(corners[i], corners[i % 4 + 1], colour) end
end

-- Walks `plan`, printing when the last foot is down.
local function walk(world, walker, plan, what)
  for _, fp in ipairs(plan) do course.draw(world, walker, fp) end
  assert(walker:follow_footsteps(plan))
  while walker:body().stepping do world:run{ seconds = 0.1 } end
  print(("%5.1f s  %s: %d of %d footprints landed"):format(world:time(), what, walker:body().footsteps_landed, #plan))
end

-- Run as a scene (not when a test requires it as a module): plan, draw, walk,
-- seen from the walker's left side.
if ... ~= "scripts.footsteps" then
  local world = adapt.world{ scene = "plaza", seed = 7 }
  local stones, beam = course.build(world)
  local walker = world:spawn{ name = "walker", at = { 0, 0, -0.6 } }
  world:on_step(function()
    local x, y, z = walker:position()
    local h = walker:heading()
    world:camera{ eye = { x + 3.4 * math.cos(h), y + 1.0, z - 3.4 * math.sin(h) }, target = { x, y + 0.6, z } }
  end)
  world:run{ seconds = 0.2 }
  walk(world, walker, assert(walker:plan_footsteps({ 3.0, 0.35, 3.9 }, { surface = stones, radius = 0.2 })), "across the stones")
  world:run{ seconds = 0.5 }
  walk(world, walker, assert(walker:plan_footsteps({ 7.2, 0.2, 3.9 }, { surface = beam, radius = 0.2 })), "along the beam")
  world:run{ seconds = 1 }
end

return course
