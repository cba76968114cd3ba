-- Full-body recordings stand on the ground: a `recording` node over every
-- joint puts the feet on the floor (not a hip height above it) for each CMU
-- file shipped under ../shared: within 2 cm on the first frame and at the
-- feet's lowest moments (the 10th percentile of the lowest foot over 20 s:
-- jumps and spins leave the ground in between).
local adapt = require "adapt"

local FEET = { "toes_l", "toes_r", "foot_l", "foot_r" }

describe("full-body recordings", function()
  for _, file in ipairs { "01_01", "131_01", "131_03", "pirouette" } do
    it("keep the feet on the ground: " .. file, function()
      local world = adapt.world{}
      local still = world:spawn{ name = "still", at = { 5, 0, 0 }, graph = { output = "c", nodes = { { name = "c", choreographer = "clip_player" } } } }
      local rest = {}
      for _, j in ipairs(FEET) do rest[j] = select(2, still:joint_position(j)) end
      local performer = assert(world:spawn{ name = "performer", graph = { output = "rec", nodes = { { name = "rec", choreographer = "recording",
        params = { file = "../shared/thirdparty/bvh-cmu/" .. file .. ".bvh", loop = false }, shadow = { all = true } } } } })
      -- the lowest foot, as a height above (or below) where it stands at rest
      local function lowest()
        local low = math.huge
        for _, j in ipairs(FEET) do low = math.min(low, select(2, performer:joint_position(j)) - rest[j]) end
        return low
      end
      local first, lows = lowest(), {}
      for _ = 1, 60 * 20 do
        world:step()
        lows[#lows + 1] = lowest()
      end
      table.sort(lows)
      local p10 = lows[#lows // 10]
      print(("recording %s: lowest foot %.1f cm on the first frame, %.1f cm at the 10th percentile (hips at %.2f m)")
        :format(file, first * 100, p10 * 100, select(2, performer:joint_position("hips"))))
      assert.is_true(math.abs(first) <= 0.02, ("first frame: %.3f m"):format(first))
      assert.is_true(math.abs(p10) <= 0.02, ("10th percentile: %.3f m"):format(p10))
    end)
  end
end)
