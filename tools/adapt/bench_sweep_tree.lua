-- The full-fidelity sweep's personal tree (adapt bench fidelity, and bench
-- behavior's second row): in parallel, wander 4 m one way or another and
-- rest a second; a beat gesture and a second's rest; reach for a point in
-- front at chest height, 0.4 m (in reach) then 2.5 m (out of reach), then
-- let go, a second each.
local bt = require "adapt.bt"

return function(me)
  local c = me.character
  local function from_here(dx, dz)
    return function() local x, y, z = c:position(); return { x + dx, y, z + dz } end
  end
  local function ahead(distance) -- a point at chest height `distance` in front
    local x, y, z = c:position()
    local h = c:heading()
    return { x + distance * math.sin(h) - 0.2 * math.cos(h), y + 1.2, z + distance * math.cos(h) + 0.2 * math.sin(h) }
  end
  local function reach(target) return bt.leaf(function() c:reach_for(target and ahead(target) or nil); return true end) end
  return bt.parallel {
    bt.loop(bt.sequence {
      bt.random { me:go_to(from_here(4, 0)), me:go_to(from_here(-4, 0)), me:go_to(from_here(0, 4)), me:go_to(from_here(0, -4)) },
      bt.wait(1.0),
    }),
    bt.loop(bt.sequence { me:gesture "beat", bt.wait(1.0) }),
    bt.loop(bt.sequence { reach(0.4), bt.wait(1.0), reach(2.5), bt.wait(1.0), reach(nil), bt.wait(1.0) }),
  }
end
