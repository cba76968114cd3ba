-- Sitting on the seat: over 20 seeds and four approach directions (one from
-- behind the chair), the sit affordance brings the hips onto the seat's
-- centre, facing the way the chair faces, without walking through it; and
-- standing up steps back out in front.
local adapt = require "adapt"

-- Signed distance from (x, z) to a chair's square footprint.
local function footprint_distance(chair, x, z)
  local dx, dz = x - chair.at[1], z - chair.at[3]
  local c, s = math.cos(chair.heading), math.sin(chair.heading)
  local lx, lz = c * dx - s * dz, s * dx + c * dz
  local qx, qz = math.abs(lx) - chair.half_size, math.abs(lz) - chair.half_size
  local ox, oz = math.max(qx, 0), math.max(qz, 0)
  return math.sqrt(ox * ox + oz * oz) + math.min(math.max(qx, qz), 0)
end

local function angle_between(a, b) return math.abs((a - b + math.pi) % (2 * math.pi) - math.pi) end

local function sit_once(seed, direction)
  local world = adapt.world{ seed = seed }
  world:use_local_navigation()
  local heading = world:random() * 2 * math.pi
  local chair = adapt.chair{ name = "chair", at = { 0.5, 0, -0.3 }, heading = heading, world = world }
  -- start 3 m away in one of four directions relative to the chair's front
  local a = heading + direction * math.pi / 2 + (world:random() - 0.5) * 0.6
  local who = world:spawn{ name = "sitter", at = { 0.5 + 3 * math.sin(a), 0, -0.3 + 3 * math.cos(a) } }
  local director = adapt.scheduler(world)
  local sit = adapt.event{ name = "sit", roles = { "who" }, tree = function(me) return chair:use("sit", me) end }
  local run = director:start(sit, { who })
  local closest = math.huge
  world:on_step(function()
    local x, _, z = who:position()
    closest = math.min(closest, footprint_distance(chair, x, z))
  end)
  for _ = 1, 40 do
    if run.state == "success" or run.state == "failure" then break end
    world:run{ seconds = 0.5 }
  end
  world:run{ seconds = 1.5 } -- the sitting clip settles
  local hx, hy, hz = who:joint_position("hips")
  local result = {
    state = run.state, why = adapt.actor(who).why, closest = closest,
    hips_off = math.sqrt((hx - chair.at[1]) ^ 2 + (hz - chair.at[3]) ^ 2), hips_height = hy,
    heading_off = math.deg(angle_between(who:heading(), heading)),
  }
  -- and up again: it steps out to the front, clear of the chair
  local stand = adapt.event{ name = "stand", roles = { "who" }, tree = function(me) return chair:use("stand", me) end }
  local up = director:start(stand, { who })
  world:run{ seconds = 4 }
  local x, _, z = who:position()
  result.stood = up.state
  result.after = footprint_distance(chair, x, z)
  result.free = chair:is_free()
  world:close()
  return result
end

describe("sitting", function()
  it("puts the hips on the seat from every side, over 20 seeds", function()
    local worst_hips, worst_heading, nearest = 0, 0, math.huge
    for seed = 1, 20 do
      for direction = 0, 3 do
        local r = sit_once(seed, direction)
        local where = ("seed %d, direction %d"):format(seed, direction)
        assert.are.equal("success", r.state, where .. ": " .. tostring(r.why))
        assert.is_true(r.hips_off < 0.05, where .. (": hips %.3f m off the seat centre"):format(r.hips_off))
        assert.is_true(math.abs(r.hips_height - 0.5) < 0.05, where .. (": hips at %.2f m"):format(r.hips_height))
        assert.is_true(r.heading_off < 10, where .. (": heading %.1f degrees off the chair's"):format(r.heading_off))
        assert.is_true(r.closest > 0.05, where .. (": the root came within %.2f m of the chair (or into it)"):format(r.closest))
        assert.are.equal("success", r.stood, where .. ": did not stand up")
        assert.is_true(r.after > 0.3, where .. ": stood up without stepping out")
        assert.is_true(r.free, where .. ": the chair is still taken")
        worst_hips, worst_heading = math.max(worst_hips, r.hips_off), math.max(worst_heading, r.heading_off)
        nearest = math.min(nearest, r.closest)
      end
    end
    print(("sitting: 80 approaches; hips at most %.1f mm off the seat centre, heading at most %.2f degrees off, roots kept %.2f m from the chairs")
      :format(worst_hips * 1000, worst_heading, nearest))
  end)
end)
