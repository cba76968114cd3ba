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

describe("a step Lua cannot pull the floor from under", function()
  -- a Lua filter runs inside the step: closing the world, spawning,
  -- despawning or stepping again from there is refused (the filter fails
  -- and passes the pose through); the same between steps is fine
  for _, case in ipairs {
    { "close", function(w) w:close() end, "world:close%(%): not during a step" },
    { "despawn", function(w) w:despawn(w:find("ann")) end, "world:despawn: not during a step" },
    { "spawn", function(w) for i = 1, 50 do w:spawn{ name = "new" .. i } end end, "world:spawn: not during a step" },
    { "step", function(w) w:step() end, "world:step: not during a step" },
  } do
    it("refuses " .. case[1] .. " from inside a step", function()
      local world = adapt.world{}
      local before = #adapt.contained()
      assert(world:register_filter("meddle_" .. case[1], function() case[2](world) end))
      local graph = { output = "m", nodes = { { name = "loco", choreographer = "locomotion" },
                                            { name = "m", filter = "meddle_" .. case[1], input = "loco" } } }
      local ann = assert(world:spawn{ name = "ann", graph = graph })
      world:run{ frames = 3 }
      assert.is_true(ann:exists())
      assert.are.equal(3, world:frame())
      local all = adapt.contained()
      assert.is_true(#all > before)
      assert.matches(case[3], all[#all].message)
      -- between steps it is allowed
      world:on_step(function() if world:frame() == 4 then world:spawn{ name = "later" } end end)
      world:run{ frames = 2 }
      assert.is_truthy(world:find("later"))
    end)
  end
end)

describe("event handlers that change the world", function()
  -- handlers run between steps, so they may do what a scene may; the
  -- dispatch holds no pointer into the world across a handler call
  local function gesturing()
    local world = adapt.world{}
    local ann = world:spawn{ name = "ann" }
    ann:gesture("wave")
    return world, ann
  end

  it("closing the world ends the step with a message", function()
    local world, ann = gesturing()
    ann:on("done_animation", function() world:close() end)
    ann:on("done_animation", function() error("not reached: the world is closed") end)
    assert.has_error(function() world:run{ seconds = 4 } end, "the world was closed by an event handler")
    assert.has_error(function() world:time() end)
  end)

  it("despawning the character whose event it is", function()
    local world, ann = gesturing()
    local calls = 0
    ann:on("done_animation", function() calls = calls + 1; world:despawn(ann) end)
    ann:on("done_animation", function() calls = calls + 1 end)
    world:run{ seconds = 4 }
    assert.is_false(ann:exists())
    assert.are.equal(2, calls) -- the event was raised: every handler hears it
  end)

  it("spawning many, with handlers of their own, from a handler", function()
    local world, ann = gesturing()
    local heard = 0
    ann:on("done_animation", function()
      for i = 1, 60 do -- the character array grows (it moves)
        local c = world:spawn{ name = "new" .. i, at = { i, 0, 0 } }
        c:on("done_animation", function() heard = heard + 1 end)
        c:gesture("wave")
      end
    end)
    ann:on("done_animation", function() heard = heard + 1 end)
    world:run{ seconds = 8 }
    assert.are.equal(61, heard)
    assert.are.equal(61, #world:characters())
  end)
end)

