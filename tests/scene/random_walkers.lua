-- A scene whose layout depends on the world's seed: used by the determinism
-- test (same seed, same trace; other seed, other trace).
local adapt = require "adapt"
local world = adapt.world{ scene = "plaza", seed = 11 }
for i = 1, 4 do
  local walker = world:spawn{
    name = "walker" .. i,
    at = { world:random() * 8 - 4, 0, world:random() * 8 - 4 },
    heading = world:random() * 2 * math.pi,
  }
  walker:play(world:random(2) == 1 and "walk" or "idle")
end
world:run{ seconds = 1 }
