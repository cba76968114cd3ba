-- scripts/narrative.lua: the story the ADAPT paper ends with (section 7.3).
--
-- Ben hands Ann a phone. She takes the call and wanders about while she
-- talks, looking at whatever catches her eye, then hangs up and hands the
-- phone back. Looking round, she spots her friends Carl and Dana, and the
-- three of them fall into conversation. A boy throws a ball at Carl; the
-- conversation breaks off, the boy runs, and the three give chase -- but he
-- slips away through a crowd that is crossing the square on its way to the
-- theater, where each of them looks for a free chair and sits down. The
-- friends give up, come back together, and their conversation goes on where
-- it stopped.
--
-- Every beat is an event from events/, started by a trigger: a time, the
-- end of another event, a sight, a collision, a key (1: the boy throws
-- now). Run it with
-- `adapt run scripts/narrative.lua` (a window when there is a display; the
-- camera follows the action) or headless; `story` below is what the test
-- (tests/lua/narrative_spec.lua) reads.
local adapt = require "adapt"
local bt = require "adapt.bt"
local hand_over = require "events.hand_over"
local phone_call = require "events.phone_call"
local conversation = require "events.group_conversation"
local chase = require "events.chase"
local flee = require "events.flee"
local go_to_theater = require "events.go_to_theater"
local wander = require "events.wander"

local story = { beats = {} }

