-- The `adapt bench behavior` workload: N agents on the mesh-free navigation,
-- each with the wander personal tree (events/wander.lua), then at 1000 with
-- the full-fidelity sweep's tree (bench_sweep_tree.lua: wander, a gesture
-- loop and a reach loop in parallel); the time of the scheduler's behavior
-- ticks alone (the world steps between them are not counted), per agent per
-- tick. Median of 5 runs of 30 ticks each. Then the same ticks back to back
-- with no world steps between (warm caches): the difference is what the
-- world's steps evict.
local adapt = require "adapt"
local wander = require "events.wander"
local sweep = require "bench_sweep_tree"

local function median(t)
  table.sort(t)
  return t[(#t + 1) // 2]
end

for _, case in ipairs{ { 100, "wander", wander }, { 1000, "wander", wander }, { 1000, "sweep", sweep } } do
  local n, tree_name, tree = case[1], case[2], case[3]
  local world = adapt.world{ seed = 1 }
  world:use_local_navigation()
  local director = adapt.scheduler(world, { hz = 30 })
  local side = math.ceil(math.sqrt(n))
  for i = 0, n - 1 do
    local c = world:spawn{ name = "w" .. i, at = { (i % side) * 2.5, 0, (i // side) * 2.5 } }
    director:set_personal(c, tree)
  end
  -- the scheduler ticks inside world steps; time them by wrapping tick
  local spent, ticks = 0, 0
  local tick = director.tick
  director.tick = function(self)
    local t0 = os.clock()
    tick(self)
    spent, ticks = spent + (os.clock() - t0), ticks + 1
  end
  world:run{ seconds = 1 } -- warm up: everyone under way
  local runs = {}
  for _ = 1, 5 do
    spent, ticks = 0, 0
    world:run{ seconds = 1 }
    runs[#runs + 1] = spent / ticks / n * 1e6
  end
  local us = median(runs)
  director.tick = tick
  local warm = {}
  for _ = 1, 5 do
    local t0 = os.clock()
    for _ = 1, 30 do director:tick() end
    warm[#warm + 1] = (os.clock() - t0) / 30 / n * 1e6
  end
  local warm_us = median(warm)
  print(("%-28s %6d agents %10.3f us per agent tick (%.3f back to back)"):format("behavior (" .. tree_name .. ")", n, us, warm_us))
  print(("bench behavior agents=%d tree=%s us_per_agent_tick=%.4f back_to_back=%.4f"):format(n, tree_name, us, warm_us))
  world:close()
end
