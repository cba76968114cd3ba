-- Specs for adapt.bt: node semantics, termination over several ticks,
-- weighted random pairing, errors naming the node path, the status trace.
local bt = require "adapt.bt"

-- A leaf that runs for `ticks` ticks then reports `result`; stopping it takes
-- `stop_ticks` ticks. `log` collects what happened.
local function task(name, ticks, result, log, stop_ticks)
  local stopping = 0
  return bt.leaf {
    name = name,
    run = function()
      log[#log + 1] = name .. " start"
      for _ = 1, ticks do bt.yield() end
      log[#log + 1] = name .. " " .. tostring(result)
      return result
    end,
    stop = function()
      stopping = stopping + 1
      if stopping <= (stop_ticks or 0) then return false end
      log[#log + 1] = name .. " stopped"
      return true
    end,
  }
end

-- Ticks a runner until it finishes; returns its status and how many ticks.
local function run(tree, options)
  local r = bt.runner(tree, options)
  for i = 1, 1000 do
    local s = r:tick()
    if s ~= "running" then return s, i, r end
  end
  error("did not finish")
end

describe("behavior tree nodes", function()
  local cases = {
    { "sequence succeeds when all do", function(l) return bt.sequence{ task("a", 1, true, l), task("b", 0, true, l) } end, "success", 2 },
    { "sequence fails at the first failure", function(l) return bt.sequence{ task("a", 0, false, l), task("b", 0, true, l) } end, "failure", 1 },
    { "selector succeeds at the first success", function(l) return bt.selector{ task("a", 0, false, l), task("b", 2, true, l) } end, "success", 3 },
    { "selector fails when all do", function(l) return bt.selector{ task("a", 0, false, l), task("b", 0, false, l) } end, "failure", 1 },
    { "parallel succeeds when all do", function(l) return bt.parallel{ task("a", 1, true, l), task("b", 3, true, l) } end, "success", 4 },
    { "parallel fails at the first failure", function(l) return bt.parallel{ task("a", 1, false, l), task("b", 9, true, l) } end, "failure", 2 },
    { "race: the first to finish decides", function(l) return bt.race{ task("a", 2, false, l), task("b", 9, true, l) } end, "failure", 3 },
    { "loop n times (the next round starts in the tick the last ended)", function(l) return bt.loop(3, task("a", 1, true, l)) end, "success", 4 },
    { "loop n fails on a failure", function(l) return bt.loop(3, task("a", 0, false, l)) end, "failure", 1 },
    { "loop until success", function(l)
        local n = 0
        return bt.until_success(bt.leaf(function() n = n + 1; return n >= 3 end))
      end, "success", 3 },
    { "loop until failure", function(l)
        local n = 0
        return bt.until_failure(bt.leaf(function() n = n + 1; return n < 4 end))
      end, "success", 4 },
    { "invert", function(l) return bt.invert(task("a", 0, true, l)) end, "failure", 1 },
    { "succeed", function(l) return bt.succeed(task("a", 0, false, l)) end, "success", 1 },
    { "fail", function(l) return bt.fail(task("a", 0, true, l)) end, "failure", 1 },
    { "a bare succeed", function() return bt.succeed() end, "success", 1 },
    { "condition", function() return bt.condition(function() return false end) end, "failure", 1 },
  }
  for _, case in ipairs(cases) do
    it(case[1], function()
      local log = {}
      local status, ticks = run(case[2](log))
      assert.are.equal(case[3], status)
      assert.are.equal(case[4], ticks)
    end)
  end

  it("wait and timeout use the clock they are given", function()
    local t = 0
    local clock = function() return t end
    local r = bt.runner(bt.wait(1), { clock = clock })
    for _ = 1, 8 do assert.are.equal("running", r:tick()); t = t + 0.125 end
    assert.are.equal("success", r:tick())
    t = 0
    local log = {}
    r = bt.runner(bt.timeout(0.5, task("slow", 100, true, log, 2)), { clock = clock })
    local ticks = 0
    repeat ticks = ticks + 1; t = t + 0.1 until r:tick() ~= "running"
    assert.are.equal("failure", r.status)
    assert.are.same({ "slow start", "slow stopped" }, log)
    assert.are.equal(8, ticks) -- the 6th tick meets the deadline and asks to stop; two more to stop
  end)

  it("assert fails its child the tick the condition stops holding", function()
    local ok, log = true, {}
    local r = bt.runner(bt.assert(function() return ok end, task("a", 100, true, log)))
    assert.are.equal("running", r:tick())
    ok = false
    assert.are.equal("failure", r:tick())
    assert.are.same({ "a start", "a stopped" }, log)
  end)

  it("guard interrupts its child when the condition changes, over as many ticks as stopping takes", function()
    local danger, log = false, {}
    local r = bt.runner(bt.guard(function() return not danger end, task("stroll", 100, true, log, 2), task("flee", 1, true, log)))
    r:tick(); r:tick()
    danger = true
    assert.are.equal("running", r:tick()) -- stroll asked to stop (1 of 3)
    assert.are.equal("running", r:tick())
    assert.are.equal("running", r:tick()) -- stroll stopped, flee starts
    assert.are.equal("success", r:tick())
    assert.are.same({ "stroll start", "stroll stopped", "flee start", "flee true" }, log)
  end)
end)

describe("sleeping", function()
  -- a clock the test moves: 0.1 s a tick
  local function ticking()
    local t = 0
    return function() return t end, function() t = t + 0.1 end
  end

  it("a waiting branch is not ticked until its wait ends, and ends on the same tick as before", function()
    local clock, advance = ticking()
    local asked, finished_at = 0, nil
    local tree = bt.parallel {
      bt.sequence { bt.wait(1), bt.leaf(function() finished_at = clock() end) },
      bt.loop(bt.sequence { bt.leaf(function() asked = asked + 1; bt.sleep(0.45) end), bt.wait(0) }),
    }
    local r = bt.runner(tree, { clock = clock })
    local ticks = 0
    while not finished_at and ticks < 100 do r:tick(); advance(); ticks = ticks + 1 end
    assert.is_near(1.0, finished_at, 1e-6) -- the wait ends when the clock reaches 1 s
    -- ticked every tick, it would start six times in these 11 ticks
    assert.is_true(asked <= 3, "the sleeping leaf was resumed " .. asked .. " times in 11 ticks")
  end)

  it("conditions are asked every tick, even beside a sleeping branch", function()
    local clock, advance = ticking()
    local asked = 0
    local tree = bt.parallel {
      bt.wait(5),
      bt.guard(function() asked = asked + 1; return true end, bt.wait(5)),
    }
    local r = bt.runner(tree, { clock = clock })
    for _ = 1, 10 do r:tick(); advance() end
    assert.equals(10, asked)
  end)

  it("nothing sleeps while the runner keeps a trace", function()
    local clock, advance = ticking()
    local resumed = 0
    local r = bt.runner(bt.leaf(function() while true do resumed = resumed + 1; bt.sleep(10) end end), { clock = clock, trace = true })
    for _ = 1, 5 do r:tick(); advance() end
    assert.equals(5, resumed)
    assert.equals(5, #r.trace)
  end)

  it("a watching leaf is resumed when its probe changes, not before, inside any nesting", function()
    local clock, advance = ticking()
    local door, resumed, opened_at = "closed", 0, nil
    local tree = bt.loop(bt.sequence { bt.parallel { bt.wait(0.05), bt.leaf(function()
      local function state() return door end
      while door == "closed" do resumed = resumed + 1; bt.watch(state) end
      opened_at = opened_at or clock()
    end) } })
    local r = bt.runner(tree, { clock = clock })
    for k = 1, 20 do
      if k == 12 then door = "open" end -- changed between ticks 11 and 12
      r:tick(); advance()
    end
    assert.is_near(1.1, opened_at, 1e-6) -- the 12th tick, as polling would
    assert.equals(1, resumed) -- and never resumed in between
  end)

  it("a watch with seconds also wakes when they have passed; a failing probe fails the tree", function()
    local clock, advance = ticking()
    local woke
    local r = bt.runner(bt.leaf(function() bt.watch(function() return 1 end, 0.5); woke = clock() end), { clock = clock })
    for _ = 1, 10 do r:tick(); advance() end
    assert.is_near(0.5, woke, 1e-6)
    local broken = bt.runner(bt.leaf(function()
      local first = true
      bt.watch(function() if first then first = false; return 1 end error("probe broke") end)
    end):named "looking", { clock = clock })
    for _ = 1, 3 do broken:tick(); advance() end
    assert.equals("failure", broken.status)
    assert.truthy(broken.error:find("looking (watch)", 1, true), broken.error)
    assert.truthy(broken.error:find("probe broke", 1, true))
    assert.has_error(function() bt.watch("door") end)
  end)

  it("bt.sleep refuses what is not a duration", function()
    assert.has_error(function() bt.sleep(-1) end)
    assert.has_error(function() bt.sleep("soon") end)
  end)
end)

describe("termination", function()
  it("reaches every running leaf through any nesting and can take several ticks", function()
    local log = {}
    local tree = bt.sequence{ bt.parallel{ task("a", 100, true, log, 3), bt.loop(task("b", 2, true, log, 1)) } }
    local r = bt.runner(tree)
    for _ = 1, 5 do r:tick() end
    local ticks = 1
    while not r:terminate() do ticks = ticks + 1 end
    assert.are.equal(4, ticks)
    assert.are.equal("terminated", r.status)
    assert.is_true(#log >= 3)
    assert.are.equal("a stopped", log[#log - 1] == "b stopped" and "a stopped" or log[#log])
  end)

  it("a parallel that fails stops its other children before it reports", function()
    local log = {}
    local status, ticks = run(bt.parallel{ task("b", 50, true, log, 2), task("a", 0, false, log) })
    assert.are.equal("failure", status)
    assert.are.equal(3, ticks)
    assert.are.same({ "b start", "a start", "a false", "b stopped" }, log)
  end)
end)

describe("weighted random choices", function()
  it("keep each weight with its child", function()
    local counts = { a = 0, b = 0, c = 0 }
    local function pick(name) return bt.leaf(function() counts[name] = counts[name] + 1 end) end
    local seed = 12345
    local function lcg() seed = (seed * 1103515245 + 12345) % 2147483648; return seed / 2147483648 end
    for _ = 1, 4000 do
      run(bt.random{ { 1, pick "a" }, { 0, pick "b" }, { 3, pick "c" } }, { random = lcg })
    end
    assert.are.equal(0, counts.b)
    assert.is_true(math.abs(counts.c / counts.a - 3) < 0.3, ("c/a = %.2f"):format(counts.c / counts.a))
  end)

  it("random sequences run everything once, random selectors stop at a success", function()
    local log = {}
    local s = run(bt.random_sequence{ task("a", 0, true, log), { 5, task("b", 0, true, log) }, task("c", 0, true, log) })
    assert.are.equal("success", s)
    table.sort(log)
    assert.are.same({ "a start", "a true", "b start", "b true", "c start", "c true" }, log)
    log = {}
    s = run(bt.random_selector{ task("a", 0, true, log), task("b", 0, true, log) })
    assert.are.equal("success", s)
    assert.are.equal(2, #log)
  end)

  it("refuse entries that are not nodes", function()
    assert.has_error(function() bt.random{ { "heavy", bt.succeed() } } end)
    assert.has_error(function() bt.random{ { -1, bt.succeed() } } end)
    assert.has_error(function() bt.sequence{ bt.succeed(), 42 } end)
  end)
end)

describe("errors and traces", function()
  it("a Lua error fails the tree with the node path and file:line", function()
    local log = {}
    local tree = bt.parallel{ task("steady", 100, true, log, 1), bt.sequence{ bt.wait(0), bt.leaf(function() error("boom") end):named "faulty" } }
    local r = bt.runner(tree:named "demo", { name = "ada" })
    local s
    repeat s = r:tick() until s ~= "running"
    assert.are.equal("failure", s)
    assert.matches("^ada/demo/2:sequence/2:faulty: .*bt_spec.lua:%d+: boom", r.error)
    assert.are.equal("steady stopped", log[#log])
  end)

  it("record which nodes ran, with what result, at which tick", function()
    local r = bt.runner(bt.sequence{ bt.wait(0), bt.invert(bt.fail()) }, { trace = true, clock = function() return 0 end })
    r:tick()
    local lines = {}
    for _, e in ipairs(r.trace) do lines[#lines + 1] = ("%d %s %s"):format(e.tick, e.path, e.status) end
    assert.are.same({ "1 tree/sequence/1:wait success", "1 tree/sequence/2:invert/fail failure", "1 tree/sequence/2:invert success",
                      "1 tree/sequence success" }, lines)
  end)
end)

describe("snapshots", function()
  it("keep the result of nodes that finished long ago, after their instances are collected", function()
    local t = 0
    local r = bt.runner(bt.sequence { bt.leaf(function() return true end):named "greet", bt.invert(bt.fail()), bt.wait(10) },
      { clock = function() return t end })
    for _ = 1, 3 do r:tick(); t = t + 0.1 end
    collectgarbage(); collectgarbage()
    local snap = bt.snapshot(r)
    assert.are.same({ "success", "success", "running" },
      { snap.children[1].status, snap.children[2].status, snap.children[3].status })
    assert.are.equal("failure", snap.children[2].children[1].status) -- fail() inside the invert
  end)

  it("show each node's latest status, terminating ones included, as tables and as DOT", function()
    local stops = 0
    local hold = bt.leaf { name = "hold", run = function() while true do bt.yield() end end,
                           stop = function() stops = stops + 1; return stops > 2 end }
    local r = bt.runner(bt.sequence{ bt.wait(0), hold, bt.succeed() }, { name = "ada", clock = function() return 0 end })
    r:tick()
    local function statuses(snap, out)
      out = out or {}
      out[snap.path] = snap.status
      for _, c in ipairs(snap.children or {}) do statuses(c, out) end
      return out
    end
    assert.are.same({ ["ada/sequence"] = "running", ["ada/sequence/1:wait"] = "success", ["ada/sequence/2:hold"] = "running",
                      ["ada/sequence/3:succeed"] = "idle" }, statuses(bt.snapshot(r)))
    assert.is_false(r:terminate())
    assert.are.equal("terminating", statuses(bt.snapshot(r))["ada/sequence/2:hold"])
    repeat until r:terminate()
    assert.are.equal("terminated", statuses(bt.snapshot(r))["ada/sequence/2:hold"])
    local dot = bt.dot{ bt.snapshot(r) }
    assert.matches('label="hold\\nterminated"', dot, 1, true)
    assert.matches("^digraph trees {", dot)
  end)
end)

describe("bt.await", function()
  -- a leaf that waits until value() is true, counting how often its probe is asked
  local function waiter(state)
    return bt.leaf(function()
      local probe = function() state.asked = state.asked + 1; return state.value end
      while not state.value do bt.await("door", probe) end
      return true
    end)
  end

  it("sleeps until the key is signalled in a runner made with signals, without asking its probe", function()
    local state = { value = false, asked = 0 }
    local r = bt.runner(waiter(state), { signals = true, clock = function() return 0 end })
    for _ = 1, 10 do assert.are.equal("running", r:tick()) end
    assert.are.equal(0, state.asked)
    assert.are.equal(math.huge, r:asleep_until())
    state.value = true
    for _ = 1, 3 do assert.are.equal("running", r:tick()) end -- nobody said so yet
    assert.is_false(r:signal("window"))
    assert.is_true(r:signal("door"))
    assert.is_nil(r:asleep_until())
    assert.are.equal("success", r:tick())
  end)

  it("is bt.watch in a runner nobody signals", function()
    local state = { value = false, asked = 0 }
    local r = bt.runner(waiter(state), { clock = function() return 0 end })
    for _ = 1, 5 do assert.are.equal("running", r:tick()) end
    assert.is_true(state.asked >= 5)
    assert.is_nil(r:asleep_until()) -- a probe to ask every tick
    state.value = true
    assert.are.equal("success", r:tick())
  end)

  it("with seconds, wakes at the latest then; a wait given up on is dropped from the key's list", function()
    local now, tries = 0, 0
    local r = bt.runner(bt.leaf(function()
      while tries < 3 do tries = tries + 1; bt.await("door", function() return false end, 0.5) end
      return true
    end), { signals = true, clock = function() return now end })
    assert.are.equal("running", r:tick())
    assert.are.equal(1, tries)
    assert.is_true(math.abs(r:asleep_until() - 0.5) < 1e-6) -- asleep, but not for ever
    now = 0.6
    assert.are.equal("running", r:tick()) -- its time ran out: the leaf tried again
    assert.are.equal(2, tries)
    assert.are.equal(1, #r.awaits.door) -- only the wait now under way is kept
    now = 0.7
    assert.is_true(r:signal("door")) -- a signal still wakes it early
    assert.are.equal("running", r:tick())
    assert.are.equal(3, tries)
    now = 1.3
    assert.are.equal("success", r:tick())
    -- nobody signals: watched, with the same deadline
    now, tries = 0, 0
    r = bt.runner(bt.leaf(function() tries = tries + 1; bt.await("door", function() return 1 end, 2); return true end), { clock = function() return now end })
    assert.are.equal("running", r:tick())
    now = 2.5
    assert.are.equal("success", r:tick())
  end)

  it("tells on_await the key, and a stopped leaf ignores a late signal", function()
    local state, told = { value = false, asked = 0 }, {}
    local r = bt.runner(waiter(state), { signals = true, clock = function() return 0 end,
                                         on_await = function(runner, key) told[#told + 1] = key; assert(runner) end })
    r:tick()
    assert.are.same({ "door" }, told)
    assert.is_true(r:terminate())
    assert.is_false(r:signal("door"))
  end)
end)

describe("leaf coroutines", function()
  it("are reused from a leaf that finished, never from one stopped half-way or failed", function()
    local seen = {}
    local function note(k, after) return bt.leaf(function() seen[k] = coroutine.running(); if after then return after() end return true end) end
    local r = bt.runner(bt.sequence { note(1), note(2) }, { clock = function() return 0 end })
    assert.are.equal("success", r:tick())
    assert.are.equal(seen[1], seen[2]) -- the second leaf ran on the first's coroutine
    -- stopped half-way: its coroutine stays with what it was doing
    r = bt.runner(note(3, function() while true do bt.yield() end end), { clock = function() return 0 end })
    r:tick()
    assert.is_true(r:terminate())
    bt.runner(note(4), {}):tick()
    assert.are_not.equal(seen[3], seen[4])
    -- failed with an error: gone
    r = bt.runner(note(5, function() error("no") end), {})
    assert.are.equal("failure", r:tick())
    bt.runner(note(6), {}):tick()
    assert.are_not.equal(seen[5], seen[6])
    -- arguments reach the leaf, and a finished leaf's are not kept
    local got
    bt.runner(bt.leaf(function(a, b, c) got = { a, b, c }; return true end, nil, 1, nil, 3), {}):tick()
    assert.are.same({ 1, nil, 3 }, got)
  end)
end)

describe("loops", function()
  it("start each iteration in the last one's instance, made fresh", function()
    local t, ran = 0, 0
    local body = bt.sequence { bt.leaf(function() ran = ran + 1; bt.yield(); return true end), bt.wait(0.5) }
    local r = bt.runner(bt.loop(body), { clock = function() return t end })
    local first
    for _ = 1, 40 do
      r:tick()
      first = first or r.root.current
      assert.are.equal(first, r.root.current) -- one table for every iteration
      t = t + 0.1
    end
    assert.is_true(ran >= 5)
    -- a counted loop still counts, and stops
    local n = 0
    local counted = bt.runner(bt.loop(3, bt.leaf(function() n = n + 1; return true end)), {})
    assert.are.equal("success", counted:tick())
    assert.are.equal(3, n)
  end)
end)
