id: campus_priya_water_bottle
instruction: I've left my water bottle somewhere on this floor. It's a steel one with my name on it, Priya. Can you bring it to me?
type: disambiguation
env: campus.yaml
success: {kind: held, objects: [water_bottle_1]}
oracle_steps:
  - Query the map for "water bottle".
  - Go south through the door into the room with the bookshelves, to the long wooden reading tables,
    and read the stickers on the stainless steel water bottles there.
  - Rule out the bottle whose sticker reads SAVE THE BEES; it has no name on it. Rule out too, wherever
    they turn up, the bottles whose stickers read CAMPUS FUN RUN 2023, MAKERSPACE CREW, TOM H. and MAYA R.
  - The stainless steel water bottle whose name sticker reads PRIYA S. is hers; pick it up.
  - Answer with it.
notes: >
  Six identical stainless steel water bottles stand around the floor (reading room x2, cafe, makerspace
  workbench, seminar room, group study room); only the sticker tells them apart. Two carry other people's
  names. The target stands on a reading table in the reading room, behind the wall south of the start,
  out of view. Held: the robot must bring it back to the person in the lobby.
