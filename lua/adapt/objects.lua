--- Smart objects (DESIGN section 5): things in the world that know how they
-- are used. Each affordance is written like a tree (a function of the object
-- and the actor that returns a node); `object:use(name, actor)` is the node a
-- calling tree runs, and while it runs the caller's ticks go to the object's
-- tree. Objects keep readable state: who occupies them, who reserved them.
--
--   local chair = adapt.chair{ name = "seat 1", at = { 2, 0, 3 }, heading = adapt.degrees(180) }
--   bt.sequence{ chair:use("sit", me), bt.wait(10), chair:use("stand", me) }
-- @module adapt.objects
local bt = require "adapt.bt"

local objects = {}

local Object = {}
Object.__index = Object

--- A smart object: name, at (a point), heading (radians: the way a user
-- faces), affordances ({ name = function(object, actor) -> node }), and
-- optionally obstacle (a size { width, height, depth }, or true) with world:
-- navigation then goes round it (see Object:block).
-- Every smart object by name (weak: a scene's objects live while it does).
local named = setmetatable({}, { __mode = "v" })

--- The smart object called name (the newest of that name), or nil.
function objects.named(name) return named[name] end

function objects.smart_object(def)
  if type(def) ~= "table" or type(def.name) ~= "string" then error("adapt.smart_object: give a table with a name", 2) end
  if type(def.affordances) ~= "table" then error("adapt.smart_object '" .. def.name .. "': affordances must be a table of functions", 2) end
  for k, f in pairs(def.affordances) do
    if type(f) ~= "function" then error(("adapt.smart_object '%s': affordance '%s' is not a function"):format(def.name, tostring(k)), 2) end
  end
  local at = def.at or { 0, 0, 0 }
  local object = setmetatable({ name = def.name, at = { at[1], at[2] or 0, at[3] }, heading = def.heading or 0,
                                affordances = def.affordances, occupant = nil, reserved_by = nil }, Object)
  if def.obstacle then object:block(def.world, def.obstacle) end
  named[def.name] = object
  return object
end

--- Makes the object an obstacle for navigation in `world` (when it has
-- navigation): a box of `size` = { width, height, depth } metres (default
-- 0.5 cube) centred on `at`, turned by its heading. Returns the obstacle, or
-- nil and why.
function Object:block(world, size)
  if not world or not world:navigation() then return nil, "the world has no navigation (yet)" end
  size = type(size) == "table" and size or { 0.5, 0.5, 0.5 }
  local w, h, d = size[1] or 0.5, size[2] or 0.5, size[3] or 0.5
  local id, why = world:add_obstacle{ box = { { self.at[1], self.at[2] + h / 2, self.at[3] }, { w / 2, h / 2, d / 2 }, self.heading } }
  self.obstacle = id
  return id, why
end

function Object:__tostring()
  return ("SmartObject(%s%s%s)"):format(self.name, self.occupant and (", occupied by " .. self.occupant.name) or "",
                                       self.reserved_by and (", reserved by " .. self.reserved_by.name) or "")
end

--- Free for this actor: nobody in it, and not reserved by someone else.
function Object:is_free(actor)
  return self.occupant == nil and (self.reserved_by == nil or self.reserved_by == actor)
end

--- Reserves the object; false and a reason when someone else has it.
function Object:reserve(actor)
  if not self:is_free(actor) then
    local who = self.occupant or self.reserved_by
    return false, ("'%s' is taken by '%s'"):format(self.name, who.name)
  end
  self.reserved_by = actor
  return true
end

function Object:release(actor)
  if self.reserved_by == actor then self.reserved_by = nil end
  if self.occupant == actor then self.occupant = nil end
end

--- A point `distance` metres in front of the object (where a user stands).
function Object:front(distance)
  local d = distance or 0
  return { self.at[1] + d * math.sin(self.heading), self.at[2], self.at[3] + d * math.cos(self.heading) }
end

--- The node that runs affordance `name` for `actor`: the object's own tree,
-- ticked in the caller's place; termination passes through to it.
function Object:use(name, actor)
  local make = self.affordances[name]
  if not make then
    local have = {}
    for k in pairs(self.affordances) do have[#have + 1] = k end
    table.sort(have)
    error(("'%s' has no affordance '%s' (it has: %s)"):format(self.name, tostring(name), table.concat(have, ", ")), 2)
  end
  local object = self
  local runner
  return bt.leaf {
    name = object.name .. ":" .. name,
    run = function()
      local ok, tree = pcall(make, object, actor)
      if not ok then error(tree, 0) end
      local c = actor.character -- its clock and its world's seeded random numbers (not math.random: runs repeat)
      runner = bt.runner(tree, { name = object.name .. ":" .. name, clock = function() return c:clock() end,
                                 random = function() return c.world:random() end })
      while true do
        local s = runner:tick()
        if runner.error then error(runner.error, 0) end
        if s ~= "running" then runner = nil; return s == "success" end
        bt.yield()
      end
    end,
    stop = function()
      if runner and not runner:terminate() then return false end
      runner = nil
      if object.reserved_by == actor then object.reserved_by = nil end -- called off before it got there
      return true
    end,
  }
end

--- Draws the object as marker lines in the world (a cross on the ground,
-- unless the object has its own shape).
function Object:draw(world)
  if self.shape then return self.shape(self, world) end
  local x, y, z = self.at[1], self.at[2], self.at[3]
  world:draw_line({ x - 0.2, y + 0.01, z }, { x + 0.2, y + 0.01, z }, { 0.9, 0.6, 0.1 })
  world:draw_line({ x, y + 0.01, z - 0.2 }, { x, y + 0.01, z + 0.2 }, { 0.9, 0.6, 0.1 })
end

-- A chair's outline: the seat centred on `at`, legs, and the back behind
-- the sitter.
local function chair_shape(self, world)
  local s, c = math.sin(self.heading), math.cos(self.heading)
  local function at(dx, dy, dz) -- dx right, dz forward, from the seat's centre on the floor
    return { self.at[1] + dx * c + dz * s, self.at[2] + dy, self.at[3] - dx * s + dz * c }
  end
  local colour, h, r = { 0.55, 0.35, 0.2 }, self.seat_height, self.half_size
  local corners = { { -r, -r }, { r, -r }, { r, r }, { -r, r } }
  for i, p in ipairs(corners) do
    local q = corners[i % 4 + 1]
    world:draw_line(at(p[1], h, p[2]), at(q[1], h, q[2]), colour)  -- the seat
    world:draw_line(at(p[1], 0, p[2]), at(p[1], h, p[2]), colour)  -- a leg
  end
  world:draw_line(at(-r, h, -r), at(-r, h + 0.5, -r), colour)         -- the back
  world:draw_line(at(r, h, -r), at(r, h + 0.5, -r), colour)
  world:draw_line(at(-r, h + 0.5, -r), at(r, h + 0.5, -r), colour)
  world:draw_line(at(-r, h + 0.3, -r), at(r, h + 0.3, -r), colour)
end

-- ---- chairs and theaters --------------------------------------------------

-- How far behind its feet a character's hips land when it sits (from its
-- sitting clip; 0.32 m for the built-in humanoid).
local function seat_back(who)
  local back = who.character:seat_offset()
  return back or 0.32
end

--- The point in front of a chair where `who` stands so that, sitting, its
-- hips land on the seat's centre.
function Object:sit_point(who) return self:front(seat_back(who)) end
--- Where `who` walks to first: clear in front of the chair, facing it.
function Object:approach_point(who) return self:front(seat_back(who) + self.clearance) end

--- A chair with the paper's "sit" affordance (Figure 8) and "stand". def:
-- name, at (the centre of the seat, on the floor), heading (radians: the
-- way a sitter faces), seat_height (0.45 m), size (0.44 m square),
-- world (to draw it in; when the world has navigation, the chair becomes an
-- obstacle there, its approach point left walkable).
--
-- sit: reserve it; walk to the approach point in front (navigation goes
-- round the chair from whichever side one comes); turn to face the way the
-- chair faces; step back onto the sit point; sit down (the hips land on the
-- seat); the reservation is given back on failure. stand: stand up and step
-- forward to the approach point.
function objects.chair(def)
  def = def or {}
  local chair
  chair = objects.smart_object {
    name = def.name or "chair", at = def.at, heading = def.heading,
    affordances = {
      sit = function(self, who)
        return bt.selector {
          bt.sequence {
            bt.leaf(function()
              local ok, why = self:reserve(who)
              if not ok then who.why = why end
              return ok
            end),
            who:go_to(function() return self:approach_point(who) end),
            who:face(self.heading),
            who:step_to(function() return self:sit_point(who) end, { hold = true, speed = 0.5, heading = self.heading }),
            who:sit_down(),
            bt.leaf(function() self.occupant, self.reserved_by = who, nil end),
          },
          bt.fail(bt.leaf(function()
            if self.occupant ~= who then
              self:release(who)
              who.character:set_velocity(nil) -- a hold from the last step lets go
            end
          end)),
        }
      end,
      stand = function(self, who)
        return bt.sequence {
          bt.condition(function() return self.occupant == who end),
          who:stand_up(),
          who:step_to(function() return self:approach_point(who) end, { speed = 0.5 }),
          bt.leaf(function() self:release(who) end),
        }
      end,
    },
  }
  chair.shape = chair_shape
  chair.seat_height = def.seat_height or 0.45
  chair.half_size = (def.size or 0.44) / 2
  chair.clearance = def.clearance or 0.45
  if def.world then
    chair:draw(def.world)
    chair:block(def.world, { 2 * chair.half_size, 1.0, 2 * chair.half_size })
  end
  return chair
end

--- Rows of chairs from `at` along +X (seats) and +Z (rows), facing `heading`
-- (default 0: +Z): rows, seats,
-- spacing (metres between seats, default 1.2) and row_gap (default 1.5);
-- world, when given, gets them drawn.
function objects.theater(def)
  def = def or {}
  local at, rows, seats = def.at or { 0, 0, 0 }, def.rows or 2, def.seats or 4
  local spacing, gap = def.spacing or 1.2, def.row_gap or 1.5
  local chairs = {}
  for r = 1, rows do
    for s = 1, seats do
      chairs[#chairs + 1] = objects.chair {
        name = ("row %d seat %d"):format(r, s),
        at = { at[1] + (s - 1) * spacing, at[2] or 0, at[3] + (r - 1) * gap },
        heading = def.heading or 0, world = def.world,
      }
    end
  end
  return chairs
end

-- ---- things worth looking at, and what a character sees ----------------------

-- Each world's objects of interest, held while the world lives (the
-- registry of names is weak: a scene need not keep them itself).
local interests = setmetatable({}, { __mode = "k" })

