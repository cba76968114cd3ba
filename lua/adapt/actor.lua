--- The Actor layer (DESIGN section 4): the Body layer's commands as blocking
-- behavior-tree leaves. Each leaf starts its task, reports "running" each
-- tick until the task succeeds or fails, and obeys termination, which may
-- take several ticks (a reach or a gaze fades its weight out before the leaf
-- reports it has stopped).
--
--   local a = adapt.actor(character)
--   bt.sequence{ a:go_to{ 3, 0, 1 }, a:face(bob), a:gesture "wave" }
--
-- Targets are points, actors, characters, or functions giving one when the
-- leaf starts ("three metres from wherever I am then").
--
-- go_to fails at once on an unreachable goal or a seated character, gesture
-- on an unknown name; `a.why` keeps the last failure's message.
-- @module adapt.actor
local bt = require "adapt.bt"

local Actor = {}
Actor.__index = Actor

local actor = {}

--- Wraps a character. Two actors of one character are the same actor.
local cache = setmetatable({}, { __mode = "k" })
function actor.new(character)
  if type(character) ~= "userdata" or not character.exists then error("adapt.actor: give a character", 2) end
  local a = cache[character]
  if not a then
    a = setmetatable({ character = character, name = character.name }, Actor)
    cache[character] = a
  end
  return a
end

function Actor:__tostring() return "Actor(" .. tostring(self.name) .. ")" end

-- The world clock through the character (seconds of simulation time).
local function now(c) return c:clock() end

local function failed(self, message)
  self.why = message
  return false, message -- the reason reaches the tree's runner (bt: last_failure)
end

-- The character behind an actor or a character; points pass through; a
-- function is asked for the target when the leaf starts.
local function target_of(t)
  if type(t) == "function" then t = t() end
  if getmetatable(t) == Actor then return t.character end
  return t
end

-- A gait's speed: a clip name ("walk", "jog", "run": its analysed speed) or
-- metres per second; nil when not given. Raises for an unknown gait.
local function speed_of(c, gait)
  if gait == nil or type(gait) == "number" then return gait end
  local v, why = c:clip_speed(gait)
  if not v then error(why, 3) end
  return v
end

local function flat_distance(a, b)
  local ax, _, az = a:position()
  local bx, _, bz
  if type(b) == "userdata" then bx, _, bz = b:position() else bx, bz = b[1], b[3] end
  return math.sqrt((ax - bx) ^ 2 + (az - bz) ^ 2)
end

-- Asleep until the feet are off their footprints' walk (the flag footsteps drops).
local function until_stepped(c)
  local function stepping() return c:flag("footsteps") end
  while stepping() > 0.5 do bt.watch(stepping) end
  return true
end

-- go_to's leaf, made once: its arguments are the actor, the target and the
-- options (a crowd's trees hold thousands of these leaves; closures per
-- leaf cost five times the table of arguments).
local function go_to_run(self, target, options)
  local c = self.character
  c:set_velocity(nil) -- let go of a step_to hold
  if options and options.footsteps then
    local t = target_of(target)
    if type(t) == "userdata" then t = { t:position() } end
    local ok, why = c:go_to(t, options)
    if not ok then return failed(self, why) end
    return until_stepped(c)
  end
  c:face(nil)         -- and face the way it walks
  local ok, why = c:go_to(target_of(target))
  if not ok then return failed(self, why) end
  if options and options.gait then -- "walk", "jog", "run" or m/s
    ok, why = c:set_speed(speed_of(c, options.gait))
    if not ok then return failed(self, why) end
  end
  -- with on_arrival = "remove" the world despawns it once there: gone is arrived
  local leaves = c:nav_settings("on_arrival") == "remove"
  local function status() return c:exists() and (c:nav_status()) or "gone" end
  while true do
    if not c:exists() then
      if leaves then return true end
      return failed(self, "'" .. self.name .. "' was despawned on the way")
    end
    local status_now, reason = c:nav_status()
    if status_now == "arrived" then return true end
    if status_now == "failed" or status_now == "idle" then return failed(self, reason or ("'" .. c.name .. "' stopped before arriving")) end
    bt.await(c.name, status) -- asleep while it stays "moving": woken when its navigation status changes
  end
