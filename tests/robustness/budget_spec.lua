-- Budgets: a runaway loop in any call the runtime makes into Lua ends with
-- "budget exceeded in ..." in that call alone, and the scene goes on; errors
-- in on_step callbacks and event handlers are contained the same way.
local adapt = require "adapt"
local bt = adapt.bt

-- Runs fn; what was contained meanwhile, as "WHAT failed: MESSAGE" lines
-- (the same goes to stderr), and what Lua's own stderr got (the scheduler's reports).
local function quietly(fn)
  local before = #adapt.contained()
  local real, said = io.stderr, {}
  io.stderr = { write = function(_, ...) for _, s in ipairs { ... } do said[#said + 1] = s end end }
  local ok, err = pcall(fn)
  io.stderr = real
  assert(ok, err)
  local all = adapt.contained()
  for i = math.min(before + 1, #all), #all do
    if all[i] then said[#said + 1] = all[i].what .. " failed (the scene goes on): " .. all[i].message .. "\n" end
  end
  return table.concat(said)
end

describe("budgets", function()
  local before
  setup(function() before = adapt.lua_budget(); adapt.lua_budget(300000) end)
  teardown(function() adapt.lua_budget(before) end)

  it("end a runaway on_step callback alone; the others and the world go on", function()
    local world = adapt.world{}
    local ticks = 0
    world:on_step(function() if world:frame() == 3 then while true do end end end)
    world:on_step(function() ticks = ticks + 1 end)
    world:on_step(function() if world:frame() == 5 then error("a plain error") end end)
    local said = quietly(function() world:run{ frames = 10 } end)
    assert.are.equal(10, ticks)
    assert.are.equal(10, world:frame())
    assert.matches("on_step callback %(.*budget_spec%.lua:%d+%) failed %(the scene goes on%): budget exceeded in on_step callback", said)
    assert.matches("failed %(the scene goes on%): .*a plain error", said)
  end)

  it("end a runaway leaf or condition as the event's failure, naming the node", function()
    local world = adapt.world{}
    local ann = world:spawn{ name = "ann" }
    local director = adapt.scheduler(world)
    local spin = adapt.event{ name = "spin", roles = { "who" }, tree = function() return bt.leaf(function() while true do end end) end }
    local think = adapt.event{ name = "think", roles = { "who" }, priority = 2,
                               tree = function() return bt.condition(function() while true do end end) end }
    local a, b
    quietly(function()
      a = director:start(spin, { ann })
      world:run{ seconds = 0.2 }
      b = director:start(think, { ann })
      world:run{ seconds = 0.2 }
    end)
    assert.are.equal("failure", a.state)
    assert.matches("spin/leaf: .*budget exceeded", a.why)
    assert.are.equal("failure", b.state)
    assert.matches("think/condition: .*budget exceeded", b.why)
  end)

  it("end a runaway handler or Lua filter alone", function()
    local world = adapt.world{}
    local ann = world:spawn{ name = "ann" }
    local heard = 0
    ann:on("done_animation", function() while true do end end)
    ann:on("done_animation", function() heard = heard + 1 end)
    assert(world:register_filter("spin", function() while true do end end))
    local said = quietly(function()
      ann:gesture "wave"
      world:run{ seconds = 3 }
    end)
    assert.are.equal(1, heard)
    assert.matches("the 'done_animation' handler of 'ann' failed %(the scene goes on%): budget exceeded", said)
    local graph = { output = "loco", nodes = { { name = "loco", choreographer = "locomotion" }, { name = "spinning", filter = "spin", input = "loco" } },
                    weights = {} }
    graph.output = "spinning"
    local bo = assert(world:spawn{ name = "bo", graph = graph })
    said = quietly(function() world:run{ frames = 3 } end)
    assert.matches("filter 'spin' %(node 'spinning'%) failed %(the scene goes on%): budget exceeded in filter 'spin' %(node 'spinning'%)", said)
    assert.is_true(bo:exists())
  end)
end)
