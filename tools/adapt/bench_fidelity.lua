-- `adapt bench fidelity`: the full-fidelity sweep behind the paper's Figure 10.
-- N agents on a Recast/Detour navmesh (a flat 160 m square), each at full
-- fidelity: a personal tree at 30 Hz wandering with DetourCrowd, a gesture
-- loop, a reach switched between a target in reach, one out of reach and
-- none, a gaze at a moving neighbour, and a ragdoll hit every 3 to 7 s. No
-- rendering. For each N: milliseconds per step (median of three timed
-- windows after a warm-up), the update rate, microseconds per agent, and the
-- split: animation (every character's graph), navigation (DetourCrowd and the
-- layer), behavior (the scheduler's ticks), other (props, events, callbacks).
--   adapt bench fidelity [--agents 10,50,150] [--seconds S] [--threads T]
-- (T threads animate the characters; navigation and Lua stay on one)
local adapt = require "adapt"
local bt = require "adapt.bt"

local counts, seconds, threads = { 10, 50, 150, 300, 500, 1000, 2000 }, 1.0, 1
local i = 1
while arg and arg[i] do
  if arg[i] == "--agents" and arg[i + 1] then
    counts = {}
    for n in arg[i + 1]:gmatch("%d+") do counts[#counts + 1] = tonumber(n) end
    i = i + 2
  elseif arg[i] == "--threads" and arg[i + 1] then
    threads = assert(math.tointeger(tonumber(arg[i + 1])), "--threads takes a whole number")
    i = i + 2
  elseif arg[i] == "--seconds" and arg[i + 1] then
    seconds = assert(tonumber(arg[i + 1]), "--seconds takes a number")
    i = i + 2
  else
    error("bench fidelity: unknown argument '" .. tostring(arg[i]) .. "' (--agents N,N,... --seconds S --threads T)")
  end
end

-- the ground: one flat square, written as an OBJ for the navmesh builder
local function ground_obj(half)
  local path = os.tmpname()
  local f = assert(io.open(path, "w"))
  f:write(("v %g 0 %g\nv %g 0 %g\nv %g 0 %g\nv %g 0 %g\nf 1 2 3\nf 1 3 4\n"):format(-half, -half, -half, half, half, half, half, -half))
  f:close()
  return path
end

local function sweep_tree(me, world)
  local c = me.character
  local function from_here(dx, dz)
    return function() local x, y, z = c:position(); return { x + dx, y, z + dz } end
  end
  local function ahead(distance) -- a point at chest height `distance` in front
    local x, y, z = c:position()
    local h = c:heading()
    return { x + distance * math.sin(h) - 0.2 * math.cos(h), y + 1.2, z + distance * math.cos(h) + 0.2 * math.sin(h) }
  end
  local function reach(target) return bt.leaf(function() c:reach_for(target and ahead(target) or nil); return true end) end
  return bt.parallel {
    bt.loop(bt.sequence {
      bt.random { me:go_to(from_here(4, 0)), me:go_to(from_here(-4, 0)), me:go_to(from_here(0, 4)), me:go_to(from_here(0, -4)) },
      bt.wait(1.0),
    }),
    bt.loop(bt.sequence { me:gesture "beat", bt.wait(1.0) }),
    bt.loop(bt.sequence { reach(0.4), bt.wait(1.0), reach(2.5), bt.wait(1.0), reach(nil), bt.wait(1.0) }),
  }
end

local function median(t) table.sort(t); return t[(#t + 1) // 2] end

print(("%-8s %10s %8s %12s %10s %10s %10s %10s"):format("agents", "ms/step", "Hz", "us/agent", "anim ms", "nav ms", "behav ms", "other ms"))
for _, n in ipairs(counts) do
  local world = adapt.world{ seed = 1, threads = threads }
  local side = math.ceil(math.sqrt(n))
  local spacing = 2.5
  local obj = ground_obj(math.max(20, side * spacing / 2 + 12))
  assert(world:build_navmesh{ obj = obj, max_agents = n + 16, tile_size = 128 })
  os.remove(obj)
  local director = adapt.scheduler(world, { hz = 30 })
  local people = {}
  for k = 0, n - 1 do
    people[#people + 1] = assert(world:spawn{ name = "a" .. k, at = { (k % side - side / 2) * spacing, 0, (k // side - side / 2) * spacing } })
  end
  for k, c in ipairs(people) do
    c:gaze_at(people[k % n + 1]) -- a neighbour, walking about
    director:set_personal(c, function(me) return sweep_tree(me, world) end)
  end
  -- ragdoll hits: each agent again after 3 to 7 s, bucketed by frame
  local hits = {}
  local function plan(c, frame) local f = frame + math.floor((3 + 4 * world:random()) * 60); hits[f] = hits[f] or {}; table.insert(hits[f], c) end
  for _, c in ipairs(people) do plan(c, 0) end
  world:on_step(function(w)
    local f = w:frame()
    local due = hits[f]
    if not due then return end
    hits[f] = nil
    for _, c in ipairs(due) do
      local x, y, z = c:position()
      c:send("reaction", "hit", { x, y + 1.3, z }, { 8 * (w:random() - 0.5), 0, 8 * (w:random() - 0.5) })
      plan(c, f)
    end
  end)
  -- behavior ticks timed inside the steps
  local behavior = 0
  local tick = director.tick
  director.tick = function(self) local t0 = adapt.wall_clock(); tick(self); behavior = behavior + adapt.wall_clock() - t0 end
  world:run{ seconds = 2 } -- warm up: everyone walking, gesturing, reaching
  local rows = {}
  for _ = 1, 3 do
    behavior = 0
    world:profile(true)
    local frames = math.max(10, math.floor(seconds * 60 / math.max(1, n / 500)))
    local t0 = adapt.wall_clock()
    world:run{ frames = frames }
    local total = adapt.wall_clock() - t0
    local p = world:profile()
    world:profile(false)
    rows[#rows + 1] = { total / frames * 1e3, p.animation / frames * 1e3, p.navigation / frames * 1e3, behavior / frames * 1e3,
                        (total - p.animation - p.navigation - behavior) / frames * 1e3 }
  end
  table.sort(rows, function(a, b) return a[1] < b[1] end)
  local r = rows[2]
  print(("%-8d %10.3f %8.1f %12.2f %10.3f %10.3f %10.3f %10.3f"):format(n, r[1], 1000 / r[1], r[1] * 1000 / n, r[2], r[3], r[4], r[5]))
  print(("bench fidelity agents=%d ms_per_step=%.4f hz=%.2f us_per_agent=%.3f threads=%d animation_ms=%.4f navigation_ms=%.4f behavior_ms=%.4f other_ms=%.4f")
    :format(n, r[1], 1000 / r[1], r[1] * 1000 / n, threads, r[2], r[3], r[4], r[5]))
  io.stdout:flush()
  world:close()
  collectgarbage()
end
