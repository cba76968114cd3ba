--- The BML realizer: blocks of BML 1.0 behaviors, aligned by their sync
-- points, run on the character's own choreographers.
--
--   local block = assert(ada:bml [[
--     <bml id="hello">
--       <speech id="s1"><text>Hi <sync id="name"/> Bob, good to see you.</text></speech>
--       <gesture id="g1" lexeme="WAVE" stroke="s1:name"/>
--       <head lexeme="NOD" start="g1:relax"/>
--       <gaze target="bob" start="0" end="s1:end+0.5"/>
--     </bml>]])
--   block:on(function(f) print(f.type, f.behavior, f.sync, f.time) end)
--
-- How a block is realized. The reader (io/adapt_bml.h) gives behaviors and
-- constraints. Each behavior has a profile: its seven sync points, in
-- seconds from its start at its own pace -- a gesture's from its clip (the
-- clip analysis, or the lexicon), a nod's from its curve, a speech's from its
-- words at `bml.speaking_rate` words per second. A behavior is planned as
-- soon as every time it refers to is known: one constraint fixes its start;
-- two fix its pace too -- a gesture or a nod is time-warped (0.5x..2x), a
-- gaze, a pointing or a wait holds longer, a speech cannot change (the first
-- constraint wins and a warning says so). Times that only the world can tell
-- (when a walk arrives, when a seat is reached) are known when they happen, and
-- what waits on them is planned then; a gesture planned to have started
-- already is started part-way through its clip, so its stroke still lands on
-- time. At the block's start, a plan that begins before the block is
-- shifted later as a whole.
--
-- Behaviors begin when their start comes and report each sync point as it
-- is reached: gestures and nods from the node's own clock (gesture_time,
-- head_time), walks from navigation, the rest from the plan. Feedback goes
-- to handlers (block:on, bml.on), to block.feedback, to the trace as notes,
-- and warnings to stderr as well.
--
-- Composition: merge starts now, append after the character's blocks end,
-- replace interrupts those of the same or lower priority first. Two
-- behaviors on one channel (the gesture node, the gaze, a hand...) do not
-- mix: the one from the block of higher priority (or, equal, the newer)
-- takes it, and the other is interrupted or skipped, with a warning.
-- @module adapt.bml
local core = require "adapt.core"
local bt = require "adapt.bt"
local actor = require "adapt.actor"
local objects = require "adapt.objects"

local bml = {}

--- Words per second of speech (150 words a minute).
bml.speaking_rate = 2.5
--- How far a time warp may go (pace factors).
bml.min_speed, bml.max_speed = 0.5, 2.0

local SYNCS = { "start", "ready", "strokeStart", "stroke", "strokeEnd", "relax", "end" }
local INDEX = {}
for i, s in ipairs(SYNCS) do INDEX[s] = i end
local START, READY, STROKE, RELAX, END = 1, 2, 4, 6, 7

-- Walking speeds by manner (m/s).
local MANNER = { STROLL = 1.0, WALK = 1.4, JOG = 2.5, RUN = 4.0, SPRINT = 5.0 }
local HEAD_MOVES = { NOD = "nod", SHAKE = "shake", TILT = "tilt" }
local STANCES = { SITTING = "sit", STANDING = "stand" }

-- ---- the lexicon ------------------------------------------------------------------

local lexicon = {}

local function merge_lexicon(t, source)
  if type(t) ~= "table" then return nil, source .. ": a lexicon is a table of LEXEME = { clip = ... }" end
  for lexeme, entry in pairs(t) do
    if type(lexeme) ~= "string" or type(entry) ~= "table" or type(entry.clip) ~= "string" then
      return nil, ("%s: entry '%s' needs clip = \"name\""):format(source, tostring(lexeme))
    end
    if entry.channel ~= nil and entry.channel ~= "gesture" and entry.channel ~= "body" then
      return nil, ("%s: entry '%s': channel must be \"gesture\" or \"body\""):format(source, lexeme)
    end
  end
  for lexeme, entry in pairs(t) do lexicon[lexeme:upper()] = entry end
  return true
end

