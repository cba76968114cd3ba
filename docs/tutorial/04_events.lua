-- Chapter 4: events. (docs/tutorial/04_events.md)
local adapt = require "adapt"
local bt = adapt.bt

local world = adapt.world{ scene = "plaza", seed = 3 }
world:use_local_navigation()
local ann = world:spawn{ name = "ann", at = { -2, 0, 0 } }
local bob = world:spawn{ name = "bob", at = { 2, 0, 0 } }

-- an event: roles, a priority, parameters by name, a tree over the roles
local greeting = adapt.event {
  name = "greeting", roles = { "host", "guest" }, priority = 0.5,
  params = { place = { 0, 0, 2 } },
  tree = function(host, guest, p)
    return bt.sequence {
      host:face_each_other(guest, p.place),
      bt.race { host:gaze_at(guest), guest:gaze_at(host), host:gesture "wave" }, -- until the wave ends
    }
  end,
}

local director = adapt.scheduler(world)
director:set_personal(ann, require "events.wander")
local inst = director:start(greeting, { ann, bob }, { place = { 0, 0, 2.5 } })
local seen = {}
world:on_step(function() if seen[#seen] ~= inst.state then seen[#seen + 1] = inst.state end end)
world:run{ seconds = 12 }
print("the greeting went: " .. table.concat(seen, " -> "))
-- expect: the greeting went: waiting -> running -> success
