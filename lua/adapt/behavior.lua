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
-- running, terminating, success, failure, terminated, refused (`why` says why).
-- @module adapt.behavior
local bt = require "adapt.bt"
local actor = require "adapt.actor"
local event = require "adapt.event"
local reload = require "adapt.reload"

local behavior = {}

local Event = event.metatable

--- Defines an event (adapt.event): name, roles, priority, tree.
behavior.event = event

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
-- sleeping changes nothing).
function behavior.scheduler(world, options)
  options = options or {}
  local hz = options.hz or 30
  if type(hz) ~= "number" or hz <= 0 then error("adapt.scheduler: hz must be a positive number", 2) end
  local s = setmetatable({
    world = world, period = 1 / hz, behind = 0, ticks = 0,
    processes = {}, order = {}, events = {}, trace = options.trace and {} or nil,
    pending = options.trace and {} or nil, -- the runners' shared sink for this tick's statuses
    sleep = options.sleep ~= false,
  }, Scheduler)
  s.now = world:time()
  s.clock = function() return s.now end
  world:on_step(function() s:advance(world:dt()) end)
  schedulers[s] = true
  return s
end

-- The behavior clock every runner of a scheduler reads: the world's time,
-- read once per behavior tick (Scheduler:tick) rather than once per runner.
local function clock_of(s) return s.clock end
local function random_of(s) return function() return s.world:random() end end