--- Adds the entries of a lexicon file (a Lua file returning a table) or
-- table; true, or nil and a message naming the file and the entry.
function bml.lexicon(file_or_table)
  if type(file_or_table) == "table" then return merge_lexicon(file_or_table, "lexicon") end
  local chunk, why = loadfile(file_or_table, "t", {})
  if not chunk then return nil, why end
  local ok, t = pcall(chunk)
  if not ok then return nil, file_or_table .. ": " .. tostring(t) end
  return merge_lexicon(t, file_or_table)
end

--- The lexicon in use: LEXEME -> entry.
function bml.lexemes() return lexicon end

for _, dir in ipairs(core.asset_dirs()) do
  local f = io.open(dir .. "/bml_lexicon.lua")
  if f then
    f:close()
    assert(bml.lexicon(dir .. "/bml_lexicon.lua"))
    break
  end
end

-- ---- per-world state ---------------------------------------------------------------

local worlds = setmetatable({}, { __mode = "k" })

local Block = {}
Block.__index = Block

local function feedback(block, record)
  record.block, record.time = block.id, record.time or block.state.world:time()
  block.feedback[#block.feedback + 1] = record
  if record.type == "sync" then block.reached[record.behavior .. ":" .. record.sync] = record.time end
  if record.type == "warning" or record.type == "failed" then
    block.warnings[#block.warnings + 1] = record.message
    io.stderr:write(("adapt: bml '%s' of '%s': %s\n"):format(block.id, block.character.name, record.message))
  end
  local w = block.state.world
  w:trace_note { bml = record.type, character = block.character.name, block = block.id, behavior = record.behavior,
                 sync = record.sync, message = record.message }
  for _, fn in ipairs(block.handlers) do fn(record, block) end
  for _, fn in ipairs(block.state.handlers) do fn(record, block) end
end

local function warn(block, message) feedback(block, { type = "warning", message = message }) end

local function label(b) -- "line 3: <gesture id="g1">"
  local id = b.spec and b.spec.id or b.id
  return ("line %d: <%s%s>"):format(b.line, b.kind, id and (' id="' .. id .. '"') or "")
end

-- ---- targets ----------------------------------------------------------------------

-- A target: a character, "name:joint", a smart object by name, or "x y z".
-- Returns a thing for the Body layer (a character or a point) or nil, why.
local function resolve_target(world, text, b)
  local c = world:find(text)
  if c then return c end
  local who, joint = text:match("^([^:]+):(.+)$")
  if who then
    local other = world:find(who)
    if other then
      local x, y, z = other:joint_position(joint)
      if x then return function() return { other:joint_position(joint) } end end
      return nil, ("%s: '%s' has no joint '%s'"):format(label(b), who, joint)
    end
  end
  local object = objects.named(text)
  if object then return object end
  local x, y, z = text:match("^%s*(%-?[%d.]+)[%s,]+(%-?[%d.]+)[%s,]+(%-?[%d.]+)%s*$")
  if x then return { tonumber(x), tonumber(y), tonumber(z) } end
  return nil, ("%s: no character, joint, object or point '%s'"):format(label(b), text)
end

-- The value a Body command takes: a character or a point, now (a smart
-- object's point raised by height, for looking at it).
local function target_now(t, height)
  if type(t) == "function" then return t() end
  if type(t) == "table" and t.at then return { t.at[1], (t.at[2] or 0) + (t.look_height or height or 0.8), t.at[3] } end
  return t
end

-- ---- profiles: sync times at the behavior's own pace ---------------------------------

local function gesture_profile(c, entry)
  local syncs = assert(c:clip_syncs(entry.clip))
  local rel = {}
  for i, s in ipairs(SYNCS) do rel[i] = (entry.syncs and entry.syncs[s]) or syncs[s] end
  for i = 2, 7 do if rel[i] < rel[i - 1] then rel[i] = rel[i - 1] end end
  return rel
end

local function flat_profile(ready, stroke_end, finish)
  return { 0, ready, ready, ready, stroke_end, stroke_end, finish }
end

-- How a behavior of each kind meets two constraints: "warp" its pace,
-- "hold" longer (after sync index hold), or neither ("fixed").
local function prepare(state, block, spec)
  local c = block.character
  local b = { spec = spec, kind = spec.kind, id = spec.id or ("#" .. spec.index), line = spec.line, block = block,
              state = "waiting", reached = {}, times = {}, speed = 1, extra = 0, open = {} }
  local kind = spec.kind
  if kind == "gesture" then
    local entry = lexicon[spec.lexeme:upper()]
    if not entry then
      local names = {}
      for k in pairs(lexicon) do names[#names + 1] = k end
      table.sort(names)
      return nil, ("%s: no lexeme '%s' in the lexicon (%s)"):format(label(b), spec.lexeme, table.concat(names, ", "))
    end
    local ok, why = c:clip_syncs(entry.clip)
    if not ok then return nil, ("%s: lexeme '%s': %s"):format(label(b), spec.lexeme, why) end
    b.entry, b.rel, b.fit = entry, gesture_profile(c, entry), "warp"
    b.channel = entry.channel == "body" and "body" or "gesture"
    if entry.point and spec.target then b.point_channel = true end
  elseif kind == "head" then
    local move = HEAD_MOVES[spec.lexeme:upper()]
    if not move then return nil, ("%s: no head lexeme '%s' (NOD, SHAKE, TILT)"):format(label(b), spec.lexeme) end
    b.move, b.repeats, b.amount = move, math.max(1, math.floor(spec.repetition or 1)), math.min(1, spec.amount or 0.5)
    b.rel, b.duration = core.bml_head_syncs(move, b.repeats) -- the head node's own curves
    b.fit, b.channel = "warp", "head"
  elseif kind == "speech" then
    local rate = bml.speaking_rate
    local n = math.max(spec.words or 0, 0)
    b.rel = flat_profile(0, n / rate, math.max(n / rate, 0.3))
    b.rel[2], b.rel[3], b.rel[4] = 0, 0, 0
    b.marks = {}
    for _, m in ipairs(spec.marks or {}) do b.marks[m.id] = m.word / rate end
    b.fit, b.channel = "fixed", "speech"
  elseif kind == "gaze" or kind == "gazeShift" then
    b.rel, b.fit, b.hold, b.channel = flat_profile(0.5, 0.5, kind == "gazeShift" and 0.5 or 0.5), "hold", READY, "gaze"
    if kind == "gaze" and not spec.sync["end"] then b.open[END] = true; b.open[RELAX] = true end
  elseif kind == "pointing" then
    b.rel, b.fit, b.hold, b.channel = flat_profile(0.8, 1.8, 2.3), "hold", STROKE, nil
  elseif kind == "locomotion" then
    b.rel, b.fit, b.channel = flat_profile(0.5, 0.5, 0.5), "fixed", "locomotion"
    for i = 3, 7 do b.open[i] = true end
    local manner = (spec.manner or "WALK"):upper()
    b.speed_mps = MANNER[manner]
    if not b.speed_mps then
      b.speed_mps = MANNER.WALK
      b.warning = ("%s: manner '%s' is not one of STROLL, WALK, JOG, RUN, SPRINT; walking"):format(label(b), spec.manner)
    end
  elseif kind == "posture" or kind == "postureShift" then
    b.stance = STANCES[(spec.stance or ""):upper()]
    if not b.stance then return nil, ("%s: stance '%s' is not SITTING or STANDING"):format(label(b), tostring(spec.stance)) end
    b.rel, b.fit, b.channel = flat_profile(1.4, 1.4, 1.4), "fixed", "locomotion"
    for i = 2, 7 do b.open[i] = true end
  elseif kind == "wait" then
    local d = spec.duration or 1
    b.rel, b.fit, b.hold = { 0, 0, 0, 0, d, d, d }, "hold", STROKE
  end
  if spec.target then
    local t, why = resolve_target(state.world, spec.target, b)
    if not t then return nil, why end
    b.target = t
    if (kind == "posture" or kind == "postureShift") and not (type(t) == "table" and t.use) then
      return nil, ("%s: target '%s' is not a seat (a smart object with sit and stand)"):format(label(b), spec.target)
    end
  end
  if b.point_channel or kind == "pointing" then
    local mode = (spec.mode or ""):upper()
    b.hand = mode == "LEFT_HAND" and "left" or (mode == "RIGHT_HAND" and "right" or "either")
    b.reach_channel = "reach_" .. b.hand
  end
  return b
end

-- ---- planning ---------------------------------------------------------------------

-- The planned (or observed) time of sync i (or mark) of behavior b; nil when
-- not known yet.
local function time_of(b, sync, mark)
  if mark then
    if b.start and b.marks and b.marks[mark] then return b.start + b.marks[mark] / b.speed end
    return nil
  end
  local i = INDEX[sync]
  if b.times[i] then return b.times[i] end
  if not b.start or b.open[i] then return nil end
  local rel = b.rel[i] + ((b.hold and i > b.hold) and b.extra or 0)
  return b.start + rel / b.speed
end

local function planned(b, i) return time_of(b, SYNCS[i]) end

local TERMINAL = { done = true, failed = true, skipped = true, interrupted = true }

-- The time a constraint stands for; nil while unknown; nil, why when it will
-- never be known (what it waits on ended without reaching that point).
local function ref_time(block, b, ref)
  if not ref.behavior then return block.start + ref.offset end
  local other = block.behaviors[ref.behavior]
  local base = time_of(other, ref.sync, ref.mark)
  if base then return base + ref.offset end
  if TERMINAL[other.state] then
    return nil, ("%s waits on %s:%s, which %s"):format(label(b), other.id, ref.mark or ref.sync, other.state == "done" and "never came" or other.state)
  end
  return nil
end

-- A held behavior's end, once what it waits on has happened: the hold is
-- stretched so that the constrained point lands there.
local function resolve_deferred(block, b, now)
  local last
  for _, d in ipairs(b.deferred) do
    local T, why = ref_time(block, b, d.ref)
    if why then b.deferred = nil; warn(block, why .. "; ended it now"); for i = b.hold + 1, 7 do b.open[i] = nil end; b.extra = (now - b.start) * b.speed - b.rel[7]; return end
    if not T then return end
    if not last or d.i > last.i then last = { i = d.i, T = T } end
  end
  b.deferred = nil
  for i = b.hold + 1, 7 do b.open[i] = nil end
  local shortest = -(b.rel[b.hold + 1] - b.rel[b.hold])
  b.extra = math.max(shortest, (last.T - b.start) * b.speed - b.rel[last.i])
end

-- Plans b when every time it refers to is known: returns true when planned,
-- false to wait, or nil, why when it never can be (what it waits on ended
-- without reaching that point).
local function try_plan(block, b, now)
  local cons, deferred = {}, {}
  for i, s in ipairs(SYNCS) do
    local ref = b.spec.sync[s]
    if ref then
      local T, why = ref_time(block, b, ref)
      if why then return nil, why end
      if T then cons[#cons + 1] = { i = i, T = T, rel = b.rel[i], text = s }
      elseif b.fit == "hold" and i > b.hold then deferred[#deferred + 1] = { i = i, ref = ref, text = s }
      else return false end
    end
  end
  if deferred[1] then
    -- a gaze, pointing or wait that knows its start but not yet its end (a
    -- walk's arrival): it starts, holds, and is told the end when it comes
    for _, con in ipairs(cons) do if con.i > b.hold then return false end end
    b.deferred = deferred
    for i = b.hold + 1, 7 do b.open[i] = true end
  end
  table.sort(cons, function(x, y) return x.rel < y.rel or (x.rel == y.rel and x.i < y.i) end)
  -- a gaze, pointing or wait told only when to end holds from the block's start
  if b.fit == "hold" and cons[1] and cons[1].i > b.hold then
    table.insert(cons, 1, { i = START, T = block.start, rel = 0, text = "start" })
  end
  local a, z = cons[1], cons[#cons]
  if not a then b.start = block.start; b.state = "planned"; return true end
  if z ~= a and z.rel > a.rel then
    local want, have = z.T - a.T, z.rel - a.rel
    if b.fit == "hold" and b.hold and a.i <= b.hold and z.i > b.hold and want - have >= -(b.rel[b.hold + 1] - b.rel[b.hold]) then
      b.extra = want - have
    elseif b.fit == "warp" and want > 0 then
      local speed = have / want
      if speed < bml.min_speed or speed > bml.max_speed then
        warn(block, ("%s: meeting both %s and %s needs %.2fx its pace; kept %s"):format(label(b), a.text, z.text, speed, a.text))
      else b.speed = speed end
    else
      warn(block, ("%s: cannot stretch to meet both %s and %s; kept %s"):format(label(b), a.text, z.text, a.text))
    end
  end
  local rel_a = a.rel + ((b.hold and a.i > b.hold) and b.extra or 0)
  b.start = a.T - rel_a / b.speed
  b.state = "planned"
  for _, con in ipairs(cons) do
    local t = planned(b, con.i)
    if t and math.abs(t - con.T) > 1e-3 then
      warn(block, ("%s: %s lands %.2f s from its constraint"):format(label(b), con.text, t - con.T))
    end
  end
  return true
end

local function plan(block, now)
  local progress = true
  while progress do
    progress = false
    for _, b in ipairs(block.behaviors) do
      if b.state == "waiting" then
        local ok, why = try_plan(block, b, now)
        if ok then progress = true
        elseif ok == nil then b.state = "skipped"; progress = true; warn(block, why) end
      end
    end
  end
end

-- ---- realizing ------------------------------------------------------------------------

local function reach(block, b, i, now, why)
  if b.reached[i] then return end
  b.reached[i] = true
  b.times[i] = b.times[i] or now
  feedback(block, { type = "sync", behavior = b.id, sync = SYNCS[i], time = now, message = why })
end

-- Lets go of what b held on channel ch: a finished speech leaves the
-- overlay, a gaze (not a gazeShift) looks away, a whole-body clip gives the
-- body back to locomotion, a hand lets go; a gesture, a nod or a walk is
-- stopped only when cut short.
local function release(c, ch, b, state)
  local cut = state ~= "done"
  if ch == "speech" then
    local st = worlds[c.world]
    if st then st.speaking[c.name] = nil end
  elseif ch == "gaze" then if cut or b.kind == "gaze" then c:gaze_at(nil) end
  elseif ch == "body" then c:stop()
  elseif ch:sub(1, 6) == "reach_" then c:reach_for(nil, ch:sub(7))
  elseif cut and ch == "gesture" then c:gesture(nil)
  elseif cut and ch == "head" then c:head(nil)
  elseif cut and ch == "locomotion" then
    c:stop_moving()
    if b.runner then b.runner:terminate() end
  end
end

local function finish(block, b, now, state, why)
  if TERMINAL[b.state] then return end
  local c = block.character
  if state == "done" then for i = 1, 7 do reach(block, b, i, now) end end
  b.state = state
  local held = block.state.channels[c.name] or {}
  for ch, holder in pairs(held) do
    if holder == b then held[ch] = nil; release(c, ch, b, state) end
  end
  if state == "failed" then feedback(block, { type = "failed", behavior = b.id, message = why })
  elseif state == "interrupted" then warn(block, ("%s was interrupted%s"):format(label(b), why and (": " .. why) or "")) end
end

-- Takes a channel for b; false when a behavior of a block of higher priority holds it.
local function take(block, b, ch)
  local st, c = block.state, block.character
  st.channels[c.name] = st.channels[c.name] or {}
  local holder = st.channels[c.name][ch]
  if holder and holder ~= b and not TERMINAL[holder.state] then
    if holder.block.priority > block.priority then
      b.state = "skipped"
      warn(block, ("%s skipped: %s of block '%s' (priority %d) holds the %s"):format(label(b), label(holder), holder.block.id, holder.block.priority, ch))
      return false
    end
    finish(holder.block, holder, st.world:time(), "interrupted", ("block '%s' took the %s"):format(block.id, ch))
  end
  st.channels[c.name][ch] = b
  return true
end

-- The point a pointing arm aims at: arm's length from the shoulder toward the target.
local function pointing_point(c, target)
  local p = target_now(target, 1.0)
  if type(p) == "userdata" then
    local x, y, z = p:joint_position("head")
    if not x then x, y, z = p:position(); y = y + 1.5 end
    p = { x, y, z }
  end
  local sx, sy, sz = c:joint_position("upper_arm_r")
  if not sx then sx, sy, sz = c:position(); sy = sy + 1.4 end
  local dx, dy, dz = p[1] - sx, p[2] - sy, p[3] - sz
  local d = math.sqrt(dx * dx + dy * dy + dz * dz)
  if d < 1e-3 then return p end
  local reach_len = math.min(d, 0.55)
  return { sx + dx / d * reach_len, sy + dy / d * reach_len, sz + dz / d * reach_len }
end

local function begin(block, b, now)
  local c, spec = block.character, b.spec
  if b.channel and not take(block, b, b.channel) then return end
  if b.reach_channel and not take(block, b, b.reach_channel) then return end
  if b.warning then warn(block, b.warning) end
  local late = math.max(0, now - b.start)
  local ok, why = true, nil
  b.state = "running"
  b.began = now
  if b.kind == "gesture" then
    if b.channel == "body" then ok, why = c:play(b.entry.clip, { loop = false, speed = b.speed })
    else ok, why = c:gesture(b.entry.clip, { speed = b.speed, from = late * b.speed }) end
    b.seen_playing = false
    if ok and b.point_channel then ok, why = c:reach_for(pointing_point(c, b.target), b.hand) end
  elseif b.kind == "pointing" then
    ok, why = c:reach_for(pointing_point(c, b.target), b.hand)
  elseif b.kind == "head" then
    ok, why = c:head(b.move, { amount = b.amount, repeats = b.repeats, duration = b.duration / b.speed })
  elseif b.kind == "gaze" or b.kind == "gazeShift" then
    ok, why = c:gaze_influence(spec.influence or "whole")
    if ok then ok, why = c:gaze_at(target_now(b.target)) end
  elseif b.kind == "locomotion" then
    c:set_speed(b.speed_mps) -- no navigation: go_to says so below
    local t = target_now(b.target)
    ok, why = c:go_to(type(t) == "table" and t.at or t)
  elseif b.kind == "posture" or b.kind == "postureShift" then
    local who = actor.new(c)
    if b.target then
      b.runner = bt.runner(b.target:use(b.stance, who), { clock = function() return c:clock() end, name = "bml" })
    elseif b.stance == "sit" then ok, why = c:sit_down()
    else ok, why = c:stand_up() end
  elseif b.kind == "speech" then
    local text = (spec.text or ""):gsub("%s+", " "):gsub("^ ", ""):gsub(" $", "")
    block.state.speaking[c.name] = { text = text, block = block.id }
    block.state.world:trace_note { speech = text, character = c.name }
  end
  if not ok then finish(block, b, now, "failed", ("%s: %s"):format(label(b), why)); return end
  reach(block, b, START, now)
end

-- Each step: the sync points a running behavior reached.
local function poll(block, b, now, dt)
  local c = block.character
  if b.deferred then resolve_deferred(block, b, now) end
  local function due(i) return not b.open[i] and planned(b, i) and planned(b, i) <= now + dt * 0.5 end
  if b.kind == "gesture" and b.channel == "gesture" then
    local t = c:flag("gesture_time")
    if t and t >= 0 then b.seen_playing = true end
    for i = 2, 7 do
      if not b.reached[i] and ((t and t >= b.rel[i] - 1e-4) or (b.seen_playing and (not t or t < 0))) then reach(block, b, i, now) end
    end
    if b.point_channel and b.reached[RELAX] and not b.let_go then b.let_go = true; c:reach_for(nil, b.hand) end
    if b.reached[END] then finish(block, b, now, "done") end
    if not b.seen_playing and now - b.began > 0.5 then finish(block, b, now, "failed", label(b) .. ": the gesture did not play") end
    return
  end
  if b.kind == "head" then
    local t = c:flag("head_time")
    if t and t >= 0 then b.seen_playing = true end
    for i = 2, 7 do
      if not b.reached[i] and ((t and t >= (b.rel[i] - 1e-4) / b.speed) or (b.seen_playing and (not t or t < 0))) then reach(block, b, i, now) end
    end
    if b.reached[END] then finish(block, b, now, "done") end
    return
  end
  if b.kind == "locomotion" then
    if due(READY) then reach(block, b, READY, now) end
    local status, why = c:nav_status()
    if status == "arrived" then finish(block, b, now, "done")
    elseif status == "failed" or status == "idle" then finish(block, b, now, "failed", ("%s: %s"):format(label(b), why or "stopped before arriving")) end
    return
  end
  if b.kind == "posture" or b.kind == "postureShift" then
    local settled
    if b.runner then
      local s = b.runner:tick()
      if s == "failure" then finish(block, b, now, "failed", ("%s: %s"):format(label(b), actor.new(c).why or b.runner.error or "could not reach the seat")); return end
      settled = s == "success"
    else
      local sitting = (c:flag("is_sitting") or 0) > 0.5
      settled = (b.stance == "sit") == sitting and now - b.began > 0.2 and not c:body().is_gesturing
      if b.stance == "sit" then settled = sitting and c:weight("sitting") > 0.99 end
    end
    if settled then finish(block, b, now, "done") end
    return
  end
  if b.marks then
    b.speaking_marks = b.speaking_marks or {}
    for id, rel in pairs(b.marks) do
      if not b.speaking_marks[id] and b.start + rel / b.speed <= now + dt * 0.5 then
        b.speaking_marks[id] = true
        feedback(block, { type = "sync", behavior = b.id, sync = id, time = now })
      end
    end
  end
  for i = 2, 7 do if due(i) then reach(block, b, i, now) end end
  if b.kind == "pointing" and b.reached[RELAX] and not b.let_go then b.let_go = true; c:reach_for(nil, b.hand) end
  if b.reached[END] then finish(block, b, now, "done") end
end

local function settle(block, now)
  local open, active = {}, false
  for _, b in ipairs(block.behaviors) do
    if not TERMINAL[b.state] then
      if b.state == "running" and b.open[END] and b.kind == "gaze" then open[#open + 1] = b else active = true end
    end
  end
  if not active then
    for _, b in ipairs(open) do finish(block, b, now, "done") end -- a gaze without an end lasts the block
    local failed = false
    for _, b in ipairs(block.behaviors) do failed = failed or b.state == "failed" end
    block.status = failed and "failed" or "done"
    if failed and not block.why then
      for _, f in ipairs(block.feedback) do if f.type == "failed" then block.why = f.message; break end end
    end
    feedback(block, { type = "end", message = block.status })
  end
end

local function stuck(block)
  -- waiting behaviors that nothing running or planned can release: a cycle
  for _, b in ipairs(block.behaviors) do
    if b.state == "planned" or b.state == "running" then return false end
  end
  for _, b in ipairs(block.behaviors) do
    if b.state == "waiting" then
      b.state = "skipped"
      warn(block, label(b) .. ": its constraints wait on each other (a cycle); skipped")
    end
  end
  return true
end

local function advance(block, now, dt)
  if block.status ~= "running" then return end
  plan(block, now)
  for _, b in ipairs(block.behaviors) do
    if b.state == "planned" and b.start <= now + dt * 0.5 then begin(block, b, now) end
  end
  for _, b in ipairs(block.behaviors) do
    if b.state == "running" then poll(block, b, now, dt) end
  end
  plan(block, now)
  stuck(block)
  settle(block, now)
end

local function start_block(block, now)
  block.status = "running"
  block.start = now
  feedback(block, { type = "start" })
  -- a first plan; what starts before the block moves later as a whole
  plan(block, now)
  local earliest = now
  for _, b in ipairs(block.behaviors) do
    if b.state == "planned" and b.start < earliest then earliest = b.start end
  end
  if earliest < now - 1e-6 then
    local shift = now - earliest
    for _, b in ipairs(block.behaviors) do if b.state == "planned" then b.start = b.start + shift end end
    for _, b in ipairs(block.behaviors) do
      for _, s in ipairs(SYNCS) do
        local ref = b.spec.sync[s]
        if ref and not ref.behavior then
          warn(block, ("%s: %s=%.2f moved %.2f s later, with the block's plan"):format(label(b), s, ref.offset, shift))
        end
      end
    end
  end
end

local function interrupt(block, now, why)
  if block.status == "pending" then block.status = "interrupted"; block.why = why; feedback(block, { type = "end", message = "interrupted" }); return end
  for _, b in ipairs(block.behaviors) do
    if b.state == "running" then finish(block, b, now, "interrupted", why)
    elseif not TERMINAL[b.state] then b.state = "skipped" end
  end
  block.status, block.why = "interrupted", why
  feedback(block, { type = "end", message = "interrupted" })
end

local function tick(st, world, now)
  local dt = world:dt()
  for _, name in ipairs(st.order) do
    local list = st.blocks[name]
    local c = list.character
    if not c:exists() then
      for _, block in ipairs(list) do if block.status == "running" or block.status == "pending" then block.status = "failed"; block.why = "the character is gone" end end
      st.blocks[name] = { character = c }
    else
      local busy = false
      for _, block in ipairs(list) do
        if block.status == "pending" and not busy then start_block(block, now) end
        if block.status == "running" then advance(block, now, dt) end
        if block.status == "running" or block.status == "pending" then busy = true end
      end
      local keep = { character = c } -- forget finished blocks
      for _, block in ipairs(list) do if block.status == "running" or block.status == "pending" then keep[#keep + 1] = block end end
      st.blocks[name] = keep
    end
  end
end

local function state_of(world)
  local st = worlds[world]
  if not st then
    st = { world = world, blocks = {}, order = {}, channels = {}, speaking = {}, handlers = {} }
    worlds[world] = st
    world:on_step(function(w, now) tick(st, w, now) end)
  end
  return st
end

-- ---- the Lua face ----------------------------------------------------------------------

--- Runs a BML block on character c. Returns the block, or nil and a
-- message (malformed BML naming the line and element, an unknown target,
-- lexeme or stance, a block meant for another character).
function bml.run(c, xml)
  if type(c) ~= "userdata" or not c.exists then error("bml: give a character", 2) end
  if type(xml) ~= "string" then error("bml: give the block as a string of XML", 2) end
  if not c:exists() then error("bml: the character is gone", 2) end
  local spec, why = core.bml_parse(xml)
  if not spec then return nil, why end
  if spec.character and spec.character ~= c.name then
    return nil, ("bml: block '%s' is for characterId '%s', not '%s'"):format(spec.id, spec.character, c.name)
  end
  local world = c.world
  local st = state_of(world)
  local block = setmetatable({ id = spec.id, character = c, priority = spec.priority, composition = spec.composition,
                               status = "pending", feedback = {}, warnings = {}, reached = {}, handlers = {},
                               behaviors = {}, state = st }, Block)
  for i, s in ipairs(spec.behaviors) do
    s.index = i
    local b, err = prepare(st, block, s)
    if not b then return nil, "bml: " .. err end
    block.behaviors[i] = b
  end
  local list = st.blocks[c.name]
  if not list then
    list = { character = c }
    st.blocks[c.name] = list
    st.order[#st.order + 1] = c.name
  end
  local now = world:time()
  if spec.composition == "replace" then
    for _, other in ipairs(list) do
      if (other.status == "running" or other.status == "pending") and other.priority <= block.priority then
        interrupt(other, now, ("replaced by block '%s'"):format(block.id))
      end
    end
  end
  local queued = false
  for _, other in ipairs(list) do queued = queued or other.status == "running" or other.status == "pending" end
  list[#list + 1] = block
  if spec.composition == "append" and queued then
    -- waits for every earlier block (tick starts it when they end)
    block.after = true
  else
    start_block(block, now)
    advance(block, now, world:dt())
  end
  for _, w in ipairs(spec.warnings) do warn(block, w) end
  return block
end

--- Calls fn(record, block) for each feedback record of this block: type
-- "start", "sync" (behavior, sync), "warning", "failed" (behavior, message)
-- or "end" (message: "done", "failed" or "interrupted"); time in seconds.
function Block:on(fn)
  if type(fn) ~= "function" then error("block:on: give a function", 2) end
  self.handlers[#self.handlers + 1] = fn
  return self
end

--- When sync `name` ("g1:stroke", "s1:tm1") was reached, or nil.
function Block:time_of(name) return self.reached[name] end

--- Stops the block: running behaviors end, the rest are skipped.
function Block:interrupt()
  if self.status == "running" or self.status == "pending" then interrupt(self, self.state.world:time(), "interrupted by the caller") end
end

function Block:__tostring() return ("BML block '%s' (%s)"):format(self.id, self.status) end

--- Calls fn(record, block) for the feedback of every block in world.
function bml.on(world, fn) local st = state_of(world); st.handlers[#st.handlers + 1] = fn end

--- What character c is saying now (a speech behavior running), or nil.
function bml.speech(c)
  local st = worlds[c.world]
  local s = st and st.speaking[c.name]
  return s and s.text
end

-- A pending APPEND block waits while any earlier block of its character runs:
-- tick() starts pending blocks in order, one after another finishes.

core.add_character_method("bml", bml.run)

return bml
