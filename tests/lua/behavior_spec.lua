-- Specs for the Body and Actor layers, events and the scheduler: the
-- conversation end to end, suspension, priority, errors, determinism.
local adapt = require "adapt"
local bt = require "adapt.bt"

local function distance(c, p)
  local x, _, z = c:position()
  return math.sqrt((x - p[1]) ^ 2 + (z - p[3]) ^ 2)
end

-- A personal tree that counts its ticks.
local function counting(counter)
  return function(me)
    return bt.loop(bt.leaf(function() counter[me.name] = (counter[me.name] or 0) + 1 end))
  end
end

describe("the Body layer", function()
  local world, ada
  before_each(function()
    world = adapt.world{}
    world:use_local_navigation()
    ada = world:spawn{ name = "ada" }
  end)

  it("commands return at once and queries report progress", function()
    assert.is_true(ada:reach_for{ -0.35, 1.2, 0.35 })
    assert.is_true(ada:can_reach{ -0.35, 1.2, 0.35 })
    assert.is_false(ada:can_reach{ 5, 1, 0 })
    world:run{ seconds = 1.5 }
    local b = ada:body()
    assert.is_true(b.reaching and b.reached)
    assert.is_true(b.reach_error < 0.01)
    assert.is_true(b.weights.reach > 0.99)
    ada:reach_for(nil)
    world:run{ seconds = 1 }
    assert.is_false(ada:body().reaching)
  end)

  it("keeps sitting and walking apart", function()
    ada:sit_down()
    world:run{ seconds = 0.2 }
    local ok, why = ada:go_to{ 3, 0, 3 }
    assert.is_nil(ok)
    assert.matches("sitting; stand up first", why)
    world:run{ seconds = 3 }
    ada:stand_up()
    world:run{ seconds = 3 }
    assert.is_false(ada:body().is_sitting)
    assert.is_true(ada:go_to{ 3, 0, 3 })
    world:step()
    assert.are.same({ nil, "sit_down: 'ada' is walking; stop moving first" }, { ada:sit_down() })
    local ok, why = ada:gesture "tango"
    assert.is_nil(ok)
    assert.matches("no clip named 'tango'", why)
  end)
end)

describe("props in hand", function()
  it("are attached to a hand, handed over and dropped", function()
    local world = adapt.world{}
    local ada, bo = world:spawn{ name = "ada" }, world:spawn{ name = "bo", at = { 0.8, 0, 0.6 }, heading = math.pi }
    local cup = world:place{ at = { 0.3, 1.0, 0.3 } }
    ada:attach(cup, "hand_r")
    world:run{ seconds = 0.5 }
    local x, y, z, holder = world:prop(cup)
    local hx, hy, hz = ada:joint_position("hand_r")
    assert.are.equal("ada", holder)
    assert.is_true(math.abs(x - hx) + math.abs(y - hy) + math.abs(z - hz) < 1e-4)
    assert.are.equal(cup, ada:held())
    ada:hand_to(bo)
    world:step()
    x, y, z, holder = world:prop(cup)
    assert.are.equal("bo", holder)
    assert.is_nil(ada:held())
    hx, hy, hz = bo:joint_position("hand_r")
    assert.is_true(math.abs(x - hx) + math.abs(y - hy) + math.abs(z - hz) < 1e-4)
    bo:drop()
    world:run{ seconds = 3 }
    x, y, z, holder = world:prop(cup)
    assert.is_nil(holder)
    assert.is_true(math.abs(y - 0.1) < 0.02, "resting at " .. y) -- on the ground (radius 0.1), still there
    assert.are.same({ nil, "drop: 'bo' holds nothing" }, { bo:drop() })
    assert.are.same({ nil, "attach: 'ada' has no joint 'tail'" }, { ada:attach(cup, "tail") })
    assert.are.same({ nil, "attach: that prop no longer exists" }, { ada:attach(99) })
    assert.is_true(world:remove_prop(cup))
    assert.are.same({ nil, "attach: that prop no longer exists" }, { ada:attach(cup) }) -- a removed prop's handle stays dead
    assert.has_error(function() ada:attach("cup") end) -- misuse: a prop is an integer handle
  end)
end)

