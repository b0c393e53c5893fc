id: firestation_lieutenant_helmet
instruction: Bring me the lieutenant's helmet.
type: disambiguation
env: firestation.yaml
success: {kind: held, objects: [helmet_6]}
oracle_steps:
  - Query the map for "helmet".
  - Go to the open black metal turnout gear racks north of the fire engines, behind the
    bay; yellow firefighter helmets sit on their upper shelves.
  - Inspect the front shields of the yellow helmets; those reading FIREFIGHTER, CAPTAIN
    or PROBATIONARY FIREFIGHTER are ruled out.
  - The helmet whose front shield reads LIEUTENANT — ENGINE 2 is the one; grasp it and
    answer with it.
notes: >-
  Six identical yellow helmets stand on two gear racks in the gear room (out of view of
  the start, through a door at the back of the apparatus bay); only the leather front
  shield tells the rank. The black breathing apparatus sets on the rack by the north
  wall also score for "helmet".
