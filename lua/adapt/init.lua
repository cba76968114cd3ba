--- The `adapt` module: worlds, characters, and (as they land) behavior.
-- The C core lives in `adapt.core`; this file is the Lua face of it.
-- @module adapt
local core = require "adapt.core"

local adapt = {}

adapt.version = core.version

--- Creates a world.
-- @param desc table: `dt` (seconds per step, default 1/60), `seed` (integer),
--   `scene` (environment asset name or path), `assets` (extra asset folders)
-- @return World
function adapt.world(desc)
  return core.world(desc or {})
end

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
adapt.bt = require "adapt.bt"
local objects = require "adapt.objects"
adapt.smart_object = objects.smart_object
adapt.chair = objects.chair
adapt.theater = objects.theater

return adapt
