-- events/phone_call.lua: a phone call on the move. The caller lifts the
-- phone to her ear and talks while she wanders about, looking at whatever
-- catches her eye (the objects of interest she can see, in turn), and hangs
-- up when the call is over. The phone is the prop she holds.
--
--   director:start(phone_call, { ann }, { seconds = 20, around = 4 })
local bt = require "adapt.bt"
local event = require "adapt.event"

return event {
  name = "phone call", roles = { "caller" }, priority = 0.6,
  params = { seconds = 20, around = 4 },
  tree = function(caller, p)
    local c = caller.character
    p.looked_at = {}

    -- the phone (whatever she holds) to her right hand and her ear, for as long as the call lasts
    local hold_the_phone = bt.leaf {
      name = "phone at ear",
      run = function()
        local phone = c:held()
        if phone then c:attach(phone, "hand_r") end
        c:gesture("phone_at_ear", { loop = true })
        while true do bt.sleep(60) end
      end,
      stop = function() c:gesture(nil); return c:flag("is_gesturing") < 0.5 end,
    }

    -- a few steps to somewhere near where the call began
    local x0, _, z0 = c:position()
    local function somewhere()
      local a, r = c.world:random() * 2 * math.pi, p.around * (0.4 + 0.6 * c.world:random())
      return { x0 + r * math.sin(a), 0, z0 + r * math.cos(a) }
    end
    local wander = bt.loop(bt.sequence { caller:go_to(somewhere), bt.wait(1) })

    -- looking at what she sees, a new thing every three seconds
    local look_around = bt.leaf {
      name = "look around",
      run = function()
        while true do
          local seen = c:visible("objects")
          local pick = seen[1 + math.floor(c.world:random() * #seen)]
          if pick then
            c:gaze_at(pick.at)
            p.looked_at[pick.name] = true
          end
          bt.sleep(3)
        end
      end,
      stop = function() c:gaze_at(nil); return c:weight("gaze") < 0.01 end,
    }

    return bt.race { hold_the_phone, wander, look_around, bt.wait(p.seconds) }
  end,
}
