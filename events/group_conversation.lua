-- events/group_conversation.lua: three or more people talk in a circle.
-- They gather round a place, each on a circle facing its centre (an
-- F-formation); then, turn by turn, one speaks (a gesture) while the others
-- look at the speaker. `group_conversation[n]` is the event for n people:
--
--   director:start(group_conversation[3], { ann, ben, cat }, { place, { turns = 8 } })
local bt = require "adapt.bt"
local event = require "adapt.event"
local actor = require "adapt.actor"

local function conversation_of(size)
  local roles = {}
  for i = 1, size do roles[i] = "talker" .. i end
  return event {
    name = ("conversation of %d"):format(size), roles = roles, priority = 0.5,
    on_preempt = "resume", -- interrupted, it goes on where it was (regrouping first)
    tree = function(...)
      local talkers = { ... }
      local place, options = talkers[size + 1], talkers[size + 2] or {}
      talkers[size + 1], talkers[size + 2] = nil, nil
      local speaker = talkers[1]

      -- a listener keeps looking at whoever speaks; the speaker at the last one
      local function listen(me)
        local last = speaker
        return bt.leaf {
          name = "listen",
          run = function()
            local looking
            while true do
              if speaker ~= me then last = speaker end
              if looking ~= last then me.character:gaze_at(last.character); looking = last end
              bt.yield()
            end
          end,
          stop = function()
            me.character:gaze_at(nil)
            return me.character:weight("gaze") < 0.01
          end,
        }
      end

      -- back in the circle before each turn (after an interruption they may be far)
      local radius = size == 2 and 0.6 or 1.2 / (2 * math.sin(math.pi / size))
      local function gathered()
        local c = type(place) == "function" and place() or place
        for _, t in ipairs(talkers) do
          local x, _, z = t.character:position()
          if (x - c[1]) ^ 2 + (z - c[3]) ^ 2 > (radius + 0.5) ^ 2 then return false end
        end
        return true
      end
      local regroup = bt.selector { bt.condition(gathered), actor.formation(talkers, place) }

      local function turn(me, gesture)
        return bt.sequence { regroup, bt.leaf(function() speaker = me; return true end), me:gesture(gesture) }
      end

      local turns, listeners = {}, {}
      for i, t in ipairs(talkers) do
        turns[#turns + 1] = turn(t, "G1")
        turns[#turns + 1] = turn(t, "G2")
        listeners[i] = listen(t)
      end
      listeners[#listeners + 1] = bt.loop(options.turns or 2 * size, bt.random(turns))
      return bt.sequence {
        actor.formation(talkers, place),
        bt.race(listeners),
      }
    end,
  }
end

return setmetatable({}, { __index = function(made, size)
  if type(size) ~= "number" or size < 2 or size % 1 ~= 0 then error("group_conversation[n]: n is a number of people, 2 or more", 2) end
  made[size] = conversation_of(size)
  return made[size]
end })
