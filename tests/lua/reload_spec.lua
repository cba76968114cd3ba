-- Specs for hot reload: a scene running with a file rewritten under it.
local adapt = require "adapt"
local bt = require "adapt.bt"

local dir = os.tmpname()
os.remove(dir)
assert(os.execute("mkdir -p '" .. dir .. "/events'"))
package.path = dir .. "/?.lua;" .. package.path

local function write(name, text)
  local f = assert(io.open(dir .. "/" .. name:gsub("%.", "/") .. ".lua", "w"))
  f:write(text)
  f:close()
end

-- a personal tree that writes which version of it runs into a shared table
local function personal_version(v)
  return ([[
local bt = require "adapt.bt"
return function(me)
  return bt.loop(bt.leaf(function() SEEN[me.name] = %d end))
end
]]):format(v)
end

local function event_version(v, on_reload)
  return ([[
local bt = require "adapt.bt"
local event = require "adapt.event"
return event {
  name = "beat", roles = { "who" }, priority = 0.5, %s
  tree = function(who, label)
    return bt.loop(bt.leaf(function() BEATS[#BEATS + 1] = label .. " v%d" end))
  end,
}
]]):format(on_reload and ('on_reload = "' .. on_reload .. '",') or "", v)
end

-- one that takes parameters: it records its mood and version
local function personal_with_params(v)
  return ([[
local bt = require "adapt.bt"
return function(me, p)
  return bt.loop(bt.leaf(function() SEEN[me.name] = p.mood .. " v%d" end))
end
]]):format(v)
end

describe("hot reload", function()
  before_each(function() _G.SEEN, _G.BEATS = {}, {} end)

  it("warns once about a personal tree it cannot replace, naming the character and the file", function()
    write("events.factory", [[
local bt = require "adapt.bt"
return { make = function(v) return function(me) return bt.loop(bt.leaf(function() SEEN[me.name] = v end)) end end }
]])
    local world = adapt.world{}
    local ada = world:spawn{ name = "ada" }
    local director = adapt.scheduler(world)
    local lines = {}
    local real = io.stderr
    io.stderr = { write = function(_, s) lines[#lines + 1] = s end }
    director:set_personal(ada, require("events.factory").make(1))
    director:set_personal(ada, function(me) return bt.succeed() end) -- made here, in the spec: not a watched file, no word
    io.stderr = real
    assert.are.equal(1, #lines)
    assert.matches("the personal tree of 'ada' is a function made in .*events/factory%.lua:2, not module 'events%.factory' itself; it will not be hot%-reloaded", lines[1])
  end)

  it("restarts an event that a Lua error ended, once its file is fixed", function()
    write("events.crashy", [[
local bt = require "adapt.bt"
local event = require "adapt.event"
return event { name = "crashy", roles = { "who" }, tree = function(who) return bt.leaf(function() BEATS[#BEATS + 1] = 1 + nil end) end }
]])
    local world = adapt.world{}
    local ada = world:spawn{ name = "ada" }
    local director = adapt.scheduler(world)
    local real = io.stderr
    io.stderr = { write = function() end }
    local inst = director:start(require "events.crashy", { ada })
    world:run{ seconds = 0.2 }
    io.stderr = real
    assert.are.equal("failure", inst.state)
    assert.matches("attempt to perform arithmetic", inst.why)
    write("events.crashy", [[
local bt = require "adapt.bt"
local event = require "adapt.event"
return event { name = "crashy", roles = { "who" }, tree = function(who) return bt.leaf(function() BEATS[#BEATS + 1] = "fixed" end) end }
]])
    assert(adapt.reload("events.crashy"))
    world:run{ seconds = 0.2 }
    assert.is_truthy(inst.restarted_as)
    assert.are.equal("success", inst.restarted_as.state)
    assert.are.same({ "fixed" }, _G.BEATS)
  end)

  it("reloads a personal tree that takes parameters, with the parameters it had", function()
    write("events.moody", personal_with_params(1))
    local world = adapt.world{}
    local ada = world:spawn{ name = "ada" }
    local director = adapt.scheduler(world)
    director:set_personal(ada, (require "events.moody"), { mood = "calm" })
    world:run{ seconds = 0.2 }
    assert.are.equal("calm v1", _G.SEEN.ada)
    write("events.moody", personal_with_params(2))
    assert(adapt.reload("events.moody"))
    world:run{ seconds = 0.3 }
    assert.are.equal("calm v2", _G.SEEN.ada)
  end)

  before_each(function() _G.SEEN, _G.BEATS = {}, {} end)

  it("runs a rewritten personal tree within a few steps, keeping the world", function()
    write("events.walker_a", personal_version(1))
    local world = adapt.world{}
    local ada = world:spawn{ name = "ada", at = { 1, 0, 2 } }
    local director = adapt.scheduler(world)
    director:set_personal(ada, require "events.walker_a")
    ada:set_velocity{ 0.5, 0, 0 }
    world:run{ seconds = 0.5 }
    assert.are.equal(1, _G.SEEN.ada)
    local x0 = ada:position()
    write("events.walker_a", personal_version(2))
    local reload = require "adapt.reload"
    local interval = reload.interval
    reload.interval = 0 -- without inotify, poll every step: the test counts steps, not milliseconds
    local steps = 0
    repeat -- the scene runs on
      world:step()
      steps = steps + 1
    until _G.SEEN.ada == 2 or steps == 120
    reload.interval = interval
    print(("reload (%s): the new tree ran after %d steps"):format(reload.method(), steps))
    assert.are.equal(2, _G.SEEN.ada)
    -- noticed between the next two steps, started at the next behavior tick (30 Hz: every other step)
    assert.is_true(steps <= 6, steps .. " steps")
    assert.is_true(ada:position() > x0) -- the world went on: same character, still walking
    assert.are.equal(1, adapt.reload_status().reloads > 0 and 1 or 0)
  end)

  it("keeps the old version when the new one has a syntax error or raises, and says where", function()
    write("events.walker_b", personal_version(1))
    local world = adapt.world{}
    local bo = world:spawn{ name = "bo" }
    local director = adapt.scheduler(world)
    director:set_personal(bo, require "events.walker_b")
    world:run{ seconds = 0.2 }
    write("events.walker_b", "local bt = require 'adapt.bt'\nreturn function(me)\n  return bt.loop(\nend\n")
    local ok, err = adapt.reload("events.walker_b")
    assert.is_nil(ok)
    assert.matches("walker_b.lua:4:", err)
    assert.matches("walker_b.lua:4:", adapt.reload_status().error)
    world:run{ seconds = 0.2 }
    assert.are.equal(1, _G.SEEN.bo)
    write("events.walker_b", "error('not today')\n")
    ok, err = adapt.reload("events.walker_b")
    assert.is_nil(ok)
    assert.matches("walker_b.lua:1: not today", err)
    _G.SEEN.bo = nil
    world:run{ seconds = 0.2 }
    assert.are.equal(1, _G.SEEN.bo) -- still the first version
    write("events.walker_b", personal_version(3))
    assert.is_true(adapt.reload("events.walker_b"))
    world:run{ seconds = 0.2 }
    assert.are.equal(3, _G.SEEN.bo)
    assert.is_nil(adapt.reload_status().error)
  end)

  it("restarts running events with the same cast and parameters, or lets them finish", function()
    write("events.beat_restart", event_version(1))
    write("events.beat_finish", event_version(1, "finish"))
    local world = adapt.world{}
    local ada, bo = world:spawn{ name = "ada" }, world:spawn{ name = "bo", at = { 2, 0, 0 } }
    local director = adapt.scheduler(world)
    local restart_event, finish_event = require "events.beat_restart", require "events.beat_finish"
    local r = director:start(restart_event, { ada }, { "r" })
    local f = director:start(finish_event, { bo }, { "f" })
    world:run{ seconds = 0.2 }
    write("events.beat_restart", event_version(2))
    write("events.beat_finish", event_version(2, "finish"))
    assert.is_true(adapt.reload("events.beat_restart"))
    assert.is_true(adapt.reload("events.beat_finish"))
    _G.BEATS = {}
    world:run{ seconds = 0.2 }
    local seen = {}
    for _, b in ipairs(_G.BEATS) do seen[b] = true end
    assert.is_true(seen["r v2"])
    assert.is_nil(seen["r v1"])
    assert.is_true(seen["f v1"]) -- left to finish with its old tree
    assert.are.equal("running", r.state)
    assert.are.equal(1, r.restarts)
    -- the next instantiation uses the new definition
    director:stop(f)
    world:run{ seconds = 0.2 }
    _G.BEATS = {}
    director:start(finish_event, { bo }, { "g" })
    world:run{ seconds = 0.2 }
    assert.are.equal("g v2", _G.BEATS[#_G.BEATS])
    assert.are.equal(restart_event, require "events.beat_restart") -- the same table, updated in place
  end)

  it("reports a deleted or FIFO watched file once, keeps the loaded version, and picks the file up again", function()
    local reload = require "adapt.reload"
    write("events.vanishing", "return { version = 1 }")
    assert.are.equal(1, require("events.vanishing").version)
    local file = dir .. "/events/vanishing.lua"
    os.remove(file)
    reload.changed()
    assert.matches("vanishing.lua: the file was deleted", adapt.reload_status().error)
    adapt.reload_status().error = nil
    reload.changed() -- once, not every poll
    assert.is_nil(adapt.reload_status().error)
    assert.are.equal(1, require("events.vanishing").version)
    -- a FIFO in its place would block a reader for ever: refused at once
    assert(os.execute("mkfifo '" .. file .. "'"))
    reload.changed()
    local ok, err = adapt.reload("events.vanishing")
    assert.is_nil(ok)
    assert.matches("not a regular file", err)
    os.remove(file)
    write("events.vanishing", "return { version = 2 }")
    reload.changed()
    assert.are.equal(2, require("events.vanishing").version)
  end)
end)
