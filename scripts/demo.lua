-- scripts/demo.lua: the default scene.
-- A few built-in humanoids on the plaza: two walk across it, two stand idle.
local adapt = require "adapt"

local world = adapt.world{ scene = "plaza", seed = 1 }

local walkers = {
  world:spawn{ name = "ada",   at = { -3, 0, -4 }, heading = adapt.degrees(20) },
  world:spawn{ name = "boris", at = {  3, 0, -5 }, heading = adapt.degrees(-15) },
}
for _, walker in ipairs(walkers) do walker:play "walk" end

local anna = world:spawn{ name = "anna", at = { -1.2, 0, 1.5 }, heading = adapt.degrees(140) }
local carl = world:spawn{ name = "carl", at = {  0.6, 0, 2.0 }, heading = adapt.degrees(-120) }
anna:play "idle"
carl:play "idle_look"

-- walkers that reach the edge of the plaza turn around
world:on_step(function()
  for _, walker in ipairs(walkers) do
    local x, _, z = walker:position()
    if math.abs(x) > 10 or math.abs(z) > 10 then
      walker:set_heading(walker:heading() + math.pi)
      walker:set_position{ x * 0.98, 0, z * 0.98 }
    end
  end
end)

world:run{ seconds = 5 }
