-- adapt.testing: scene tests in a scene author's words. Expectations run
-- the world until they hold; a failing one says what it saw, down to the
-- node statuses of the character's trees.
package.path = "./?.lua;" .. package.path -- events.* from the source tree
local testing = require "adapt.testing"
local expect = testing.expect
local bt = require "adapt.bt"
local adapt = require "adapt"
local conversation = require "events.conversation"

describe("adapt.testing", function()
  it("runs a scene until what it expects happens", function()
    local world, cast = testing.scene{ seed = 3, cast = { "ann", "bob" } }
    local director = testing.director(world)
    local talk = director:start(conversation, { cast.ann, cast.bob }, { { 1, 0, 2 } })
    expect(talk):to_succeed_within(40)
    expect(cast.ann):to_have_played("G1")
    expect(director):to_have_run("conversation/sequence/1:sequence", "success") -- the formation
    assert.has_error(function() expect(director):to_have_run("no such node") end)
    expect(cast.bob):to_reach({ 1, 0, 2 }, 1.0, 1)
    local chair = adapt.chair{ name = "test chair", at = { 4, 0, 3 }, heading = 0, world = world }
    local sit = adapt.event{ name = "sit", roles = { "who" }, tree = function(who) return chair:use("sit", who) end }
    director:start(sit, { cast.ann })
    expect(cast.ann):to_be_seated_on(chair, 20)
  end)

  it("fails with what the character was doing", function()
    local world, cast = testing.scene{ scene = false, cast = { "cy" } }
    local director = testing.director(world)
    local stuck = adapt.event{ name = "wait for ever", roles = { "who" }, tree = function() return bt.wait(1000) end }
    local inst = director:start(stuck, { cast.cy })
    local ok, err = pcall(function() expect(inst):to_succeed_within(2) end)
    assert.is_false(ok)
    assert.matches("event 'wait for ever' still running after 2 s", err)
    assert.matches("'cy' at %(0%.00, 0%.00, 0%.00%)", err)
    assert.matches("doing: event wait for ever", err)
    assert.matches("wait for ever %(cy%): running\n%s+wait  running", err)
    ok, err = pcall(function() expect(cast.cy):to_reach({ 5, 0, 5 }, 0.3, 0.5) end)
    assert.is_false(ok)
    assert.matches("'cy' did not come within 0%.30 m of %(5%.00, 5%.00%) in 0%.5 s", err)
    ok, err = pcall(function() expect(cast.cy):to_have_played("wave") end)
    assert.matches("'cy' has not played 'wave' %(it played: nothing%)", err)
  end)
end)
