-- Numbers from users that used to hang, overflow or crash: now a clear error
-- (misuse) or a sound answer.
local adapt = require "adapt"

describe("numbers from users", function()
  it("random covers any integer interval", function()
    local world = adapt.world{ seed = 3 }
    for _ = 1, 200 do
      local v = world:random(0, math.maxinteger)
      assert.is_true(math.type(v) == "integer" and v >= 0)
      local u = world:random(math.mininteger, math.maxinteger)
      assert.is_true(math.type(u) == "integer")
      local s = world:random(-3, 3)
      assert.is_true(s >= -3 and s <= 3)
    end
    assert.has_error(function() world:random(5, 1) end)
  end)

  it("a heading of any finite size is turned to, not looped over", function()
    local world = adapt.world{}
    local c = world:spawn{ name = "c" }
    assert.is_true(c:face(1e9))
    world:run{ frames = 5 }
    assert.is_true(math.abs(c:heading()) <= math.pi + 1e-6)
    assert.has_error(function() c:face(math.huge) end)
    assert.has_error(function() c:face(0 / 0) end)
  end)

  it("navmesh settings out of range are refused before Recast sees them", function()
    local world = adapt.world{ scene = "plaza" }
    for _, bad in ipairs { { agent_radius = 1e9 }, { max_agents = 1e9 }, { cell_size = 0 / 0 }, { tile_size = 100000 }, { max_slope = 90 } } do
      local k = next(bad)
      assert.has_error(function() world:build_navmesh(bad) end, nil, k)
    end
    assert.is_truthy(world:build_navmesh{ agent_radius = 0.3 })
  end)

  it("recordings with impossible times are refused with a reason", function()
    local dir = os.tmpname()
    local f = assert(io.open(dir, "w"))
    f:write("HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n" ..
            " End Site\n {\n OFFSET 0 1 0\n }\n}\nMOTION\nFrames: 1\nFrame Time: 3e38\n0 0 0 0 0 0\n")
    f:close()
    local world = adapt.world{}
    local function graph(file, speed)
      return { output = "r", nodes = { { name = "r", choreographer = "recording", params = { file = file, speed = speed }, shadow = { all = true } } } }
    end
    local ok, why = world:spawn{ name = "a", graph = graph(dir) }
    assert.is_nil(ok)
    assert.matches("Frame Time", why)
    os.remove(dir)
    ok, why = world:spawn{ name = "b", graph = graph("../shared/thirdparty/bvh-cmu/01_01.bvh", 1e39) }
    assert.is_nil(ok)
    assert.matches("speed", why)
  end)
end)
