-- A scene that fails on line 4: the CLI must print file:line and a traceback.
local adapt = require "adapt"
local world = adapt.world{}
local nobody = world:find("nobody"); print(nobody.name)
