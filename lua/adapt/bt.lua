--- Parameterized behavior trees (DESIGN section 5).
--
-- A tree is a description made of nodes (`bt.sequence{...}`, `bt.wait(2)`,
-- leaves from plain functions); a tree function of actors and places returns
-- one, so one definition serves any cast. `bt.runner(tree, options)` makes a
-- running instance that the scheduler (or a test) ticks:
--
--   runner:tick()       -> "running" | "success" | "failure"
--   runner:terminate()  -> true once everything has stopped; call it every
--                          tick until it does (a reach fades out first)
--
-- Every node instance obeys the same two calls, so termination reaches the
-- leaves through any nesting. Leaves run as coroutines: `coroutine.yield()`
-- (or `bt.yield()`) means "still running", returning true or nothing means
-- success, returning false means failure (`return false, "why"` says why:
-- runner.last_failure keeps {path, why} of the latest failing leaf). A Lua
-- error anywhere fails the whole tree with a message naming the node path
-- and file:line; runner.error keeps it.
--
-- Sleeping: a running node may say when it next needs a tick. A wait knows
-- its end; a leaf says it with `bt.sleep(seconds)` (yield, and do not resume
-- me before then) or `bt.watch(probe)` (not before probe() changes: the
-- runner asks the probe each tick, which costs far less than walking the
-- tree to resume the leaf); composites sleep until their earliest running
-- child wakes.
-- A leaf may also wait on something a scheduler reports, with
-- `bt.await(key, probe)`: in a runner made with `signals = true` it sleeps
-- until runner:signal(key) (a behavior scheduler signals a character's name
-- when its navigation status changes or it leaves), and in any other runner
-- it is bt.watch(probe).
-- A sleeping node is not ticked, so a tree that waits costs nothing until it
-- wakes. Conditions, asserts and guards never sleep (their predicates are
-- asked every tick), and nothing sleeps while the runner keeps a trace (the
-- trace records every node ticked, every tick).
-- @module adapt.bt
local bt = {}

local RUNNING, SUCCESS, FAILURE = "running", "success", "failure"
bt.RUNNING, bt.SUCCESS, bt.FAILURE = RUNNING, SUCCESS, FAILURE

local Node = {}
Node.__index = Node
bt.Node = Node

local function node(kind, fields)
  fields.kind = kind
  return setmetatable(fields, Node)
end

local function is_node(x) return getmetatable(x) == Node end
bt.is_node = is_node

local function check_children(kind, list)
  if type(list) ~= "table" then error("bt." .. kind .. ": give a list of nodes", 3) end
  for i, c in ipairs(list) do
    if not is_node(c) then error(("bt.%s: child %d is a %s, not a node"):format(kind, i, type(c)), 3) end
  end
  return list
end

--- Names a node in paths and traces: `bt.sequence{...}:named "greet"`.
function Node:named(label)
  self.label = label
  return self
end

-- ---- instances --------------------------------------------------------------

-- make(node, runner, path, parent) -> instance with tick() and terminate()
local make

local function child_path(path, n, i)
  local name = n.label or n.display or n.kind
  return i and ("%s/%d:%s"):format(path, i, name) or (path .. "/" .. name)
end

-- An instance's `path` is its place below the runner's name ("/sequence/
-- 2:wait"), one string shared by every runner whose tree has that shape (see
-- path_of); the full path a person reads is runner.name .. path, made only
-- where it is shown (traces, failures, snapshots).
local function full(inst) return inst.runner.name .. inst.path end

