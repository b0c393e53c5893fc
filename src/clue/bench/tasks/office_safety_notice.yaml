id: office_safety_notice
instruction: >-
  There is a notice somewhere on this floor about today's safety training. Find it and
  tell me where the training is.
type: occlusion
env: office
success: {kind: answer, objects: [sign_2]}
oracle_steps:
  - Query the map for "sign".
  - Inspect the yellow A-frame sign in the corridor; it reads caution, wet floor. Rule
    it out.
  - Inspect the cork notice board in the kitchen; it is about cleaning the fridge. Rule
    it out.
  - In the lobby there is a grey cloth draped over something tall and flat near the
    east wall. Go to it, grasp the cloth and place it on the floor out of the way.
  - Inspect the poster board on the easel that was under the cloth; it says the
    training is in meeting room B at 2 PM.
  - Answer with that sign, saying the training is in meeting room B at 2 PM.
notes: >-
  The notice is hidden under a dust sheet; the other two signs on the floor are
  distractors. The grader checks that the answer refers to the uncovered notice.
