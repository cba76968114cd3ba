-- scripts/bml.lua: the stage for `adapt bml FILE.xml [--character NAME]`.
-- The default scene's plaza and its four characters, standing; the block in
-- FILE.xml runs on NAME (default ada), its feedback is printed as it comes,
-- and the run ends half a second after the block does (or after 60 s).
-- Targets in the block can name the others (ada, boris, anna, carl) or
-- their joints ("boris:head"), or points ("1 1.5 2").
local adapt = require "adapt"

local file, name = arg[1], arg[2] or "ada"
if not file then error("usage: adapt bml FILE.xml [--character NAME]", 0) end
local f, why = io.open(file, "rb")
if not f then error("adapt bml: " .. why, 0) end
local xml = f:read("a")
f:close()

local world = adapt.world{ scene = "plaza", seed = 1 }
world:use_local_navigation()
local cast = {
  world:spawn{ name = "ada",   at = { -1.0, 0, 0.0 }, heading = adapt.degrees(60) },
  world:spawn{ name = "boris", at = {  1.2, 0, 1.2 }, heading = adapt.degrees(-120) },
  world:spawn{ name = "anna",  at = { 3.0, 0, -2.0 }, heading = adapt.degrees(-60) },
  world:spawn{ name = "carl",  at = {  4.0, 0, 0.5 }, heading = adapt.degrees(-90) },
}
local who = world:find(name)
if not who then
  local names = {}
  for _, c in ipairs(cast) do names[#names + 1] = c.name end
  error(("adapt bml: no character '%s' (%s)"):format(name, table.concat(names, ", ")), 0)
end
for _, c in ipairs(cast) do if c ~= who then c:face(who) end end

-- a camera beside the character and the one nearest it, seeing both
local other = who == cast[2] and cast[1] or cast[2]
local ax, _, az = who:position()
local bx, _, bz = other:position()
local mx, mz, dx, dz = (ax + bx) / 2, (az + bz) / 2, bx - ax, bz - az
local d = math.max(math.sqrt(dx * dx + dz * dz), 1e-3)
world:camera{ eye = { mx - dz / d * 4.5, 1.6, mz + dx / d * 4.5 }, target = { mx, 1.0, mz } }

local block, err = who:bml(xml)
if not block then error(err, 0) end
local quiet = os.getenv("ADAPT_QUIET")
local function show(r)
  if quiet then return end
  local what = r.type
  if r.behavior then what = what .. " " .. r.behavior .. (r.sync and (":" .. r.sync) or "") end
  print(("bml %7.3f %s%s"):format(r.time, what, r.message and ("  " .. r.message) or ""))
end
for _, r in ipairs(block.feedback) do show(r) end
block:on(show)

local limit, ended, stopped = 60, nil, false
while world:time() < limit do
  if block.status ~= "running" and block.status ~= "pending" then
    ended = ended or world:time()
    if world:time() - ended >= 0.5 then break end
  end
  if not world:run{ frames = 1 } then stopped = true; break end -- --frames, --seconds, a closed window
end
print(("bml block '%s' %s after %.2f s%s"):format(block.id, block.status, ended or world:time(),
                                                   block.why and (": " .. block.why) or ""))
summary = { block = block.id, status = block.status, warnings = #block.warnings }
if block.status ~= "done" and not stopped then error(("bml: block '%s' %s"):format(block.id, block.status), 0) end
