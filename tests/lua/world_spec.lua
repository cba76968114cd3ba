-- Specs for the adapt module's World and Character API, run by busted on
-- stock lua5.4 with the C module adapt/core.so.
local adapt = require "adapt"

describe("adapt.world", function()
  it("creates a world with a fixed step and seed", function()
    local world = adapt.world{ seed = 5 }
    assert.are.equal(0, world:frame())
    assert.are.equal(0, world:time())
    assert.is_true(math.abs(world:dt() - 1 / 60) < 1e-9)
    world:step(3)
    assert.are.equal(3, world:frame())
    assert.is_true(math.abs(world:time() - 3 / 60) < 1e-9)
  end)

  it("rejects a bad step length with a clear message", function()
    local ok, err = pcall(adapt.world, { dt = -1 })
    assert.is_false(ok)
    assert.matches("dt", err)
  end)

  it("gives the same random numbers for the same seed", function()
    local a, b = adapt.world{ seed = 9 }, adapt.world{ seed = 9 }
    for _ = 1, 20 do assert.are.equal(a:random(), b:random()) end
    for _ = 1, 50 do
      local n = a:random(3, 5)
      assert.is_true(n >= 3 and n <= 5 and math.type(n) == "integer")
    end
  end)

  it("loads the plaza scene and reports a missing one", function()
    local world = adapt.world{ scene = "plaza" }
    assert.is_truthy(world)
    local ok, err = world:load_environment("no_such_scene")
    assert.is_nil(ok)
    assert.matches("no_such_scene", err)
    local created, msg = adapt.world{ scene = "no_such_scene" }
    assert.is_nil(created)
    assert.matches("not found", msg)
  end)

  it("runs for a number of seconds or frames", function()
    local world = adapt.world{}
    assert.is_true(world:run{ seconds = 0.5 })
    assert.are.equal(30, world:frame())
    world:run{ frames = 10 }
    assert.are.equal(40, world:frame())
    assert.has_error(function() world:run() end, "run: give {seconds = S} or {frames = N}")
  end)

  it("calls on_step callbacks every step, with the time", function()
    local world = adapt.world{}
    local seen = {}
    world:on_step(function(w, t) seen[#seen + 1] = t; assert.are.equal(world, w) end)
    world:step(4)
    assert.are.equal(4, #seen)
    assert.is_true(math.abs(seen[4] - 4 / 60) < 1e-9)
  end)

  it("closes, after which it refuses use", function()
    local world = adapt.world{}
    world:close()
    assert.has_error(function() world:step() end, "the world has been closed")
    world:close() -- idempotent
  end)
end)

describe("characters", function()
  local world
  before_each(function() world = adapt.world{ seed = 1 } end)

  it("spawn where asked and are found by name", function()
    local alice = world:spawn{ name = "alice", at = { 1, 0, 2 }, heading = adapt.degrees(90) }
    assert.are.equal("alice", alice.name)
    assert.are.equal(alice, world:find("alice"))
    assert.is_nil(world:find("nobody"))
    local x, y, z = alice:position()
    assert.are.same({ 1, 0, 2 }, { x, y, z })
    assert.is_true(math.abs(alice:heading() - math.pi / 2) < 1e-6)
    assert.are.equal(1, #world:characters())
    assert.are.equal(26, #alice:joints())
  end)

  it("walk forward along their heading with root motion", function()
    local bob = world:spawn{ name = "bob", at = { 0, 0, 0 }, heading = 0 }
    bob:play("walk")
    world:run{ seconds = 1 }
    local x, _, z = bob:position()
    assert.is_true(math.abs(x) < 0.02)
    assert.is_true(math.abs(z - 1.4) < 0.02, "walked " .. z .. " m in one second")
    local hx, hy, hz = bob:joint_position("head")
    assert.is_true(hy > 1.4 and hy < 1.7)
    assert.is_true(math.abs(hx - x) < 0.2 and math.abs(hz - z) < 0.3)
  end)

  it("play clips in place when they have no travel", function()
    local carl = world:spawn{ name = "carl", at = { 3, 0, 3 } }
    carl:play("idle")
    local y0 = select(2, carl:joint_position("head"))
    world:run{ seconds = 2 }
    local x, _, z = carl:position()
    assert.are.same({ 3, 3 }, { x, z })
    assert.is_true(math.abs(select(2, carl:joint_position("head")) - y0) < 0.05)
  end)

  it("answer nil and a clear message for unknown clips and joints", function()
    local d = world:spawn{ name = "d" }
    local ok, err = d:play("moonwalk")
    assert.is_nil(ok)
    assert.matches("no clip named 'moonwalk'", err)
    assert.matches("walk", err)
    ok, err = d:joint_position("tail")
    assert.is_nil(ok)
    assert.matches("no joint named 'tail'", err)
    assert.has_error(function() d:play({}) end) -- misuse: a clip name is a string
  end)

  it("refuse duplicate names and missing models", function()
    world:spawn{ name = "e" }
    local ok, err = world:spawn{ name = "e" }
    assert.is_nil(ok)
    assert.matches("already exists", err)
    ok, err = world:spawn{ name = "f", model = "no_such_model" }
    assert.is_nil(ok)
    assert.matches("no_such_model", err)
    assert.has_error(function() world:spawn{ model = "humanoid" } end, "spawn: 'name' is required")
  end)

  it("become invalid handles once despawned", function()
    local g = world:spawn{ name = "g" }
    world:despawn(g)
    assert.is_false(g:exists())
    assert.has_error(function() g:position() end, "this character no longer exists (it was despawned)")
    assert.are.equal(0, #world:characters())
  end)

  it("load third-party rigs and play their clips", function()
    local fox_path = "../shared/thirdparty/gltf-khronos/Fox.glb"
    local f = io.open(fox_path)
    if not f then pending("third-party data not found at " .. fox_path) return end
    f:close()
    local fox = world:spawn{ name = "fox", model = fox_path }
    local clips = fox:clips()
    assert.are.same({ "Survey", "Walk", "Run" }, clips)
    assert.is_true(math.abs(fox:clip_duration("Walk") - 0.708) < 0.001)
    fox:play("Run")
    world:run{ seconds = 0.5 }
    assert.are.equal(24, #fox:joints())
  end)
end)
