-- events/go_to_theater.lua: a group goes to the theater together. Each
-- walks to the entrance, then looks for a free chair, nearest first, and
-- sits in it; whoever finds every chair taken stays standing and says so.
-- `go_to_theater[n]` is the event for n people:
--
--   director:start(go_to_theater[6], crowd, { chairs = chairs, entrance = { 0, 0, 8 } })
local bt = require "adapt.bt"
local event = require "adapt.event"

local function group_of(size)
  local roles = {}
  for i = 1, size do roles[i] = "spectator" .. i end
  return event {
    name = ("go to the theater (%d)"):format(size), roles = roles, priority = 0.4,
    params = { chairs = false, entrance = false, standing = false },
    tree = function(...)
      local people = { ... }
      local p = people[size + 1]
      p.standing = {}
      local each = {}
      for i = 1, size do
        local me = people[i]
        -- my place at the entrance, and the chairs nearest to it first
        local spot = { p.entrance[1] + (i - (size + 1) / 2) * 0.8, 0, p.entrance[3] }
        local order = {}
        for k, chair in ipairs(p.chairs) do order[k] = chair end
        local function away(chair) return (chair.at[1] - spot[1]) ^ 2 + (chair.at[3] - spot[3]) ^ 2 end
        table.sort(order, function(a, b) return away(a) < away(b) end)
        local tries = {}
        for k, chair in ipairs(order) do tries[k] = chair:use("sit", me) end
        each[i] = bt.sequence {
          me:go_to(spot),
          bt.selector {
            bt.selector(tries),
            bt.leaf(function() p.standing[#p.standing + 1] = me.name; me.why = "every chair is taken"; return true end),
          },
        }
      end
      return bt.parallel(each)
    end,
  }
end

return setmetatable({}, { __index = function(made, size)
  if type(size) ~= "number" or size < 1 or size % 1 ~= 0 then error("go_to_theater[n]: n is a number of people, 1 or more", 2) end
  made[size] = group_of(size)
  return made[size]
end })
