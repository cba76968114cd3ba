-- A scene that asks for a model that does not exist: spawn answers nil and a
-- message (an expected failure), the scene stops on it, and the host exits
-- with status 2 because what stopped it was a missing asset.
local adapt = require "adapt"
local world = adapt.world{}
assert(world:spawn{ name = "ghost", model = "no_such_model" })
