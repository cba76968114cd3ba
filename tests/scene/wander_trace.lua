-- One wanderer with a traced personal tree: the JSON trace carries its node statuses.
local adapt = require "adapt"
local world = adapt.world{ seed = 1 }
world:use_local_navigation()
local director = adapt.scheduler(world, { trace = true })
director:set_personal(world:spawn{ name = "w" }, require "events.wander")
world:run{ seconds = 1 }
