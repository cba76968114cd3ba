-- events/conversation.lua: the paper's Figure 7.
-- Two actors meet at a place. Both walk there; then, while each looks at the
-- other, they take turns at random gestures, six times.
local bt = require "adapt.bt"
local event = require "adapt.event"

return event {
  name = "conversation", roles = { "a1", "a2" }, priority = 0.5,
  tree = function(a1, a2, meeting_point)
    return bt.sequence {
      bt.parallel { a1:go_to(meeting_point), a2:go_to(meeting_point) },
      bt.race {
        a1:gaze_at(a2), a2:gaze_at(a1),
        bt.loop(6, bt.random { a1:gesture "G1", a1:gesture "G2",
                               a2:gesture "G1", a2:gesture "G2" }),
      },
    }
  end,
}
