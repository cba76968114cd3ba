-- events/hand_over.lua: one person hands a prop to another. They stand
-- facing each other, close enough to reach, and the giver holds it out
-- until the taker's hand has it (Actor give: both hands meet first).
--
--   director:start(hand_over, { ben, ann }, { prop = phone })
local bt = require "adapt.bt"
local event = require "adapt.event"

return event {
  name = "hand over", roles = { "giver", "taker" }, priority = 0.7,
  params = { prop = false },
  tree = function(giver, taker, p)
    return bt.sequence {
      giver:face_each_other(taker, nil, { spacing = 0.9 }),
      giver:give(p.prop, taker),
    }
  end,
}
