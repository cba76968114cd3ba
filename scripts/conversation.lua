-- scripts/conversation.lua: two people meet in the plaza and talk
-- (events/conversation.lua, the paper's Figure 7), while a third wanders.
local adapt = require "adapt"
local here = debug.getinfo(1, "S").source:match("^@(.*)/scripts/[^/]*$") or "."
package.path = here .. "/?.lua;" .. package.path
local conversation = require "events.conversation"
local wander = require "events.wander"

local world = adapt.world{ scene = "plaza", seed = 1 }
world:use_local_navigation()

local alice = world:spawn{ name = "alice", at = { -4, 0, 2 }, heading = adapt.degrees(90) }
local bob = world:spawn{ name = "bob", at = { 4, 0, -1 }, heading = adapt.degrees(-90) }
local carl = world:spawn{ name = "carl", at = { 0, 0, -5 } }

local director = adapt.scheduler(world)
director:set_personal(carl, wander)
local talk = director:start(conversation, { alice, bob }, { { 0, 0, 1 } })

local last = nil
world:on_step(function()
  if talk.state ~= last then
    print(("%.2f s  conversation: %s"):format(world:time(), talk.state))
    last = talk.state
  end
end)

world:run{ seconds = 20 }
