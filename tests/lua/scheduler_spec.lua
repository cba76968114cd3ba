-- The scheduler's features for stories: failures that are seen (the failing
-- leaf's reason is the instance's why, on stderr with the node path, in the
-- overlay until the next success), triggers on what ends and on commands,
-- parameters by name with a blackboard, personal trees with parameters, and
-- what an interruption does (terminate, resume where it was, requeue).
local adapt = require "adapt"
local bt = require "adapt.bt"
local inspect = require "adapt.inspect"

-- A leaf that counts its starts in log[name] and takes `seconds`.
local function step(log, name, seconds)
  return bt.leaf {
    name = name,
    run = function()
      log[name] = (log[name] or 0) + 1
      bt.sleep(seconds)
      return true
    end,
  }
end

local function stderr_of(fn)
  local real = io.stderr
  local lines = {}
  io.stderr = { write = function(_, ...) for _, s in ipairs { ... } do lines[#lines + 1] = s end end }
  local ok, err = pcall(fn)
  io.stderr = real
  assert(ok, err)
  return table.concat(lines)
end

describe("the scheduler", function()
  local world, director, ada, bo
  before_each(function()
    world = adapt.world{ seed = 1 }
    director = adapt.scheduler(world)
    ada = world:spawn{ name = "ada", at = { 0, 0, 0 } }
    bo = world:spawn{ name = "bo", at = { 1.5, 0, 0 } }
  end)

  it("says why an event failed, where, and keeps it in the overlay until the next success", function()
    local e = adapt.event{ name = "greet", roles = { "a" }, tree = function(a) return bt.sequence { a:gesture "wave", a:gesture "wavee" } end }
    local inst
    local err = stderr_of(function()
      inst = director:start(e, { ada })
      world:run{ seconds = 4 }
    end)
    assert.are.equal("failure", inst.state)
    assert.matches("no clip named 'wavee'", inst.why)
    assert.matches("greet/sequence/2:gesture wavee", inst.failed_at)
    assert.matches("adapt: event 'greet' at greet/sequence/2:gesture wavee failed: .*wavee", err)
    assert.matches("ada .*\n%s+FAILED event 'greet' at greet/sequence/2:gesture wavee: .*wavee", inspect.text(world))
    -- the overlay by name (adapt run --inspect bo), its leaves naming their actor
    local talk = adapt.event{ name = "talk", roles = { "a" }, tree = function(a) return a:gesture "G1" end }
    director:start(talk, { bo })
    world:run{ seconds = 0.2 }
    local text = inspect.text(world, "bo")
    assert.matches("> bo ", text)
    assert.matches("gesture G1 %(bo%)  running", text)
    local ok = adapt.event{ name = "wave", roles = { "a" }, tree = function(a) return a:gesture "wave" end }
    director:start(ok, { ada })
    world:run{ seconds = 3 }
    assert.is_nil(inspect.text(world):match("FAILED"))
  end)

  it("starts events after others end: on success, on failure, or at any end", function()
    local log = {}
    local first = adapt.event{ name = "first", roles = { "a" }, tree = function(a) return step(log, "first", 0.5) end }
    local bad = adapt.event{ name = "bad", roles = { "a" }, tree = function() return bt.fail() end }
    local next_one = adapt.event{ name = "next", roles = { "a" }, tree = function(a) return step(log, "next", 0.2) end }
    local consoled = adapt.event{ name = "consoled", roles = { "a" }, tree = function(a) return step(log, "consoled", 0.2) end }
    local any = adapt.event{ name = "any", roles = { "a" }, tree = function(a) return step(log, "any", 0.1) end }
    local inst = director:start(first, { ada })
    local t1 = director:trigger{ event = next_one, after = inst, outcome = "success" }
    director:trigger{ event = consoled, after = bad, outcome = "failure", cast = function(_, _, info) return { info.instance.cast[1] } end }
    director:trigger{ event = any, after = bad, options = { queue = true } } -- "end"; after consoled
    world:run{ seconds = 1 }
    assert.are.equal(1, log.next)
    assert.are.equal("success", t1.started[1].state)
    assert.is_nil(log.consoled)
    director:start(bad, { bo })
    world:run{ seconds = 1 }
    assert.are.equal(1, log.consoled)
    assert.are.equal(1, log.any)
    -- a second first does not fire the trigger made for the first instance
    director:start(first, { ada })
    world:run{ seconds = 1 }
    assert.are.equal(1, log.next)
    assert.has_error(function() director:trigger{ event = any, after = "first" } end, "trigger: after = an event or an event instance")
  end)

  it("starts or interrupts events on a command (the console, a key)", function()
    local log = {}
    local long = adapt.event{ name = "long", roles = { "a" }, priority = 1, tree = function(a) return step(log, "long", 30) end }
    local urgent = adapt.event{ name = "urgent", roles = { "a" }, priority = 2, tree = function(a) return step(log, "urgent", 0.2) end }
    local inst = director:start(long, { ada })
    director:trigger{ event = urgent, command = "now", cast = function() return { ada } end }
    world:run{ seconds = 0.5 }
    assert.are.equal(1, adapt.command("now"))
    world:run{ seconds = 0.5 }
    assert.are.equal(1, log.urgent)
    assert.are.equal("terminated", inst.state)
    assert.are.equal(0, adapt.command("nothing here"))
  end)

  it("takes parameters by name, with defaults, one blackboard for every role", function()
    local heard
    local chat = adapt.event{
      name = "chat", roles = { "a", "b" }, params = { topic = "weather", turns = 2 },
      tree = function(a, b, p)
        return bt.sequence {
          bt.leaf(function() p.said = a.name .. " on " .. p.topic end),
          bt.leaf(function() heard = b.name .. " heard: " .. p.said .. " x" .. p.turns end),
        }
      end,
    }
    local inst = director:start(chat, { ada, bo }, { topic = "ducks" })
    world:run{ seconds = 0.2 }
    assert.are.equal("success", inst.state)
    assert.are.equal("bo heard: ada on ducks x2", heard)
    assert.are.equal("ada on ducks", inst.board.said)
    assert.has_error(function() director:start(chat, { ada, bo }, { topik = "x" }) end, "start 'chat': no parameter 'topik' (it has topic, turns)")
    -- personal trees take parameters too
    local seen
    director:set_personal(bo, function(me, p) return bt.leaf(function() seen = p.mood end) end, { mood = "cheerful" })
    world:run{ seconds = 0.2 }
    assert.are.equal("cheerful", seen)
  end)

  it("resumes an interrupted event where it was, or requeues it from the start", function()
    for _, how in ipairs { "resume", "requeue", "terminate" } do
      local log = {}
      local story = adapt.event{
        name = "story", roles = { "a" }, priority = 1, on_preempt = how,
        tree = function(a) return bt.sequence { step(log, "one", 0.5), step(log, "two", 1.0), step(log, "three", 0.3) } end,
      }
      local ball = adapt.event{ name = "ball", roles = { "a" }, priority = 2, tree = function(a) return step(log, "ball", 0.5) end }
      local inst = director:start(story, { ada })
      world:run{ seconds = 0.9 } -- into "two"
      assert.are.equal(1, log.two)
      local b = director:start(ball, { ada })
      world:run{ seconds = 0.2 }
      if how == "resume" then assert.are.equal("suspended", inst.state) end
      world:run{ seconds = 3 }
      assert.are.equal("success", b.state)
      if how == "resume" then
        assert.are.equal("success", inst.state)
        assert.are.same({ one = 1, two = 2, three = 1, ball = 1 }, log) -- "two" again from its start, "one" not
        assert.are.equal(1, inst.resumed)
      elseif how == "requeue" then
        assert.are.equal("terminated", inst.state)
        assert.are.equal("success", inst.requeued_as.state)
        assert.are.same({ one = 2, two = 2, three = 1, ball = 1 }, log) -- from the start
      else
        assert.are.equal("terminated", inst.state)
        assert.are.same({ one = 1, two = 1, ball = 1 }, log)
      end
    end
    assert.has_error(function() adapt.event{ name = "x", roles = { "a" }, on_preempt = "pause", tree = function() end } end,
      'adapt.event \'x\': on_preempt is "terminate" (the default), "resume" or "requeue"')
  end)

  it("spreads the personal trees over both steps of a period when asked, each still at 30 Hz", function()
    for _, spread in ipairs { false, true } do
      local world = adapt.world{ seed = 1 }
      local director = adapt.scheduler(world, { spread = spread })
      local per_frame, per_tree = {}, {}
      for k = 1, 10 do
        local c = world:spawn{ name = "p" .. k, at = { k, 0, 0 } }
        director:set_personal(c, function()
          return bt.leaf(function()
            while true do
              local f = world:frame()
              per_frame[f] = (per_frame[f] or 0) + 1
              per_tree[k] = (per_tree[k] or 0) + 1
              bt.yield()
            end
          end)
        end)
      end
      world:run{ seconds = 2 }
      local busiest, quietest = 0, math.huge
      for f = 10, world:frame() - 1 do
        busiest, quietest = math.max(busiest, per_frame[f] or 0), math.min(quietest, per_frame[f] or 0)
      end
      for k = 1, 10 do assert.is_true(math.abs(per_tree[k] - 60) <= 1, ("tree %d ticked %d times in 2 s"):format(k, per_tree[k])) end
      if spread then
        assert.are.equal(5, busiest) -- half the trees on each step
        assert.are.equal(5, quietest)
      else
        assert.are.equal(10, busiest) -- all of them every other step
        assert.are.equal(0, quietest)
      end
    end
  end)
end)

describe("waiting on the world instead of asking it", function()
  local actor = require "adapt.actor"
  local function arrival_watch(world, c)
    local at
    world:on_step(function(w) if not at and c:exists() and c:nav_status() == "arrived" then at = w:time() end end)
    return function() return at end
  end

  it("reports each navigation change once: world:changes", function()
    local world = adapt.world{ seed = 1 }
    world:use_local_navigation()
    local ada = world:spawn{ name = "ada", at = { 0, 0, 0 } }
    world:spawn{ name = "bo", at = { 2, 0, 0 } }
    local first = world:changes()
    table.sort(first)
    assert.are.same({ "ada", "bo" }, first) -- the first call: everyone
    assert.is_nil(world:changes())
    assert(ada:go_to{ 3, 0, 3 })
    assert.are.same({ "ada" }, world:changes()) -- moving
    world:run{ seconds = 1 }
    assert.is_nil(world:changes()) -- still moving
    world:despawn(world:find("bo"))
    assert.are.same({ "bo" }, world:changes()) -- left
    world:close()
  end)

  it("reports a character whose graph raised an event: world:changes", function()
    local world = adapt.world{ seed = 1 }
    local ada = world:spawn{ name = "ada", at = { 0, 0, 0 } }
    world:spawn{ name = "bo", at = { 2, 0, 0 } }
    world:changes() -- everyone, the first time
    assert(ada:gesture("beat"))
    local seen, steps = nil, 0
    while not seen and steps < 600 do
      world:step()
      steps = steps + 1
      seen = world:changes()
    end
    assert.are.same({ "ada" }, seen) -- the gesture's done_animation, not bo, not before
    assert.is_true(steps > 10)
    assert.is_nil(world:changes())
    world:close()
  end)

  local function scene() -- a world on the local backend, a scheduler, and ada
    local world = adapt.world{ seed = 1 }
    world:use_local_navigation()
    return world, adapt.scheduler(world), world:spawn{ name = "ada", at = { 0, 0, 0 } }
  end

  it("passes over a tree asleep on its walk, and wakes it the tick after the arrival", function()
    local world, director, ada = scene()
    local arrived = arrival_watch(world, ada)
    local done
    director:set_personal(ada, function(me)
      return bt.sequence { me:go_to{ 4, 0, 0 }, bt.leaf(function() done = world:time(); return true end), bt.wait(100) }
    end)
    world:run{ seconds = 0.5 }
    local r = director.processes[actor.new(ada)].runner
    local ticks = r.ticks
    world:run{ seconds = 1 }
    assert.are.equal(ticks, r.ticks) -- walking: not ticked at all
    world:run{ seconds = 5 }
    assert.is_not_nil(arrived())
    assert.is_not_nil(done)
    assert.is_true(done - arrived() <= 1 / 30 + 1e-6, ("the leaf after the walk ran %.3f s after the arrival"):format(done - arrived()))
    world:close()
  end)

  it("passes over a tree asleep on a gesture, and wakes it the tick after the gesture ends", function()
    local world, director, ada = scene()
    local ended, done
    world:on_step(function(w)
      if not ended and w:time() > 0.2 and ada:flag("is_gesturing") < 0.5 then ended = w:time() end
    end)
    director:set_personal(ada, function(me)
      return bt.sequence { me:gesture "beat", bt.leaf(function() done = world:time(); return true end), bt.wait(100) }
    end)
    world:run{ seconds = 0.2 }
    local r = director.processes[actor.new(ada)].runner
    local ticks = r.ticks
    local length = ada:clip_duration("beat")
    assert.is_true(length > 0.5)
    world:run{ seconds = length / 2 }
    assert.are.equal(ticks, r.ticks) -- gesturing: not ticked at all
    world:run{ seconds = length + 1 }
    assert.is_not_nil(ended)
    assert.is_not_nil(done)
    assert.is_true(done >= ended - 1e-6 and done - ended <= 1 / 30 + 1 / 60 + 1e-6,
                   ("the leaf after the gesture ran %.3f s after it ended"):format(done - ended))
    world:close()
  end)

  it("wakes a leaf waiting on another character's walk, and on its leaving", function()
    local world, director, ada = scene()
    local bo = world:spawn{ name = "bo", at = { 0, 0, 2 } }
    local bo_arrived = arrival_watch(world, bo)
    local done
    director:set_personal(ada, function()
      return bt.sequence { actor.new(bo):go_to{ 4, 0, 2 }, bt.leaf(function() done = world:time(); return true end), bt.wait(100) }
    end)
    world:run{ seconds = 6 }
    assert.is_not_nil(bo_arrived())
    assert.is_true(done and done - bo_arrived() <= 1 / 30 + 1e-6)
    -- cy sends dee off, and dee is despawned on the way: cy's leaf fails at once
    local cy = world:spawn{ name = "cy", at = { 0, 0, 4 } }
    local dee = world:spawn{ name = "dee", at = { 0, 0, 6 } }
    local failed_at
    local err = stderr_of(function()
      director:set_personal(cy, function()
        return bt.selector { actor.new(dee):go_to{ 9, 0, 6 }, bt.leaf(function() failed_at = failed_at or world:time(); return true end) }
      end)
      world:run{ seconds = 0.5 }
      world:despawn(dee)
      local gone = world:time()
      world:run{ seconds = 0.5 }
      assert.is_true(failed_at and failed_at - gone <= 1 / 30 + 1e-6)
    end)
    assert.are.equal("", err)
    world:close()
  end)
end)