-- Ticks a child instance and records its status: inst.last (for snapshots),
-- runner.final once it has finished, the trace when one is kept. A sleeping
-- instance is still running and is not ticked; inst.wake is the runner time
-- before which it needs no tick (nil: every tick).
local function tick(inst)
  local runner, wake = inst.runner, inst.wake
  if wake and runner.now < wake then return RUNNING end
  local s, w = inst:tick()
  inst.last = s
  if s ~= RUNNING then runner.final[inst.path] = s end
  local t = runner.trace
  if t then t[#t + 1] = { tick = runner.ticks, path = runner.name .. inst.path, status = s } end
  inst.wake = s == RUNNING and not runner.awake and w or nil
  return s
end

-- An instance and every composite above it need a tick again (a leaf's
-- wait ended, or it was stopped and must start afresh on resume).
local function wake_path(inst)
  while inst do inst.wake = nil; inst = inst.parent end
end

-- The earlier of two wake times; nil (awake) wins.
local function earliest(a, b)
  if not a or not b then return nil end
  return a < b and a or b
end

-- Stops one instance (nil: nothing to stop): true once it has; until then
-- it reports "terminating". Call it every tick until it returns true.
local function terminate_one(inst)
  if not inst or inst.stopped then return true end
  if inst:terminate() then
    inst.stopped = true
    if inst.last == RUNNING or inst.last == "terminating" then inst.last = "terminated" end
    inst.runner.final[inst.path] = inst.last
    return true
  end
  inst.last = "terminating"
  return false
end

-- Stops every instance of a list; true when all have stopped.
local function terminate_all(list)
  local done = true
  for i = 1, #list do
    if not terminate_one(list[i]) then done = false end
  end
  return done
end

-- Each kind is a class: make() sets an instance's metatable to its kind and
-- calls init; tick and terminate are methods, and an instance's state lives
-- in its own fields (no closures per instance: one table each).
local kinds = {}
local function kind(name)
  local k = {}
  k.__index = k
  kinds[name] = k
  return k
end

-- The path of a parent's child `key` (an index or true for a lone child)
-- named `name`, made once: loops remake their children every iteration with
-- the same paths, and a crowd's trees of one shape share theirs (a tree of
-- 15 nodes kept 15 strings and 10 tables per runner). The cache grows with
-- the distinct paths ever made, not with runners or ticks.
local PATHS = {} -- parent path -> key -> child name -> child path
local function path_of(inst, child, key)
  local by_key = PATHS[inst.path]
  if not by_key then by_key = {}; PATHS[inst.path] = by_key end
  local by_name = by_key[key]
  if not by_name then by_name = {}; by_key[key] = by_name end
  local name = child.label or child.display or child.kind
  local p = by_name[name]
  if not p then
    p = child_path(inst.path, child, key ~= true and key or nil)
    by_name[name] = p
  end
  return p
end

local function child_of(inst, child, key) return make(child, inst.runner, path_of(inst, child, key), inst) end

-- An instance made fresh again in its own table (a loop's next iteration):
-- everything but what make() gave it is cleared, then init runs.
local function renew(inst)
  for k in next, inst do
    if k ~= "runner" and k ~= "path" and k ~= "node" and k ~= "parent" then inst[k] = nil end
  end
  inst:init()
  return inst
end


-- A leaf: the function runs as a coroutine with the leaf's arguments (the
-- first resume passes them; later resumes pass nothing). The coroutine's body
-- returns FINISHED before the function's result, so one resume tells a
-- finished leaf from a yielding one.
local FINISHED = {}
local Watch = {} -- the metatable of what bt.watch yields
local Await = {} -- and of what bt.await yields
local resume, create, yield = coroutine.resume, coroutine.create, coroutine.yield
local unpack = table.unpack

-- Coroutines that ran a leaf to its end wait here for the next leaf (a
-- crowd starts a leaf every few seconds per character, and a coroutine is
-- most of what a start allocates). One runs leaf after leaf: it yields
-- FINISHED and the leaf's results, and is resumed with the next leaf's
-- function and arguments. One that failed or was stopped half-way is not
-- kept; at most POOL_MAX wait.
local POOL_MAX = 256
local pool, pooled = {}, 0
local function leaf_body(run, args)
  while true do
    local result, reason = run(unpack(args, 1, args.n))
    run, args = nil, nil -- what the leaf held is not kept while it waits
    run, args = yield(FINISHED, result, reason)
  end
end