--- An object of interest: a named point in a world's scene characters
-- notice and look at (a fountain, a poster): a smart object with no
-- affordances whose `interest` is true; a marker is drawn. def: name, at, world.
function objects.interest(def)
  if type(def) ~= "table" or type(def.name) ~= "string" or type(def.at) ~= "table" or type(def.world) ~= "userdata" then
    error("adapt.interest: give { name =, at = {x, y, z}, world = }", 2)
  end
  local o = objects.smart_object { name = def.name, at = def.at, affordances = {} }
  o.interest, o.world = true, def.world
  interests[def.world] = interests[def.world] or {}
  table.insert(interests[def.world], o)
  do
    local x, y, z = o.at[1], o.at[2], o.at[3]
    def.world:draw_line({ x - 0.15, y, z }, { x + 0.15, y, z }, { 1, 0.85, 0.2 })
    def.world:draw_line({ x, y - 0.15, z }, { x, y + 0.15, z }, { 1, 0.85, 0.2 })
  end
  return o
end

--- What a character sees now (c:can_see on each): the other characters and
-- the objects of interest, nearest first. `filter`: nil (everything),
-- "characters", "objects", or a function(thing) -> boolean; options as
-- c:can_see takes ({ fov =, range = }).
function objects.visible(c, filter, options)
  if filter ~= nil and filter ~= "characters" and filter ~= "objects" and type(filter) ~= "function" then
    error("visible: filter is nil, \"characters\", \"objects\" or a function", 2)
  end
  local x, _, z = c:position()
  local seen = {}
  local function consider(thing, target, tx, tz)
    if type(filter) == "function" and not filter(thing) then return end
    if c:can_see(target, options) then seen[#seen + 1] = { thing = thing, d = (tx - x) ^ 2 + (tz - z) ^ 2 } end
  end
  if filter ~= "objects" then
    for _, o in ipairs(c.world:characters()) do
      if o ~= c then
        local ox, _, oz = o:position()
        consider(o, o, ox, oz)
      end
    end
  end
  if filter ~= "characters" then
    for _, o in ipairs(interests[c.world] or {}) do consider(o, o.at, o.at[1], o.at[3]) end -- in the order they were made
  end
  table.sort(seen, function(a, b) return a.d < b.d end)
  local out = {}
  for i, s in ipairs(seen) do out[i] = s.thing end
  return out
end

require("adapt.core").add_character_method("visible", objects.visible)

return objects
