id: campus_wet_floor_sign
instruction: I've just mopped the toilets and the floor is still wet. Put something out in there so nobody slips.
type: functional
env: campus.yaml
robot_start: {x: 24.0, y: 9.0, yaw_deg: 180}
success: {kind: placed, objects: [wet_floor_sign_1], near: washbasin_2, radius: 2.5}
oracle_steps:
  - Query the map for "wet floor sign".
  - Go east to the end of the corridor and through the door into the cleaning closet.
  - The yellow folding wet floor sign whose sign reads CAUTION — WET FLOOR is the one; pick it up.
  - Go to the white ceramic washbasins in the toilets, south of the corridor.
  - Place the wet floor sign next to the white ceramic washbasin.
  - Answer with it.
notes: >
  The robot starts in the middle of the corridor facing away from the toilets and the cleaning closet at the
  corridor's east end. It must infer that a wet floor sign warns people, find it in the closet (among a mop,
  a mop bucket, a broom, cleaning sprays and a vacuum cleaner) and stand it inside the toilets: success if it
  rests within 2.5 m of the washbasins by the toilets' entrance.
