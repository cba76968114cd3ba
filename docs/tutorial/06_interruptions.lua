-- Chapter 6: interruptions, and failures you can see. (docs/tutorial/06_interruptions.md)
local adapt = require "adapt"
local bt = adapt.bt
local conversation = require "events.group_conversation"

local world = adapt.world{ scene = "plaza", seed = 5 }
world:use_local_navigation()
local ann = world:spawn{ name = "ann", at = { -1, 0, 0 } }
local bob = world:spawn{ name = "bob", at = { 1, 0, 0 } }
local director = adapt.scheduler(world)

-- a talk that can be interrupted and go on (group conversations resume)
local talk = director:start(conversation[2], { ann, bob }, { { 0, 0, 1 }, { turns = 6 } })

-- a phone rings for bob 4 s in: an urgent little event of his own
local phone = adapt.event { name = "phone", roles = { "who" }, priority = 0.9,
  tree = function(who) return bt.sequence { who:gesture "phone_at_ear", who:gesture "shrug" } end }
director:trigger{ event = phone, at = 4, cast = function() return { bob } end }

-- and a misspelt gesture: the event fails, and says where and why
local oops = adapt.event { name = "oops", roles = { "who" }, priority = 0.2,
  tree = function(who) return who:gesture "wavve" end }
local carl = world:spawn{ name = "carl", at = { 4, 0, 0 } }
local failed = director:start(oops, { carl })

world:run{ seconds = 30 }
print(("the talk: %s, resumed %d time(s)"):format(talk.state, talk.resumed or 0))
print(("oops: %s at %s"):format(failed.state, failed.failed_at))
-- expect: the talk: success, resumed 1 time(s)
-- expect: oops: failure at oops/gesture wavve
