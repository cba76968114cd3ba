-- The BML realizer (lua/adapt/bml.lua, io/adapt_bml.h): sync points honoured
-- to the frame, composition, gaze influence, the lexicon, the Actor leaf,
-- and the messages for malformed blocks.
local adapt = require "adapt"
local bt = require "adapt.bt"

local FRAME = 1 / 60

local function stage()
  local world = assert(adapt.world{ seed = 3 })
  local ada = world:spawn{ name = "ada", at = { 0, 0, 0 } }
  local bob = world:spawn{ name = "bob", at = { 0.8, 0, 2.5 }, heading = math.pi }
  return world, ada, bob
end

local function run_until_done(world, block, limit)
  local t0 = world:time()
  while (block.status == "running" or block.status == "pending") and world:time() - t0 < (limit or 20) do world:step() end
end

-- How far forward the head leans (radians): the neck-to-head bone's tilt
-- toward the character's forward, which grows as the head nods down.
local function head_lean(c)
  local nx, ny, nz = c:joint_position("neck")
  local hx, hy, hz = c:joint_position("head")
  local h = c:heading()
  local fwd = (hx - nx) * math.sin(h) + (hz - nz) * math.cos(h)
  return math.atan(fwd, hy - ny)
end

describe("BML", function()
  it("fires a gesture's stroke within one frame of the speech mark it is aligned to", function()
    local world, ada = stage()
    local block = assert(ada:bml [[
      <bml id="b1">
        <speech id="s1"><text>Look at <sync id="tm1"/> this one here, please.</text></speech>
        <gesture id="g1" lexeme="BEAT" stroke="s1:tm1"/>
      </bml>]])
    run_until_done(world, block)
    assert.are.equal("done", block.status)
    local mark, stroke = block:time_of("s1:tm1"), block:time_of("g1:stroke")
    assert.is_truthy(mark and stroke)
    assert.is_true(math.abs(stroke - mark) <= FRAME + 1e-6, ("stroke %.3f s, mark %.3f s"):format(stroke, mark))
    -- and the stroke is the clip's: the gesture node's own clock said so
    assert.is_true(mark > 0.5) -- two words in
  end)

  it("time-warps a gesture to meet two constraints", function()
    local world, ada = stage()
    local block = assert(ada:bml [[
      <bml id="b2">
        <wait id="w" duration="3"/>
        <gesture id="g" lexeme="SHRUG" start="0.2" end="w:end"/>
      </bml>]])
    run_until_done(world, block)
    assert.are.equal("done", block.status)
    local s, e = block:time_of("g:start"), block:time_of("g:end")
    assert.is_true(math.abs(s - 0.2) <= FRAME + 1e-6, "start " .. s)
    assert.is_true(math.abs(e - 3.0) <= 2 * FRAME + 1e-6, "end " .. e)
    assert.are.equal(0, #block.warnings)
  end)

  it("lands a nod at the pointing gesture's stroke, and the head really moves then", function()
    local world, ada = stage()
    local block = assert(ada:bml [[
      <bml id="b3">
        <gesture id="point" lexeme="POINT" target="bob" start="0.5"/>
        <head id="nod" lexeme="NOD" amount="1" stroke="point:stroke"/>
      </bml>]])
    local lean, peak, peak_t = head_lean(ada), -math.huge, nil
    local rest = lean
    while block.status == "running" and world:time() < 8 do
      world:step()
      local l = head_lean(ada) - rest
      if l > peak then peak, peak_t = l, world:time() end
    end
    assert.are.equal("done", block.status)
    local stroke, nod = block:time_of("point:stroke"), block:time_of("nod:stroke")
    assert.is_true(math.abs(nod - stroke) <= FRAME + 1e-6, ("nod %.3f, point %.3f"):format(nod, stroke))
    -- the head's largest forward lean comes at the nod's stroke (within two frames)
    assert.is_true(peak > math.rad(5), ("the head leaned %.1f degrees"):format(math.deg(peak)))
    assert.is_true(math.abs(peak_t - nod) <= 2 * FRAME + 1e-6, ("lean peak at %.3f, nod stroke %.3f"):format(peak_t, nod))
  end)

  it("runs appended blocks in order and lets replace preempt", function()
    local world, ada = stage()
    local first = assert(ada:bml [[<bml id="first"><gesture id="g" lexeme="BEAT"/></bml>]])
    local second = assert(ada:bml [[<bml id="second" composition="APPEND"><gesture id="g" lexeme="SHRUG"/></bml>]])
    assert.are.equal("pending", second.status)
    run_until_done(world, second)
    assert.are.equal("done", first.status)
    assert.are.equal("done", second.status)
    assert.is_true(second:time_of("g:start") >= first:time_of("g:end") - 1e-6, "second started before the first ended")

    local long = assert(ada:bml [[<bml id="long"><gesture id="g" lexeme="WAVE"/><wait id="w" duration="5"/></bml>]])
    world:run{ seconds = 0.5 }
    local now = assert(ada:bml [[<bml id="now" composition="REPLACE"><gesture id="g" lexeme="POINT"/></bml>]])
    assert.are.equal("interrupted", long.status)
    assert.are.equal("running", now.status)
    assert.is_nil(long:time_of("g:end"))
    run_until_done(world, now)
    assert.are.equal("done", now.status)
    -- a higher priority block is not replaced by a lower one
    local high = assert(ada:bml [[<bml id="high" priority="5"><wait id="w" duration="2"/></bml>]])
    local low = assert(ada:bml [[<bml id="low" composition="REPLACE" priority="1"><wait id="w" duration="1"/></bml>]])
    assert.are.equal("running", high.status)
    assert.are.equal("running", low.status)
  end)

  it("moves the joints each gaze influence names, and only those", function()
    -- where the shoulders are 1.5 s into a gaze of this influence (nil: no
    -- gaze) at a point 72 degrees to the left, and how far off the head aims
    local function pose(influence)
      local world, ada = stage()
      world:run{ seconds = 0.2 }
      if influence then
        assert(ada:bml(([[<bml id="g"><gaze id="z" target="3 1.6 1" influence="%s" end="2"/></bml>]]):format(influence)))
      end
      world:run{ seconds = 1.5 }
      local at = {}
      for _, j in ipairs{ "upper_arm_l", "upper_arm_r" } do at[j] = { ada:joint_position(j) } end
      return at, ada:body().gaze_error, ada:weight("gaze")
    end
    local still = pose(nil)
    local function turned(influence)
      local at, err, weight = pose(influence)
      local moved = 0
      for j, p in pairs(at) do moved = math.max(moved, math.sqrt((p[1] - still[j][1]) ^ 2 + (p[2] - still[j][2]) ^ 2 + (p[3] - still[j][3]) ^ 2)) end
      return moved, err, weight
    end
    local head_moved, head_err, head_w = turned("HEAD")
    local shoulder_moved, shoulder_err = turned("SHOULDER")
    local waist_moved, waist_err = turned("WAIST")
    assert.is_true(head_w > 0.99, "the gaze is on")
    -- HEAD: the spine stays put (the shoulders do not move) but the head turns
    -- as far as it may (55 of the 72 degrees)
    assert.is_true(head_moved < 0.002, ("HEAD moved the shoulders %.4f m"):format(head_moved))
    assert.is_true(head_err < math.rad(22), ("HEAD left the head %.1f degrees off"):format(math.deg(head_err)))
    -- SHOULDER turns the spine some, WAIST more, and the aim improves with it
    assert.is_true(shoulder_moved > 0.02, ("SHOULDER moved the shoulders only %.4f m"):format(shoulder_moved))
    assert.is_true(waist_moved > 1.3 * shoulder_moved, ("WAIST %.4f m vs SHOULDER %.4f m"):format(waist_moved, shoulder_moved))
    assert.is_true(waist_err < shoulder_err + 1e-3 and shoulder_err <= head_err + 1e-3,
                   ("errors HEAD %.1f, SHOULDER %.1f, WAIST %.1f degrees"):format(math.deg(head_err), math.deg(shoulder_err), math.deg(waist_err)))
  end)

  it("walks to a seat, looks at it on the way, sits, then gestures: times the world tells", function()
    local world = assert(adapt.world{ seed = 3 })
    world:use_local_navigation()
    local ada = world:spawn{ name = "ada", at = { 0, 0, 0 } }
    local chair = adapt.chair{ name = "bml seat", at = { 3, 0, 4 }, heading = math.pi, world = world }
    local block = assert(ada:bml [[<bml id="go">
      <locomotion id="walk" target="bml seat" manner="JOG"/>
      <gaze id="look" target="bml seat" start="0" end="walk:end"/>
      <postureShift id="sit" target="bml seat" start="walk:end"><stance type="SITTING"/></postureShift>
      <gesture id="g" lexeme="SHRUG" start="sit:end+0.2"/>
    </bml>]])
    run_until_done(world, block, 30)
    assert.are.equal("done", block.status)
    local walked = block:time_of("walk:end")
    assert.is_true(block:time_of("look:start") < 0.05, "the gaze waited for the walk")
    assert.is_true(math.abs(block:time_of("look:end") - walked) <= FRAME + 1e-6)
    assert.is_true(block:time_of("sit:start") >= walked - 1e-6)
    assert.is_true(math.abs(block:time_of("g:start") - (block:time_of("sit:end") + 0.2)) <= FRAME + 1e-6)
    assert.is_true(ada:body().is_sitting)
    assert.are.equal(chair, chair.occupant and chair or nil)
    local x, _, z = ada:position()
    local sx, _, sz = table.unpack(chair:sit_point(adapt.actor(ada)))
    assert.is_true(math.sqrt((x - sx) ^ 2 + (z - sz) ^ 2) < 0.05, "not on the seat's sit point")
  end)

  it("reaches every clip of the built-in humanoid through a lexeme", function()
    local _, ada = stage()
    local reached = {}
    for _, entry in pairs(adapt.bml.lexemes()) do reached[entry.clip] = true end
    for _, clip in ipairs(ada:clips()) do
      assert.is_true(reached[clip] == true, "no lexeme plays clip '" .. clip .. "'")
    end
  end)

  it("gives an Actor leaf that succeeds at the block's end and fails on an error", function()
    local world, ada = stage()
    local a = adapt.actor(ada)
    local r = bt.runner(a:bml [[<bml id="ok"><head id="h" lexeme="SHAKE" repetition="2"/></bml>]], { clock = function() return world:time() end })
    local s = r:tick()
    while s == "running" and world:time() < 5 do world:step(); s = r:tick() end
    assert.are.equal("success", s)
    local bad = bt.runner(a:bml [[<bml id="bad"><gaze id="z" target="nobody"/></bml>]], { clock = function() return world:time() end })
    assert.are.equal("failure", bad:tick())
    assert.matches("no character, joint, object or point 'nobody'", a.why, 1, true)
    assert.matches("line 1", a.why, 1, true)
  end)

end)

describe("malformed BML", function()
  local world, ada = stage()
  local cases = {
    { "<bml id='x'><gesture lexeme='BEAT'>", "line 1: no element found" },
    { "<gesture id='g' lexeme='BEAT'/>", "the root element must be <bml>" },
    { "<bml><gesture lexeme='BEAT'/></bml>", "the block needs an id" },
    { "<bml id='x'>\n<gesture id='g'/></bml>", "line 2: <gesture>: a gesture needs a lexeme" },
    { "<bml id='x'><gesture id='g' lexeme='BEAT' stroke='s9:tm1'/></bml>", "refers to 's9', which is not a behavior of this block" },
    { "<bml id='x'><speech id='s'><text>hi</text></speech><gesture id='g' lexeme='BEAT' stroke='s:tm1'/></bml>", "'tm1' is not a sync point" },
    { "<bml id='x'><gesture id='g' lexeme='BEAT' stroke='g2:climax'/><head id='g2' lexeme='NOD'/></bml>", "'climax' is not a sync point" },
    { "<bml id='x'><gesture id='g' lexeme='BEAT'/><gesture id='g' lexeme='SHRUG'/></bml>", "the id is already used in this block" },
    { "<bml id='x'><wait id='w' duration='soon'/></bml>", "duration='soon' is not a number >= 0" },
    { "<bml id='x'><gesture id='g' lexeme='BEAT' start='-1'/></bml>", "a time before the block's start" },
    { "<bml id='x'><gesture id='g' lexeme='BEAT' start='w:end+x'/><wait id='w'/></bml>", "the offset '+x' is not a number" },
    { "<bml id='x' composition='SOMETIMES'/>", "composition 'SOMETIMES' is not MERGE, APPEND or REPLACE" },
    { "<bml id='x' priority='high'/>", "priority 'high' is not a whole number" },
    { "<bml id='x'><gaze id='z'/></bml>", "<gaze>: a target is required" },
    { "<bml id='x'><head id='h'/></bml>", "a head behavior needs a lexeme" },
    { "<bml id='x'><postureShift id='p'/></bml>", "needs a <stance type=\"SITTING\"/>" },
    { "<bml id='x'><gesture id='g' lexeme='BEAT' stroke='g:start'/></bml>", "refers to the behavior itself" },
    { "<bml id='x'><speech id='s'><text>a <sync/> b</text></speech></bml>", "a mark needs an id" },
    { "<bml id='x'><gesture id='g' lexeme='TANGO'/></bml>", "no lexeme 'TANGO' in the lexicon" },
    { "<bml id='x'><head id='h' lexeme='WIGGLE'/></bml>", "no head lexeme 'WIGGLE'" },
    { "<bml id='x'><gaze id='z' target='zork'/></bml>", "no character, joint, object or point 'zork'" },
    { "<bml id='x' characterId='bob'><head id='h' lexeme='NOD'/></bml>", "is for characterId 'bob', not 'ada'" },
    { "<bml id='x'><posture id='p' target='ada'><stance type='SITTING'/></posture></bml>", "is not a seat" },
    { "<bml id='x'><gesture id='g' lexeme='BEAT' start='g2:end'/><gesture id='g2' lexeme='SHRUG' start='g:end'/></bml>", nil },
  }
  for i, case in ipairs(cases) do
    if case[2] then
      it(("case %d gives its message: %s"):format(i, case[2]), function()
        local block, why = ada:bml(case[1])
        assert.is_nil(block)
        assert.matches(case[2], why, 1, true)
        assert.matches("^bml: ", why)
      end)
    end
  end

  it("skips behaviors whose constraints wait on each other, with a warning", function()
    local block = assert(ada:bml(cases[#cases][1]))
    world:run{ seconds = 0.2 }
    assert.are.equal("done", block.status)
    assert.matches("a cycle", block.warnings[1], 1, true)
  end)

  it("keeps unsupported behaviors as warnings and runs the rest", function()
    local block = assert(ada:bml [[
      <bml id="partial">
        <faceLexeme id="f1" lexeme="SMILE"/>
        <head id="h1" lexeme="NOD"/>
      </bml>]])
    run_until_done(world, block)
    assert.are.equal("done", block.status)
    assert.matches("<faceLexeme>: this behavior is not supported", table.concat(block.warnings, "\n"), 1, true)
    assert.is_truthy(block:time_of("h1:end"))
  end)

  it("reads every prefix and random corruption of a block without crashing", function()
    local core = require "adapt.core"
    local f = assert(io.open("docs/bml/greeting.xml"))
    local xml = f:read("a")
    f:close()
    assert.is_table(core.bml_parse(xml))
    local function check(text)
      local block, why = core.bml_parse(text)
      assert.is_true(type(block) == "table" or type(why) == "string")
    end
    for i = 0, #xml do check(xml:sub(1, i)) end
    local seed = 7
    local function random(n) seed = (seed * 1103515245 + 12345) % 2147483648; return seed % n end
    for _ = 1, 300 do
      local t = {}
      for i = 1, #xml do
        local r, ch = random(100), xml:sub(i, i)
        if r < 2 then ch = string.char(random(256)) elseif r < 3 then ch = "" elseif r < 4 then ch = ch .. ch end
        t[#t + 1] = ch
      end
      check(table.concat(t))
    end
  end)

  it("raises on misuse", function()
    assert.has_error(function() ada:bml(42) end)
    assert.has_error(function() adapt.bml.run("ada", "<bml id='x'/>") end)
  end)
end)
