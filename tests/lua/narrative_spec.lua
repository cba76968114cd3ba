-- The paper's closing story (scripts/narrative.lua), run headless with a
-- fixed seed: each beat in its time window, as the README tells it.
package.path = "./?.lua;" .. package.path
local story = require "scripts.narrative"

local function dist(a, b)
  local ax, _, az = a:position()
  local bx, _, bz = b:position()
  return math.sqrt((ax - bx) ^ 2 + (az - bz) ^ 2)
end

-- Runs the story for `seconds`, recording what the beats need; also a
-- digest of everyone's root every half second (for determinism).
local function run(seed, seconds)
  story.make(seed)
  local w, c = story.world, story.cast
  local rec = { holders = {}, digest = {}, call_moved = 0, phone_at_ear = 0, fastest_chaser = 0 }
  local last_holder
  local call_start
  local everyone = { c.ann, c.ben, c.carl, c.dana, c.kid }
  for _, p in ipairs(c.crowd) do everyone[#everyone + 1] = p end
  w:on_step(function()
    local holder = (c.ann:held() and "ann") or (c.ben:held() and "ben") or "nobody"
    if holder ~= last_holder then rec.holders[#rec.holders + 1] = holder; last_holder = holder end
    local call = story.call.started[1]
    if call and call.state == "running" then
      local x, _, z = c.ann:position()
      call_start = call_start or { x, z }
      rec.call_moved = math.max(rec.call_moved, math.sqrt((x - call_start[1]) ^ 2 + (z - call_start[2]) ^ 2))
      local _, hy = c.ann:joint_position("hand_r")
      local _, head = c.ann:joint_position("head")
      if c.ann:flag("is_gesturing") > 0.5 and hy > head - 0.35 then rec.phone_at_ear = rec.phone_at_ear + w:dt() end
    end
    local chase = story.chase.started[1]
    if chase and chase.state == "running" then
      for _, n in ipairs { "ann", "carl", "dana" } do
        local vx, _, vz = c[n]:velocity()
        rec.fastest_chaser = math.max(rec.fastest_chaser, math.sqrt(vx * vx + vz * vz))
      end
      rec.chase_gap = math.min(dist(c.ann, c.kid), dist(c.carl, c.kid), dist(c.dana, c.kid))
    end
    if w:frame() % 30 == 0 then
      local line = {}
      for i, p in ipairs(everyone) do local x, _, z = p:position(); line[i] = ("%.4f,%.4f"):format(x, z) end
      rec.digest[#rec.digest + 1] = table.concat(line, ";")
    end
  end)
  w:run{ seconds = seconds }
  rec.digest = table.concat(rec.digest, "\n")
  return rec
end

describe("the narrative scene", function()
  local rec
  setup(function() rec = run(7, 80) end)

  local function beat(pattern)
    for _, b in ipairs(story.beats) do if b.what:match(pattern) then return b.t end end
  end

  it("hands the phone over and back: it changes hands twice", function()
    assert.are.same({ "ben", "ann", "ben" }, rec.holders)
    assert.is_true(beat("Ben hands Ann") < 2)
    assert.is_true(beat("hands the phone back") < 25)
  end)

  it("has Ann wander while she talks on the phone, looking at things she sees", function()
    local call = story.call.started[1]
    assert.are.equal("success", call.state)
    assert.is_true(rec.call_moved > 1.5, "she wandered " .. rec.call_moved .. " m")
    assert.is_true(rec.phone_at_ear > 12, "the phone at her ear for " .. rec.phone_at_ear .. " s")
    local looked = 0
    for _ in pairs(call.board.looked_at) do looked = looked + 1 end
    assert.is_true(looked >= 2, "she looked at " .. looked .. " objects of interest")
  end)

  it("starts the conversation of three once she has seen her friends", function()
    local talk = story.talk.started[1]
    assert.is_truthy(talk)
    assert.are.equal("conversation of 3", talk.event.name)
    assert.is_true(beat("spots Carl and Dana") > beat("hands the phone back"))
    assert.is_true(story.talk_began < 30)
  end)

  it("is interrupted by the ball, and resumed afterwards, not restarted", function()
    local hit
    for _, h in ipairs(story.world:hits()) do if h.character == story.cast.carl and h.thrower == story.cast.kid then hit = h end end
    assert.is_truthy(hit, "the ball did not hit Carl")
    assert.is_true(hit.time > story.talk_began and hit.time < 50, ("hit at %.1f s, the talk began at %.1f s"):format(hit.time, story.talk_began))
    local talk = story.talk.started[1]
    assert.are.equal(1, talk.resumed)
    assert.are.equal(1, #story.talk.started) -- the same conversation went on
    assert.is_true(talk.state == "running" or talk.state == "success", ("the talk ended %s: %s"):format(tostring(talk.state), tostring(talk.why)))
  end)

  it("chases at running speed and fails with the boy beyond reach", function()
    local chase = story.chase.started[1]
    assert.are.equal("failure", chase.state)
    assert.is_true(chase.board.escaped)
    assert.is_true(rec.fastest_chaser > 0.9 * story.cast.carl:clip_speed("run"), "fastest chaser " .. rec.fastest_chaser)
    assert.is_true(rec.chase_gap > 1.2, "the nearest chaser was " .. rec.chase_gap .. " m from the boy")
    assert.are.equal("success", story.flee.started[1].state)
  end)

  it("brings the crowd to the theater, each in a free chair, on the seat", function()
    local theater = story.crowd.started[1]
    assert.are.equal("success", theater.state)
    local seated = 0
    for _, chair in ipairs(story.chairs) do
      if chair.occupant then
        seated = seated + 1
        local hx, _, hz = chair.occupant.character:joint_position("hips")
        assert.is_true(math.sqrt((hx - chair.at[1]) ^ 2 + (hz - chair.at[3]) ^ 2) < 0.05, chair.occupant.name .. " beside the seat")
      end
    end
    assert.is_true(seated >= #story.cast.crowd - math.max(0, #story.cast.crowd - #story.chairs))
    assert.are.equal(#story.cast.crowd - seated, #theater.board.standing)
    for _, p in ipairs(story.cast.crowd) do
      local x, _, z = p:position()
      assert.is_true(z > 8.5 and math.abs(x - 5.9) < 4, p.name .. " did not reach the theater")
    end
  end)

  it("tells the same story twice for a seed", function()
    local again = run(7, 80)
    local a, b = {}, {}
    for l in rec.digest:gmatch("[^\n]+") do a[#a + 1] = l end
    for l in again.digest:gmatch("[^\n]+") do b[#b + 1] = l end
    for i = 1, math.max(#a, #b) do
      assert.are.equal(a[i], b[i], ("the runs part at %.1f s"):format(i * 0.5))
    end
  end)
end)
