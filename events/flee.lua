-- events/flee.lua: someone runs away from someone (or somewhere) until far
-- enough. The threat is a parameter, not a role: running from a person does
-- not take that person from what they are doing.
--
--   director:start(flee, { kid }, { from = carl, far = 20 })
local event = require "adapt.event"

return event {
  name = "flee", roles = { "runaway" }, priority = 0.9,
  params = { from = false, far = 20, gait = "run" },
  tree = function(runaway, p)
    return runaway:flee(p.from, { until_distance = p.far, gait = p.gait })
  end,
}
