-- Chapter 7: a scripted scene test. (docs/tutorial/07_testing.md)
-- Run it: build/adapt test docs/tutorial/07_testing_spec.lua
local adapt = require "adapt"
local testing = require "adapt.testing"
local expect = testing.expect
local conversation = require "events.conversation"

describe("a meeting in the square", function()
  it("has Ann and Bob talk, then Ann take the chair", function()
    local world, cast = testing.scene{ seed = 3, cast = { "ann", "bob" } }
    local director = testing.director(world)
    expect(director:start(conversation, { cast.ann, cast.bob }, { { 1, 0, 2 } })):to_succeed_within(40)
    expect(cast.ann):to_have_played("G1")

    local chair = adapt.chair{ name = "the chair", at = { 4, 0, 3 }, heading = 0, world = world }
    local sit = adapt.event{ name = "sit", roles = { "who" }, tree = function(who) return chair:use("sit", who) end }
    director:start(sit, { cast.ann })
    expect(cast.ann):to_be_seated_on(chair, 20)
  end)
end)
