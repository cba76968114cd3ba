--- Events and the scheduler (DESIGN section 5).
--
-- An event is a pre-authored tree over actors:
--
--   local conversation = adapt.event{ name = "conversation", roles = { "a1", "a2" },
--                                     priority = 0.5, tree = function(a1, a2, place) ... end }
--
-- A scheduler ticks every active tree on the behavior clock (30 Hz of
-- simulation time by default). Each character has a behavior process holding
-- its personal tree (priority 0, the lowest). Starting an event whose
-- priority is higher than each participant's current tree terminates those
-- trees gracefully (over as many ticks as they need), waits until every
-- participant is ready, then starts; meanwhile and during the event the
-- participants' personal trees get no ticks. When the event ends (success,
-- failure or termination) the personal trees start again. An event that is
-- not eligible is refused with a reason, or queued with `{ queue = true }`.
--
-- Event instances are tables whose `state` is one of: queued, waiting,
-- running, suspending, suspended (an event with on_preempt = "resume", on
-- hold while a higher one has part of its cast), terminating, success,
-- failure, terminated, refused (`why` says why).
-- @module adapt.behavior
local bt = require "adapt.bt"
local actor = require "adapt.actor"
local event = require "adapt.event"
local reload = require "adapt.reload"

local behavior = {}

local Event = event.metatable

--- Defines an event (adapt.event): name, roles, priority, tree.
behavior.event = event

-- Named parameters (a table with string keys, the event's `params` giving
-- defaults) reach the tree as one table after the roles, which is also the
-- event's blackboard: every role's leaves may read and write it (inst.board).
-- A list is passed on as positional arguments, as before.
local function named(params) return next(params) ~= nil and params[1] == nil end

local Scheduler = {}
Scheduler.__index = Scheduler

-- every scheduler hears about reloads (weakly held: a dropped one is forgotten)
local schedulers = setmetatable({}, { __mode = "k" })
reload.on_reload(function(name, old, new)
  for s in pairs(schedulers) do s:reloaded(name, old, new) end
end)