end
local function go_to_stop(self) self.character:stop_moving(); return true end

--- Walks to a point or an actor (stopping 1 m short); success on arrival.
-- options.gait: "walk", "jog", "run" (that clip's speed) or metres per
-- second. With options.footsteps, to a point on planned footprints (c:go_to
-- with footsteps = true; options.surface as c:plan_footsteps takes it).
function Actor:go_to(target, options)
  return bt.leaf { name = "go_to", run = go_to_run, stop = go_to_stop, args = { self, target, options, n = 3 } }
end

--- Chases a character, heading for where it will be (its position plus its
-- velocity over the time it takes to get there, up to 1.5 s ahead), at
-- options.gait ("run" by default; "walk", "jog" or m/s): success within
-- options.distance (1.2 m); failure when it gets options.give_up metres
-- away (15) or after options.timeout seconds (30). Needs navigation.
function Actor:pursue(target, options)
  local c = self.character
  options = options or {}
  local reach, give_up, timeout = options.distance or 1.2, options.give_up or 15, options.timeout or 30
  return bt.leaf {
    name = "pursue",
    run = function()
      local t = target_of(target)
      local speed = speed_of(c, options.gait or "run")
      c:set_velocity(nil)
      c:face(nil)
      local ok, why = c:set_speed(speed)
      if not ok then return failed(self, why) end
      local started, aim = now(c), nil
      while true do
        if not t:exists() then return failed(self, "pursue: the target is gone") end
        local d = flat_distance(c, t)
        if d <= reach then c:stop_moving(); return true end
        if d >= give_up then c:stop_moving(); return failed(self, ("pursue: '%s' got away (%.1f m)"):format(t.name, d)) end
        if now(c) - started > timeout then c:stop_moving(); return failed(self, ("pursue: still %.1f m from '%s' after %g s"):format(d, t.name, timeout)) end
        local x, y, z = t:position()
        local vx, _, vz = t:velocity()
        local ahead = math.min(1.5, d / speed)
        local px, pz = x + vx * ahead, z + vz * ahead
        if not aim or (aim[1] - px) ^ 2 + (aim[3] - pz) ^ 2 > 0.25 then -- a new aim point when it moved half a metre
          aim = { px, y, pz }
          ok, why = c:go_to(aim)
          if not ok then return failed(self, why) end
        end
        bt.yield()
      end
    end,
    stop = function() c:stop_moving(); return true end,
  }
end

--- Runs away from a character (or a point) until options.until_distance
-- metres (10) from it, at options.gait ("run"): each half second it heads
-- for a point 6 m further along the line from the threat through itself
-- (the nearest walkable one). Failure when cornered (not a metre further
-- on in 3 s) or after options.timeout seconds (30).
function Actor:flee(from, options)
  local c = self.character
  options = options or {}
  local far, timeout = options.until_distance or 10, options.timeout or 30
  return bt.leaf {
    name = "flee",
    run = function()
      local threat = target_of(from)
      local speed = speed_of(c, options.gait or "run")
      c:set_velocity(nil)
      c:face(nil)
      local ok, why = c:set_speed(speed)
      if not ok then return failed(self, why) end
      local started, last_aim = now(c), -1
      local sx, _, sz = c:position()
      local moved_at = now(c) -- the last time it got a metre further on
      while true do
        local d = flat_distance(c, threat)
        if d >= far then c:stop_moving(); return true end
        local x, _, z = c:position()
        if (x - sx) ^ 2 + (z - sz) ^ 2 > 1 then sx, sz, moved_at = x, z, now(c) end
        if now(c) - moved_at > 3 then c:stop_moving(); return failed(self, ("flee: cornered %.1f m from it"):format(d)) end
        if now(c) - started > timeout then c:stop_moving(); return failed(self, ("flee: only %.1f m away after %g s"):format(d, timeout)) end
        if now(c) - last_aim >= 0.5 then
          last_aim = now(c)
          local x, y, z = c:position()
          local tx, tz
          if type(threat) == "userdata" then tx, _, tz = threat:position() else tx, tz = threat[1], threat[3] end
          local dx, dz = x - tx, z - tz
          local n = math.sqrt(dx * dx + dz * dz)
          if n < 1e-3 then dx, dz, n = math.sin(c:heading()), math.cos(c:heading()), 1 end
          ok, why = c:go_to({ x + dx / n * 6, y, z + dz / n * 6 }, { snap = true })
          if not ok then return failed(self, why) end
        end
        bt.yield()
      end
    end,
    stop = function() c:stop_moving(); return true end,
  }
end

--- Walks on footprints (c:follow_footsteps; `steps` may be a function
-- giving them when the leaf starts): success when the last one lands,
-- failure at once when one is out of reach (`a.why` names the step and the
-- limit). Terminated, it stops after the step under way.
function Actor:follow_footsteps(steps)
  local c = self.character
  return bt.leaf {
    name = "follow_footsteps",
    run = function()
      local ok, why = c:follow_footsteps(type(steps) == "function" and steps() or steps)
      if not ok then return failed(self, why) end
      return until_stepped(c)
    end,
    stop = function()
      c:follow_footsteps(nil)
      return c:flag("footsteps") < 0.5
    end,
  }
end

-- The smallest angle between two headings (radians).
local function angle_between(a, b) return math.abs((a - b + math.pi) % (2 * math.pi) - math.pi) end

--- Turns toward a point, an actor, or a heading (a number, radians); success
-- when facing it within 10 degrees. It keeps facing it afterwards, until
-- something else sets the facing (a go_to faces the way it walks again).
function Actor:face(target)
  local c = self.character
  return bt.leaf {
    name = "face",
    run = function()
      local t = target_of(target)
      local ok, why = c:face(t)
      if not ok then return failed(self, why) end
      local started = now(c)
      while true do
        local want
        if type(t) == "number" then want = t
        else
          local x, _, z = c:position()
          local tx, tz
          if type(t) == "userdata" then tx, _, tz = t:position() else tx, tz = t[1], t[3] end
          if (tx - x) ^ 2 + (tz - z) ^ 2 < 1e-4 then return true end
          want = math.atan(tx - x, tz - z)
        end
        if angle_between(c:heading(), want) < math.rad(10) then return true end
        if now(c) - started > 5 then return failed(self, "face: still turning after 5 s") end
        bt.yield()
      end
    end,
  }
end

-- Drives c straight toward (px, pz) at up to speed, keeping its facing, one
-- behavior tick at a time, until it is within 1 cm (true) or 10 s passed.
local function step_towards(c, px, pz, speed)
  local started, last = now(c), now(c)
  while true do
    local x, y, z = c:position()
    local dx, dz = px - x, pz - z
    local d = math.sqrt(dx * dx + dz * dz)
    if d < 0.01 then c:set_position{ px, y, pz }; return true end
    if now(c) - started > 10 then return false, d end
    local v = math.min(speed, d / math.max(now(c) - last, 1 / 30)) -- the next tick does not overshoot
    c:set_velocity{ dx / d * v, 0, dz / d * v }
    last = now(c)
    bt.yield()
  end
end

--- Steps straight to a point nearby (the last half metre to a seat, say),
-- keeping the way it faces, whatever the direction: forwards, sideways or
-- backwards, at up to `speed` m/s (default 0.6), past navigation (no
-- avoidance: keep it short). `heading` (radians, or a function giving them)
-- turns it to that heading on the way instead. Success on the point, to the centimetre. With
-- `hold` (default false) the character is then held there (its navigation
-- agent waits) until a later step_to or go_to.
function Actor:step_to(target, options)
  local c = self.character
  options = options or {}
  local speed, hold = options.speed or 0.6, options.hold
  return bt.leaf {
    name = "step_to",
    run = function()
      local t = target_of(target)
      c:stop_moving()
      local heading = options.heading
      if type(heading) == "function" then heading = heading() end
      c:face(heading or c:heading())
      local px, pz
      if type(t) == "userdata" then px, _, pz = t:position() else px, pz = t[1], t[3] end
      local ok, left = step_towards(c, px, pz, speed)
      c:set_velocity(hold and ok and { 0, 0, 0 } or nil)
      if not (hold and ok) then c:face(nil) end
      if not ok then return failed(self, ("step_to: still %.2f m away after 10 s"):format(left)) end
      return true
    end,
    stop = function() c:set_velocity(nil); c:face(nil); return true end,
  }
end

--- Runs a BML block on the character (c:bml; see adapt.bml): success when
-- the block ends with every behavior done, failure when it cannot start
-- (malformed BML, an unknown target or lexeme: `a.why` has the message) or
-- ends failed or interrupted. Terminating the leaf interrupts the block.
-- `xml` may be a function giving the text when the leaf starts.
function Actor:bml(xml)
  local c = self.character
  local block
  return bt.leaf {
    name = "bml",
    run = function()
      local why
      block, why = c:bml(type(xml) == "function" and xml() or xml)
      if not block then return failed(self, why) end
      while true do
        local status = block.status
        if status == "done" then return true end
        if status == "failed" or status == "interrupted" then
          return failed(self, block.why or ("bml block '" .. block.id .. "' " .. status))
        end
        bt.watch(function() return block.status end)
      end
    end,
    stop = function()
      if block then block:interrupt() end
      return true
    end,
  }
end

-- Leaves whose task lasts until it is called off: the gaze.
local function fading(c, weight, off)
  local asked = false
  return function()
    if not asked then off(); asked = true end
    if c:weight(weight) < 0.01 then asked = false; return true end
    return false
  end
end

--- Looks at a point or an actor until terminated (the gaze fades out then).
function Actor:gaze_at(target)
  local c = self.character
  return bt.leaf {
    name = "gaze_at",
    run = function()
      local ok, why = c:gaze_at(target_of(target))
      if not ok then return failed(self, why) end
      while true do bt.yield() end
    end,
    stop = fading(c, "gaze", function() c:gaze_at(nil) end),
  }
end

-- The point a reach aims at: a point, or a character's head.
local function reach_point(t)
  if type(t) == "userdata" then
    local x, y, z = t:joint_position("head")
    if not x then x, y, z = t:position(); y = y + 1.2 end
    return { x, y, z }
  end
  return t
end


-- When p is a little (up to 0.7 m) beyond the arm, steps closer, keeping its
-- facing; returns the hand that reaches it best.
local function step_within_reach(c, p)
  local reachable, gap = c:can_reach(p)
  if not reachable and gap <= 0.7 then
    local x, _, z = c:position()
    local dx, dz = p[1] - x, p[3] - z
    local d = math.sqrt(dx * dx + dz * dz)
    local go = math.min(gap + 0.05, d - 0.2)
    if go > 0 then
      c:stop_moving()
      c:face(c:heading())
      step_towards(c, x + dx / d * go, z + dz / d * go, 0.6)
      c:set_velocity(nil)
      c:face(nil)
    end
  end
  return select(3, c:can_reach(p))
end

--- Reaches for a point or an actor's head. options (or a number: seconds):
-- hand ("right", "left", default "either": the one on the target's side),
-- seconds (3: give up after), step (true: when the target is up to 0.7 m
-- beyond the arm, step closer first), hold (false: once there, wait
-- `duration` seconds (0), let go and succeed when the arm is back; true:
-- succeed with the hand left there, until a later reach_for or release).
function Actor:reach_for(target, options)
  local c = self.character
  if type(options) == "number" then options = { seconds = options } end
  options = options or {}
  local seconds, hand = options.seconds or 3, options.hand or "either"
  local used = hand
  return bt.leaf {
    name = "reach_for",
    run = function()
      local t = target_of(target)
      local p = reach_point(t)
      local best = options.step ~= false and step_within_reach(c, p) or select(3, c:can_reach(p))
      if hand == "either" then used = best or "either" end
      local ok, why = c:reach_for(t, used)
      if not ok then return failed(self, why) end
      local started = now(c)
      while not c:body().reached do
        bt.yield()
        if now(c) - started > seconds then
          return failed(self, ("reach_for: %.2f m short after %g s"):format(c:body().reach_error, seconds))
        end
      end
      if options.hold then return true end
      local until_ = now(c) + (options.duration or 0)
      if now(c) < until_ then bt.sleep(until_ - now(c)) end
      while now(c) < until_ do bt.yield() end
      c:reach_for(nil, used)
      while c:weight(used == "left" and "reach_l" or "reach") > 0.01 do bt.yield() end
      return true
    end,
    stop = fading(c, used == "left" and "reach_l" or "reach", function() c:reach_for(nil, used) end),
  }
end

--- Lets go of a reach (a hand left out by reach_for{ hold = true }): hand
-- "right", "left" or "either" (both); success when the arm is back.
function Actor:release(hand)
  local c = self.character
  hand = hand or "either"
  return bt.leaf {
    name = "release",
    run = function()
      c:reach_for(nil, hand)
      while (hand ~= "left" and c:weight("reach") > 0.01) or (hand ~= "right" and (c:weight("reach_l") or 0) > 0.01) do bt.yield() end
      return true
    end,
  }
end

-- gesture's leaf, made once (as go_to's): the actor and the clip's name.
local function gesture_run(self, name)
  local c = self.character
  local ok, why = c:gesture(name)
  if not ok then return failed(self, why) end
  local started, length = now(c), c:clip_duration(name) or 5
  local seen = false
  local function playing_now() return c:flag("is_gesturing") > 0.5 end
  local first = true
  while true do
    -- one tick for the gesture to start, then asleep until the graph says
    -- something (its done_animation) or the clip's length and a second
    -- have passed
    if first then bt.yield(); first = false
    else bt.await(c.name, playing_now, math.max(0, started + length + 1 - now(c))) end
    local playing = playing_now()
    if playing then seen = true end
    if (seen and not playing) or now(c) - started > length + 1 then
      -- what it has played, for scene tests (adapt.testing): each name once,
      -- in the order first played, and how often (a gesture loop must not
      -- grow a list for ever)
      local times = self.times_played or {}
      self.times_played = times
      if not times[name] then self.played = self.played or {}; self.played[#self.played + 1] = name end
      times[name] = (times[name] or 0) + 1
      return true
    end
  end
end
local function gesture_stop(self)
  local c = self.character
  c:gesture(nil)
  return c:flag("is_gesturing") < 0.5
end

--- Plays an upper-body gesture once; success when it has finished.
function Actor:gesture(name)
  return bt.leaf { name = "gesture " .. tostring(name), run = gesture_run, stop = gesture_stop, args = { self, name, n = 2 } }
end

--- Sits down where it stands; success once fully seated. Terminated, it stands up.
function Actor:sit_down()
  local c = self.character
  return bt.leaf {
    name = "sit_down",
    run = function()
      local ok, why = c:sit_down()
      if not ok then return failed(self, why) end
      local function seated() return c:flag("is_seated") end
      while seated() < 0.5 do bt.await(c.name, seated, 1) end -- woken by done_sitting (a second at most between looks)
      return true
    end,
    stop = function()
      c:stand_up()
      return c:flag("is_sitting") < 0.5
    end,
  }
end

--- Stands up; success once standing.
function Actor:stand_up()
  local c = self.character
  return bt.leaf {
    name = "stand_up",
    run = function()
      local ok, why = c:stand_up()
      if not ok then return failed(self, why) end
      local function sitting() return c:flag("is_sitting") end
      while sitting() > 0.5 do bt.await(c.name, sitting, 1) end -- woken by done_standing (a second at most between looks)
      return true
    end,
  }
end

-- ---- props in hand --------------------------------------------------------------

local JOINT = { right = "hand_r", left = "hand_l" }
local NODE = { right = "reach", left = "reach_l" }

-- Reaches (held) for the point p() with `hand`, until there; fails after 3 s.
local function reach_and_wait(self, p, hand, what)
  local c = self.character
  local ok, why = c:reach_for(p(), hand)
  if not ok then return failed(self, why) end
  local started = now(c)
  while not c:body().reached do
    bt.yield()
    c:reach_for(p(), hand) -- the point may move (the other one's hand)
    if now(c) - started > 3 then return failed(self, ("%s: %.2f m short after 3 s"):format(what, c:body().reach_error)) end
  end
  return true
end

local function let_go(c, hand)
  c:reach_for(nil, hand)
  while c:weight(NODE[hand]) > 0.01 do bt.yield() end
end

--- Picks a prop up from where it is: reaches for it (stepping closer when
-- it is a little too far), puts it in the hand at contact, brings the arm back.
function Actor:pick_up(prop, hand)
  local c = self.character
  return bt.leaf {
    name = "pick_up",
    run = function()
      local x, y, z = c.world:prop(target_of(prop))
      if not x then return failed(self, "pick_up: that prop no longer exists") end
      local h = hand or step_within_reach(c, { x, y, z }) or "right"
      if not reach_and_wait(self, function() return { x, y, z } end, h, "pick_up") then return false end
      local ok, why = c:attach(target_of(prop), JOINT[h])
      if not ok then let_go(c, h); return failed(self, why) end
      let_go(c, h)
      return true
    end,
    stop = function() c:reach_for(nil); return true end,
  }
end

--- Puts what it holds down at a point (on a table, say): reaches there, lets
-- go of the prop at contact, brings the arm back.
function Actor:put_down(point)
  local c = self.character
  return bt.leaf {
    name = "put_down",
    run = function()
      local prop = c:held()
      if not prop then return failed(self, ("put_down: '%s' holds nothing"):format(c.name)) end
      local p = target_of(point)
      local h = step_within_reach(c, p) or "right"
      if not reach_and_wait(self, function() return p end, h, "put_down") then return false end
      c:drop()
      let_go(c, h)
      return true
    end,
    stop = function() c:reach_for(nil); return true end,
  }
end

--- Gives what it holds to another actor, hand to hand: both reach for a
-- point between them (the giver with the hand holding it, the taker with
-- the hand on that side), the prop changes hands when both are there, and
-- both bring their arms back. A two-actor leaf for events; `other:take(prop,
-- from)` is the same node seen from the taker.
function Actor:give(prop, other)
  local giver, taker = self, other
  local g, t = giver.character, taker.character
  local gh, th
  local function meet(side)
    local gx, _, gz = g:position()
    local tx, _, tz = t:position()
    local dx, dz = tx - gx, tz - gz
    local d = math.max(math.sqrt(dx * dx + dz * dz), 1e-3)
    local o = 0.01 * side -- the hands 2 cm apart, one either side of the middle
    return { (gx + tx) / 2 + dx / d * o, 1.1, (gz + tz) / 2 + dz / d * o }
  end
  return bt.leaf {
    name = "give",
    run = function()
      local p = target_of(prop) or g:held()
      if not p or g:held() ~= p then return failed(giver, ("give: '%s' does not hold that"):format(g.name)) end
      gh = "right" -- the hand it is in
      for side, joint in pairs(JOINT) do
        local x, y, z = g:joint_position(joint)
        local px, py, pz = g.world:prop(p)
        if x and (x - px) ^ 2 + (y - py) ^ 2 + (z - pz) ^ 2 < 1e-4 then gh = side end
      end
      local _, _, best = t:can_reach(meet(1))
      th = best or "right"
      local ok1, why1 = g:reach_for(meet(-1), gh)
      local ok2, why2 = t:reach_for(meet(1), th)
      if not (ok1 and ok2) then return failed(giver, why1 or why2) end
      -- contact: both arms fully out and the two hands (2 cm apart by aim)
      -- within 5 cm of each other, whatever each one's own tolerance
      local function contact()
        local gb, tb = g:body(), t:body()
        return g:weight(NODE[gh]) >= 0.99 and t:weight(NODE[th]) >= 0.99 and gb.reach_error + tb.reach_error <= 0.03
      end
      local started = now(g)
      while not contact() do
        bt.yield()
        g:reach_for(meet(-1), gh)
        t:reach_for(meet(1), th)
        if now(g) - started > 4 then
          g:reach_for(nil); t:reach_for(nil)
          return failed(giver, "give: the hands did not meet in 4 s")
        end
      end
      local ok, why = t:attach(p, JOINT[th]) -- at contact: from one hand into the other
      if not ok then return failed(giver, why) end
      giver.handed_over = { at = now(g), giver_hand = JOINT[gh], taker_hand = JOINT[th] }
      g:reach_for(nil, gh)
      t:reach_for(nil, th)
      while g:weight(NODE[gh]) > 0.01 or t:weight(NODE[th]) > 0.01 do bt.yield() end
      return true
    end,
    stop = function() g:reach_for(nil); t:reach_for(nil); return true end,
  }
end

--- Takes a prop from another actor, hand to hand (the same node as
-- `from:give(prop, me)`).
function Actor:take(prop, from) return from:give(prop, self) end

-- ---- formations --------------------------------------------------------------

local function point_of(t)
  t = target_of(t)
  if type(t) == "userdata" then local x, y, z = t:position(); return { x, y, z } end
  return t
end

--- Where each of `actors` stands to talk around `centre`: two stand
-- `spacing` apart (default 1.2 m) on either side of it; three or more on a
-- circle whose neighbours are `spacing` apart (an F-formation). Each keeps
-- the side it comes from (slots in the order of their angles round the
-- centre, turned to move everyone least). Returns { {x, y, z, heading}, ... }
-- in the actors' order, each heading facing the centre.
function actor.formation_slots(actors, centre, spacing)
  local n, c = #actors, point_of(centre)
  spacing = spacing or 1.2
  local r = n == 2 and spacing / 2 or spacing / (2 * math.sin(math.pi / n))
  local order = {}
  for i, a in ipairs(actors) do
    local x, _, z = a.character:position()
    order[i] = { i = i, angle = math.atan(x - c[1], z - c[3]) }
  end
  table.sort(order, function(p, q) return p.angle < q.angle end)
  local sx, sy = 0, 0 -- circular mean of each one's offset from its evenly spaced slot
  for k, o in ipairs(order) do
    local d = o.angle - (k - 1) * 2 * math.pi / n
    sx, sy = sx + math.cos(d), sy + math.sin(d)
  end
  local start = math.atan(sy, sx)
  local slots = {}
  for k, o in ipairs(order) do
    local a = start + (k - 1) * 2 * math.pi / n
    local x, z = c[1] + r * math.sin(a), c[3] + r * math.cos(a)
    slots[o.i] = { x, c[2] or 0, z, heading = math.atan(c[1] - x, c[3] - z) }
  end
  return slots
end

--- A node that puts `actors` in a formation for talk around `centre` (a
-- point, an actor, or a function giving one; see formation_slots) and turns
-- each to face the centre: two face each other. Success when all are there.
function actor.formation(actors, centre, options)
  options = options or {}
  local slots
  local function slot(i) return function() return slots[i] end end
  local places = {}
  for i, a in ipairs(actors) do
    places[i] = bt.sequence {
      a:go_to(slot(i)),
      a:step_to(slot(i), { heading = function() return slots[i].heading end, hold = true }),
      a:face(function() return slots[i].heading end),
    }
  end
  return bt.sequence {
    bt.leaf(function() slots = actor.formation_slots(actors, centre, options.spacing); return true end),
    bt.parallel(places),
  }
end

--- Two actors face each other `spacing` apart (default 1.2 m), around the
-- point between them (or `centre`).
function Actor:face_each_other(other, centre, options)
  local me = self
  return actor.formation({ me, other }, centre or function()
    local x, y, z = me.character:position()
    local ox, _, oz = other.character:position()
    return { (x + ox) / 2, y, (z + oz) / 2 }
  end, options)
end

-- Every leaf an actor makes says whose it is (snapshots, the overlay, the
-- DOT export show "gesture wave (ann)"); node paths stay as they were.
for k, f in pairs(Actor) do
  if type(f) == "function" and not k:match("^__") then
    Actor[k] = function(self, ...)
      local n = f(self, ...)
      if type(n) == "table" and n.kind == "leaf" and n.who == nil then n.who = self.name end
      return n
    end
  end
end

return actor
