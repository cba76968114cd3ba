-- events/conversation.lua: the paper's Figure 7.
-- Two actors meet at a place: they walk there and stand facing each other,
-- a little over a metre apart; then, while each looks at the other, they
-- take turns at random gestures, six times.
local bt = require "adapt.bt"
local event = require "adapt.event"
local actor = require "adapt.actor"

return event {
  name = "conversation", roles = { "a1", "a2" }, priority = 0.5,
  tree = function(a1, a2, meeting_point)
    return bt.sequence {
      actor.formation({ a1, a2 }, meeting_point),
      bt.race {
        a1:gaze_at(a2), a2:gaze_at(a1),
        bt.loop(6, bt.random { a1:gesture "G1", a1:gesture "G2",
                               a2:gesture "G1", a2:gesture "G2" }),
      },
    }
  end,
}
