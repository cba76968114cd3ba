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
  return false
end

-- The character behind an actor or a character; points pass through; a
-- function is asked for the target when the leaf starts.
local function target_of(t)
  if type(t) == "function" then t = t() end
  if getmetatable(t) == Actor then return t.character end
  return t
end

--- Walks to a point or an actor (stopping 1 m short); success on arrival.
function Actor:go_to(target)
  local c = self.character
  return bt.leaf {
    name = "go_to",
    run = function()
      c:set_velocity(nil) -- let go of a step_to hold
      c:face(nil)         -- and face the way it walks
      local ok, why = c:go_to(target_of(target))
      if not ok then return failed(self, why) end
      while true do
        local status, reason = c:nav_status()
        if status == "arrived" then return true end
        if status == "failed" or status == "idle" then return failed(self, reason or ("'" .. c.name .. "' stopped before arriving")) end
        bt.yield()
      end
    end,
    stop = function() c:stop_moving(); return true end,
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
      local started, last = now(c), now(c)
      while true do
        local x, y, z = c:position()
        local px, pz
        if type(t) == "userdata" then px, _, pz = t:position() else px, pz = t[1], t[3] end
        local dx, dz = px - x, pz - z
        local d = math.sqrt(dx * dx + dz * dz)
        if d < 0.01 then
          c:set_position{ px, y, pz }
          c:set_velocity(hold and { 0, 0, 0 } or nil)
          if not hold then c:face(nil) end
          return true
        end
        -- slow down so the next tick does not overshoot (ticks are 1/30 s apart)
        local tick = math.max(now(c) - last, 1 / 30)
        local v = math.min(speed, d / tick)
        c:set_velocity{ dx / d * v, 0, dz / d * v }
        last = now(c)
        if now(c) - started > 10 then
          c:set_velocity(nil)
          return failed(self, ("step_to: still %.2f m away after 10 s"):format(d))
        end
        bt.yield()
      end
    end,
    stop = function() c:set_velocity(nil); c:face(nil); return true end,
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

--- Reaches for a point or an actor's head; success when the hand is there,
-- failure after `seconds` (default 3) without getting there.
function Actor:reach_for(target, seconds)
  local c = self.character
  return bt.leaf {
    name = "reach_for",
    run = function()
      local ok, why = c:reach_for(target_of(target))
      if not ok then return failed(self, why) end
      local started = now(c)
      while true do
        bt.yield()
        if c:body().reached then return true end
        if now(c) - started > (seconds or 3) then
          return failed(self, ("reach_for: %.2f m short after %g s"):format(c:body().reach_error, seconds or 3))
        end
      end
    end,
    stop = fading(c, "reach", function() c:reach_for(nil) end),
  }
end

--- Plays an upper-body gesture once; success when it has finished.
function Actor:gesture(name)
  local c = self.character
  return bt.leaf {
    name = "gesture " .. tostring(name),
    run = function()
      local ok, why = c:gesture(name)
      if not ok then return failed(self, why) end
      local started, length = now(c), c:clip_duration(name) or 5
      local seen = false
      while true do
        bt.yield()
        local playing = c:flag("is_gesturing") > 0.5
        if playing then seen = true elseif seen then return true end
        if now(c) - started > length + 1 then return true end
      end
    end,
    stop = function()
      c:gesture(nil)
      return c:flag("is_gesturing") < 0.5
    end,
  }
end

--- Sits down where it stands; success once fully seated. Terminated, it stands up.
function Actor:sit_down()
  local c = self.character
  return bt.leaf {
    name = "sit_down",
    run = function()
      local ok, why = c:sit_down()
      if not ok then return failed(self, why) end
      while c:flag("is_seated") < 0.5 do bt.yield() end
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
      while c:flag("is_sitting") > 0.5 do bt.yield() end
      return true
    end,
  }
end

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

return actor
