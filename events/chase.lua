-- events/chase.lua: a group runs after someone, each heading for where the
-- runaway is going. It ends when one of them has caught up, and fails when
-- the runaway gets too far ahead of all of them. The runaway is a parameter,
-- not a role (it is busy running away). `chase[n]` is the event for n chasers:
--
--   director:start(chase[2], { carl, dana }, { runaway = kid, give_up = 12 })
local bt = require "adapt.bt"
local event = require "adapt.event"

local function chase_of(size)
  local roles = {}
  for i = 1, size do roles[i] = "chaser" .. i end
  return event {
    name = ("chase by %d"):format(size), roles = roles, priority = 0.9,
    params = { runaway = false, give_up = 12, timeout = 20, gait = "run" },
    tree = function(...)
      local cast = { ... }
      local p = cast[size + 1]
      local runaway = p.runaway
      local look, after = {}, {}
      for i = 1, size do
        look[i] = cast[i]:face(runaway) -- first they see who it was
        after[i] = cast[i]:pursue(runaway, { gait = p.gait, give_up = p.give_up, timeout = p.timeout })
      end
      -- the first to finish decides: one caught up, or (all having failed) it got away
      return bt.sequence {
        bt.parallel(look),
        bt.selector { bt.race(after), bt.fail(bt.leaf(function() p.escaped = true end)) },
      }
    end,
  }
end

return setmetatable({}, { __index = function(made, size)
  if type(size) ~= "number" or size < 1 or size % 1 ~= 0 then error("chase[n]: n is a number of chasers, 1 or more", 2) end
  made[size] = chase_of(size)
  return made[size]
end })
