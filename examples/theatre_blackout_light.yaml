id: theatre_blackout_light
instruction: The crew can't see a thing back here during the blackout. Find me something they can actually use to see where they're going.
type: functional
env: theatre.yaml
success: {kind: answer, objects: [flashlight_2]}
oracle_steps:
  - Query the map for "flashlight".
  - Go to the black prop table covered in taped outlines against the north wall of the wings; two black metal flashlights lie on it.
  - Inspect the tape on each flashlight. Rule out the one whose tape reads "DEAD - NEEDS BATTERIES".
  - Answer with the flashlight whose tape reads "CREW - TESTED OK, FRESH BATTERIES".
notes: A portable light is needed; the ghost light is fixed on a stand and one flashlight is dead, so only the tested flashlight serves.
