--- Event definitions: what a multi-character event is, as data, apart from
-- the scheduler that runs them (adapt.behavior). An event file reads:
--
--   local bt = require "adapt.bt"
--   local event = require "adapt.event"
--   return event { name = "conversation", roles = { "a1", "a2" }, priority = 0.5,
--                  tree = function(a1, a2, place) return bt.sequence { ... } end }
--
-- The modules depend one way: adapt.bt (trees) <- adapt.actor (leaves over a
-- character) <- adapt.event (definitions) <- adapt.behavior (the scheduler,
-- triggers) <- adapt.objects; adapt.bt knows none of the others.
-- @module adapt.event

local Event = {}
Event.__index = Event

--- Defines an event: name, roles (a list of role names), priority (> 0),
-- tree (a function of one actor per role, then the event's parameters),
-- params (optional: the parameters it takes by name, with their defaults;
-- the tree then gets one table of them, which is also the blackboard all
-- roles read and write), on_preempt (what a higher-priority event taking one
-- of its cast does to it: "terminate", the default; "resume": it is
-- suspended, its running leaves stopped, and goes on where it was once the
-- interruption ends; "requeue": it ends, and starts afresh when its cast is
-- free again), on_reload ("restart" or "finish").
local function event(def)
  if type(def) ~= "table" then error("adapt.event: give a table { name, roles, priority, tree }", 2) end
  if type(def.name) ~= "string" or def.name == "" then error("adapt.event: a name is needed", 2) end
  if type(def.roles) ~= "table" or #def.roles == 0 then error("adapt.event '" .. def.name .. "': roles must list at least one role", 2) end
  local priority = def.priority or 1
  if type(priority) ~= "number" or priority <= 0 then
    error("adapt.event '" .. def.name .. "': the priority must be a number above 0 (personal trees have 0)", 2)
  end
  if type(def.tree) ~= "function" then error("adapt.event '" .. def.name .. "': tree must be a function of the roles", 2) end
  if def.on_reload ~= nil and def.on_reload ~= "restart" and def.on_reload ~= "finish" then
    error("adapt.event '" .. def.name .. "': on_reload is \"restart\" (the default) or \"finish\"", 2)
  end
  if def.on_preempt ~= nil and def.on_preempt ~= "terminate" and def.on_preempt ~= "resume" and def.on_preempt ~= "requeue" then
    error("adapt.event '" .. def.name .. "': on_preempt is \"terminate\" (the default), \"resume\" or \"requeue\"", 2)
  end
  if def.params ~= nil and type(def.params) ~= "table" then error("adapt.event '" .. def.name .. "': params must be a table of names and defaults", 2) end
  return setmetatable({ name = def.name, roles = def.roles, priority = priority, tree = def.tree, on_reload = def.on_reload,
                        on_preempt = def.on_preempt or "terminate", params = def.params }, Event)
end


return setmetatable({ metatable = Event }, { __call = function(_, def) return event(def) end })
