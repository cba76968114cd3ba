--- Scripted scene tests: run a scene to a time or a condition, and say
-- what it should have done, in words a scene author uses. With busted
-- (`adapt test FILE...` sets the paths):
--
--   local testing = require "adapt.testing"
--   local expect = testing.expect
--   describe("the meeting", function()
--     it("ends with the two talking", function()
--       local world, cast = testing.scene{ seed = 3, cast = { "ann", "bob" } }
--       local talk = testing.director(world):start(conversation, { cast.ann, cast.bob }, { { 0, 0, 1 } })
--       expect(talk):to_succeed_within(30)
--       expect(cast.ann):to_have_played("G1")
--     end)
--   end)
--
-- An expectation runs the world until it holds, or fails after its time
-- with a message that says what it saw: where the character was, and the
-- node statuses of its trees (the last ones the scheduler ran).
-- @module adapt.testing
local adapt = require "adapt"
local actor = require "adapt.actor"
local behavior = require "adapt.behavior"

local testing = {}

--- A world for a test: def.scene (default "plaza"; false: none), def.seed
-- (default 1), def.navigation ("local", the default; "navmesh"; false), and
-- def.cast, a list of names (or {name =, at =, ...} spawn tables) spawned
-- 1.5 m apart along x. Returns the world and the cast by name.
function testing.scene(def)
  def = def or {}
  local world = assert(adapt.world{ scene = def.scene == nil and "plaza" or def.scene or nil, seed = def.seed or 1 })
  local nav = def.navigation == nil and "local" or def.navigation
  if nav == "local" then world:use_local_navigation()
  elseif nav == "navmesh" then assert(world:build_navmesh{})
  elseif nav then error("testing.scene: navigation is \"local\", \"navmesh\" or false", 2) end
  local cast = {}
  for i, who in ipairs(def.cast or {}) do
    local spec = type(who) == "table" and who or { name = who }
    spec.at = spec.at or { (i - 1) * 1.5, 0, 0 }
    cast[spec.name] = assert(world:spawn(spec))
  end
  return world, cast
end

local directors = setmetatable({}, { __mode = "k" })

--- The world's scheduler for a test (made on first use; traced, so a
-- failing expectation can show the trees' statuses).
function testing.director(world)
  directors[world] = directors[world] or adapt.scheduler(world, { trace = true })
  return directors[world]
end

--- Runs the world until `until_` (a function) is true or `seconds` have
-- passed; true when the condition held (false at the time limit).
function testing.run(world, seconds, until_)
  local stop = world:time() + seconds
  while world:time() < stop - 1e-9 do
    if until_ and until_() then return true end
    world:step()
  end
  return until_ == nil or until_() and true or false
end

