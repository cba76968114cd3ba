-- Reach that lets go, with either hand; props picked up, put down and handed
-- over hand to hand.
local adapt = require "adapt"
local bt = require "adapt.bt"

local function run(world, node, seconds)
  local r = bt.runner(node, { clock = function() return world:time() end })
  local status = "running"
  for _ = 1, math.floor((seconds or 8) * 30) do
    status = r:tick()
    if status ~= "running" then break end
    world:run{ frames = 2 }
  end
  return status
end

local function distance(a, b) return math.sqrt((a[1] - b[1]) ^ 2 + (a[2] - b[2]) ^ 2 + (a[3] - b[3]) ^ 2) end
local function joint(c, name) return { c:joint_position(name) } end

describe("reach", function()
  it("uses the hand on the target's side, gets within 1 cm, and lets go", function()
    for _, case in ipairs { { point = { 0.35, 1.2, 0.35 }, hand = "left", node = "reach_l", tip = "fingers_l" },
                            { point = { -0.35, 1.2, 0.35 }, hand = "right", node = "reach", tip = "fingers_r" } } do
      local world = adapt.world{}
      local c = world:spawn{ name = "ada" }
      local a = adapt.actor(c)
      local best, hand = math.huge, nil
      world:on_step(function()
        local b = c:body()
        if b.reaching then hand = b.reach_hand; best = math.min(best, distance(joint(c, case.tip), case.point)) end
      end)
      assert.are.equal("success", run(world, a:reach_for(case.point, { tolerance = 0.01 })))
      assert.are.equal(case.hand, hand)
      assert.is_true(best <= 0.011, ("%s hand %.1f mm from the target"):format(case.hand, best * 1000))
      assert.is_true(c:weight(case.node) <= 0.01, "the arm stayed out")
      print(("reach with the %s hand: %.1f mm from the target, then released"):format(case.hand, best * 1000))
    end
  end)

  it("holds when asked, until released", function()
    local world = adapt.world{}
    local c = world:spawn{ name = "ada" }
    local a = adapt.actor(c)
    assert.are.equal("success", run(world, a:reach_for({ -0.35, 1.2, 0.35 }, { hold = true })))
    world:run{ seconds = 1 }
    assert.is_true(c:weight("reach") > 0.99)
    assert.are.equal("success", run(world, a:release()))
    assert.is_true(c:weight("reach") <= 0.01)
  end)

  it("steps closer for a target a little out of reach", function()
    local world = adapt.world{}
    local c = world:spawn{ name = "ada" }
    local target = { -0.2, 1.2, 1.2 }
    local now, step = c:can_reach(target)
    assert.is_false(now)
    assert.is_true(step > 0.2 and step < 0.7)
    assert.are.equal("success", run(world, adapt.actor(c):reach_for(target)))
    local _, _, z = c:position()
    assert.is_true(z > 0.2, "it did not step")
  end)
end)

describe("props from hand to hand", function()
  it("picks up, gives at contact with both hands together, and puts down", function()
    local world = adapt.world{}
    local ann = world:spawn{ name = "ann" }
    local ben = world:spawn{ name = "ben", at = { 0, 0, 1.2 }, heading = math.pi }
    local a, b = adapt.actor(ann), adapt.actor(ben)
    local cup = world:place{ at = { -0.3, 1.0, 0.45 }, radius = 0.04 }
    assert.are.equal("success", run(world, a:pick_up(cup)))
    assert.are.equal(cup, ann:held())
    -- the hand-over: watch the moment the prop changes hands
    -- (it changes hands between two steps: the poses then are the last step's)
    local at_transfer, last
    world:on_step(function()
      local _, _, _, holder = world:prop(cup)
      if holder == "ben" and not at_transfer then at_transfer = last end
      local closest = math.huge
      for _, x in ipairs { "fingers_l", "fingers_r" } do
        for _, y in ipairs { "fingers_l", "fingers_r" } do closest = math.min(closest, distance(joint(ann, x), joint(ben, y))) end
      end
      last = closest
    end)
    local gave = run(world, a:give(cup, b))
    assert.are.equal("success", gave, a.why)
    assert.are.equal(cup, ben:held())
    assert.is_nil(ann:held())
    assert.is_true(at_transfer and at_transfer <= 0.05, ("hands %.3f m apart at the transfer"):format(at_transfer or -1))
    assert.is_true(ann:weight("reach") <= 0.01 and ann:weight("reach_l") <= 0.01 and ben:weight("reach") <= 0.01 and ben:weight("reach_l") <= 0.01)
    print(("hand-over: hands %.1f cm apart when the cup changed hands"):format(at_transfer * 100))
    local put = run(world, b:put_down{ 0.3, 0.9, 0.7 })
    assert.are.equal("success", put, b.why)
    assert.is_nil(ben:held())
    local ok = run(world, b:give(cup, a))
    assert.are.equal("failure", ok)
    assert.matches("does not hold", b.why)
  end)
end)