local Leaf = kind("leaf")
-- A leaf is under way while it has a coroutine (self.co): no other flag, so
-- an instance stays within eight fields (a ninth doubles its table).
function Leaf:init() end
function Leaf:tick()
  local ok, what, result, reason
  local n, co = self.node, self.co
  self.watch = nil
  if not co then
    if pooled > 0 then co = pool[pooled]; pool[pooled] = nil; pooled = pooled - 1
    else co = create(leaf_body) end
    self.co = co
    self.runner.live[self] = true
    ok, what, result, reason = resume(co, n.run, n.args)
  else
    ok, what, result, reason = resume(co)
  end
  if not ok then
    self.co = nil
    self.runner.live[self] = nil
    self.runner:fail(full(self), what, co)
    return FAILURE
  end
  if what ~= FINISHED then
    local runner = self.runner
    local mt = getmetatable(what)
    if mt == Await then
      if runner.signals then -- asleep until the key is signalled or the time is up (self.watch holds the wait)
        what.inst, self.watch = self, what
        local list = runner.awaits[what.key]
        if not list then list = {}; runner.awaits[what.key] = list end
        local kept = 0 -- waits given up on (their time ran out: the leaf moved on) go
        for i = 1, #list do
          local old = list[i]
          list[i] = nil
          if old.inst.watch == old then kept = kept + 1; list[kept] = old end
        end
        list[kept + 1] = what
        if runner.on_await then runner.on_await(runner, what.key) end
        return RUNNING, what.seconds and runner.now + what.seconds - 1e-9 or math.huge
      end
      what = setmetatable({ probe = what.probe, value = what.probe(), seconds = what.seconds }, Watch) -- nobody signals: watched
      mt = Watch
    end
    if mt == Watch then -- bt.watch: asleep until the probe's value changes
      what.inst, self.watch = self, what
      runner.watches[#runner.watches + 1] = what
      return RUNNING, what.seconds and runner.now + what.seconds - 1e-9 or math.huge
    end
    -- bt.sleep(s) yielded s: no tick until s seconds from now
    return RUNNING, type(what) == "number" and what > 0 and runner.now + what - 1e-9 or nil
  end
  self.co = nil
  self.runner.live[self] = nil
  if pooled < POOL_MAX then pooled = pooled + 1; pool[pooled] = co end -- finished: ready for another leaf
  if result == false then -- a leaf fails with false and, if it says, why
    self.runner.last_failure = { path = full(self), why = reason ~= nil and tostring(reason) or "failed" }
    return FAILURE
  end
  return SUCCESS
end
function Leaf:terminate()
  local n = self.node
  if not self.co or not n.stop then self.co = nil; self.runner.live[self] = nil; return true end
  local ok, done = pcall(n.stop, table.unpack(n.args, 1, n.args.n))
  if not ok then self.runner:fail(full(self) .. " (stopping)", done); self.co = nil; self.runner.live[self] = nil; return true end
  if done ~= false then self.co = nil; self.runner.live[self] = nil; return true end
  return false
end

-- sequence and selector: the children one after another; a sequence stops
-- at the first failure, a selector at the first success.
local function composite(name, stop_on, otherwise)
  local K = kind(name)
  function K:init() self.i = 1 end
  function K:tick()
    local children = self.node.children
    while true do
      if self.finishing then return self.finishing end
      local i = self.i
      local c = children[i]
      if not c then return otherwise end
      local current = self.current
      if not current then current = child_of(self, c, i); self.current = current end
      local s = tick(current)
      if s == RUNNING then return RUNNING, current.wake end
      self.current = nil
      if s == stop_on then self.finishing = s else self.i = i + 1 end
    end
  end
  function K:terminate() return terminate_one(self.current) end
end
composite("sequence", FAILURE, SUCCESS)
composite("selector", SUCCESS, FAILURE)

-- parallel: all must succeed (the first failure ends it); race: the first to
-- finish decides. Either way the others are terminated before it reports.
local function concurrent(name, race)
  local K = kind(name)
  function K:init()
    local children = {}
    for i, c in ipairs(self.node.children) do children[i] = child_of(self, c, i) end
    self.children, self.results = children, {}
  end
  function K:tick()
    local wake, children, results = math.huge, self.children, self.results
    if not self.verdict then
      local all_done = true
      for i = 1, #children do
        if not results[i] then
          local c = children[i]
          local s = tick(c)
          if s ~= RUNNING then
            results[i] = s
            c.stopped = true
            if race or s == FAILURE then self.verdict = s; break end
          else
            all_done = false
            wake = earliest(wake, c.wake)
          end
        end
      end
      if not self.verdict and all_done then self.verdict = SUCCESS end
    end
    if self.verdict then
      if terminate_all(children) then return self.verdict end
      return RUNNING -- the others are still winding down
    end
    return RUNNING, wake
  end
  function K:terminate() return terminate_all(self.children) end
end
concurrent("parallel", false)
concurrent("race", true)

-- loop: count times (the first failure fails it), until a status, or
-- forever (whatever the child reports). An until- or forever-loop starts at
-- most one iteration a tick, so an instant child cannot hang the scheduler.
local Loop = kind("loop")
function Loop:init() self.done = 0 end
function Loop:tick()
  local n = self.node
  while true do
    if n.count and self.done >= n.count then return SUCCESS end
    local current = self.current
    if not current then current = child_of(self, n.child, true); self.current = current
    elseif current.last ~= RUNNING then renew(current) end -- the last iteration's child, started afresh in its own table
    local s = tick(current)
    if s == RUNNING then return RUNNING, current.wake end
    self.done = self.done + 1
    if n.until_status then
      if s == n.until_status then return SUCCESS end
      return RUNNING
    end
    if not n.count then return RUNNING end
    if s == FAILURE then return FAILURE end
  end
end
function Loop:terminate() return terminate_one(self.current) end

-- weighted random choices; entries keep their weights paired with them
local function weighted_order(runner, entries)
  local pool, order = {}, {}
  for i, e in ipairs(entries) do pool[i] = e end
  while #pool > 0 do
    local total = 0
    for _, e in ipairs(pool) do total = total + e.weight end
    local r, pick = runner.random() * total, #pool
    for k, e in ipairs(pool) do
      if r < e.weight then pick = k; break end
      r = r - e.weight
    end
    order[#order + 1] = table.remove(pool, pick)
  end
  return order
end

local Random = kind("random")
function Random:init()
  local n = self.node
  local order = weighted_order(self.runner, n.entries)
  if n.mode == "one" then order = { order[1] } end
  self.order, self.i = order, 1 -- paths keep each child's own index, whatever the draw
end
function Random:tick()
  local mode = self.node.mode
  while true do
    local e = self.order[self.i]
    if not e then return mode == "selector" and FAILURE or SUCCESS end
    local current = self.current
    if not current then current = child_of(self, e.node, e.index); self.current = current end
    local s = tick(current)
    if s == RUNNING then return RUNNING, current.wake end
    self.current = nil
    if mode == "one" then return s end
    if (mode == "sequence" and s == FAILURE) or (mode == "selector" and s == SUCCESS) then return s end
    self.i = self.i + 1
  end
end
function Random:terminate() return terminate_one(self.current) end

-- decorators
local Map = kind("map") -- invert / succeed / fail
function Map:init() self.child = child_of(self, self.node.child, true) end
function Map:tick()
  local child = self.child
  local s = tick(child)
  if s == RUNNING then return RUNNING, child.wake end
  child.stopped = true
  return self.node.map[s]
end
function Map:terminate() return terminate_one(self.child) end

local Constant = kind("constant")
function Constant:init() end
function Constant:tick() return self.node.status end
function Constant:terminate() return true end

local Wait = kind("wait")
function Wait:init() end
function Wait:tick()
  local now = self.runner.now
  local until_t = self.until_t
  if not until_t then until_t = now + self.node.seconds; self.until_t = until_t end
  if now >= until_t - 1e-9 then return SUCCESS end
  return RUNNING, until_t - 1e-9
end
function Wait:terminate() return true end

local Timeout = kind("timeout")
function Timeout:init() self.child = child_of(self, self.node.child, true) end
function Timeout:tick()
  local now, child = self.runner.now, self.child
  self.deadline = self.deadline or now + self.node.seconds
  if not self.verdict then
    local s = tick(child)
    if s ~= RUNNING then child.stopped = true; return s end
    if now >= self.deadline - 1e-9 then self.verdict = FAILURE end
  end
  if self.verdict then return terminate_one(child) and self.verdict or RUNNING end
  return RUNNING, earliest(child.wake, self.deadline - 1e-9)
end
function Timeout:terminate() return terminate_one(self.child) end

local function check(runner, path, fn, ...)
  local ok, v = pcall(fn, ...)
  if not ok then runner:fail(runner.name .. path, v); return false end
  return v and true or false
end

local Condition = kind("condition")
function Condition:init() end
function Condition:tick() return check(self.runner, self.path, self.node.predicate) and SUCCESS or FAILURE end
function Condition:terminate() return true end

-- assert: the child runs while the predicate holds; it fails (after the
-- child has stopped) the first tick the predicate is false.
local Assert = kind("assert")
function Assert:init() self.child = child_of(self, self.node.child, true) end
function Assert:tick()
  if not self.verdict and not check(self.runner, self.path, self.node.predicate) then self.verdict = FAILURE end
  if self.verdict then return terminate_one(self.child) and self.verdict or RUNNING end
  local s = tick(self.child)
  if s ~= RUNNING then self.child.stopped = true end
  return s
end
function Assert:terminate() return terminate_one(self.child) end

-- guard: runs `yes` while the predicate holds and `no` (or fails) while it
-- does not; when the predicate changes, the running branch is terminated
-- (over as many ticks as it takes) and the other branch starts afresh.
local Guard = kind("guard")
function Guard:init() self.switching = false end
function Guard:tick()
  local n = self.node
  local want = check(self.runner, self.path, n.predicate)
  if self.branch and self.active ~= want then self.switching = true end
  if self.switching then
    if not terminate_one(self.branch) then return RUNNING end
    self.branch, self.switching = nil, false
  end
  if not self.branch then
    self.active = want
    local target = want and n.yes or n.no
    if not target then return FAILURE end
    self.branch = child_of(self, target, want and 1 or 2)
  end
  local s = tick(self.branch)
  if s ~= RUNNING then self.branch.stopped = true; self.branch = nil end
  return s
end
function Guard:terminate() return terminate_one(self.branch) end

make = function(n, runner, path, parent)
  local k = kinds[n.kind]
  if not k then error("bt: unknown node kind '" .. tostring(n.kind) .. "'") end
  local inst = setmetatable({ runner = runner, path = path, node = n, parent = parent }, k)
  inst:init()
  return inst
end

-- ---- constructors -------------------------------------------------------------

local NO_ARGS = table.pack() -- shared by every leaf without arguments (never written)

--- A leaf from a plain function, run as a coroutine with `...` as arguments.
-- `stop`, when given, is called on termination with the same arguments until
-- it returns something other than false. Or bt.leaf{ run =, stop =, name =,
-- args = } with args a list (copied) or a table.pack result (kept as it is:
-- with n, its nils count).
function bt.leaf(run, stop, ...)
  if type(run) == "table" then
    local a = run.args
    local args = a and (a.n and a or table.pack(table.unpack(a))) or NO_ARGS
    return node("leaf", { run = run.run, stop = run.stop, label = run.name, args = args })
  end
  if type(run) ~= "function" then error("bt.leaf: give a function", 2) end
  return node("leaf", { run = run, stop = stop, args = select("#", ...) > 0 and table.pack(...) or NO_ARGS })
end

--- Inside a leaf: still running, come back next tick.
bt.yield = coroutine.yield

--- Inside a leaf: still running, and not resumed until `probe()` returns
-- something else (compared with ~=) than it returns now, or, when given,
-- `seconds` have passed. The leaf may be resumed sooner (a runner keeping a
-- trace resumes every tick), so call it in a loop that checks again:
--   while c:nav_status() == "moving" do bt.watch(status) end
function bt.watch(probe, seconds)
  if type(probe) ~= "function" then error("bt.watch: give a function", 2) end
  if seconds ~= nil and (type(seconds) ~= "number" or seconds < 0) then error("bt.watch: seconds must be >= 0", 2) end
  return coroutine.yield(setmetatable({ probe = probe, value = probe(), seconds = seconds }, Watch))
end

--- Inside a leaf: still running, and not resumed until the runner is told
-- `key` happened (runner:signal(key)) when it was made with `signals =
-- true`; in another runner, until `probe()` returns something else, as
-- bt.watch. With seconds, resumed then at the latest. Call it in a loop
-- that checks again:
--   while c:nav_status() == "moving" do bt.await(c.name, status) end
function bt.await(key, probe, seconds)
  if key == nil then error("bt.await: give a key", 2) end
  if type(probe) ~= "function" then error("bt.await: give a probe function", 2) end
  if seconds ~= nil and (type(seconds) ~= "number" or seconds < 0) then error("bt.await: seconds must be >= 0", 2) end
  return coroutine.yield(setmetatable({ key = key, probe = probe, seconds = seconds }, Await))
end

--- Inside a leaf: still running, and no tick for `seconds` (the leaf resumes
-- on the first tick at or after then). For a leaf that knows nothing it
-- waits on can change sooner; anything it must notice at once, poll instead.
function bt.sleep(seconds)
  if type(seconds) ~= "number" or seconds < 0 then error("bt.sleep: give seconds >= 0", 2) end
  return coroutine.yield(seconds)
end

function bt.sequence(children) return node("sequence", { children = check_children("sequence", children) }) end
function bt.selector(children) return node("selector", { children = check_children("selector", children) }) end
function bt.parallel(children) return node("parallel", { children = check_children("parallel", children) }) end
function bt.race(children) return node("race", { children = check_children("race", children) }) end

--- loop(n, child): n times (fails on the first failure); loop(child): forever.
function bt.loop(count, child)
  if child == nil then count, child = nil, count end
  if not is_node(child) then error("bt.loop: give a count and a node, or a node", 2) end
  if count ~= nil and (type(count) ~= "number" or count < 0) then error("bt.loop: the count must be a number >= 0", 2) end
  return node("loop", { count = count, child = child })
end
function bt.until_success(child) return node("loop", { child = child, until_status = SUCCESS }) end
function bt.until_failure(child) return node("loop", { child = child, until_status = FAILURE }) end

local function entries(kind, list)
  if type(list) ~= "table" then error("bt." .. kind .. ": give a list", 3) end
  local out = {}
  for i, e in ipairs(list) do
    local w, n = 1, e
    if not is_node(e) then
      if type(e) ~= "table" or type(e[1]) ~= "number" or not is_node(e[2]) then
        error(("bt.%s: entry %d must be a node or {weight, node}"):format(kind, i), 3)
      end
      w, n = e[1], e[2]
      if w < 0 then error(("bt.%s: entry %d has a negative weight"):format(kind, i), 3) end
    end
    out[i] = { weight = w, node = n, index = i }
  end
  return out
end

--- Runs one child, drawn by weight: entries are nodes (weight 1) or {weight, node}.
function bt.random(list) return node("random", { entries = entries("random", list), mode = "one" }) end
--- Tries the children in a weighted random order until one succeeds.
function bt.random_selector(list) return node("random", { entries = entries("random_selector", list), mode = "selector" }) end
--- Runs all children in a weighted random order (the first failure fails it).
function bt.random_sequence(list) return node("random", { entries = entries("random_sequence", list), mode = "sequence" }) end

function bt.invert(child) return node("map", { display = "invert", child = child, map = { success = FAILURE, failure = SUCCESS } }) end
--- succeed(child): success whatever the child reports; succeed(): success at once.
function bt.succeed(child)
  if child == nil then return node("constant", { display = "succeed", status = SUCCESS }) end
  return node("map", { display = "succeed", child = child, map = { success = SUCCESS, failure = SUCCESS } })
end
function bt.fail(child)
  if child == nil then return node("constant", { display = "fail", status = FAILURE }) end
  return node("map", { display = "fail", child = child, map = { success = FAILURE, failure = FAILURE } })
end

function bt.wait(seconds)
  if type(seconds) ~= "number" or seconds < 0 then error("bt.wait: give seconds >= 0", 2) end
  return node("wait", { seconds = seconds })
end
function bt.timeout(seconds, child)
  if type(seconds) ~= "number" or not is_node(child) then error("bt.timeout: give seconds and a node", 2) end
  return node("timeout", { seconds = seconds, child = child })
end
function bt.condition(predicate)
  if type(predicate) ~= "function" then error("bt.condition: give a function", 2) end
  return node("condition", { predicate = predicate })
end
function bt.assert(predicate, child)
  if type(predicate) ~= "function" or not is_node(child) then error("bt.assert: give a function and a node", 2) end
  return node("assert", { predicate = predicate, child = child })
end
--- guard(predicate, yes [, no]): reactive: switches branch when the predicate changes.
function bt.guard(predicate, yes, no)
  if type(predicate) ~= "function" or not is_node(yes) or (no ~= nil and not is_node(no)) then
    error("bt.guard: give a function and one or two nodes", 2)
  end
  return node("guard", { predicate = predicate, yes = yes, no = no })
end

-- ---- snapshots ----------------------------------------------------------------

-- The children of a node description with the index its paths use.
local function children_of(n)
  local k = n.kind
  if k == "sequence" or k == "selector" or k == "parallel" or k == "race" then
    local out = {}
    for i, c in ipairs(n.children) do out[i] = { c, i } end
    return out
  elseif k == "random" then
    local out = {}
    for i, e in ipairs(n.entries) do out[i] = { e.node, e.index } end
    return out
  elseif k == "guard" then
    local out = { { n.yes, 1 } }
    if n.no then out[2] = { n.no, 2 } end
    return out
  elseif n.child then
    return { { n.child, nil } }
  end
  return {}
end

-- The live instance below `inst` at `path`, if there is one: the composite's
-- current child, a decorator's child, a guard's branch, a parallel's child.
local function live_child(inst, path, i)
  if not inst then return nil end
  local x = inst.current or inst.child or inst.branch
  if x and x.path == path then return x end
  x = inst.children and i and inst.children[i]
  return x and x.path == path and x or nil
end

--- The tree as nested tables { name, kind, path, status, children, who },
-- each node with its latest status ("idle" for nodes that have not run);
-- who: the actor a leaf acts for (Actor leaves say), else nil.
function bt.snapshot(runner)
  local function walk(n, path, inst)
    local status = inst and inst.last or runner.final[path] or "idle"
    local out = { name = n.label or n.display or n.kind, kind = n.kind, path = runner.name .. path, status = status, children = {}, who = n.who }
    for _, c in ipairs(children_of(n)) do
      local p = child_path(path, c[1], c[2])
      out.children[#out.children + 1] = walk(c[1], p, live_child(inst, p, c[2]))
    end
    if #out.children == 0 then out.children = nil end -- leaves
    return out
  end
  return walk(runner.root.node, runner.root.path, runner.root)
end

local colours = { running = "#f0c040", success = "#60c060", failure = "#e06050", terminating = "#c080e0", terminated = "#a0a0a0", idle = "#ffffff" }

-- A DOT string: quotes and backslashes escaped, newlines as \n.
local function quote(text)
  return '"' .. text:gsub('[\\"]', '\\%0'):gsub("\n", "\\n") .. '"'
end

--- Graphviz DOT of snapshots ({ snapshot, ... }), one cluster each.
function bt.dot(snapshots)
  local lines, id = { "digraph trees {", "  node [shape=box, style=filled, fontname=\"sans\"];" }, 0
  for k, snap in ipairs(snapshots) do
    lines[#lines + 1] = ("  subgraph cluster_%d { label=%s;"):format(k, quote(snap.title or snap.path))
    local function walk(s)
      id = id + 1
      local me = "n" .. id
      lines[#lines + 1] = ("    %s [label=%s, fillcolor=\"%s\"];"):format(me, quote(s.name .. (s.who and (" (" .. s.who .. ")") or "") .. "\n" .. s.status), colours[s.status] or "#ffffff")
      for _, c in ipairs(s.children or {}) do
        local child = walk(c)
        lines[#lines + 1] = ("    %s -> %s;"):format(me, child)
      end
      return me
    end
    walk(snap)
    lines[#lines + 1] = "  }"
  end
  lines[#lines + 1] = "}"
  return table.concat(lines, "\n") .. "\n"
end

-- ---- runners ------------------------------------------------------------------

local Runner = {}
Runner.__index = Runner

--- A running instance of a tree.
-- options: name (the path's root, default "tree"), signals (true: whoever
-- ticks the runner calls runner:signal(key) when what a bt.await waits on
-- happens), on_await (a function(runner, key) told each key a leaf starts
-- waiting on), clock (a function giving
-- seconds; default os.clock), random (a function giving [0, 1); default
-- math.random), trace (true: keep {tick, path, status} records in runner.trace;
-- a table: append them to it, so several runners can share one sink), sleep
-- (false: tick every node every tick, as a trace does; the same results,
-- slower)
function bt.runner(tree, options)
  if not is_node(tree) then error("bt.runner: give a node", 2) end
  options = options or {}
  local r = setmetatable({
    name = options.name or "tree",
    clock = options.clock or os.clock,
    random = options.random or math.random,
    trace = type(options.trace) == "table" and options.trace or (options.trace and {} or nil),
    signals = options.signals == true, -- someone calls signal(key) for what bt.await waits on
    on_await = options.on_await, -- told each key a leaf starts waiting on
    awaits = {}, -- key -> the waits of leaves asleep in bt.await
    awake = options.trace ~= nil and options.trace ~= false or options.sleep == false, -- nothing sleeps
    ticks = 0,
    now = 0, -- the clock at the start of this tick
    watches = {}, -- leaves asleep in bt.watch
    status = RUNNING,
    error = nil,
    final = {}, -- for snapshots: each path's last result
    live = {}, -- the leaves whose coroutine is under way (for suspend)
  }, Runner)
  r.root = make(tree, r, "/" .. (tree.label or tree.display or tree.kind))
  return r
end

-- Records the first error: the node path, then the message (file:line first).
function Runner:fail(path, message, co)
  if self.error then return end
  local msg = tostring(message)
  if co then msg = debug.traceback(co, msg) end
  self.error = path .. ": " .. msg
end

--- One tick; a finished runner keeps reporting its result.
function Runner:tick()
  if self.status ~= RUNNING then return self.status end
  self.ticks = self.ticks + 1
  self.now = self.clock()
  local ws = self.watches
  if ws[1] then -- wake the leaves whose probe changed, and the path down to them
    local keep = 0
    for i = 1, #ws do
      local w = ws[i]
      ws[i] = nil
      local inst = w.inst
      if inst.watch == w and not inst.stopped then
        local ok, v = pcall(w.probe)
        if not ok then self:fail(full(inst) .. " (watch)", v) end
        if not ok or v ~= w.value then
          inst.watch = nil
          wake_path(inst)
        else
          keep = keep + 1
          ws[keep] = w
        end
      end
    end
  end
  if not self.error then
    local s = tick(self.root)
    if not self.error then self.status = s; return s end
  end
  -- a Lua error fails the tree: what is still running winds down first
  if terminate_one(self.root) then self.status = FAILURE end
  return self.status == RUNNING and RUNNING or FAILURE
end

--- Wakes the leaves asleep in bt.await(key): they resume on the next tick.
-- True when one was waiting.
function Runner:signal(key)
  local list = self.awaits[key]
  if not list then return false end
  self.awaits[key] = nil
  local woke = false
  for i = 1, #list do
    local inst = list[i].inst
    if inst.watch == list[i] and not inst.stopped then
      inst.watch = nil
      wake_path(inst)
      woke = true
    end
  end
  return woke
end

--- The time before which ticking this runner would change nothing (its
-- tree asleep, no probe to ask), or nil when the next tick may.
function Runner:asleep_until()
  if self.status ~= RUNNING or self.awake or self.error or self.watches[1] or self.suspended then return nil end
  return self.root.wake
end

--- Puts a running tree on hold: every leaf under way is stopped (its stop
-- called, over as many ticks as it takes) and will start again from its
-- beginning, while the composites keep their place (a sequence its step, a
-- loop its count). True once every leaf has stopped; call it every tick
-- until then, and don't tick the tree while it is suspended. runner:resume()
-- lets it go on where it was.
function Runner:suspend()
  if self.status ~= RUNNING then return true end
  self.suspended = true
  local all = true
  for leaf in pairs(self.live) do
    local n = leaf.node
    local done = true
    if n.stop then
      local ok, d = pcall(n.stop, table.unpack(n.args, 1, n.args.n))
      if not ok then self:fail(full(leaf) .. " (suspending)", d) else done = d ~= false end
    end
    if done then
      self.live[leaf] = nil
      leaf.co, leaf.watch = nil, nil
      leaf.last = "suspended"
      wake_path(leaf) -- tick the way down to it on resume
    else
      all = false
    end
  end
  return all
end

function Runner:resume() self.suspended = false end

--- Asks the tree to stop; true once it has (the status is then "terminated",
-- or "failure" after an error). Call it every tick until it returns true.
function Runner:terminate()
  if self.status ~= RUNNING then return true end
  if terminate_one(self.root) then
    self.status = self.error and FAILURE or "terminated"
    return true
  end
  return false
end

return bt
