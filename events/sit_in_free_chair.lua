-- events/sit_in_free_chair.lua: look for a free chair, nearest first, and
-- sit in it. A chair someone else has reserved or taken is skipped; with no
-- free chair left the event fails, and says so.
local bt = require "adapt.bt"
local event = require "adapt.event"

return event {
  name = "sit in a free chair", roles = { "who" }, priority = 0.4,
  tree = function(who, chairs)
    local x, _, z = who.character:position()
    local function distance(chair) return (chair.at[1] - x) ^ 2 + (chair.at[3] - z) ^ 2 end
    local nearest_first = {}
    for i, chair in ipairs(chairs) do nearest_first[i] = chair end
    table.sort(nearest_first, function(a, b) return distance(a) < distance(b) end)
    local tries = {}
    for i, chair in ipairs(nearest_first) do tries[i] = chair:use("sit", who) end
    tries[#tries + 1] = bt.fail(bt.leaf(function() who.why = "every chair is taken" end))
    return bt.selector(tries)
  end,
}
