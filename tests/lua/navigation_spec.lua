-- Specs for navigation as scenes use it: a navmesh from the plaza, go_to,
-- failures that come at once, moving targets, orientation, obstacles, and
-- the mesh-free backend through the same calls.
local adapt = require "adapt"

local function flat_distance(a, b)
  local ax, _, az = a:position()
  local bx, _, bz
  if type(b) == "table" then bx, bz = b[1], b[3] else bx, _, bz = b:position() end
  return math.sqrt((ax - bx) ^ 2 + (az - bz) ^ 2)
end

local function run_until(world, seconds, done)
  for _ = 1, math.floor(seconds * 60) do
    world:step()
    if done() then return true end
  end
  return false
end

describe("navigation on the plaza", function()
  local world
  before_each(function()
    world = adapt.world{ scene = "plaza", seed = 3 }
    local info = world:build_navmesh{}
    assert.is_true(info.polygons > 10)
  end)

  it("walks a character to a goal around the pillars", function()
    local ada = world:spawn{ name = "ada", at = { -8, 0, -7 } }
    assert.is_true(ada:go_to{ 8, 0, 8 })
    assert.are.equal("moving", (ada:nav_status()))
    assert.is_true(run_until(world, 25, function() return ada:has_arrived() end))
    assert.is_true(flat_distance(ada, { 8, 0, 8 }) < 0.5)
    local path = world:find_path({ -8, 0, -7 }, { 8, 0, 8 })
    assert.is_true(#path >= 2)
  end)

  it("fails at once for a goal off the walkable area, and says why", function()
    local bo = world:spawn{ name = "bo", at = { 0, 0, 0 } }
    local ok, err = bo:go_to({ 0, 0, 40 }, { snap = false })
    assert.is_nil(ok)
    assert.matches("'bo'", err)
    local status, reason = bo:nav_status()
    assert.are.equal("failed", status)
    assert.is_string(reason)
    assert.is_nil(world:find_path({ 0, 0, 0 }, { 0, 0, 40 }))
  end)

  it("turns toward its movement no faster than 120 degrees per second", function()
    local cy = world:spawn{ name = "cy", at = { 0, 0, 0 }, heading = 0 }
    assert.is_true(cy:go_to{ 0, 0, -6 }) -- straight behind it
    local previous, fastest = cy:heading(), 0
    for _ = 1, 120 do
      world:step()
      local h = cy:heading()
      local d = math.abs((h - previous + math.pi) % (2 * math.pi) - math.pi)
      fastest = math.max(fastest, d)
      previous = h
    end
    assert.is_true(fastest <= math.rad(120) / 60 + 1e-4)
    assert.is_true(math.abs(math.abs(cy:heading()) - math.pi) < 0.2) -- now facing -Z
  end)

  it("follows a moving character", function()
    local leader = world:spawn{ name = "leader", at = { -6, 0, 2 } }
    local dog = world:spawn{ name = "dog", at = { 4, 0, 4 } }
    leader:go_to{ 6, 0, -3 }
    assert.is_true(dog:go_to(leader, { distance = 1.5 }))
    dog:set_speed(2.5)
    world:run{ seconds = 15 }
    assert.is_true(flat_distance(dog, leader) < 2.2)
  end)

  it("faces a character when told to", function()
    local a = world:spawn{ name = "a", at = { 0, 0, 0 } }
    local b = world:spawn{ name = "b", at = { 3, 0, 0 } }
    a:face(b)
    world:run{ seconds = 1 }
    assert.is_true(math.abs(a:heading() - math.pi / 2) < 1e-3)
    a:face(0.5)
    world:run{ seconds = 1 }
    assert.is_true(math.abs(a:heading() - 0.5) < 1e-3)
  end)

  it("routes around an obstacle dropped on the way", function()
    local ed = world:spawn{ name = "ed", at = { -8, 0, 3 } }
    ed:go_to{ 8, 0, 3 }
    world:run{ seconds = 1 }
    local id = world:add_obstacle{ box = { { 0, 0.5, 3 }, { 1, 1, 2.5 } } }
    local inside = false
    run_until(world, 30, function()
      local x, _, z = ed:position()
      if math.abs(x) < 1 and math.abs(z - 3) < 2.5 then inside = true end
      return ed:has_arrived()
    end)
    assert.is_false(inside)
    assert.is_true(ed:has_arrived())
    assert.is_true(world:remove_obstacle(id))
  end)

  it("gives random walkable points near a place, from the world's seed", function()
    local x, y, z = world:random_point({ 0, 0, 0 }, 4)
    assert.is_number(x)
    assert.is_true(math.sqrt(x * x + z * z) <= 4.01)
    assert.is_true(math.abs(y) < 0.3)
  end)
end)

describe("the mesh-free backend", function()
  it("takes the same calls", function()
    local world = adapt.world{}
    world:use_local_navigation{}
    assert.are.equal("local", world:navigation())
    world:add_obstacle{ cylinder = { { 0, 0, 0 }, 1.0, 2 } }
    local a = world:spawn{ name = "a", at = { -6, 0, 0.1 } }
    local b = world:spawn{ name = "b", at = { 6, 0, 0 } }
    a:go_to{ 6, 0, 0 }
    b:go_to{ -6, 0, 0 }
    local closest = math.huge
    run_until(world, 30, function()
      closest = math.min(closest, flat_distance(a, b))
      return a:has_arrived() and b:has_arrived()
    end)
    assert.is_true(a:has_arrived() and b:has_arrived())
    assert.is_true(closest > 0.55)
  end)

  it("is needed before go_to", function()
    local world = adapt.world{}
    local c = world:spawn{ name = "c" }
    local ok, why = c:go_to{ 1, 0, 1 }
    assert.is_nil(ok)
    assert.matches("no navigation", why)
    -- misuse still raises: a goal that is not a point or a character
    assert.has_error(function() c:go_to("north") end, "go_to: the goal must be a table {x, y, z}")
  end)
end)

describe("following a standing character", function()
  -- DetourCrowd's separation used to hold a follower 2 m short of anyone
  -- standing at its goal, "moving" for ever (the local backend arrived)
  for _, backend in ipairs { "detour", "local" } do
    local function world_with(b)
      local world = adapt.world{ scene = "plaza", seed = 3 }
      if b == "detour" then assert(world:build_navmesh{}) else assert(world:use_local_navigation{}) end
      return world
    end

    it("ends at the stated distance on " .. backend, function()
      local world = world_with(backend)
      local bob = world:spawn{ name = "bob", at = { 3, 0, 2 } }
      for i, distance in ipairs { 1.0, 2.5 } do
        local ann = world:spawn{ name = "ann" .. i, at = { -4, 0, -3 - i } }
        assert.is_true(ann:go_to(bob, { distance = distance }))
        assert.is_true(run_until(world, 20, function() return ann:has_arrived() end),
          ("%s: still %s at %.2f m from bob"):format(backend, ann:nav_status(), flat_distance(ann, bob)))
        local d = flat_distance(ann, bob)
        assert.is_true(d >= 0.6 and d <= distance + 0.3, ("%s: ended %.2f m from bob, asked %.1f"):format(backend, d, distance))
        world:despawn(ann)
      end
    end)
  end

  it("fails as stuck, with a reason, when someone stands in the only door", function()
    local world = adapt.world{ scene = "plaza", seed = 3 }
    -- a room around (-4, -4) whose one door (0.9 m, at x = -4 on its north wall) bob's friend blocks
    for _, wall in ipairs { { { -6, 0, -4 }, { 0.3, 2, 4.3 } }, { { -2, 0, -4 }, { 0.3, 2, 4.3 } }, { { -4, 0, -6 }, { 4.3, 2, 0.3 } },
                            { { -5.225, 0, -2 }, { 1.55, 2, 0.3 } }, { { -2.775, 0, -2 }, { 1.55, 2, 0.3 } } } do
      world:add_block{ at = wall[1], size = wall[2] }
    end
    assert(world:build_navmesh{})
    local bob = world:spawn{ name = "bob", at = { 4, 0, 3 } }
    local guard = world:spawn{ name = "guard", at = { -4, 0, -1.95 } }
    assert.is_true(guard:go_to{ -4, 0, -1.95 }) -- an agent of its own, standing in the door
    local ann = world:spawn{ name = "ann", at = { -4, 0, -4.5 } }
    assert.is_true(ann:go_to(bob))
    run_until(world, 30, function() return ann:nav_status() ~= "moving" end)
    local status, why = ann:nav_status()
    assert.are.equal("failed", status, ("ann is %s at %.2f m from bob"):format(status, flat_distance(ann, bob)))
    assert.matches("stuck: no progress toward the followed character", why)
  end)
end)

describe("per-agent settings", function()
  for _, backend in ipairs { "detour", "local" } do
    it("a wider agent keeps its width from others, and a faster one arrives sooner, on " .. backend, function()
      local world = adapt.world{ scene = "plaza", seed = 3 }
      if backend == "detour" then assert(world:build_navmesh{ agent_radius = 0.5 }) else assert(world:use_local_navigation{}) end
      -- head-on along z = 6 (clear of the pillars): the wide one takes its room
      local wide = world:spawn{ name = "wide", at = { -7, 0, 6 }, nav = { radius = 1.0, quality = "high" } }
      local thin = world:spawn{ name = "thin", at = { 7, 0, 6.1 } }
      assert.is_true(wide:go_to{ 7, 0, 6 })
      assert.is_true(thin:go_to{ -7, 0, 6 })
      local closest = math.huge
      run_until(world, 30, function()
        closest = math.min(closest, flat_distance(wide, thin))
        return wide:has_arrived() and thin:has_arrived()
      end)
      assert.is_true(wide:has_arrived() and thin:has_arrived(), backend .. ": " .. tostring(wide:nav_status()) .. " " .. tostring(thin:nav_status()))
      local thin_r = thin:nav_settings().radius
      assert.is_true(closest >= 1.0 + thin_r - 0.08, ("%s: closest %.2f m, radii 1.0 + %.2f"):format(backend, closest, thin_r))
      -- settings given later apply to the agent it has: a runner arrives sooner
      local t_walk, t_run
      for _, speed in ipairs { 1.0, 3.0 } do
        local c = world:spawn{ name = "r" .. speed, at = { -7, 0, 7.5 } }
        assert.is_true(c:go_to{ 7, 0, 7.5 })
        assert.is_true(c:set_nav{ max_speed = speed, max_accel = 20, separation = 0 })
        local t0 = world:time()
        assert.is_true(run_until(world, 30, function() return c:has_arrived() end))
        if speed == 1.0 then t_walk = world:time() - t0 else t_run = world:time() - t0 end
        world:despawn(c)
      end
      assert.is_true(t_run < t_walk * 0.5, ("%s: %.1f s at 3 m/s vs %.1f s at 1 m/s"):format(backend, t_run, t_walk))
    end)
  end

  it("reads back what was set, and refuses what is out of range", function()
    local world = adapt.world{}
    local c = world:spawn{ name = "c", nav = { radius = 0.25, separation = 0.5, quality = "low" } } -- before any navigation
    assert.are.same({ radius = 0.25, separation = 0.5, quality = "low" }, c:nav_settings())
    world:use_local_navigation{}
    assert.is_true(c:go_to{ 1, 0, 1 })
    local s = c:nav_settings()
    assert.are.equal(0.25, s.radius)
    assert.are.equal("low", s.quality)
    assert.has_error(function() c:set_nav{ radius = 0 } end, "set_nav: radius must be a number from 0.05 to 5")
    assert.has_error(function() c:set_nav{ quality = "best" } end)
    assert.is_true(c:set_nav{ on_arrival = "remove" })
    assert.are.equal("remove", c:nav_settings().on_arrival)
    -- one setting without the table; every key the table has, and none other
    for k, v in pairs(c:nav_settings()) do assert.are.equal(v, c:nav_settings(k)) end
    assert.has_error(function() c:nav_settings("wings") end)
    assert.has_error(function() c:set_nav{ on_arrival = "vanish" } end, "set_nav: on_arrival must be \"stay\", \"make_room\" or \"remove\" (not vanish)")
    assert.has_error(function() c:set_nav{ wings = 2 } end, "set_nav: no setting 'wings' (radius, height, max_speed, max_accel, quality, separation, on_arrival, area_costs)")
    assert.has_error(function() world:spawn{ name = "d", nav = { max_speed = -1 } } end)
    assert.is_nil(world:find("d"))
  end)
end)

describe("arriving where others stand", function()
  -- four characters sent to one point, one after another: with make_room
  -- each that got there steps aside for the next, so every one of them
  -- reaches the point itself; standing, the later ones stop beside the first
  local function closest_approaches(backend, on_arrival)
    local world = adapt.world{ scene = "plaza", seed = 3 }
    if backend == "detour" then assert(world:build_navmesh{}) else assert(world:use_local_navigation{}) end
    local goal, best, cs = { 4, 0, 6 }, {}, {}
    for i = 1, 4 do
      cs[i] = world:spawn{ name = "c" .. i, at = { -6, 0, 3 + i * 1.2 }, nav = { on_arrival = on_arrival } }
      assert.is_true(cs[i]:go_to(goal))
      best[i] = math.huge
      run_until(world, 1.5, function() return false end) -- they set off a little apart
    end
    run_until(world, 30, function()
      for i, c in ipairs(cs) do best[i] = math.min(best[i], flat_distance(c, goal)) end
      return false
    end)
    for _, c in ipairs(cs) do local st, why = c:nav_status(); assert.are.equal("arrived", st, backend .. " " .. c.name .. ": " .. tostring(why)) end
    return best
  end

  for _, backend in ipairs { "detour", "local" } do
    it("each reaches the point when the ones there make room, on " .. backend, function()
      local with = closest_approaches(backend, "make_room")
      for i, d in ipairs(with) do assert.is_true(d <= 0.45, ("%s: c%d came within %.2f m of the goal"):format(backend, i, d)) end
      if backend == "detour" then -- (the local backend's contact pass shoves the arrived aside anyway)
        local without = closest_approaches(backend, "stay")
        assert.is_true(math.max(table.unpack(without)) > 0.6, backend .. ": standing, the later ones could not get to the point")
      end
    end)
  end
end)

describe("leaving on arrival", function()
  -- on_arrival = "remove", as SteerSuite does with an agent at its last goal:
  -- five sent to one point each get there and leave, so none stands in the
  -- way of the next; a go_to leaf counts leaving as arriving; one sent on
  -- before the next step stays
  for _, backend in ipairs { "detour", "local" } do
    it("each reaches the point and leaves, on " .. backend, function()
      local bt = require "adapt.bt"
      local world = adapt.world{ scene = "plaza", seed = 3 }
      if backend == "detour" then assert(world:build_navmesh{}) else assert(world:use_local_navigation{}) end
      local goal, cs, best, runners = { 4, 0, 6 }, {}, {}, {}
      for i = 1, 5 do
        cs[i] = world:spawn{ name = "c" .. i, at = { -6, 0, 2 + i * 1.2 }, nav = { on_arrival = "remove" } }
        runners[i] = bt.runner(adapt.actor(cs[i]):go_to(goal), { clock = function() return world:time() end })
        best[i] = math.huge
      end
      local results, finished = {}, 0
      run_until(world, 40, function()
        for i, c in ipairs(cs) do
          if c:exists() then
            best[i] = math.min(best[i], flat_distance(c, goal))
            assert.is_not.equal("failed", (c:nav_status()))
          end
          if not results[i] then
            local r = runners[i]:tick()
            if r ~= "running" then results[i] = r; finished = finished + 1 end
          end
        end
        return #world:characters() == 0 and finished == 5
      end)
      for i, c in ipairs(cs) do
        assert.is_false(c:exists(), backend .. ": c" .. i .. " is still there")
        assert.is_true(best[i] <= 0.45, ("%s: c%d came within %.2f m of the goal"):format(backend, i, best[i]))
        assert.are.equal("success", results[i], backend .. ": c" .. i .. "'s go_to: " .. tostring(results[i]) .. " " .. tostring(runners[i].error))
      end
      -- arrived and sent on again before the next step: it stays
      local d = world:spawn{ name = "d", at = { 2, 0, 6 }, nav = { on_arrival = "remove" } }
      assert.is_true(d:go_to(goal))
      run_until(world, 10, function() return d:nav_status() == "arrived" end)
      assert.are.equal("arrived", (d:nav_status()))
      assert.is_true(d:go_to{ -4, 0, 6 })
      world:step()
      assert.is_true(d:exists(), backend .. ": sent on, it left anyway")
    end)
  end
end)

describe("area costs", function()
  -- a band of mud across the straight way: avoided by everyone at cost 20,
  -- crossed by one whose own costs make it plain ground
  local function inside_mud(c) local x, _, z = c:position() return math.abs(x) < 1.5 and math.abs(z) < 3 end

  it("routes around a costly area, unless a character's own costs say otherwise", function()
    local world = adapt.world{ scene = "plaza", seed = 3 }
    assert.is_true(world:mark_area{ name = "mud", at = { 0, 0, 0 }, size = { 3, 1, 6 }, cost = 20 })
    assert(world:build_navmesh{})
    local careful = world:spawn{ name = "careful", at = { -7, 0, 0 } }
    local muddy = world:spawn{ name = "muddy", at = { -7, 0, 0.5 }, nav = { area_costs = { mud = 1 } } }
    assert.is_true(careful:go_to{ 7, 0, 0 })
    assert.is_true(muddy:go_to{ 7, 0, 0.5 })
    local in_careful, in_muddy = 0, 0
    run_until(world, 40, function()
      if inside_mud(careful) then in_careful = in_careful + 1 end
      if inside_mud(muddy) then in_muddy = in_muddy + 1 end
      return careful:has_arrived() and muddy:has_arrived()
    end)
    assert.is_true(careful:has_arrived() and muddy:has_arrived())
    assert.are.equal(0, in_careful, "the careful one walked in the mud")
    assert.is_true(in_muddy > 60, "the muddy one went round: " .. in_muddy .. " steps in the mud")
    -- areas are part of the mesh; unknown names are misuse
    local ok, why = world:mark_area{ name = "ice", at = { 0, 0, 0 }, size = { 1, 1, 1 }, cost = 5 }
    assert.is_nil(ok)
    assert.matches("before build_navmesh", why)
    assert.has_error(function() careful:set_nav{ area_costs = { lava = 2 } } end, "set_nav: area_costs: no area named 'lava' (world:mark_area{name = ...} first)")
  end)

  it("are refused by the local backend, which has no paths", function()
    local world = adapt.world{}
    assert.is_true(world:mark_area{ name = "mud", at = { 0, 0, 0 }, size = { 2, 1, 2 }, cost = 3 })
    assert.is_true(world:use_local_navigation{}) -- the marks wait for a navmesh
    local ok, why = world:mark_area{ name = "sand", at = { 0, 0, 0 }, size = { 2, 1, 2 }, cost = 3 }
    assert.is_nil(ok)
    assert.matches("before build_navmesh", why)
  end)
end)

describe("links", function()
  -- two platforms 0.6 m up (more than an agent climbs) with a 1.5 m gap
  -- between them: only a jump link joins them
  local function platforms(with_link)
    local world = adapt.world{ scene = "plaza", seed = 3 }
    world:add_block{ at = { -3, 0, -10 }, size = { 4, 0.6, 3 } }
    world:add_block{ at = { 2.5, 0, -10 }, size = { 4, 0.6, 3 } }
    if with_link then assert.is_true(world:add_link{ from = { -1.1, 0.6, -10 }, to = { 0.6, 0.6, -10 }, kind = "jump" }) end
    assert(world:build_navmesh{})
    return world, world:spawn{ name = "ann", at = { -4, 0.6, -10 } }
  end

  it("a character crosses a gap on a jump link, jumping it, and walks on", function()
    local world, ann = platforms(true)
    assert.is_true(ann:go_to{ 3.5, 0.6, -10 })
    local jumped, lowest, over_gap = false, math.huge, 0
    run_until(world, 15, function()
      local x, y = ann:position()
      if select(2, ann:weight("jump")) > 0.5 then jumped = true end
      if x > -0.9 and x < 0.4 then over_gap = over_gap + 1; lowest = math.min(lowest, y) end
      return ann:has_arrived()
    end)
    assert.is_true(ann:has_arrived(), "ann is " .. tostring(ann:nav_status()))
    assert.is_true(jumped, "ann crossed without jumping")
    assert.is_true(over_gap > 0 and lowest > 0.5, ("over the gap for %d steps, lowest %.2f m"):format(over_gap, lowest))
    local x, y = ann:position()
    assert.is_true(x > 3 and y > 0.5)
  end)

  it("without the link there is no way across, and links are part of the mesh", function()
    local world, ann = platforms(false)
    local ok, why = ann:go_to{ 3.5, 0.6, -10 }
    if ok then -- a partial path to the edge: it never arrives
      run_until(world, 20, function() return ann:nav_status() ~= "moving" end)
      assert.are_not.equal("arrived", (ann:nav_status()))
    else
      assert.matches("no path", why)
    end
    local ok2, why2 = world:add_link{ from = { 0, 0, 0 }, to = { 1, 0, 0 } }
    assert.is_nil(ok2)
    assert.matches("before build_navmesh", why2)
    assert.has_error(function() world:add_link{ from = { 0, 0, 0 }, to = { 1, 0, 0 }, kind = "fly" } end)
  end)
end)