--- A scheduler over a world. options: hz (behavior ticks per simulated
-- second, default 30), trace (true: keep every tree's node statuses in
-- scheduler.trace as {tick, path, status}, and note them in the world's JSON
-- trace as {"behavior_tick", "nodes": [{"path", "status"}]}), sleep (false:
-- every node of every tree ticked every tick, none asleep: for checking that
-- sleeping changes nothing), spread (true: half the personal trees -- every
-- other character -- tick half a period earlier, so at 60 Hz steps and 30 Hz
-- behavior the steps share the work of a crowd instead of alternating heavy
-- and light; events and triggers keep the period's own step. Off by
-- default: a scene's characters then act on the same steps as before).
function behavior.scheduler(world, options)
  options = options or {}
  local hz = options.hz or 30
  if type(hz) ~= "number" or hz <= 0 then error("adapt.scheduler: hz must be a positive number", 2) end
  local s = setmetatable({
    world = world, period = 1 / hz, behind = 0, ticks = 0,
    processes = {}, order = {}, events = {}, ended = {}, commands = {}, trace = options.trace and {} or nil,
    waiters = {}, -- a character's name -> the runners with a leaf waiting on it (bt.await)
    pending = options.trace and {} or nil, -- the runners' shared sink for this tick's statuses
    sleep = options.sleep ~= false,
    spread = options.spread == true, phase = false,
  }, Scheduler)
  s.now = world:time()
  -- the behavior clock every runner reads: the world's time, read once per
  -- behavior tick (Scheduler:tick) rather than once per runner
  s.clock = function() return s.now end
  -- what every runner of this scheduler is given (one function each, not one per runner):
  s.random = function() return world:random() end
  s.on_await = function(runner, key) -- its leaf waits on `key` (a character's name)
    local set = s.waiters[key]
    if not set then set = {}; s.waiters[key] = set end
    set[runner] = true
  end
  world:on_step(function() s:advance(world:dt()) end)
  schedulers[s] = true
  return s
end


-- A failure, said on stderr and kept: s.errors lists the last 100 distinct
-- ones (a repeat is counted in s.repeats, not said again); with the
-- instance, each cast member's failure shows in the overlay until that
-- member's next event succeeds (Scheduler:failure).
local MAX_ERRORS = 100
local function report(s, what, message, inst)
  local line = what .. ": " .. message
  -- the same failure again (a predicate or a personal tree that fails every
  -- tick) is counted, not said again: in full once, then at 10, 100, 1000...
  if not s.repeats or s.repeat_keys > 1000 then s.repeats, s.repeat_keys = {}, 0 end
  if not s.repeats[line] then s.repeat_keys = s.repeat_keys + 1 end
  local n = (s.repeats[line] or 0) + 1
  s.repeats[line] = n
  if n == 1 then
    io.stderr:write(("adapt: %s failed: %s\n"):format(what, message))
    s.errors = s.errors or {}
    s.errors[#s.errors + 1] = line
    if #s.errors > MAX_ERRORS then table.remove(s.errors, 1) end
  else
    local p = 10
    while p < n do p = p * 10 end
    if p == n then io.stderr:write(("adapt: %s failed again (%d times so far): %s\n"):format(what, n, message)) end
  end
  if inst then
    s.failures = s.failures or {}
    for _, a in ipairs(inst.cast) do s.failures[a.name] = line end
  end
end

--- The last failure of an event the character took part in, since its last
-- event succeeded (nil when none): "event 'x' at path: why".
function Scheduler:failure(character)
  return self.failures and self.failures[character.name]
end

function Scheduler:succeeded(inst)
  if not self.failures then return end
  for _, a in ipairs(inst.cast) do self.failures[a.name] = nil end
end

-- A character's process, made on first use.
function Scheduler:process(character)
  local a = actor.new(character)
  local p = self.processes[a]
  if not p then
    p = { actor = a, name = a.name, lane = #self.order % 2 } -- lane 1: ticked half a period early (spread)
    self.processes[a] = p
    self.order[#self.order + 1] = p
  end
  return p
end

local function new_personal_runner(s, p)
  if not p.personal then p.runner = nil; return end
  local ok, tree = pcall(p.personal, p.actor, p.params)
  if not ok or not bt.is_node(tree) then
    report(s, "personal tree of '" .. p.name .. "'", ok and "the function did not return a node" or tostring(tree))
    p.runner = nil
    return
  end
  p.runner = bt.runner(tree, { name = p.name, clock = s.clock, random = s.random, trace = s.pending, sleep = s.sleep, signals = true, on_await = s.on_await })
  p.runner.process = p
end

--- Gives a character its personal tree: a function of its actor (and of
-- `params`, a table handed to it each time) that returns a node (called
-- afresh each time the tree starts), or a node.
function Scheduler:set_personal(character, tree, params)
  if type(params) == "string" then params = nil end -- require's second result: set_personal(c, require "x")
  if params ~= nil and type(params) ~= "table" then error("set_personal: params must be a table", 2) end
  local p = self:process(character)
  p.params = params
  local source = tree
  if bt.is_node(tree) then
    local node = tree
    tree = function() return node end
  end
  if type(tree) ~= "function" then error("set_personal: give a function of the actor or a node", 2) end
  if type(source) == "function" and not reload.is_module_value(source) then
    -- made inside a watched module (a factory's closure): editing that file cannot reach it
    local info = debug.getinfo(source, "S")
    local file = info.source:sub(1, 1) == "@" and info.source:sub(2) or nil
    local module = file and reload.module_of_file(file)
    if module then
      io.stderr:write(("adapt: the personal tree of '%s' is a function made in %s:%d, not module '%s' itself; it will not be hot-reloaded (give set_personal the module's own function)\n")
        :format(p.name, file, info.linedefined, module))
    end
  end
  p.source = source
  p.personal = tree
  p.stopping = p.runner ~= nil and not p.owner -- the old one winds down first
  if not p.stopping and not p.owner then new_personal_runner(self, p) end
end

-- After a module reloaded: running instances of a changed event restart (or
-- finish, as the event says); personal trees made by a changed function
-- restart with the new one.
function Scheduler:reloaded(_, old, new)
  if getmetatable(new) == Event then
    -- instances that a Lua error ended start again, same cast and parameters, now their file is fixed
    local still = {}
    for _, inst in ipairs(self.crashed or {}) do
      if inst.event == new then inst.restarted_as = self:start(new, inst.cast, inst.board or inst.params, { queue = true })
      else still[#still + 1] = inst end
    end
    self.crashed = still
    for _, inst in ipairs(self.events) do
      if inst.event == new and (new.on_reload or "restart") == "restart" and (inst.state == "running" or inst.state == "waiting") then
        inst.restart = true
        self:stop(inst)
      end
    end
  end
  for _, p in ipairs(self.order) do
    if p.source ~= nil and p.source == old then
      if type(new) == "function" or bt.is_node(new) then
        self:set_personal(p.actor.character, new, p.params) -- with the parameters it had
      end
    end
  end
end

--- Every active tree with its nodes' latest statuses: a list of
-- { title, kind = "personal" | "event", who = {names}, state, tree = bt.snapshot }.
function Scheduler:snapshot()
  local out = {}
  for _, inst in ipairs(self.events) do
    if inst.runner then
      local who = {}
      for i, a in ipairs(inst.cast) do who[i] = a.name end
      local tree = bt.snapshot(inst.runner)
      tree.title = ("%s (%s): %s"):format(inst.event.name, table.concat(who, ", "), inst.state)
      out[#out + 1] = { title = tree.title, kind = "event", name = inst.event.name, who = who, state = inst.state, tree = tree }
    end
  end
  for _, p in ipairs(self.order) do
    if p.runner and not p.owner then
      local tree = bt.snapshot(p.runner)
      tree.title = ("%s: personal tree, %s"):format(p.name, p.runner.status)
      out[#out + 1] = { title = tree.title, kind = "personal", who = { p.name }, state = p.runner.status, tree = tree }
    end
  end
  return out
end

--- The live schedulers (for inspectors).
function behavior.schedulers()
  local out = {}
  for s in pairs(schedulers) do out[#out + 1] = s end
  return out
end

--- Writes every scheduler's snapshot to PREFIX.json and PREFIX.dot; returns
-- how many trees.
function behavior.export_trees(prefix)
  local all = {}
  for s in pairs(schedulers) do
    for _, t in ipairs(s:snapshot()) do all[#all + 1] = t end
  end
  table.sort(all, function(a, b) return a.title < b.title end)
  local trees = {}
  for i, t in ipairs(all) do trees[i] = t.tree end
  local core = require "adapt.core"
  local f = assert(io.open(prefix .. ".json", "w"))
  f:write(core.json(#all > 0 and all or {}, true), "\n")
  f:close()
  f = assert(io.open(prefix .. ".dot", "w"))
  f:write(bt.dot(trees))
  f:close()
  return #all
end

--- What a character is doing: "event <name>", "personal", "suspended" or "idle".
function Scheduler:doing(character)
  local p = self:process(character)
  if p.owner then return p.owner.state == "running" and ("event " .. p.owner.event.name) or "suspended" end
  if p.runner and p.runner.status == "running" then return "personal" end
  return "idle"
end

--- Starts an event: scheduler:start(event, { cast... }, { params... }, options).
-- The cast has one character or actor per role; options.queue = true queues
-- an event that is not eligible yet instead of refusing it. Returns the
-- instance (check its state: it may be refused).
function Scheduler:start(event, cast, params, options)
  if getmetatable(event) ~= Event then error("start: give an event made by adapt.event", 2) end
  if type(cast) ~= "table" or #cast ~= #event.roles then
    error(("start '%s': give %d cast members (%s)"):format(event.name, #event.roles, table.concat(event.roles, ", ")), 2)
  end
  params = params or {}
  if type(params) ~= "table" then error(("start '%s': parameters are a table"):format(event.name), 2) end
  local inst = { event = event, cast = {}, params = params, options = options or {}, state = "waiting" }
  if event.params or named(params) then -- by name: defaults, unknown names refused, one blackboard
    local board = {}
    for k, v in pairs(event.params or {}) do board[k] = v end
    for k, v in pairs(params) do
      if type(k) ~= "string" then error(("start '%s': give parameters by name or by position, not both"):format(event.name), 2) end
      if event.params and event.params[k] == nil then
        local known = {}
        for name in pairs(event.params) do known[#known + 1] = name end
        table.sort(known)
        error(("start '%s': no parameter '%s' (it has %s)"):format(event.name, k, table.concat(known, ", ")), 2)
      end
      board[k] = v
    end
    inst.board = board
  end
  local seen = {}
  for i, c in ipairs(cast) do
    local a = (type(c) == "table" and c.character) and c or actor.new(c)
    if seen[a] then inst.state, inst.why = "refused", ("'%s' is cast twice"):format(a.name); return inst end
    seen[a] = true
    inst.cast[i] = a
  end
  self.events[#self.events + 1] = inst
  self:admit(inst)
  return inst
end

-- Takes the cast if the event outranks what each member is doing.
function Scheduler:admit(inst)
  for _, a in ipairs(inst.cast) do
    local p = self:process(a.character)
    local current = p.owner and p.owner ~= inst and p.owner.event.priority or 0
    if inst.event.priority <= current then
      local why = ("'%s' is in '%s' (priority %g, this event has %g)"):format(a.name, p.owner.event.name, current, inst.event.priority)
      if inst.options.queue then inst.state, inst.why = "queued", why else inst.state, inst.why = "refused", why end
      return false
    end
  end
  for _, a in ipairs(inst.cast) do
    local p = self:process(a.character)
    local other = p.owner
    if other and other ~= inst then self:preempt(other, inst) end
    p.owner = inst
  end
  inst.state, inst.why = "waiting", nil
  return true
end

-- What taking part of an event's cast does to it (its on_preempt): it ends
-- ("terminate"), ends and queues again ("requeue"), or is put on hold and
-- goes on later ("resume": suspending, suspended, then running again).
function Scheduler:preempt(other, by)
  other.preempted_by = by
  local how = other.event.on_preempt
  if how == "resume" and (other.state == "running" or other.state == "suspending" or other.state == "suspended") then
    if other.state == "running" then other.state = "suspending" end
  elseif how ~= "terminate" and other.state == "waiting" then
    other.state = "queued" -- not started yet: it starts once its cast is free
  else
    if how == "requeue" then other.requeue = true end
    self:stop(other)
  end
end

-- A suspended event goes on once each of its cast is free again (no other
-- event owns it; a personal tree that started meanwhile winds down first).
local function try_resume(s, inst)
  for _, a in ipairs(inst.cast) do
    local p = s:process(a.character)
    if p.owner and p.owner ~= inst then return false end
  end
  local all = true
  for _, a in ipairs(inst.cast) do
    local p = s:process(a.character)
    p.owner = inst
    if p.runner then
      if p.runner:terminate() then p.runner = nil else all = false end
    end
  end
  if not all then return false end
  inst.runner:resume()
  inst.state = "running"
  inst.resumed = (inst.resumed or 0) + 1
  return true
end

--- Ends a running or waiting event gracefully (over as many ticks as it takes).
function Scheduler:stop(inst)
  if inst.state == "running" or inst.state == "waiting" or inst.state == "suspending" or inst.state == "suspended" then
    inst.state = "terminating"
  end
  if inst.state == "queued" then inst.state = "terminated" end
end

local function finished(state) return state == "success" or state == "failure" or state == "terminated" or state == "refused" end

local function release(s, inst)
  s.ended[#s.ended + 1] = inst -- for the triggers on what ends (after =)
  for _, a in ipairs(inst.cast) do
    local p = s:process(a.character)
    if p.owner == inst then
      p.owner = nil
      p.runner = nil -- the personal tree starts afresh next tick
    end
  end
end

-- Is every cast member free: personal trees wound down, previous events over?
local function ready(s, inst)
  local all = true
  for _, a in ipairs(inst.cast) do
    local p = s:process(a.character)
    if p.runner then
      if p.runner:terminate() then p.runner = nil else all = false end
    end
    for _, other in ipairs(s.events) do
      if other ~= inst and not finished(other.state) and other.state ~= "queued" and other.state ~= "suspended" then
        for _, b in ipairs(other.cast) do if b == a then all = false end end
      end
    end
  end
  return all
end

local function begin(s, inst)
  local args = {}
  for i, a in ipairs(inst.cast) do args[i] = a end
  if inst.board then args[#args + 1] = inst.board
  else for _, v in ipairs(inst.params) do args[#args + 1] = v end end
  local ok, tree = pcall(inst.event.tree, table.unpack(args))
  if not ok or not bt.is_node(tree) then
    inst.state, inst.why = "failure", ok and "the tree function did not return a node" or tostring(tree)
    report(s, "event '" .. inst.event.name .. "'", inst.why)
    release(s, inst)
    return
  end
  inst.runner = bt.runner(tree, { name = inst.event.name, clock = s.clock, random = s.random, trace = s.pending, sleep = s.sleep, signals = true, on_await = s.on_await })
  inst.state = "running"
end

-- ---- triggers ------------------------------------------------------------------

local check_sight

local function inside(region, c)
  local x, _, z = c:position()
  if region.radius then
    local p = region.center or { 0, 0, 0 }
    return (x - p[1]) ^ 2 + (z - p[3]) ^ 2 <= region.radius ^ 2
  end
  return x >= region.min[1] and x <= region.max[1] and z >= region.min[2] and z <= region.max[2]
end

--- Starts an event when something happens. def: event, and one of
--   region = { center = {x, y, z}, radius = r } or { min = {x, z}, max = {x, z} },
--            on = "enter" (default) or "exit": per character crossing it
--   at = t (seconds of simulation), every = t (seconds)
--   when = function(world) -> boolean (starts on each false-to-true change)
--   collision = true: a prop hit a character
--   after = an event or an instance, outcome = "success" | "failure" | "end"
--           (default): when one ends so (default cast: its cast and parameters)
--   command = "name": when adapt.command("name") is called (the console, a key)
--   sees = { who =, what =, fov =, range = }: when who starts to see what
-- cast = function(character_or_nil, world, info) -> cast list, params, or nil
-- for "not now" (a sight trigger asks again while it still sees) (default:
-- the character that crossed or was hit, no parameters; time, predicate and
-- command triggers must give one). info: { instance = the one that ended },
-- { seer =, seen = }, { prop =, thrower = } for a collision, { command = }.
-- options = { queue = true } queues when not eligible; once = true: the
-- trigger starts one instance at most.
-- Returns the trigger; trigger.started lists the instances it started.
function Scheduler:trigger(def)
  if type(def) ~= "table" or getmetatable(def.event) ~= Event then error("trigger: give { event = an adapt.event, ... }", 2) end
  local kinds = (def.region and 1 or 0) + (def.at and 1 or 0) + (def.every and 1 or 0) + (def.when and 1 or 0) + (def.collision and 1 or 0)
    + (def.after and 1 or 0) + (def.command and 1 or 0) + (def.sees and 1 or 0)
  if kinds ~= 1 then error("trigger: give exactly one of region, at, every, when, collision, after, command, sees", 2) end
  if def.after then
    if getmetatable(def.after) ~= Event and not (type(def.after) == "table" and getmetatable(def.after.event) == Event) then
      error("trigger: after = an event or an event instance", 2)
    end
    local outcome = def.outcome or "end"
    if outcome ~= "success" and outcome ~= "failure" and outcome ~= "end" then error("trigger: outcome is \"success\", \"failure\" or \"end\"", 2) end
  end
  if def.command ~= nil and type(def.command) ~= "string" then error("trigger: command = a name", 2) end
  if def.region and not (def.region.radius or (def.region.min and def.region.max)) then
    error("trigger: a region is { center =, radius = } or { min = {x, z}, max = {x, z} }", 2)
  end
  if (def.at or def.every or def.when or def.command) and type(def.cast) ~= "function" then
    error("trigger: time, predicate and command triggers need a cast function", 2)
  end
  if def.every and not (type(def.every) == "number" and def.every > 0) then error("trigger: every must be a positive number of seconds", 2) end
  local t = { def = def, started = {}, inside = {}, next_time = def.at or def.every, was = false, hits = {} }
  self.triggers = self.triggers or {}
  self.triggers[#self.triggers + 1] = t
  return t
end

local function fire(s, t, character, info)
  if t.def.once and t.started[1] then return false end -- spent
  local cast, params
  if t.def.cast then
    local ok, a, b = pcall(t.def.cast, character, s.world, info)
    if not ok then report(s, "trigger of '" .. t.def.event.name .. "'", tostring(a)); return end
    if a == nil then return false end -- not now (a sight trigger asks again while it still sees)
    cast, params = a, b
  elseif info and info.instance then
    cast, params = {}, info.instance.board or info.instance.params -- after an event: its cast, its parameters
    for i, a in ipairs(info.instance.cast) do cast[i] = a end
  else
    cast = { character }
  end
  if #cast ~= #t.def.event.roles then
    report(s, "trigger of '" .. t.def.event.name .. "'", ("its cast has %d members, the event %d roles"):format(#cast, #t.def.event.roles))
    return
  end
  local inst = s:start(t.def.event, cast, params or {}, t.def.options)
  t.started[#t.started + 1] = inst
  return true
end

-- Whether a finished instance is what an after-trigger waits for.
local function ended_as(def, inst)
  local what = def.after
  if getmetatable(what) == Event then
    if inst.event ~= what then return false end
  elseif inst ~= what then
    return false
  end
  local outcome = def.outcome or "end"
  if outcome == "end" then return inst.state ~= "refused" end
  return inst.state == outcome
end

--- Fires the triggers with `command = name` (a console line, a key):
-- adapt.command(name) reaches every scheduler. Returns how many fired.
function Scheduler:command(name)
  local n = 0
  for _, t in ipairs(self.triggers or {}) do
    if t.def.command == name then fire(self, t, nil, { command = name }); n = n + 1 end
  end
  return n
end

function behavior.command(name)
  local n = 0
  for s in pairs(schedulers) do n = n + s:command(name) end
  return n
end

-- A sight trigger: def.sees = { who = character or list, what = character,
-- list or function(world) -> list, fov =, range = }: fires for each (who,
-- what) pair when who starts to see what (c:can_see), with the info
-- { seer = who, seen = what }; the default cast is { who, what }.
local function as_list(v, world)
  if type(v) == "function" then v = v(world) end
  if type(v) == "userdata" then return { v } end
  if type(v) == "table" and v.character then return { v.character } end
  local out = {}
  for i, x in ipairs(v or {}) do out[i] = type(x) == "table" and x.character or x end
  return out
end

check_sight = function(s, t)
  local d = t.def.sees
  t.seen = t.seen or {}
  for _, who in ipairs(as_list(d.who, s.world)) do
    for _, what in ipairs(as_list(d.what, s.world)) do
      if who ~= what and who:exists() and what:exists() then
        local key = who.name .. "\0" .. what.name
        local now = who:can_see(what, d) and true or false
        local started = t.seen[key]
        if now and not t.seen[key] then
          if t.def.cast then started = fire(s, t, who, { seer = who, seen = what })
          else
            local inst = s:start(t.def.event, { who, what }, {}, t.def.options)
            t.started[#t.started + 1] = inst
            started = true
          end
        end
        t.seen[key] = now and started
      end
    end
  end
end

local function check_triggers(s)
  local now = s.world:time()
  local ended = s.ended
  if ended[1] then s.ended = {} end -- a fresh list only when something ended
  local triggers = s.triggers
  if not triggers then return end
  for _, t in ipairs(triggers) do
    local d = t.def
    if d.after then
      for _, inst in ipairs(ended) do
        if ended_as(d, inst) then fire(s, t, nil, { instance = inst }) end
      end
    elseif d.command then -- fired by Scheduler:command
    elseif d.sees then
      check_sight(s, t)
    elseif d.region then
      for _, c in ipairs(s.world:characters()) do
        local key = c.name
        local is_in = inside(d.region, c)
        local was = t.inside[key]
        t.inside[key] = is_in
        if was ~= nil and was ~= is_in and ((d.on or "enter") == "enter") == is_in then fire(s, t, c) end
      end
    elseif d.at or d.every then
      if t.next_time and now >= t.next_time - 1e-9 then
        t.next_time = d.every and (t.next_time + d.every) or nil
        fire(s, t, nil)
      end
    elseif d.when then
      local ok, v = pcall(d.when, s.world)
      if not ok then report(s, "trigger predicate of '" .. d.event.name .. "'", tostring(v)); v = false end
      if v and not t.was then fire(s, t, nil) end
      t.was = v and true or false
    elseif d.collision then -- the world's hit log since the last look: prop, hit character, thrower
      local hits, total = s.world:hits(t.since or 0)
      t.since = total
      for _, h in ipairs(hits) do fire(s, t, h.character, { prop = h.prop, thrower = h.thrower }) end
    end
  end
end

-- What the world says changed (navigation statuses, events the graphs
-- raised, characters that left):
-- every runner with a leaf waiting on that character (self.waiters, filled
-- by the runners' on_await) is signalled, and a personal tree it wakes is
-- no longer passed over as asleep.
local function wake_on(self, name)
  local runners = self.waiters[name]
  if not runners then return end
  self.waiters[name] = nil
  for r in pairs(runners) do
    r:signal(name)
    if r.process then r.process.sleeping = nil end
  end
end

local function take_changes(self)
  local changed = self.world:changes()
  if changed then for i = 1, #changed do wake_on(self, changed[i]) end end
end

--- One behavior tick (the world's steps call this through advance).
-- The personal trees (of one lane, or all with lane nil).
-- A tree asleep (p.sleeping: its runner, until p.wake, with nothing to ask
-- in between) is passed over without touching it: in a crowd most are, and
-- asking each cost a cache miss or three. Signals wake it (wake_on).
local function tick_personal(self, lane)
  local order, now = self.order, self.now
  for i = 1, #order do
    local p = order[i]
    if lane and p.lane ~= lane then
      -- the other half's step
    elseif p.sleeping and p.sleeping == p.runner and now < p.wake and not p.owner and not p.stopping then
      -- asleep
    elseif not p.actor.character:exists() then
      p.runner, p.personal, p.stopping = nil, nil, false -- despawned (or left on arrival): its tree ends
    elseif not p.owner then
      if p.stopping then
        if not p.runner or p.runner:terminate() then p.stopping = false; new_personal_runner(self, p) end
      else
        if p.personal and not p.runner then new_personal_runner(self, p) end
        local r = p.runner
        if r and r.status == "running" then
          local before = r.error
          r:tick()
          if r.error and not before then report(self, "personal tree of '" .. p.name .. "'", r.error) end
          local wake = r:asleep_until()
          p.sleeping, p.wake = wake and r or nil, wake
        end
      end
    end
  end
end

-- This tick's node statuses, from every runner (finished ones too): kept in
-- self.trace and noted in the JSON trace.
local function note_trace(self)
  if not (self.trace and #self.pending > 0) then return end
  local fresh = {}
  for i, e in ipairs(self.pending) do
    self.trace[#self.trace + 1] = e
    fresh[i] = { path = e.path, status = e.status }
    self.pending[i] = nil
  end
  self.world:trace_note{ behavior_tick = self.ticks, nodes = fresh }
end

-- One behavior tick: triggers, events and the personal trees; with lane 1
-- (spread), only the personal trees of that lane, half a period early.
function Scheduler:tick(lane)
  self.now = self.world:time()
  take_changes(self)
  if lane == 1 then
    tick_personal(self, 1)
    note_trace(self)
    return
  end
  self.ticks = self.ticks + 1
  check_triggers(self)
  for _, inst in ipairs(self.events) do
    if inst.state == "queued" then self:admit(inst) end
  end
  for _, inst in ipairs(self.events) do
    if inst.state == "waiting" and ready(self, inst) then begin(self, inst) end
    if inst.state == "running" then
      local status = inst.runner:tick()
      if status ~= "running" then
        inst.state = status
        local runner = inst.runner
        if runner.error then
          inst.why = runner.error
          report(self, "event '" .. inst.event.name .. "'", inst.why, inst)
          self.crashed = self.crashed or {}
          self.crashed[#self.crashed + 1] = inst -- restarted when its file is fixed (reloaded)
        elseif status == "failure" then -- the leaf that failed it says why, and where
          local last = runner.last_failure or { path = runner.name, why = "failed" }
          inst.why, inst.failed_at = last.why, last.path
          report(self, "event '" .. inst.event.name .. "' at " .. last.path, last.why, inst)
        else
          self:succeeded(inst)
        end
        release(self, inst)
      end
    elseif inst.state == "terminating" then
      if not inst.runner or inst.runner:terminate() then
        if inst.restart then -- reloaded: the same cast and parameters, the new tree
          inst.restart, inst.runner, inst.state = false, nil, "waiting"
          inst.restarts = (inst.restarts or 0) + 1
        else
          inst.state = "terminated"
          release(self, inst)
          if inst.requeue then -- again from the start, once the cast is free
            inst.requeued_as = self:start(inst.event, inst.cast, inst.board or inst.params, { queue = true })
          end
        end
      end
    elseif inst.state == "suspending" then
      if inst.runner:suspend() then inst.state = "suspended" end
    end
  end
  for _, inst in ipairs(self.events) do
    if inst.state == "suspended" then try_resume(self, inst) end
  end
  -- drop finished events from the active list, in place (the instances keep their state)
  local events, kept = self.events, 0
  for i = 1, #events do
    local inst = events[i]
    events[i] = nil
    if not finished(inst.state) then kept = kept + 1; events[kept] = inst end
  end
  tick_personal(self, self.spread and 0 or nil)
  note_trace(self)
end

--- Advances the behavior clock by dt seconds of simulation, ticking as due
-- (spread: in half periods, lane 1's personal trees on the first half).
function Scheduler:advance(dt)
  self.behind = self.behind + dt
  local step = self.spread and self.period * 0.5 or self.period
  while self.behind >= step - 1e-9 do
    self.behind = self.behind - step
    if self.spread then self.phase = not self.phase end
    if self.phase then self:tick(1) else self:tick() end
  end
end

return behavior
