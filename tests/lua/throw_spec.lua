-- Props in flight: world:throw_at solves the arc that reaches a point or a
-- character (leading one that walks), says when the speed cannot reach, and
-- a collision trigger hears the prop, its thrower and who was hit.
local adapt = require "adapt"
local bt = require "adapt.bt"

describe("throw_at", function()
  it("lands on a point, hits a standing and a walking character, and names the least speed", function()
    local world = adapt.world{ seed = 1 }
    local ball = assert(world:throw_at{ from = { 0, 1.5, 0 }, target = { 6, 0.11, 4 }, speed = 9 })
    local closest = math.huge
    for _ = 1, 120 do
      world:step()
      local x, y, z = world:prop(ball)
      if x then closest = math.min(closest, math.sqrt((x - 6) ^ 2 + (y - 0.11) ^ 2 + (z - 4) ^ 2)) end
    end
    assert.is_true(closest < 0.1)
    local thrower = world:spawn{ name = "kid", at = { 0, 0, 0 } }
    local target = world:spawn{ name = "dad", at = { 7, 0, 3 } }
    local walker = world:spawn{ name = "mum", at = { -4, 0, 8 } }
    walker:set_velocity{ 1.4, 0, 0 }
    world:run{ seconds = 0.2 }
    local _, since = world:hits()
    local x, y, z = thrower:joint_position("hand_r")
    assert(world:throw_at{ from = { x, y, z }, target = target, speed = 10, by = thrower })
    assert(world:throw_at{ from = { x, y, z }, target = walker, speed = 10, by = thrower })
    world:run{ seconds = 1.5 }
    local hits = world:hits(since)
    local hit = {}
    for _, h in ipairs(hits) do hit[h.character.name] = h.thrower and h.thrower.name or "?" end
    assert.are.same({ dad = "kid", mum = "kid" }, hit) -- both, and never the thrower itself
    local ok, why = world:throw_at{ from = { 0, 1, 0 }, target = { 40, 0, 0 }, speed = 12 }
    assert.is_nil(ok)
    assert.matches("out of reach at 12.0 m/s %(40.0 m away, %-1.0 m up: it needs 19.%d m/s%)", why)
  end)

  it("tells a collision trigger the prop, the thrower and who was hit", function()
    local world = adapt.world{ seed = 1 }
    local director = adapt.scheduler(world)
    local kid = world:spawn{ name = "kid", at = { 0, 0, 0 } }
    local dad = world:spawn{ name = "dad", at = { 0, 0, 5 } }
    local heard
    local react = adapt.event{ name = "react", roles = { "hit", "culprit" }, tree = function(hit, culprit)
      return bt.leaf(function() heard = hit.name .. " was hit by " .. culprit.name end)
    end }
    director:trigger{ event = react, collision = true, cast = function(c, _, info) return { c, info.thrower } end }
    assert(world:throw_at{ from = { 0, 1.5, 0.4 }, target = dad, speed = 9, by = kid })
    world:run{ seconds = 1.5 }
    assert.are.equal("dad was hit by kid", heard)
  end)
end)