--- Builds the scene in a new world (seed: the story's one random choice
-- after another) and returns it with its director and cast.
function story.make(seed)
  local world = adapt.world{ scene = "plaza", seed = seed or 7 }
  world:use_local_navigation()
  local director = adapt.scheduler(world)
  local function beat(what) story.beats[#story.beats + 1] = { t = world:time(), what = what } end
  story.beats = {}

  -- the square: a fountain, a mural, a statue to look at; a theater of five chairs
  world:add_block{ at = { 3, 0, -5 }, size = { 1.4, 0.6, 1.4 }, color = { 0.35, 0.5, 0.7 } }
  adapt.interest{ name = "fountain", at = { 3, 0.8, -5 }, world = world }
  adapt.interest{ name = "mural", at = { -1, 1.2, -8.8 }, world = world }
  adapt.interest{ name = "statue", at = { -5.7, 1.6, -6 }, world = world }
  adapt.interest{ name = "crates", at = { 8, 0.8, -3 }, world = world }
  local chairs = adapt.theater{ at = { 3.5, 0, 12 }, rows = 1, seats = 5, heading = 0, world = world }

  local cast = {
    ann = world:spawn{ name = "ann", at = { -1, 0, -3 }, heading = math.pi },
    ben = world:spawn{ name = "ben", at = { -2.5, 0, -1.5 } },
    carl = world:spawn{ name = "carl", at = { -4, 0, 4 } },
    dana = world:spawn{ name = "dana", at = { -5, 0, 5.5 } },
    kid = world:spawn{ name = "kid", at = { 10, 0, 1 }, scale = 0.6 },
    crowd = {},
  }
  for i = 1, 6 do
    cast.crowd[i] = world:spawn{ name = "walker" .. i, at = { i % 2 == 0 and 5.0 or 6.4, 0, -0.6 + i * 0.8 }, heading = 0 }
  end
  local phone = world:place{ at = { 0, 0, 0 }, radius = 0.05, mass = 0.2 }
  cast.ben:attach(phone, "hand_r")
  director:set_personal(cast.carl, wander)
  director:set_personal(cast.dana, wander)
  story.world, story.director, story.cast, story.chairs, story.phone = world, director, cast, chairs, phone

  -- 1. Ben hands Ann the phone
  local given = director:trigger{ event = hand_over, at = 1,
    cast = function() beat("Ben hands Ann the phone"); return { cast.ben, cast.ann }, { prop = phone } end }
  -- 2. once she has it, the call: she wanders and looks about
  story.call = director:trigger{ event = phone_call, after = hand_over, outcome = "success",
    cast = function(_, _, info)
      if info.instance ~= given.started[1] then return nil end
      beat("Ann takes the call"); return { cast.ann }, { seconds = 16, around = 3 }
    end }
  -- 3. the call over, she hands it back
  local returned = director:trigger{ event = hand_over, after = phone_call,
    cast = function() beat("Ann hangs up and hands the phone back"); return { cast.ann, cast.ben }, { prop = phone } end }
  -- 4. free again, she spots her friends: the three talk, on a spot between them
  local talk = director:trigger{ event = conversation[3], once = true, sees = { who = cast.ann, what = { cast.carl, cast.dana }, range = 15 },
    cast = function()
      if director:doing(cast.ann) ~= "idle" or not returned.started[1] or returned.started[1].state ~= "success" then return nil end
      local x1, _, z1 = cast.ann:position()
      local x2, _, z2 = cast.carl:position()
      beat("Ann spots Carl and Dana")
      return { cast.ann, cast.carl, cast.dana }, { { (x1 + x2) / 2, 0, (z1 + z2) / 2 }, { turns = 14 } }
    end }
  story.talk, story.given, story.returned = talk, given, returned
  -- 5. a while into the conversation the boy throws a ball at Carl ...
  local throw = adapt.event{ name = "throw", roles = { "thrower" }, priority = 0.8, params = { at = false },
    tree = function(thrower, p)
      local target = p.at -- an actor, not part of the cast: the throw must not take him from his talk
      return bt.sequence {
        thrower:go_to(function() -- six metres from the target, on the side the crowd will cross
          local x, _, z = target.character:position()
          return { x + 6, 0, z }
        end),
        thrower:face(target),
        bt.leaf(function()
          local x, y, z = thrower.character:joint_position("hand_r")
          beat("the boy throws a ball at Carl")
          story.ball = assert(world:throw_at{ from = { x, y + 0.3, z }, target = target.character, speed = 12, by = thrower.character })
          return true
        end),
      }
    end }
  local throwing = director:trigger{ event = throw, once = true, when = function()
      local t = talk.started[1]
      return t and t.state == "running" and world:time() > (story.talk_began or math.huge) + 4
    end, cast = function() return { cast.kid }, { at = adapt.actor(cast.carl) } end }
  -- (or now: key 1 in the window, or adapt.command("1") at the console)
  director:trigger{ event = throw, once = true, command = "1", cast = function()
      local t = talk.started[1]
      if not (t and t.state == "running") or throwing.started[1] then return nil end
      return { cast.kid }, { at = adapt.actor(cast.carl) }
    end }
  -- ... and as he throws, a crowd starts across the square for the theater
  story.crowd = director:trigger{ event = go_to_theater[#cast.crowd], once = true, after = throw,
    cast = function() beat("the crowd sets off for the theater"); return cast.crowd, { chairs = chairs, entrance = { 5.9, 0, 9.5 } } end }
  -- 6. the ball hits: the boy runs, the three chase him
  story.flee = director:trigger{ event = flee, collision = true, once = true, cast = function(hit, _, info)
      if hit ~= cast.carl or info.thrower ~= cast.kid then return nil end
      beat("the ball hits Carl; the boy runs"); return { cast.kid }, { from = cast.carl, far = 16 }
    end }
  story.chase = director:trigger{ event = chase[3], collision = true, once = true, cast = function(hit, _, info)
      if hit ~= cast.carl or info.thrower ~= cast.kid then return nil end
      beat("the three give chase"); return { cast.ann, cast.carl, cast.dana }, { runaway = cast.kid, give_up = 11, timeout = 4.5 }
    end }
  director:trigger{ event = adapt.event{ name = "gave up", roles = { "a" }, tree = function() return bt.succeed() end },
    after = chase[3], outcome = "failure",
    cast = function() beat("the boy gets away; the friends go back to their talk"); return { cast.ben } end }

  -- what the story noticed along the way
  world:on_step(function()
    local t = talk.started[1]
    if t and t.state == "running" and not story.talk_began then story.talk_began = world:time() end
  end)
  return story
end

--- A camera that follows the action: whoever the newest running event has
-- (the highest priority first), seen from the side, easing from one to the next.
function story.follow_camera()
  local world, director = story.world, story.director
  local cx, cz, eye
  world:on_step(function()
    local best, focus
    for _, inst in ipairs(director.events) do
      if inst.state == "running" and (not best or inst.event.priority >= best.event.priority) and inst.event.name ~= "gave up" then
        best, focus = inst, inst.cast
      end
    end
    focus = focus or { { character = story.cast.ann } }
    local x, z = 0, 0
    for _, a in ipairs(focus) do local px, _, pz = a.character:position(); x, z = x + px, z + pz end
    x, z = x / #focus, z / #focus
    if not cx then cx, cz = x, z end
    local k = 1 - math.exp(-world:dt() / 0.8)
    cx, cz = cx + (x - cx) * k, cz + (z - cz) * k
    eye = { cx + 6, 3.6, cz - 7.5 }
    world:camera{ eye = eye, target = { cx, 0.8, cz } }
  end)
end

-- Run as a scene (a test requires it as a module instead).
if ... ~= "scripts.narrative" then
  story.make(7)
  story.follow_camera()
  local printed = 0
  story.world:on_step(function()
    while printed < #story.beats do
      printed = printed + 1
      print(("%5.1f s  %s"):format(story.beats[printed].t, story.beats[printed].what))
    end
  end)
  story.world:run{ seconds = 80 }
  local seated = 0
  for _, chair in ipairs(story.chairs) do if chair.occupant then seated = seated + 1 end end
  print(("%5.1f s  the end: %d of %d in the crowd seated"):format(story.world:time(), seated, #story.cast.crowd))
end

return story