local function report(s, what, message)
  io.stderr:write(("adapt: %s failed: %s\n"):format(what, message))
  s.errors = s.errors or {}
  s.errors[#s.errors + 1] = what .. ": " .. message
end

-- A character's process, made on first use.
function Scheduler:process(character)
  local a = actor.new(character)
  local p = self.processes[a]
  if not p then
    p = { actor = a, name = a.name }
    self.processes[a] = p
    self.order[#self.order + 1] = p
  end
  return p
end

local function new_personal_runner(s, p)
  if not p.personal then p.runner = nil; return end
  local ok, tree = pcall(p.personal, p.actor)
  if not ok or not bt.is_node(tree) then
    report(s, "personal tree of '" .. p.name .. "'", ok and "the function did not return a node" or tostring(tree))
    p.runner = nil
    return
  end
  p.runner = bt.runner(tree, { name = p.name, clock = clock_of(s), random = random_of(s), trace = s.pending, sleep = s.sleep })
end

--- Gives a character its personal tree: a function of its actor that
-- returns a node (called afresh each time the tree starts), or a node.
function Scheduler:set_personal(character, tree)
  local p = self:process(character)
  local source = tree
  if bt.is_node(tree) then
    local node = tree
    tree = function() return node end
  end
  if type(tree) ~= "function" then error("set_personal: give a function of the actor or a node", 2) end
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
        self:set_personal(p.actor.character, new)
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
  local inst = { event = event, cast = {}, params = params or {}, options = options or {}, state = "waiting" }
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
    local current = p.owner and p.owner.event.priority or 0
    if inst.event.priority <= current then
      local why = ("'%s' is in '%s' (priority %g, this event has %g)"):format(a.name, p.owner.event.name, current, inst.event.priority)
      if inst.options.queue then inst.state, inst.why = "queued", why else inst.state, inst.why = "refused", why end
      return false
    end
  end
  for _, a in ipairs(inst.cast) do
    local p = self:process(a.character)
    if p.owner then p.owner.preempted_by = inst; self:stop(p.owner) end
    p.owner = inst
  end
  inst.state, inst.why = "waiting", nil
  return true
end

--- Ends a running or waiting event gracefully (over as many ticks as it takes).
function Scheduler:stop(inst)
  if inst.state == "running" or inst.state == "waiting" then inst.state = "terminating" end
  if inst.state == "queued" then inst.state = "terminated" end
end

local function finished(state) return state == "success" or state == "failure" or state == "terminated" or state == "refused" end

local function release(s, inst)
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
      if other ~= inst and not finished(other.state) and other.state ~= "queued" then
        for _, b in ipairs(other.cast) do if b == a then all = false end end
      end
    end
  end
  return all
end

local function begin(s, inst)
  local args = {}
  for i, a in ipairs(inst.cast) do args[i] = a end
  for _, v in ipairs(inst.params) do args[#args + 1] = v end
  local ok, tree = pcall(inst.event.tree, table.unpack(args))
  if not ok or not bt.is_node(tree) then
    inst.state, inst.why = "failure", ok and "the tree function did not return a node" or tostring(tree)
    report(s, "event '" .. inst.event.name .. "'", inst.why)
    release(s, inst)
    return
  end
  inst.runner = bt.runner(tree, { name = inst.event.name, clock = clock_of(s), random = random_of(s), trace = s.pending, sleep = s.sleep })
  inst.state = "running"
end

-- ---- triggers ------------------------------------------------------------------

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
-- cast = function(character_or_nil, world) -> cast list, params list (default:
-- the character that crossed or was hit, no parameters; time and predicate
-- triggers must give one). options = { queue = true } queues when not eligible.
-- Returns the trigger; trigger.started lists the instances it started.
function Scheduler:trigger(def)
  if type(def) ~= "table" or getmetatable(def.event) ~= Event then error("trigger: give { event = an adapt.event, ... }", 2) end
  local kinds = (def.region and 1 or 0) + (def.at and 1 or 0) + (def.every and 1 or 0) + (def.when and 1 or 0) + (def.collision and 1 or 0)
  if kinds ~= 1 then error("trigger: give exactly one of region, at, every, when, collision", 2) end
  if def.region and not (def.region.radius or (def.region.min and def.region.max)) then
    error("trigger: a region is { center =, radius = } or { min = {x, z}, max = {x, z} }", 2)
  end
  if (def.at or def.every or def.when) and type(def.cast) ~= "function" then error("trigger: time and predicate triggers need a cast function", 2) end
  if def.every and not (type(def.every) == "number" and def.every > 0) then error("trigger: every must be a positive number of seconds", 2) end
  local t = { def = def, started = {}, inside = {}, next_time = def.at or def.every, was = false, hits = {} }
  self.triggers = self.triggers or {}
  self.triggers[#self.triggers + 1] = t
  return t
end

local function fire(s, t, character)
  local cast, params
  if t.def.cast then
    local ok, a, b = pcall(t.def.cast, character, s.world)
    if not ok then report(s, "trigger of '" .. t.def.event.name .. "'", tostring(a)); return end
    cast, params = a, b
  else
    cast = { character }
  end
  local inst = s:start(t.def.event, cast, params or {}, t.def.options)
  t.started[#t.started + 1] = inst
end

local function check_triggers(s)
  local now = s.world:time()
  for _, t in ipairs(s.triggers or {}) do
    local d = t.def
    if d.region then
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
    elseif d.collision then
      for _, c in ipairs(s.world:characters()) do
        if not t.hits[c.name] then
          t.hits[c.name] = { count = 0 }
          local counter = t.hits[c.name]
          c:on("prop_hit", function() counter.count = counter.count + 1 end)
        end
        local h = t.hits[c.name]
        if h.count > 0 then h.count = 0; fire(s, t, c) end
      end
    end
  end
end

--- One behavior tick (the world's steps call this through advance).
function Scheduler:tick()
  self.ticks = self.ticks + 1
  self.now = self.world:time()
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
        if inst.runner.error then inst.why = inst.runner.error; report(self, "event '" .. inst.event.name .. "'", inst.why) end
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
        end
      end
    end
  end
  -- drop finished events from the active list (the instances keep their state)
  local active = {}
  for _, inst in ipairs(self.events) do if not finished(inst.state) then active[#active + 1] = inst end end
  self.events = active
  for _, p in ipairs(self.order) do
    if not p.owner then
      if p.stopping then
        if not p.runner or p.runner:terminate() then p.stopping = false; new_personal_runner(self, p) end
      else
        if p.personal and not p.runner then new_personal_runner(self, p) end
        if p.runner and p.runner.status == "running" then
          local before = p.runner.error
          p.runner:tick()
          if p.runner.error and not before then report(self, "personal tree of '" .. p.name .. "'", p.runner.error) end
        end
      end
    end
  end
  if self.trace and #self.pending > 0 then
    -- this tick's node statuses, from every runner (finished ones too): kept
    -- in self.trace and noted in the JSON trace
    local fresh = {}
    for i, e in ipairs(self.pending) do
      self.trace[#self.trace + 1] = e
      fresh[i] = { path = e.path, status = e.status }
      self.pending[i] = nil
    end
    self.world:trace_note{ behavior_tick = self.ticks, nodes = fresh }
  end
end

--- Advances the behavior clock by dt seconds of simulation, ticking as due.
function Scheduler:advance(dt)
  self.behind = self.behind + dt
  while self.behind >= self.period - 1e-9 do
    self.behind = self.behind - self.period
    self:tick()
  end
end

return behavior