describe("Actor leaves", function()
  it("report success, failure, and stop over several ticks", function()
    local world = adapt.world{}
    world:use_local_navigation()
    local ada = adapt.actor(world:spawn{ name = "ada" })
    local clock = function() return world:time() end
    local r = bt.runner(ada:gesture "tango", { clock = clock })
    assert.are.equal("failure", r:tick())
    assert.matches("tango", ada.why)
    -- a reach called off fades out before the leaf reports it stopped
    -- (the target is out of range, so the leaf is still running)
    r = bt.runner(ada:reach_for({ -2, 1.2, 0.5 }, 30), { clock = clock })
    for _ = 1, 20 do r:tick(); world:step(); world:step() end
    local ticks = 1
    while not r:terminate() do ticks = ticks + 1; world:step(); world:step() end
    assert.is_true(ticks > 5, "stopping took " .. ticks .. " ticks")
    assert.is_true(ada.character:weight("reach") < 0.01)
    -- go_to succeeds on arrival
    r = bt.runner(ada:go_to{ 2, 0, 1 }, { clock = clock })
    local s
    for _ = 1, 600 do s = r:tick(); if s ~= "running" then break end; world:step() end
    assert.are.equal("success", s)
    assert.is_true(distance(ada.character, { 2, 0, 1 }) < 0.6)
  end)
end)