-- What a character was doing, for a failing expectation: where, and the
-- latest status of each node of its trees.
local function account(c)
  local lines = {}
  local x, y, z = c:position()
  lines[#lines + 1] = ("'%s' at (%.2f, %.2f, %.2f), heading %.0f degrees"):format(c.name, x, y, z, math.deg(c:heading()))
  for _, s in ipairs(behavior.schedulers()) do
    if s.world == c.world then
      lines[#lines + 1] = "  doing: " .. s:doing(c)
      if s:failure(c) then lines[#lines + 1] = "  last failure: " .. s:failure(c) end
      for _, t in ipairs(s:snapshot()) do
        for _, who in ipairs(t.who) do
          if who == c.name then
            local function walk(n, depth)
              lines[#lines + 1] = ("  %s%s  %s"):format(("  "):rep(depth), n.name, n.status)
              for _, child in ipairs(n.children or {}) do walk(child, depth + 1) end
            end
            lines[#lines + 1] = "  " .. t.title
            walk(t.tree, 1)
          end
        end
      end
    end
  end
  return table.concat(lines, "\n")
end

local Expectation = {}
Expectation.__index = Expectation

--- expect(x): x is an event instance (from director:start) or a character.
function testing.expect(subject)
  return setmetatable({ subject = subject }, Expectation)
end

local function character_of(x)
  if type(x) == "table" and x.character then return x.character end
  return x
end

local function world_of(x)
  if type(x) == "table" and x.cast then return x.cast[1].character.world end
  return character_of(x).world
end

-- Under busted an expectation that does not hold is a test failure (a
-- luassert assertion), elsewhere an error; either way with the account.
local has_luassert, luassert = pcall(require, "luassert")
local function fail(message, who)
  local parts = { message }
  for _, c in ipairs(who) do parts[#parts + 1] = account(character_of(c)) end
  local text = table.concat(parts, "\n")
  if has_luassert then luassert(false, text, 2) end
  error(text, 3)
end

--- The event instance succeeds within `seconds` of simulation.
function Expectation:to_succeed_within(seconds)
  local inst = self.subject
  if type(inst) ~= "table" or not inst.event then error("to_succeed_within: expect(an event instance)", 2) end
  local done = testing.run(world_of(inst), seconds, function()
    return inst.state ~= "waiting" and inst.state ~= "running" and inst.state ~= "queued" and inst.state ~= "terminating"
      and inst.state ~= "suspending" and inst.state ~= "suspended"
  end)
  if inst.state ~= "success" then
    fail(("event '%s' %s after %g s%s"):format(inst.event.name, done and ("ended " .. inst.state) or ("still " .. inst.state), seconds,
         inst.why and (": " .. inst.why) or ""), inst.cast)
  end
  return self
end

--- The character stands within `tolerance` metres (default 0.3) of `point`
-- within `seconds` (default 30).
function Expectation:to_reach(point, tolerance, seconds)
  local c = character_of(self.subject)
  tolerance, seconds = tolerance or 0.3, seconds or 30
  local function near()
    local x, _, z = c:position()
    return (x - point[1]) ^ 2 + (z - point[3]) ^ 2 <= tolerance ^ 2
  end
  if not testing.run(c.world, seconds, near) then
    fail(("'%s' did not come within %.2f m of (%.2f, %.2f) in %g s"):format(c.name, tolerance, point[1], point[3], seconds), { c })
  end
  return self
end

--- The character is seated on `chair` (its hips over the seat, within 5 cm)
-- within `seconds` (default 30).
function Expectation:to_be_seated_on(chair, seconds)
  local c = character_of(self.subject)
  seconds = seconds or 30
  local function seated()
    if c:flag("is_seated") < 0.5 then return false end
    local x, _, z = c:joint_position("hips")
    return (x - chair.at[1]) ^ 2 + (z - chair.at[3]) ^ 2 <= 0.05 ^ 2
  end
  if not testing.run(c.world, seconds, seated) then
    local x, _, z = c:joint_position("hips")
    fail(("'%s' is not seated on '%s' after %g s (hips %.2f m from its seat)"):format(c.name, chair.name, seconds,
         math.sqrt((x - chair.at[1]) ^ 2 + (z - chair.at[3]) ^ 2)), { c })
  end
  return self
end

--- The character has played gesture `name` (an Actor gesture leaf that
-- finished), or does within `seconds` (default 0: it already has).
function Expectation:to_have_played(name, seconds)
  local c = character_of(self.subject)
  local a = actor.new(c)
  local function played()
    for _, n in ipairs(a.played or {}) do if n == name then return true end end
    return false
  end
  if not testing.run(c.world, seconds or 0, played) then
    fail(("'%s' has not played '%s' (it played: %s)"):format(c.name, name, #(a.played or {}) > 0 and table.concat(a.played, ", ") or "nothing"), { c })
  end
  return self
end

--- expect(director):to_have_run(pattern, status): the scheduler's trace
-- (testing.director keeps one) has a node whose path matches `pattern` (a
-- Lua pattern) reported with `status` (default "success") -- the trace of
-- node statuses, for what no other expectation names.
function Expectation:to_have_run(pattern, status)
  local s = self.subject
  if type(s) ~= "table" or not s.trace then error("to_have_run: expect(a traced scheduler: testing.director(world))", 2) end
  status = status or "success"
  for _, r in ipairs(s.trace) do
    if r.status == status and r.path:match(pattern) then return self end
  end
  local seen = {}
  for i = math.max(1, #s.trace - 9), #s.trace do seen[#seen + 1] = s.trace[i].path .. " " .. s.trace[i].status end
  fail(("no node matching '%s' reported %s (the last ones: %s)"):format(pattern, status, table.concat(seen, "; ")), {})
end

return testing
