-- Perception: c:can_see looks from the eyes, within a field of view around
-- the way the head faces and a range, and a wall blocks it; c:visible lists
-- what is seen, nearest first; a sight trigger starts an event when someone
-- comes into view.
local adapt = require "adapt"
local bt = require "adapt.bt"

describe("perception", function()
  it("sees ahead, not behind the back, not through a wall, not too far", function()
    local world = adapt.world{ seed = 1 }
    world:add_block{ at = { 0, 0, 4 }, size = { 3, 2.5, 0.2 } } -- a wall 4 m ahead
    local eve = world:spawn{ name = "eve", at = { 0, 0, 0 } }
    local front = world:spawn{ name = "front", at = { 1, 0, 2 } }
    local back = world:spawn{ name = "back", at = { 0.3, 0, -2 } }
    local hidden = world:spawn{ name = "hidden", at = { 0, 0, 6 } }
    local far = world:spawn{ name = "far", at = { 30, 0, 60 } } -- past the wall's end
    world:run{ seconds = 0.2 }
    assert.is_true(eve:can_see(front))
    local seen, why = eve:can_see(back)
    assert.is_false(seen); assert.are.equal("behind", why)
    seen, why = eve:can_see(hidden)
    assert.is_false(seen); assert.are.equal("blocked", why)
    seen, why = eve:can_see(far)
    assert.is_false(seen); assert.are.equal("too far", why)
    assert.is_true(eve:can_see(far, { range = 100 }))
    assert.is_false(eve:can_see(front, { fov = 20 })) -- 27 degrees off her axis
    -- turning round: the one behind is seen, the one in front not
    eve:face(math.pi)
    world:run{ seconds = 2 }
    assert.is_true(eve:can_see(back))
    assert.is_false(eve:can_see(front))
    -- a gaze turns the head, and what it sees with it
    eve:face(0)
    world:run{ seconds = 2 }
    assert.is_false(eve:can_see(front, { fov = 30 }))
    eve:gaze_at(front)
    world:run{ seconds = 1.5 }
    assert.is_true(eve:can_see(front, { fov = 30 }))
  end)

  it("lists what a character sees, nearest first, with objects of interest", function()
    local world = adapt.world{ seed = 1 }
    world:add_block{ at = { -1.6, 0, 3 }, size = { 2, 2.5, 0.2 } } -- hides "walled"
    local eve = world:spawn{ name = "eve", at = { 0, 0, 0 } }
    world:spawn{ name = "near", at = { 0.5, 0, 2 } }
    world:spawn{ name = "further", at = { -0.5, 0, 5 } }
    world:spawn{ name = "walled", at = { -2, 0, 5 } }
    local fountain = adapt.interest{ name = "fountain", at = { 2, 1, 6 }, world = world }
    adapt.interest{ name = "poster", at = { 0, 1.5, -4 }, world = world } -- behind her
    world:run{ seconds = 0.2 }
    local names = {}
    for i, thing in ipairs(eve:visible()) do names[i] = thing.name end
    assert.are.same({ "near", "further", "fountain" }, names)
    assert.are.same({ fountain }, eve:visible "objects")
    assert.are.equal(2, #eve:visible "characters")
    assert.are.equal(1, #eve:visible(function(t) return t.name == "near" end))
    assert.has_error(function() eve:visible "everything" end)
  end)

  it("starts an event when someone comes into view", function()
    local world = adapt.world{ seed = 1 }
    world:use_local_navigation()
    world:add_block{ at = { 0, 0, 3 }, size = { 4, 2.5, 0.2 } }
    local eve = world:spawn{ name = "eve", at = { 0, 0, 0 } }
    local friend = world:spawn{ name = "friend", at = { 0, 0, 6 } } -- behind the wall
    local director = adapt.scheduler(world)
    local greeted = {}
    local greet = adapt.event{ name = "greet", roles = { "who", "whom" },
                               tree = function(who, whom) return bt.leaf(function() greeted[#greeted + 1] = who.name .. " saw " .. whom.name end) end }
    director:trigger{ event = greet, sees = { who = eve, what = { friend } } }
    world:run{ seconds = 1 }
    assert.are.equal(0, #greeted)
    assert(friend:go_to{ 3.5, 0, 3 }) -- round the end of the wall
    world:run{ seconds = 6 }
    assert.are.same({ "eve saw friend" }, greeted) -- once, when she came into view
  end)
end)
