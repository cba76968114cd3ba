-- The error rule at the Lua boundary (README "Errors"), checked for every
-- binding: misuse (a wrong type, a despawned character, a closed world)
-- raises; an expected failure returns nil and a message. The method lists
-- come from the module itself, so a new method must be classified here.
local adapt = require "adapt"
local core = require "adapt.core"

local api = core.api()

-- Methods whose failures are expected ones: a call that fails, for each.
local minimal = { output = "loco", nodes = { { name = "loco", choreographer = "clip_player" } } }
local expected = {
  World = {
    spawn = function(w) return w:spawn{ name = "x", model = "no_such_model" } end,
    load_environment = function(w) return w:load_environment("no_such_scene") end,
    build_navmesh = function(w) return w:build_navmesh{} end, -- no environment to build from
    find_path = function(w) return w:find_path({ 0, 0, 0 }, { 1, 0, 1 }) end, -- no navigation
    random_point = function(w) return w:random_point({ 0, 0, 0 }, 1) end,
    add_obstacle = function(w) return w:add_obstacle{ box = { { 0, 0, 0 }, { 1, 1, 1 } } } end,
    remove_obstacle = function(w) w:use_local_navigation(); return w:remove_obstacle(12345) end,
    throw = function(w)
      for _ = 1, 64 do assert(w:throw{ from = { 0, 5, 0 }, velocity = { 0, 0, 0 } }) end
      return w:throw{ from = { 0, 5, 0 }, velocity = { 0, 0, 0 } } -- the pool is full
    end,
    throw_at = function(w) return w:throw_at{ from = { 0, 1, 0 }, target = { 80, 0, 0 }, speed = 5 } end, -- out of reach
    place = function(w)
      for _ = 1, 64 do assert(w:place{ at = { 0, 0, 0 } }) end
      return w:place{ at = { 0, 0, 0 } }
    end,
    remove_prop = function(w) local p = w:place{ at = { 0, 0, 0 } }; w:remove_prop(p); return w:remove_prop(p) end,
    derive_graph = function(w) return w:derive_graph({ "gaze" }, { model = "no_such_model" }) end,
    check_graph = function(w) return w:check_graph("no_such_graph.json") end,
    register_filter = function(w) return w:register_filter("clamp", function() end) end, -- a built-in's name
    register_choreographer = function(w) return w:register_choreographer("gaze", {}, function() end) end,
    draw_line = function(w)
      for _ = 1, 4096 do w:draw_line({ 0, 0, 0 }, { 1, 0, 0 }) end
      return w:draw_line({ 0, 0, 0 }, { 1, 0, 0 })
    end,
    add_block = function(w) return w:add_block{ at = { 0, 0, 0 }, size = { 1, 0, 1 } } end, -- no height
    mark_area = function(w) w:use_local_navigation(); return w:mark_area{ name = "mud", at = { 0, 0, 0 }, size = { 1, 1, 1 } } end, -- after navigation
    add_link = function(w) return w:add_link{ from = { 0, 0, 0 }, to = { 0, 0, 0 } } end, -- nowhere to go
    use_local_navigation = false, -- fails only when out of memory
  },
  Character = {
    joint_position = function(c) return c:joint_position("tail") end,
    clip_duration = function(c) return c:clip_duration("moonwalk") end,
    clip_syncs = function(c) return c:clip_syncs("moonwalk") end,
    clip_speed = function(c) return c:clip_speed("moonwalk") end,
    reach_for = function(c) return c.world:spawn{ name = "m1", graph = minimal }:reach_for{ 0, 1, 1 } end, -- no reach node
    gaze_at = function(c) return c.world:spawn{ name = "m2", graph = minimal }:gaze_at{ 0, 1, 1 } end,
    go_to = function(c) return c:go_to{ 1, 0, 1 } end, -- no navigation
    gesture = function(c) return c:gesture("tango") end,
    head = function(c) return c:head("wiggle") end,
    gaze_influence = function(c) return c:gaze_influence("toes") end,
    bml = function(c) return c:bml("<bml id='b'><gesture lexeme='BEAT' stroke='nobody:stroke'/></bml>") end,
    play = function(c) return c:play("moonwalk") end,
    stop = function(c) return c.world:spawn{ name = "m3", graph = minimal }:stop() end, -- no locomotion node
    sit_down = function(c) return c.world:spawn{ name = "m4", graph = minimal }:sit_down() end,
    stand_up = function(c) return c.world:spawn{ name = "m5", graph = minimal }:stand_up() end,
    attach = function(c) return c:attach(c.world:place{ at = { 0, 1, 0 } }, "tail") end,
    hand_to = function(c) return c:hand_to(c.world:spawn{ name = "m6", at = { 1, 0, 0 } }) end, -- holds nothing
    drop = function(c) return c:drop() end,
    set_speed = function(c) return c:set_speed(2) end, -- no navigation
    set_nav = function() -- wider than the navmesh was built for
      local w = adapt.world{ scene = "plaza" }
      assert(w:build_navmesh{})
      local big = w:spawn{ name = "big" }
      assert(big:go_to{ 1, 0, 1 })
      return big:set_nav{ radius = 3 }
    end,
    send = function(c) return c:send("gaze", "play", "idle") end,
    set_weight = function(c) return c:set_weight("wobble", 1) end,
    set_weight_now = function(c) return c:set_weight_now("wobble", 1) end,
    weight = function(c) return c:weight("wobble") end,
    swap_nodes = function(c) return c:swap_nodes("gaze", "ghost") end,
    contributions = function(c) return c:contributions() end,
    face = false, -- a live target is always faced; a dead one is misuse
    follow_footsteps = function(c) return c:follow_footsteps{ { 0.1, 2.5, 0, foot = "l" } } end, -- beyond the gait's reach
    plan_footsteps = function(c) return c:plan_footsteps({ 0, 0, 5 }, { surface = { { at = { 0, 0, 0 }, size = { 0.4, 0, 0.4 } } } }) end,
    feet = function(c) return assert(c.world:spawn{ name = "fig2", model = "../shared/thirdparty/gltf-khronos/RiggedFigure.glb" }):feet() end, -- no foot tags
    gait_limits = function(c) return assert(c.world:spawn{ name = "fig3", model = "../shared/thirdparty/gltf-khronos/RiggedFigure.glb" }):gait_limits() end,
    seat_offset = function(c) -- a rig without a sitting clip
      return assert(c.world:spawn{ name = "fox", model = "../shared/thirdparty/gltf-khronos/Fox.glb" }):seat_offset()
    end,
  },
}

