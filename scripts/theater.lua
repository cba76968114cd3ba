-- scripts/theater.lua: eight people come into a small theater of six chairs.
-- Each looks for a free chair, nearest first (events/sit_in_free_chair.lua);
-- six sit down, and the two who find every chair taken say so and stay.
local adapt = require "adapt"
local sit_in_free_chair = require "events.sit_in_free_chair"

local world = adapt.world{ scene = "plaza", seed = 2 }
world:use_local_navigation()
local chairs = adapt.theater{ at = { -1.2, 0, 2 }, rows = 2, seats = 3, heading = adapt.degrees(180), world = world }

local director = adapt.scheduler(world)
local visits = {}
for i = 1, 8 do
  local person = world:spawn{ name = "guest" .. i, at = { -5 + 1.4 * i, 0, -3 - (i % 2) } }
  visits[i] = { who = person, run = director:start(sit_in_free_chair, { person }, { chairs }) }
end

local told = {}
world:on_step(function()
  for _, v in ipairs(visits) do
    local state = v.run.state
    if (state == "success" or state == "failure") and not told[v] then
      told[v] = true
      local why = adapt.actor(v.who).why
      print(("%5.1f s  %s: %s"):format(world:time(), v.who.name,
        state == "success" and "seated" or ("no seat (" .. tostring(why) .. ")")))
    end
  end
end)

world:run{ seconds = 25 }
