-- Specs for the coordinator as Lua sees it: the Figure 3 graph of the
-- humanoid, messages, weights, flags and events, graphs authored as Lua
-- tables, filters written in Lua, derivation and rearrangement.
local adapt = require "adapt"

local function near(a, b, tol) return math.abs(a - b) <= (tol or 1e-6) end

describe("the humanoid's default graph", function()
  local world, ada
  before_each(function()
    world = adapt.world{}
    ada = world:spawn{ name = "ada" }
  end)

  it("is the paper's Figure 3, evaluated in order", function()
    local g = ada:graph()
    assert.are.equal("humanoid", g.name)
    assert.are.same({ "sitting", "locomotion", "jump", "gesture", "body", "jump_blend", "feet", "gesture_blend", "gaze",
                      "gaze_blend", "reach", "reach_blend", "reach_l", "reach_l_blend", "reaction", "reaction_blend", "head", "head_blend" }, g.order)
    assert.are.equal("transformer", g.nodes.gaze.kind)
    assert.are.equal("generator", g.nodes.gesture.kind)
    assert.are.equal(16, g.nodes.gesture.joints) -- upper body only
  end)

  it("bypasses choreographers whose weight is zero", function()
    world:step()
    assert.are.same({ 2, 8 }, { ada:stats() }) -- locomotion and the foot_ik filter
    ada:set_weight_now("gaze", 1)
    world:step()
    assert.are.same({ 3, 7 }, { ada:stats() })
    assert.are.same({ 3, 7 }, { world:stats() })
  end)

  it("fades weights at the default rate of 2 per second", function()
    ada:set_weight("gesture", 1)
    world:run{ seconds = 0.25 }
    local current, target = ada:weight("gesture")
    assert.is_true(near(current, 0.5, 1e-3))
    assert.are.equal(1, target)
    world:run{ seconds = 0.25 }
    assert.is_true(near((ada:weight("gesture")), 1))
  end)

  it("relays messages by node, or to every node that accepts them", function()
    assert.are.equal(1, ada:send("gesture", "play", "idle_look"))
    assert.are.equal(2, ada:send("play", "idle"))      -- locomotion and gesture
    assert.are.equal(2, ada:send("*", "play", "idle"))
    assert.is_nil((ada:send("gesture", "play", "tango")))
    local ok, err = ada:send("gaze", "play", "idle")
    assert.is_nil(ok)
    assert.matches("does not accept 'play'", err)
    ok, err = ada:send("juggle")
    assert.is_nil(ok)
    assert.matches("accepts 'juggle'", err)
    assert.has_error(function() ada:send("gesture", "play", print) end) -- misuse: a function is no message argument
  end)

  it("delivers events to handlers after the step that raised them", function()
    local seen = {}
    ada:on("done_animation", function(c, event, node) seen[#seen + 1] = { c.name, event, node, world:frame() } end)
    ada:send("gesture", "play", "walk", false)
    ada:set_weight_now("gesture", 1) -- a bypassed choreographer is not updated, so it would never finish
    world:run{ seconds = 1.1 }
    assert.are.equal(1, #seen)
    assert.are.same({ "ada", "done_animation", "gesture" }, { seen[1][1], seen[1][2], seen[1][3] })
    assert.is_true(seen[1][4] >= 60 and seen[1][4] <= 62)
  end)

  it("queues events for characters without handlers", function()
    ada:send("locomotion", "play", "walk", false)
    world:run{ seconds = 1.1 }
    local events = ada:events()
    assert.are.equal(1, #events)
    assert.are.same({ name = "done_animation", node = "locomotion" }, events[1])
    assert.are.same({}, ada:events())
  end)

  it("reports contributions per joint when asked", function()
    local none, why = ada:contributions()
    assert.is_nil(none)
    assert.matches("world:show{contributions = true}", why)
    world:show{ contributions = true }
    ada:set_weight_now("gesture", 0.25)
    world:step()
    local c = ada:contributions()
    assert.is_true(near(c.head.locomotion, 0.75, 1e-5))
    assert.is_true(near(c.head.gesture, 0.25, 1e-5))
    assert.are.same({ locomotion = 1 }, c.shin_l)
  end)

  it("can be rearranged while characters use it", function()
    ada:swap_nodes("gaze", "reach")
    local order = ada:graph().order
    assert.are.equal("reach", order[9])
    world:step()
    local ok, why = ada:swap_nodes("gaze", "body")
    assert.is_nil(ok)
    assert.is_string(why)
    ada:swap_nodes("reach", "gaze")
    assert.are.equal("gaze", ada:graph().order[9])
  end)
end)

describe("graphs authored in Lua", function()
  local world
  before_each(function() world = adapt.world{} end)

  local upper_body_graph = {
    name = "waver", output = "mix", weights = { wave = 1 },
    nodes = {
      { name = "locomotion", choreographer = "clip_player", params = { clip = "walk" } },
      { name = "upper", choreographer = "clip_player", params = { clip = "idle_look" }, shadow = { below = "spine1" } },
      { name = "mix", blend = { { from = "locomotion" }, { from = "upper", weight = "wave" } } },
    },
  }

  it("are shared by every character spawned with the same table", function()
    local a = world:spawn{ name = "a", graph = upper_body_graph }
    local b = world:spawn{ name = "b", graph = upper_body_graph, at = { 2, 0, 0 } }
    assert.are.equal(a:graph().source, b:graph().source)
    a:swap_nodes("locomotion", "upper")
    assert.are.same(a:graph().order, b:graph().order)
  end)

  it("report mistakes with the node and the place", function()
    local ok, err = world:spawn{ name = "x", graph = {
      output = "mix", nodes = { { name = "mix", blend = { "a", "ghost" } }, { name = "a", choreographer = "clip_player" } } } }
    assert.is_nil(ok)
    assert.matches("node 'mix': blend input 2 comes from 'ghost'", err)
    ok, err = world:check_graph({ output = "a", nodes = { { name = "a", choreographer = "clip_player", params = { fn = print } } } })
    assert.is_nil(ok)
    assert.matches("nodes%[1%]%.params%.fn", err)
    assert.is_true(world:check_graph("humanoid.graph.json"))
    ok, err = world:check_graph("no_such_graph.json")
    assert.is_nil(ok)
    assert.matches("not found", err)
  end)

  it("take filters written in Lua", function()
    world:register_filter("raise_head", function(pose, joints)
      local head = pose[joints.head]
      head[2] = head[2] + 0.25
    end)
    local g = { output = "up", nodes = {
      { name = "locomotion", choreographer = "clip_player", params = { clip = "idle" } },
      { name = "up", filter = "raise_head", input = "locomotion" } } }
    local tall = world:spawn{ name = "tall", graph = g }
    local plain = world:spawn{ name = "plain", at = { 0, 0, 0 } }
    plain:play "idle"
    world:step()
    local _, ht = tall:joint_position("head")
    local _, hp = plain:joint_position("head")
    assert.is_true(near(ht - hp, 0.25, 0.02))
  end)

  it("keep running when a Lua filter fails, passing the pose through", function()
    local calls = 0
    world:register_filter("broken", function() calls = calls + 1; error("boom") end)
    local walk = { name = "locomotion", choreographer = "clip_player", params = { clip = "walk" } }
    local c = world:spawn{ name = "c", graph = { output = "f", nodes = {
      walk, { name = "f", filter = "broken", input = "locomotion" } } } }
    local ref = world:spawn{ name = "ref", graph = { output = "locomotion", nodes = { walk } } }
    local hand_early
    for frame = 1, 30 do
      world:step()
      -- the failing filter hands its input on untouched: the same pose as without it
      for _, joint in ipairs { "head", "hand_l", "foot_r" } do
        local x, y, z = c:joint_position(joint)
        local rx, ry, rz = ref:joint_position(joint)
        assert.is_true(math.abs(x - rx) + math.abs(y - ry) + math.abs(z - rz) < 1e-5, joint .. " differs at frame " .. frame)
      end
      if frame == 5 then hand_early = { select(1, ref:joint_position("hand_l")) } end
    end
    assert.are.equal(1, calls) -- it failed once and was not called again
    -- and the pose compared is a walking one, not the rest pose both would share
    local hx = ref:joint_position("hand_l")
    assert.is_true(math.abs(hx - hand_early[1]) > 1e-3 or select(3, ref:position()) > 0.3)
  end)

  it("refuse a Lua filter's non-finite numbers whole, passing the pose through", function()
    -- a NaN in one joint, after the filter changed others: nothing of it lands
    world:register_filter("nan", function(pose)
      pose[1][2] = pose[1][2] + 0.5       -- the root raised: must not land either
      pose[#pose][1] = 0 / 0
    end)
    local walk = { name = "locomotion", choreographer = "clip_player", params = { clip = "walk" } }
    local c = world:spawn{ name = "c", graph = { output = "f", nodes = { walk, { name = "f", filter = "nan", input = "locomotion" } } } }
    local ref = world:spawn{ name = "ref", graph = { output = "locomotion", nodes = { walk } } }
    for _ = 1, 5 do world:step() end
    for _, joint in ipairs { "hips", "head", "foot_r" } do
      local x, y, z = c:joint_position(joint)
      local rx, ry, rz = ref:joint_position(joint)
      assert.is_true(x == x and y == y and z == z, joint .. " is NaN")
      assert.is_true(math.abs(x - rx) + math.abs(y - ry) + math.abs(z - rz) < 1e-5, joint .. " differs")
    end
  end)

  it("derive the chain of blends from specificity (the paper's Figure 5)", function()
    local g = world:derive_graph({
      { name = "reach", choreographer = "passthrough", shadow = { below = "clavicle_r" } },
      { name = "gaze", choreographer = "passthrough", shadow = { below = "spine", exclude_below = { "clavicle_l", "clavicle_r" } } },
      { name = "locomotion", choreographer = "clip_player" },
      { name = "gesture", choreographer = "clip_player", shadow = { below = "spine1" } },
    })
    local names = {}
    for _, n in ipairs(g.nodes) do names[#names + 1] = n.name end
    assert.are.same({ "locomotion", "gesture", "blend_gesture", "gaze", "blend_gaze", "reach", "blend_reach" }, names)
    assert.are.equal("blend_reach", g.output)
    local c = world:spawn{ name = "derived", graph = g }
    c:send("locomotion", "play", "walk")
    world:run{ seconds = 0.5 }
    assert.is_true(select(3, c:position()) > 0.5)
  end)
end)

describe("choreographers written in Lua", function()
  it("work in a graph like C ones, with the pose in one flat list", function()
    local world = adapt.world{}
    local calls = 0
    -- a transformer: nods the head by turning its quaternion about x
    world:register_choreographer("nod", { kind = "transformer" }, function(pose, info)
      calls = calls + 1
      local i = (info.index.head - 1) * 7
      local a = 0.3 -- radians
      local qx, qy, qz, qw = pose[i + 4], pose[i + 5], pose[i + 6], pose[i + 7]
      local s, c = math.sin(a / 2), math.cos(a / 2)
      pose[i + 4], pose[i + 5], pose[i + 6], pose[i + 7] =
        c * qx + s * qw, c * qy + s * qz, c * qz - s * qy, c * qw - s * qx
      assert(#info.joints == 2 and info.dt > 0)
    end)
    local g = { output = "mix", weights = { nod = 1 }, nodes = {
      { name = "locomotion", choreographer = "clip_player", params = { clip = "idle" } },
      { name = "nod", choreographer = "nod", input = "locomotion", shadow = { joints = { "neck", "head" } } },
      { name = "mix", blend = { { from = "locomotion" }, { from = "nod", weight = "nod" } } } } }
    local a = world:spawn{ name = "a", graph = g }
    local b = world:spawn{ name = "b", graph = { output = "locomotion", nodes = { g.nodes[1] } } }
    world:run{ frames = 10 }
    assert.are.equal(10, calls)
    local ax, ay, az = a:joint_position("fingers_l")
    local bx, by, bz = b:joint_position("fingers_l")
    assert.are.same({ ax, ay, az }, { bx, by, bz }) -- only its shadow moved
    -- the head nodded: its top moved forward and down relative to b's
    local _, hy = a:joint_position("head")
    assert.is_true(math.abs(hy - select(2, b:joint_position("head"))) < 1e-6) -- the head joint itself stays
  end)

  it("generators start from their own last pose", function()
    local world = adapt.world{}
    world:register_choreographer("drift", {}, function(pose, info)
      pose[2] = pose[2] + 0.01 -- the first covered joint rises 1 cm a step
    end)
    local c = world:spawn{ name = "c", graph = { output = "d", nodes = {
      { name = "d", choreographer = "drift", shadow = { joints = { "hips" } } } } } }
    local _, y0 = c:joint_position("hips")
    world:run{ frames = 20 }
    local _, y1 = c:joint_position("hips")
    assert.is_true(math.abs((y1 - y0) - 0.2) < 1e-4)
    assert.has_error(function() world:register_choreographer("x", { kind = "wizard" }, print) end)
  end)
end)

describe("physical reactions", function()
  it("a ball thrown at a character buckles it and hands it back to the animation", function()
    local world = adapt.world{}
    local ada = world:spawn{ name = "ada" }
    world:throw{ from = { 0, 1.5, 4 }, velocity = { 0, 1, -9 } }
    world:run{ seconds = 1.5 }
    local names = {}
    for _, e in ipairs(ada:events()) do names[#names + 1] = e.name end
    assert.are.same({ "prop_hit", "done_reacting" }, names)
    assert.has_error(function() world:throw{ from = { 0, "up", 0 }, velocity = { 0, 0, 1 } } end)
    assert.has_error(function() world:throw{ from = { 0, 1, 0 }, velocity = { 0, 0, 1 }, radius = -1 } end)
  end)

  it("take a blow sent as a message, with the point and the impulse", function()
    local world = adapt.world{}
    local ada = world:spawn{ name = "ada" }
    assert.are.equal(1, ada:send("reaction", "hit", { 0, 1.4, 0.1 }, { 0, 0, -40 }))
    world:step()
    assert.is_true(ada:flag("ragdoll_energy") > 1)
    assert.is_true(ada:flag("ragdoll_stretch") <= 0.01)
    assert.is_nil((ada:send("reaction", "hit", "chest")))
  end)
end)

describe("gaze and reach from Lua", function()
  it("look at another character, within limits set per character", function()
    local world = adapt.world{}
    local ada = world:spawn{ name = "ada" }
    local bob = world:spawn{ name = "bob", at = { 2, 0, 1 } }
    ada:send("gaze", "set", "head", "max_bend", 20)
    ada:send("gaze", "set_target", bob)
    world:run{ seconds = 2 }
    -- bob is about 63 degrees to the side: the spine takes its share, the head
    -- stops at 20 degrees; at the original's 55 only the thresholds' dead zone is left
    assert.is_true(ada:weight("gaze") > 0.99)
    local held_back = ada:flag("gaze_error")
    ada:send("gaze", "set", "head", "max_bend", 55)
    world:run{ seconds = 2 }
    assert.is_true(held_back > 0.25)
    assert.is_true(ada:flag("gaze_error") < 0.15)
    assert.is_nil((ada:send("gaze", "set", "tail", "max_bend", 20)))
    assert.is_nil((ada:send("gaze", "set", "head", "wobble", 1)))
  end)

  it("reach for a point and report it", function()
    local world = adapt.world{}
    local ada = world:spawn{ name = "ada" }
    local reached = false
    ada:on("reached", function() reached = true end)
    ada:send("reach", "set", "tolerance", 0.005)
    ada:send("reach", "set_target", { -0.35, 1.2, 0.35 })
    world:run{ seconds = 1.5 }
    assert.is_true(reached)
    assert.is_true(ada:flag("reach_error") <= 0.005)
    assert.is_nil((ada:send("reach", "set", "tolerance", -1)))
  end)
end)