describe("events and the scheduler", function()
  local conversation = dofile("events/conversation.lua")

  it("drop the personal tree of a character that is gone", function()
    local world = adapt.world{ seed = 2 }
    world:use_local_navigation()
    local ada = world:spawn{ name = "ada", at = { 0, 0, 0 } }
    local director = adapt.scheduler(world)
    director:set_personal(ada, function(a) return bt.loop(bt.sequence{ a:go_to{ 3, 0, 0 }, a:go_to{ -3, 0, 0 } }) end)
    world:run{ seconds = 0.5 }
    world:despawn(ada)
    world:run{ seconds = 1 }
    assert.is_nil(director.errors, "ticked the tree of a despawned character: " .. table.concat(director.errors or {}, "; "))
  end)

  it("run the conversation of Figure 7 end to end, then hand back to the personal trees", function()
    local world = adapt.world{ seed = 2 }
    world:use_local_navigation()
    local alice = world:spawn{ name = "alice", at = { -3, 0, 0 } }
    local bob = world:spawn{ name = "bob", at = { 3, 0, 1 } }
    local director = adapt.scheduler(world)
    local counter = {}
    director:set_personal(alice, counting(counter))
    director:set_personal(bob, counting(counter))
    world:run{ seconds = 0.5 }
    local before = { alice = counter.alice, bob = counter.bob }
    assert.is_true(before.alice > 10)
    local gestures = 0
    alice:on("done_animation", function() gestures = gestures + 1 end)
    bob:on("done_animation", function() gestures = gestures + 1 end)
    local place = { 0, 0, 0.5 }
    local talk = director:start(conversation, { alice, bob }, { place })
    local suspended_ticks, close_and_facing, best_gaze = 0, false, math.huge
    for _ = 1, 60 * 40 do
      world:step()
      if talk.state == "running" then
        suspended_ticks = suspended_ticks + (counter.alice - before.alice) + (counter.bob - before.bob)
        before.alice, before.bob = counter.alice, counter.bob
        local a, b = alice:body(), bob:body()
        if distance(alice, place) < 1 and distance(bob, place) < 1 and a.gazing and b.gazing then
          best_gaze = math.min(best_gaze, math.max(a.gaze_error, b.gaze_error))
          close_and_facing = true
        end
        assert.are.equal("event conversation", director:doing(alice))
      end
      if talk.state ~= "running" and talk.state ~= "waiting" then break end
    end
    assert.are.equal("success", talk.state)
    assert.are.equal(0, suspended_ticks) -- no personal ticks during the event
    assert.is_true(close_and_facing)
    print(("conversation: both within 1 m, heads at best %.1f degrees off each other"):format(math.deg(best_gaze)))
    assert.is_true(best_gaze < math.rad(30)) -- looking at each other, within the gaze's dead zones
    assert.is_true(gestures >= 6, "gestures: " .. gestures)
    world:run{ seconds = 0.5 }
    assert.is_true(counter.alice > before.alice and counter.bob > before.bob) -- the personal trees resumed
  end)

  it("preempt lower priorities, refuse or queue otherwise", function()
    local world = adapt.world{}
    local ada = world:spawn{ name = "ada" }
    local director = adapt.scheduler(world)
    local log = {}
    local function holding(name, priority)
      return adapt.event{ name = name, roles = { "who" }, priority = priority, tree = function(who)
        return bt.leaf {
          run = function() log[#log + 1] = name .. " runs"; while true do bt.yield() end end,
          stop = function() log[#log + 1] = name .. " stops"; return true end,
        }
      end }
    end
    local low, high = holding("low", 0.3), holding("high", 0.9)
    local a = director:start(low, { ada })
    world:run{ seconds = 0.2 }
    assert.are.equal("running", a.state)
    local b = director:start(high, { ada })
    world:run{ seconds = 0.2 }
    assert.are.equal("terminated", a.state)
    assert.are.equal("running", b.state)
    assert.are.same({ "low runs", "low stops", "high runs" }, log)
    local c = director:start(holding("again", 0.5), { ada })
    assert.are.equal("refused", c.state)
    assert.matches("'ada' is in 'high' %(priority 0.9", c.why)
    local d = director:start(holding("later", 0.5), { ada }, {}, { queue = true })
    assert.are.equal("queued", d.state)
    director:stop(b)
    world:run{ seconds = 0.2 }
    assert.are.equal("terminated", b.state)
    assert.are.equal("running", d.state)
    assert.has_error(function() adapt.event{ name = "x", roles = {}, tree = print } end)
    assert.has_error(function() director:start(low, { ada, ada }) end)
  end)

  it("a Lua error in one tree fails that tree and the others keep running", function()
    local world = adapt.world{}
    local ada, bo = world:spawn{ name = "ada" }, world:spawn{ name = "bo", at = { 2, 0, 0 } }
    local director = adapt.scheduler(world)
    local counter = {}
    director:set_personal(ada, function() return bt.sequence{ bt.wait(0.1), bt.leaf(function() error("oops") end) } end)
    director:set_personal(bo, counting(counter))
    world:run{ seconds = 1 }
    assert.are.equal(1, #director.errors)
    assert.matches("personal tree of 'ada': ada/sequence/2:leaf: .*behavior_spec.lua:%d+: oops", director.errors[1])
    assert.is_true(counter.bo >= 29)
  end)

  it("sleeping trees change nothing: the same walk, gestures and reaches as trees ticked throughout", function()
    local function run(sleep)
      local world = adapt.world{ seed = 5 }
      world:use_local_navigation()
      local director = adapt.scheduler(world, { sleep = sleep })
      local people = {}
      for i = 1, 4 do
        people[i] = world:spawn{ name = "w" .. i, at = { 3 * i, 0, 0 } }
        director:set_personal(people[i], function(me)
          return bt.parallel {
            dofile("events/wander.lua")(me),
            bt.loop(bt.sequence { me:gesture "beat", bt.wait(0.7) }),
            bt.loop(bt.sequence { me:reach_for({ 3 * i + 0.3, 1.2, 0.4 }, { duration = 0.5 }), bt.wait(0.4) }),
          }
        end)
      end
      local lines = {}
      for _ = 1, 60 * 8 do
        world:step()
        for _, c in ipairs(people) do
          local x, _, z = c:position()
          local b = c:body()
          lines[#lines + 1] = ("%.5f %.5f %s %.3f %.3f"):format(x, z, c:nav_status(), b.weights.reach or 0, c:flag("is_gesturing"))
        end
      end
      return table.concat(lines, "\n"), director
    end
    local asleep, awake = run(true), run(false)
    assert.is_true(#asleep > 10000)
    assert.are.equal(awake, asleep)
  end)

  it("give identical traces for identical seeds", function()
    local function trace(seed)
      local world = adapt.world{ seed = seed }
      world:use_local_navigation()
      local director = adapt.scheduler(world, { trace = true })
      for i = 1, 3 do director:set_personal(world:spawn{ name = "w" .. i, at = { 3 * i, 0, 0 } }, dofile("events/wander.lua")) end
      world:run{ seconds = 6 }
      local lines = {}
      for _, e in ipairs(director.trace) do lines[#lines + 1] = e.tick .. " " .. e.path .. " " .. e.status end
      local x, _, z = world:find("w1"):position()
      return table.concat(lines, "\n") .. ("\n%.4f %.4f"):format(x, z)
    end
    local a, b, c = trace(7), trace(7), trace(8)
    assert.are.equal(a, b)
    assert.are_not.equal(a, c)
    assert.is_true(#a > 1000)
  end)
end)

describe("smart objects", function()
  it("five people, three chairs: three sit, two fail cleanly", function()
    local world = adapt.world{ seed = 3 }
    world:use_local_navigation()
    local chairs = adapt.theater{ at = { -1.2, 0, 3 }, rows = 1, seats = 3 }
    local director = adapt.scheduler(world)
    local sit = dofile("events/sit_in_free_chair.lua")
    local people, runs = {}, {}
    for i = 1, 5 do
      people[i] = world:spawn{ name = "p" .. i, at = { -4 + 2 * i, 0, -2 } }
      runs[i] = director:start(sit, { people[i] }, { chairs })
    end
    for _ = 1, 60 * 30 do
      world:step()
      local busy = false
      for _, r in ipairs(runs) do busy = busy or r.state == "running" or r.state == "waiting" end
      if not busy then break end
    end
    local sat, failed = 0, 0
    for i, r in ipairs(runs) do
      if r.state == "success" then
        sat = sat + 1
        assert.is_true(people[i]:body().is_sitting)
      else
        failed = failed + 1
        assert.are.equal("failure", r.state)
        assert.is_false(people[i]:body().is_sitting)
        assert.are.equal("every chair is taken", adapt.actor(people[i]).why)
      end
    end
    assert.are.equal(3, sat)
    assert.are.equal(2, failed)
    local occupants = {}
    for _, c in ipairs(chairs) do
      assert.is_not_nil(c.occupant)
      assert.is_nil(c.reserved_by)
      occupants[c.occupant.name] = true
      assert.is_true(distance(c.occupant.character, c.at) < 0.6)
    end
    local n = 0
    for _ in pairs(occupants) do n = n + 1 end
    assert.are.equal(3, n) -- one person a chair
    -- stand: the chair is free again
    local who = chairs[1].occupant
    local stand = director:start(adapt.event{ name = "stand", roles = { "who" }, tree = function(me) return chairs[1]:use("stand", me) end }, { who })
    world:run{ seconds = 4 }
    assert.are.equal("success", stand.state)
    assert.is_true(chairs[1]:is_free())
    assert.has_error(function() chairs[1]:use("dance", who) end, "'row 1 seat 1' has no affordance 'dance' (it has: sit, stand)")
  end)

  it("give the reservation back when a sit is called off on the way", function()
    local world = adapt.world{}
    world:use_local_navigation()
    local chair = adapt.chair{ name = "armchair", at = { 0, 0, 4 } }
    local director = adapt.scheduler(world)
    local ada = world:spawn{ name = "ada" }
    local visit = director:start(adapt.event{ name = "sit", roles = { "who" }, tree = function(me) return chair:use("sit", me) end }, { ada })
    world:run{ seconds = 0.5 }
    assert.are.equal("ada", chair.reserved_by.name)
    director:stop(visit)
    world:run{ seconds = 0.5 }
    assert.are.equal("terminated", visit.state)
    assert.is_true(chair:is_free())
    assert.is_false(ada:body().moving)
  end)
end)

describe("triggers", function()
  local function marker(log, name)
    return adapt.event{ name = name, roles = { "who" }, priority = 0.6, tree = function(who, note)
      return bt.leaf(function() log[#log + 1] = ("%s %s %s"):format(name, who.name, tostring(note)) end)
    end }
  end

  it("a predicate or personal tree that fails every tick is said once and counted, not flooded", function()
    local world = adapt.world{}
    local ada = world:spawn{ name = "ada" }
    local director = adapt.scheduler(world)
    director:trigger{ event = marker({}, "never"), when = function() error("no such door") end, cast = function() return { ada }, {} end }
    director:set_personal(ada, function() error("bad tree") end)
    world:run{ seconds = 3 }
    assert.are.equal(2, #director.errors)
    local counts = {}
    for line, n in pairs(director.repeats) do counts[#counts + 1] = n; assert.is_truthy(line:match("no such door") or line:match("bad tree")) end
    table.sort(counts)
    assert.is_true(counts[1] >= 60, "each failure repeats every tick: " .. counts[1])
  end)

  it("start events on regions, times, predicates and collisions, with the cast they choose", function()
    local world = adapt.world{}
    local ada = world:spawn{ name = "ada", at = { -3, 0, 0 } }
    local bo = world:spawn{ name = "bo", at = { 3, 0, 0 } }
    local director = adapt.scheduler(world)
    local log = {}
    director:trigger{ event = marker(log, "entered"), region = { center = { 0, 0, 0 }, radius = 1 } }
    director:trigger{ event = marker(log, "left"), region = { min = { -5, -1 }, max = { -2, 1 } }, on = "exit" }
    director:trigger{ event = marker(log, "at"), at = 0.5, cast = function() return { bo }, { "half" } end }
    local every = director:trigger{ event = marker(log, "every"), every = 1, cast = function() return { bo }, {} end }
    local close = false
    director:trigger{ event = marker(log, "close"), when = function() return close end, cast = function() return { ada }, {} end }
    director:trigger{ event = marker(log, "hit"), collision = true }
    ada:set_velocity{ 1.5, 0, 0 } -- walks out of the left box, then into the circle
    world:run{ seconds = 2.2 }
    close = true
    world:run{ seconds = 0.2 }
    close = false
    world:run{ seconds = 0.2 }
    close = true
    world:throw{ from = { 3, 1.4, 4 }, velocity = { 0, 1, -9 } }
    world:run{ seconds = 1 }
    local seen = {}
    for _, line in ipairs(log) do seen[line] = (seen[line] or 0) + 1 end
    assert.are.equal(1, seen["left ada nil"])
    assert.are.equal(1, seen["entered ada nil"])
    assert.are.equal(1, seen["at bo half"])
    assert.are.equal(3, seen["every bo nil"])
    assert.are.equal(2, seen["close ada nil"])
    assert.are.equal(1, seen["hit bo nil"])
    assert.are.equal(3, #every.started)
    assert.has_error(function() director:trigger{ event = marker(log, "x"), at = 1 } end) -- no cast
    assert.has_error(function() director:trigger{ event = marker(log, "x"), at = 1, every = 2, cast = print } end)
  end)
end)

describe("the inspector", function()
  it("lists who does what, the selected one's tree with live statuses, and its graph", function()
    local world = adapt.world{}
    local ada, bo = world:spawn{ name = "ada" }, world:spawn{ name = "bo", at = { 2, 0, 0 } }
    local director = adapt.scheduler(world)
    director:set_personal(ada, bt.sequence{ bt.wait(0), bt.leaf(function() while true do bt.yield() end end):named "idle about" })
    world:run{ seconds = 0.2 }
    local text = require("adapt.inspect").text(world, 1)
    assert.matches("> ada +personal", text)
    assert.matches("  bo +idle", text)
    assert.matches("ada: personal tree, running\n  sequence  running\n    wait  success\n    idle about  running", text, 1, true)
    assert.matches("ada's graph: .*locomotion 1.00", text)
    assert.matches("updated: locomotion feet", text, 1, true)
    assert.matches("> bo", require("adapt.inspect").text(world, 2))
  end)
end)
