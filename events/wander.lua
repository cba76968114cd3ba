-- events/wander.lua: a personal tree. Walk three metres in a random
-- direction, look around for a moment, and do it again, for ever.
local bt = require "adapt.bt"

return function(me)
  -- a place dx, dz metres from wherever the wanderer stands when it sets off
  local function from_here(dx, dz)
    return function()
      local x, y, z = me.character:position()
      return { x + dx, y, z + dz }
    end
  end
  return bt.loop(bt.sequence {
    bt.random { me:go_to(from_here(3, 0)), me:go_to(from_here(-3, 0)),
                me:go_to(from_here(0, 3)), me:go_to(from_here(0, -3)) },
    bt.wait(1.5),
  })
end
