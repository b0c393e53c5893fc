id: office_dana_mug
instruction: Bring me Dana's coffee mug.
type: disambiguation
env: office
success: {kind: held, objects: [mug_3]}
oracle_steps:
  - Query the map for "mug".
  - White mugs stand on the desk in the south-west office, on the kitchen counter, on the
    table in the large north meeting room and on the desk in the office north of the
    corridor between the lobby and that meeting room.
  - Go to the desk in the north office between the lobby and the meeting room and
    inspect its mug; the name DANA is printed on it.
  - Grasp that mug.
  - Answer that you are holding Dana's mug.
notes: >-
  Four white mugs differ only in their print; a white pen cup on a desk is a further
  look-alike.