-- Methods that cannot fail (queries, settings): nil from a query means "none".
local never = {
  World = { "find", "characters", "despawn", "changes", "step", "run", "on_step", "time", "frame", "dt", "random", "stats",
            "trace_note", "clear_lines", "camera", "show", "navigation", "prop", "profile", "close", "hits" },
  Character = { "position", "set_position", "heading", "set_heading", "velocity", "set_velocity", "joints", "clips",
                "exists", "clock", "body", "can_reach", "can_see", "held", "stop_moving", "nav_status", "has_arrived",
                "nav_settings", "flag", "events", "on", "stats", "graph", "graph_state" },
}

local function set(list) local s = {} for _, k in ipairs(list) do s[k] = true end return s end

describe("the Lua boundary", function()
  for _, kind in ipairs { "World", "Character" } do
    it("classifies every " .. kind .. " method", function()
      local quiet = set(never[kind])
      for _, name in ipairs(api[kind]) do
        assert.is_true(expected[kind][name] ~= nil or quiet[name] == true, kind .. ":" .. name .. " is not classified in boundary_spec")
      end
    end)
  end

  it("answers nil and a message for every expected failure", function()
    for _, kind in ipairs { "World", "Character" } do
      for name, call in pairs(expected[kind]) do
        if call then
          local world = adapt.world{}
          local c = world:spawn{ name = "ada" }
          local ok, why = call(kind == "World" and world or c)
          assert.is_nil(ok, kind .. ":" .. name .. " did not fail")
          assert.is_string(why, kind .. ":" .. name .. " gave no message")
          assert.is_true(#why > 10, kind .. ":" .. name .. ": '" .. why .. "' says too little")
          world:close()
        end
      end
    end
  end)

  it("raises for a despawned character, whatever the method", function()
    local world = adapt.world{}
    local c = world:spawn{ name = "gone" }
    world:despawn(c)
    for _, name in ipairs(api.Character) do
      if name ~= "exists" then
        local ok, err = pcall(c[name], c, { 0, 0, 0 }, { 0, 0, 0 })
        assert.is_false(ok, "Character:" .. name .. " accepted a despawned character")
        assert.matches("no longer exists", err)
      end
    end
    assert.is_false(c:exists())
  end)

  it("raises for a closed world, whatever the method", function()
    local world = adapt.world{}
    local c = world:spawn{ name = "ada" }
    world:close()
    for _, name in ipairs(api.World) do
      if name ~= "close" then
        local ok, err = pcall(world[name], world, {}, {})
        assert.is_false(ok, "World:" .. name .. " accepted a closed world")
        assert.matches("closed", err)
      end
    end
    for _, name in ipairs(api.Character) do
      if name ~= "exists" then
        local ok, err = pcall(c[name], c, {})
        assert.is_false(ok, "Character:" .. name .. " accepted a character of a closed world")
        assert.matches("closed", err)
      end
    end
    world:close() -- closing twice is fine
  end)

  it("raises when self is not the right type, whatever the method", function()
    local world = adapt.world{}
    local c = world:spawn{ name = "ada" }
    for _, kind in ipairs { "World", "Character" } do
      local object = kind == "World" and world or c
      for _, name in ipairs(api[kind]) do
        local ok, err = pcall(object[name], 42)
        assert.is_false(ok, kind .. ":" .. name .. " accepted 42 as self")
        assert.matches("expected", err)
      end
    end
  end)

  it("raises for wrong argument types and non-finite numbers", function()
    local world = adapt.world{}
    local c = world:spawn{ name = "ada" }
    local misuse = {
      function() world:spawn{ model = "humanoid" } end,                 -- no name
      function() world:spawn{ name = "n", at = { 0, 0 / 0, 0 } } end,     -- NaN
      function() world:run{ seconds = -1 } end,
      function() world:random(5, 1) end,
      function() world:throw{ from = { 0, 1, 0 }, velocity = { 0, 0, 1 }, radius = -1 } end,
      function() world:add_obstacle{ sphere = {} } end,
      function() world:trace_note(print) end,
      function() c:play({}) end,
      function() c:go_to("north") end,
      function() c:go_to({ 1, 0, 1 }, "fast") end,
      function() c:reach_for("head") end,
      function() c:set_speed(-1) end,
      function() c:set_heading(math.huge) end,
      function() c:send("gesture", "play", print) end,
      function() c:attach("cup") end,
      function() c:hand_to({}) end,
      function() c:face(0 / 0) end,
      function() return c.nmae end, -- a misspelt field
    }
    for i, f in ipairs(misuse) do
      assert.is_false(pcall(f), "misuse case " .. i .. " did not raise")
    end
  end)
end)
