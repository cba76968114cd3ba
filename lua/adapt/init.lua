--- The `adapt` module: worlds, characters, and (as they land) behavior.
-- The C core lives in `adapt.core`; this file is the Lua face of it.
-- @module adapt
local core = require "adapt.core"
local reload = require "adapt.reload" -- first, so it sees every module the scene requires

local adapt = {}

adapt.version = core.version

--- Creates a world.
-- @param desc table: `dt` (seconds per step, default 1/60), `seed` (integer),
--   `scene` (environment asset name or path), `assets` (extra asset folders)
-- @return World, or nil and a message (a missing or malformed scene)
function adapt.world(desc)
  local world, why = core.world(desc or {})
  if not world then return nil, why end
  world:on_step(function() reload.poll() end) -- changed modules reload between steps
  return world
end

--- Reloads module `name` now (nil: every module whose file changed); true
-- (or a count), or nil and the error when the file fails (the old version stays).
function adapt.reload(name)
  if name then return reload.module(name) end
  return reload.changed()
end

--- The instruction budget of each call the runtime makes into Lua (on_step
-- callbacks, event handlers, Lua choreographers and filters, console lines;
-- a behavior tick runs inside on_step): past it, "budget exceeded in ..."
-- is raised in that call and the scene goes on. Sets it when given (<= 0:
-- none); returns it. Default 50 million (adapt run --lua-budget).
adapt.lua_budget = core.lua_budget
--- The last 32 errors contained in calls into Lua (on_step callbacks, event
-- handlers, console lines...): { {what =, message =}, ... }, oldest first.
adapt.contained = core.contained

--- Seconds of wall time (monotonic), for measuring.
adapt.wall_clock = core.wall_clock

--- The last reload's outcome: { error = message or nil, reloads = n, last = name }
adapt.reload_status = reload.status

--- Folders searched for named assets, in order.
function adapt.asset_dirs()
  return core.asset_dirs()
end

--- Degrees to radians (headings are radians everywhere).
function adapt.degrees(d)
  return d * math.pi / 180
end

--- Behavior: actors (blocking leaves over a character), events and the scheduler.
local actor = require "adapt.actor"
local behavior = require "adapt.behavior"
adapt.actor = actor.new
adapt.event = behavior.event
adapt.scheduler = behavior.scheduler
adapt.command = behavior.command -- fires every scheduler's triggers with command = name
adapt.bt = require "adapt.bt"
local objects = require "adapt.objects"
adapt.smart_object = objects.smart_object
adapt.chair = objects.chair
adapt.theater = objects.theater
adapt.interest = objects.interest -- an object of interest (c:visible lists those it sees)
--- BML blocks on characters (c:bml(xml)), their lexicon and feedback.
adapt.bml = require "adapt.bml"

return adapt
