-- Formations for talk: the two-person conversation (Figure 7) and groups of
-- three and four stand with neighbours 1.0-1.4 m apart, each torso facing
-- within 20 degrees of the partner or the circle's centre while they talk.
local adapt = require "adapt"
local conversation = dofile("events/conversation.lua")
local group = dofile("events/group_conversation.lua")

-- The way a torso faces, from its shoulders (the right one on the left when
-- seen from the front), as a heading.
local function torso_heading(c)
  local lx, _, lz = c:joint_position("upper_arm_l")
  local rx, _, rz = c:joint_position("upper_arm_r")
  local sx, sz = rx - lx, rz - lz -- points to its right
  return math.atan(sz, -sx)
end

local function angle_between(a, b) return math.abs((a - b + math.pi) % (2 * math.pi) - math.pi) end

local function talk(n, seed)
  local world = adapt.world{ seed = seed }
  world:use_local_navigation()
  local people = {}
  for i = 1, n do
    local a = 2 * math.pi * i / n + world:random()
    people[i] = world:spawn{ name = "p" .. i, at = { 5 * math.sin(a), 0, 1 + 5 * math.cos(a) } }
  end
  local director = adapt.scheduler(world)
  local run = director:start(n == 2 and conversation or group[n], people, { { 0, 0, 1 }, { turns = 40 } })
  local placed = false
  for _ = 1, 40 do -- until every one stands still in the formation
    world:run{ seconds = 0.5 }
    placed = run.state == "running"
    for _, p in ipairs(people) do
      local vx, _, vz = p:velocity()
      placed = placed and p:nav_status() ~= "moving" and vx * vx + vz * vz < 1e-6
    end
    if placed then break end
  end
  assert.is_true(placed, ("%d people never stood in formation"):format(n))
  local near, far, worst = math.huge, 0, 0
  for _ = 1, 60 do -- two seconds of talk: gestures and gazes at the speakers
    world:run{ frames = 2 }
    local cx, cz = 0, 0
    for _, p in ipairs(people) do local x, _, z = p:position(); cx, cz = cx + x / n, cz + z / n end
    for i, p in ipairs(people) do
      local x, _, z = p:position()
      local qx, _, qz = people[i % n + 1]:position()
      local d = math.sqrt((x - qx) ^ 2 + (z - qz) ^ 2)
      near, far = math.min(near, d), math.max(far, d)
      worst = math.max(worst, math.deg(angle_between(torso_heading(p), math.atan(cx - x, cz - z))))
    end
  end
  assert.are.equal("running", run.state)
  world:close()
  return near, far, worst
end

describe("formations for talk", function()
  for _, n in ipairs { 2, 3, 4 } do
    it(("place %d people to face each other"):format(n), function()
      for seed = 1, 3 do
        local near, far, worst = talk(n, seed)
        print(("formation of %d (seed %d): neighbours %.2f-%.2f m apart, torsos at most %.1f degrees off the centre")
          :format(n, seed, near, far, worst))
        assert.is_true(near >= 1.0 and far <= 1.4)
        assert.is_true(worst <= 20)
      end
    end)
  end

  it("keep the side each one comes from", function()
    local world = adapt.world{}
    local a = adapt.actor(world:spawn{ name = "a", at = { -3, 0, 0 } })
    local b = adapt.actor(world:spawn{ name = "b", at = { 3, 0, 0.5 } })
    local c = adapt.actor(world:spawn{ name = "c", at = { 0, 0, 4 } })
    local slots = require("adapt.actor").formation_slots({ a, b, c }, { 0, 0, 0 })
    assert.is_true(slots[1][1] < 0 and slots[2][1] > 0 and slots[3][3] > 0)
    for i = 1, 3 do
      local j = i % 3 + 1
      assert.is_true(math.abs(math.sqrt((slots[i][1] - slots[j][1]) ^ 2 + (slots[i][3] - slots[j][3]) ^ 2) - 1.2) < 1e-6)
    end
  end)
end)
