-- A scene that asks for a model that does not exist: exit status 2.
local adapt = require "adapt"
local world = adapt.world{}
world:spawn{ name = "ghost", model = "no_such_model" }
