-- The BML lexicon of the built-in humanoid: which clip a <gesture lexeme=>
-- plays. Extend it with your own file (same shape) through
-- adapt.bml.lexicon("my_lexicon.lua"); later entries win.
--
--   LEXEME = { clip = "name", channel = "gesture" | "body", point = true, syncs = { stroke = 0.6 } }
--
-- channel "gesture" (the default) plays the clip on the upper body (the
-- gesture node: walking legs keep walking); "body" plays it on the whole body
-- through the locomotion node, in place. point: a target= aims the arm at it
-- (through reach) as the clip plays. syncs: sync points in seconds into the
-- clip, overriding what the clip analysis finds.
return {
  -- conversational gestures (upper body)
  BEAT = { clip = "beat" },
  POINT = { clip = "point", point = true },
  SHRUG = { clip = "shrug" },
  WAVE = { clip = "wave" },
  EXPLAIN = { clip = "G1" },
  G1 = { clip = "G1" },
  OFFER = { clip = "G2" },
  G2 = { clip = "G2" },
  PHONE = { clip = "phone_at_ear", syncs = { ready = 0.3, strokeStart = 0.3, stroke = 0.3, strokeEnd = 3.7, relax = 3.7 } },
  -- whole-body clips, played in place
  IDLE = { clip = "idle", channel = "body" },
  LOOK_AROUND = { clip = "idle_look", channel = "body" },
  WALK = { clip = "walk", channel = "body" },
  JOG = { clip = "jog", channel = "body" },
  RUN = { clip = "run", channel = "body" },
  WALK_BACKWARD = { clip = "walk_backward", channel = "body" },
  STRAFE_LEFT = { clip = "strafe_left", channel = "body" },
  STRAFE_RIGHT = { clip = "strafe_right", channel = "body" },
  TURN_LEFT = { clip = "turn_left", channel = "body" },
  TURN_RIGHT = { clip = "turn_right", channel = "body" },
  SIT_DOWN = { clip = "sit_down", channel = "body" },
  SIT_IDLE = { clip = "sit_idle", channel = "body" },
  STAND_UP = { clip = "stand_up", channel = "body" },
  JUMP = { clip = "jump", channel = "body" },
}
