-- `adapt bench fidelity`: the full-fidelity sweep behind the paper's Figure 10.
-- N agents on a Recast/Detour navmesh (a flat 160 m square), each at full
-- fidelity: a personal tree at 30 Hz wandering with DetourCrowd, a gesture
-- loop, a reach switched between a target in reach, one out of reach and
-- none, a gaze at a moving neighbour, and a ragdoll hit every 3 to 7 s. No
-- rendering. For each N: milliseconds per step (median of three timed
-- windows of --seconds each, default 1, after an 8 s warm-up), the update rate, microseconds per agent, and the
-- split: animation (every character's graph), navigation (DetourCrowd and the
-- layer), behavior (the scheduler's ticks), other (props, events, callbacks).
--   adapt bench fidelity [--agents 10,50,150] [--seconds S] [--threads 1,2]
--                        [--spread on|off] [--plot FILE.png]
-- behavior_us_per_tick is the behavior time per personal-tree tick (each
-- agent's tree ticks at 30 Hz: half a tick per agent per 60 Hz step).
-- The steps are uneven (behavior ticks at 30 Hz on 60 Hz steps; ragdolls):
-- p95_ms and max_ms are the 95th percentile and the longest step of the
-- timed windows, what a frame budget sees. --spread (on by default) has the
-- scheduler tick half the personal trees half a period early, so the two
-- steps of each behavior period share the trees.
-- (T threads animate the characters; navigation and Lua stay on one. Several
-- thread counts run the sweep once each; --plot draws update rate against
-- agents on log axes with the 60 Hz line, one line per thread count, like
-- the paper's Figure 10.)
local adapt = require "adapt"
local bt = require "adapt.bt"

local counts, seconds, thread_counts, plot_path, spread = { 10, 50, 150, 300, 500, 1000, 2000 }, 1.0, { 1 }, nil, true
local i = 1
while arg and arg[i] do
  if arg[i] == "--agents" and arg[i + 1] then
    counts = {}
    for n in arg[i + 1]:gmatch("%d+") do counts[#counts + 1] = tonumber(n) end
    i = i + 2
  elseif arg[i] == "--threads" and arg[i + 1] then
    thread_counts = {}
    for t in arg[i + 1]:gmatch("[^,]+") do
      local n = math.tointeger(tonumber(t))
      if not n or n < 1 then error("bench fidelity: --threads takes whole numbers >= 1, like 1,2 (got '" .. arg[i + 1] .. "')") end
      thread_counts[#thread_counts + 1] = n
    end
    i = i + 2
  elseif arg[i] == "--plot" and arg[i + 1] then
    plot_path = arg[i + 1]
    -- fail now, not after the sweep: the file must be writable
    local f, why = io.open(plot_path, "wb")
    if not f then error("bench fidelity: cannot write the plot: " .. why) end
    f:close()
    i = i + 2
  elseif arg[i] == "--spread" and (arg[i + 1] == "on" or arg[i + 1] == "off") then
    spread = arg[i + 1] == "on"
    i = i + 2
  elseif arg[i] == "--seconds" and arg[i + 1] then
    seconds = assert(tonumber(arg[i + 1]), "--seconds takes a number")
    i = i + 2
  else
    error("bench fidelity: unknown argument '" .. tostring(arg[i]) .. "' (--agents N,N,... --seconds S --threads T,T --spread on|off --plot FILE.png)")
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

-- each agent's personal tree (bench_sweep_tree.lua: bench behavior times it too)
local sweep_tree = require "bench_sweep_tree"

local function median(t) table.sort(t); return t[(#t + 1) // 2] end

-- One sweep point: returns ms per step and its split (animation,
-- navigation, behavior, other), the median of three timed windows.
local function measure(n, threads)
  local world = adapt.world{ seed = 1, threads = threads }
  local side = math.ceil(math.sqrt(n))
  local spacing = 2.5
  local obj = ground_obj(math.max(20, side * spacing / 2 + 12))
  assert(world:build_navmesh{ obj = obj, max_agents = n + 16, tile_size = 128 })
  os.remove(obj)
  -- twice: a closed world's finalizer lets go of what it held only in the first
  collectgarbage("collect"); collectgarbage("collect")
  local heap_before = collectgarbage("count") -- KB, before anyone exists
  local director = adapt.scheduler(world, { hz = 30, spread = spread })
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
  director.tick = function(self, lane) local t0 = adapt.wall_clock(); tick(self, lane); behavior = behavior + adapt.wall_clock() - t0 end
  -- each step's wall time: from one on_step call to the next
  local steps, last = {}, nil
  world:on_step(function()
    local t = adapt.wall_clock()
    if last then steps[#steps + 1] = t - last end
    last = t
  end)
  -- warm up: everyone walking, gesturing, reaching, and the ragdoll hits
  -- (the first at 3 to 7 s) under way, so the timed windows see the steady
  -- state (a 2 s warm-up timed the crowd before anyone had been hit)
  world:run{ seconds = 8 }
  local rows, all = {}, {}
  for _ = 1, 3 do
    behavior = 0
    world:profile(true)
    local frames = math.max(10, math.floor(seconds * 60)) -- a second each by default: a window sees a fifth of the hit cycle
    steps, last = {}, nil
    local t0 = adapt.wall_clock()
    world:run{ frames = frames }
    local total = adapt.wall_clock() - t0
    local p = world:profile()
    world:profile(false)
    for _, d in ipairs(steps) do all[#all + 1] = d end
    rows[#rows + 1] = { total / frames * 1e3, p.animation / frames * 1e3, p.navigation / frames * 1e3, behavior / frames * 1e3,
                        (total - p.animation - p.navigation - behavior) / frames * 1e3 }
  end
  table.sort(all)
  table.sort(rows, function(a, b) return a[1] < b[1] end)
  local r = rows[2]
  r[8], r[9] = (all[math.max(1, math.ceil(#all * 0.95))] or 0) * 1e3, (all[#all] or 0) * 1e3
  all, steps = nil, {} -- the bench's own arrays are not the agents' heap
  collectgarbage("collect")
  local heap_kb = (collectgarbage("count") - heap_before) / n -- the Lua heap each agent keeps, live
  r[6], r[7] = heap_kb, world:time()
  world:close()
  collectgarbage()
  return r
end

local series = {}
for _, threads in ipairs(thread_counts) do
  print(("threads %d"):format(threads))
  print(("%-8s %10s %8s %12s %10s %10s %10s %10s"):format("agents", "ms/step", "Hz", "us/agent", "anim ms", "nav ms", "behav ms", "other ms"))
  local line = { label = threads == 1 and "1 thread" or (threads .. " threads"), x = {}, y = {} }
  for _, n in ipairs(counts) do
    local r = measure(n, threads)
    print(("%-8d %10.3f %8.1f %12.2f %10.3f %10.3f %10.3f %10.3f"):format(n, r[1], 1000 / r[1], r[1] * 1000 / n, r[2], r[3], r[4], r[5]))
    print(("bench fidelity agents=%d ms_per_step=%.4f hz=%.2f us_per_agent=%.3f threads=%d animation_ms=%.4f navigation_ms=%.4f behavior_ms=%.4f other_ms=%.4f behavior_us_per_tick=%.3f lua_kb_per_agent=%.2f simulated_s=%.1f p95_ms=%.4f max_ms=%.4f spread=%d")
      :format(n, r[1], 1000 / r[1], r[1] * 1000 / n, threads, r[2], r[3], r[4], r[5], r[4] * 1000 * 2 / n, r[6], r[7], r[8], r[9], spread and 1 or 0))
    io.stdout:flush()
    line.x[#line.x + 1], line.y[#line.y + 1] = n, 1000 / r[1]
  end
  series[#series + 1] = line
end

if plot_path then
  local plot = require "adapt.plot"
  local ok, why = plot.loglog(plot_path, {
    title = "adapt bench fidelity: update rate at full fidelity (no rendering)",
    x_label = "agents", y_label = "steps per second (Hz)",
    series = series, lines = { { y = 60, label = "60 Hz" } },
  })
  if not ok then error("bench fidelity: " .. why) end
  print("plot: " .. plot_path)
end
