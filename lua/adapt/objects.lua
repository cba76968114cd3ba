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
-- faces), affordances ({ name = function(object, actor) -> node }).
function objects.smart_object(def)
  if type(def) ~= "table" or type(def.name) ~= "string" then error("adapt.smart_object: give a table with a name", 2) end
  if type(def.affordances) ~= "table" then error("adapt.smart_object '" .. def.name .. "': affordances must be a table of functions", 2) end
  for k, f in pairs(def.affordances) do
    if type(f) ~= "function" then error(("adapt.smart_object '%s': affordance '%s' is not a function"):format(def.name, tostring(k)), 2) end
  end
  local at = def.at or { 0, 0, 0 }
  return setmetatable({ name = def.name, at = { at[1], at[2] or 0, at[3] }, heading = def.heading or 0,
                        affordances = def.affordances, occupant = nil, reserved_by = nil }, Object)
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
      runner = bt.runner(tree, { name = object.name .. ":" .. name, clock = function() return actor.character:clock() end })
      while true do
        local s = runner:tick()
        if runner.error then error(runner.error, 0) end
        if s ~= "running" then runner = nil; return s == "success" end
        bt.yield()
      end
    end,
    stop = function() return not runner or runner:terminate() end,
  }
end

-- ---- chairs and theaters --------------------------------------------------

--- A chair with the paper's "sit" affordance (Figure 8: reserve it, go to
-- the sit point, face away from the back, sit down; the reservation is
-- given back on failure) and "stand". def: name, at, heading.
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
            who:go_to(self:front(0)),
            who:face(self:front(2)),
            who:sit_down(),
            bt.leaf(function() self.occupant, self.reserved_by = who, nil end),
          },
          bt.fail(bt.leaf(function() if self.occupant ~= who then self:release(who) end end)),
        }
      end,
      stand = function(self, who)
        return bt.sequence {
          bt.condition(function() return self.occupant == who end),
          who:stand_up(),
          bt.leaf(function() self:release(who) end),
        }
      end,
    },
  }
  return chair
end

--- Rows of chairs facing +Z from `at` (the back-left seat): rows, seats,
-- spacing (metres between seats, default 1.2) and row_gap (default 1.5).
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
        heading = def.heading or 0,
      }
    end
  end
  return chairs
end

return objects
