--- The inspector overlay's text (window key I; `adapt run --overlay` draws it
-- into headless frames too): the characters with what each is doing, the
-- selected one's behavior tree with every node's live status, its pose
-- graph's weights with the choreographers updated or bypassed this frame,
-- what each character is saying (a BML speech) or how far along its
-- footprints it is, and the last reload error. Tab selects the next character.
-- @module adapt.inspect
local reload = require "adapt.reload"
local behavior = require "adapt.behavior"
local bml = require "adapt.bml"

local inspect = {}

local function tree_lines(snap, depth, out)
  out[#out + 1] = ("%s%s%s  %s"):format(("  "):rep(depth), snap.name, snap.who and (" (" .. snap.who .. ")") or "", snap.status)
  for _, c in ipairs(snap.children or {}) do tree_lines(c, depth + 1, out) end
  return out
end

--- The overlay for `world`, character number `selected` (1-based, wraps)
-- or the character of that name.
function inspect.text(world, selected)
  local lines = {}
  local status = reload.status()
  if status.error then lines[#lines + 1] = "RELOAD FAILED, the previous version runs: " .. status.error end
  local characters = world:characters()
  if #characters == 0 then
    lines[#lines + 1] = "no characters"
    return table.concat(lines, "\n")
  end
  local index
  if type(selected) == "string" then -- by name (adapt run --inspect NAME); the first when there is none
    for i, c in ipairs(characters) do if c.name == selected then index = i end end
  end
  index = index or ((type(selected) == "number" and selected or 1) - 1) % #characters + 1
  local chosen = characters[index]
  local scheds = behavior.schedulers()
  lines[#lines + 1] = ("t = %.2f s   characters (Tab: next):"):format(world:time())
  for i, c in ipairs(characters) do
    local doing, failure = "-", nil
    for _, s in ipairs(scheds) do
      if s.world == world then doing, failure = s:doing(c), s:failure(c) or failure end
    end
    lines[#lines + 1] = ("%s %-12s %s"):format(i == index and ">" or " ", c.name, doing)
    if failure then lines[#lines + 1] = ("  %-12s FAILED %s"):format("", failure) end
    local said = bml.speech(c)
    if said then lines[#lines + 1] = ("  %-12s says: \"%s\""):format("", said) end
    if c:flag("footsteps") > 0.5 then
      lines[#lines + 1] = ("  %-12s on footprints: %d landed"):format("", c:flag("footstep"))
    end
  end
  -- the selected one's trees
  for _, s in ipairs(scheds) do
    if s.world == world then
      for _, t in ipairs(s:snapshot()) do
        for _, who in ipairs(t.who) do
          if who == chosen.name then
            lines[#lines + 1] = ""
            lines[#lines + 1] = t.title
            tree_lines(t.tree, 1, lines)
          end
        end
      end
    end
  end
  -- and its pose graph
  local g = chosen:graph_state()
  local names = {}
  for name in pairs(g.weights) do names[#names + 1] = name end
  table.sort(names)
  local weights = {}
  for _, name in ipairs(names) do weights[#weights + 1] = ("%s %.2f"):format(name, g.weights[name]) end
  lines[#lines + 1] = ""
  lines[#lines + 1] = chosen.name .. "'s graph: " .. table.concat(weights, "  ")
  lines[#lines + 1] = "  updated: " .. table.concat(g.updated, " ")
  lines[#lines + 1] = "  bypassed: " .. table.concat(g.bypassed, " ")
  return table.concat(lines, "\n")
end

-- ---- the live inspector's data (adapt run --inspect-port) --------------------

-- Each world's event instances seen so far, with the times their states
-- changed: { inst, name, cast, history = { {t, state}, ... } } (the last 60).
local timelines = setmetatable({}, { __mode = "k" })

local function timeline(world, now)
  local tl = timelines[world]
  if not tl then tl = { list = {}, by = {} }; timelines[world] = tl end
  for _, s in ipairs(behavior.schedulers()) do
    if s.world == world then
      for _, inst in ipairs(s.events) do
        if not tl.by[inst] then
          local cast = {}
          for i, a in ipairs(inst.cast) do cast[i] = a.name end
          local entry = { inst = inst, name = inst.event.name, cast = cast, history = {} }
          tl.by[inst] = entry
          tl.list[#tl.list + 1] = entry
          if #tl.list > 60 then tl.by[table.remove(tl.list, 1).inst] = nil end
        end
      end
    end
  end
  local out = {}
  for i, e in ipairs(tl.list) do
    local last = e.history[#e.history]
    if not last or last.state ~= e.inst.state then e.history[#e.history + 1] = { t = now, state = e.inst.state } end
    out[i] = { name = e.name, cast = e.cast, state = e.inst.state, why = e.inst.why, history = e.history }
  end
  return out
end

--- Everything the browser inspector shows, as a table for JSON: the time,
-- the last reload error, every character (where, what it does, its last
-- failure, its graph's weights and the nodes updated and bypassed), every
-- tree with its nodes' statuses, and the events with their state changes.
function inspect.state(world)
  local now = world:time()
  local out = { t = now, frame = world:frame(), reload_error = reload.status().error, characters = {}, trees = {} }
  local scheds = behavior.schedulers()
  for i, c in ipairs(world:characters()) do
    local x, y, z = c:position()
    local doing, failure = "idle", nil
    for _, s in ipairs(scheds) do
      if s.world == world then doing, failure = s:doing(c), s:failure(c) or failure end
    end
    local g = c:graph_state()
    out.characters[i] = { name = c.name, x = x, y = y, z = z, heading = c:heading(), doing = doing, failure = failure,
                          says = bml.speech(c), weights = g.weights, updated = g.updated, bypassed = g.bypassed }
  end
  for _, s in ipairs(scheds) do
    if s.world == world then
      for _, t in ipairs(s:snapshot()) do out.trees[#out.trees + 1] = t end
    end
  end
  out.events = timeline(world, now)
  return out
end

return inspect
