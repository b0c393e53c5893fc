id: campus_seminar_clicker
instruction: I can't find the presentation clicker. I think it got buried under something in the seminar room. Could you bring it to me?
type: occlusion
env: campus.yaml
success: {kind: held, objects: [clicker_1]}
oracle_steps:
  - Query the map for "presentation clicker".
  - Go east along the corridor and north into the seminar room, to the white laminate seminar tables.
  - Grasp the cardigan and place it on the floor; a grey knitted cardigan lies on the table nearest the door.
  - Inspect what was under it; the small black presentation clicker whose label reads SEMINAR ROOM 2.10 —
    RETURN TO HELP DESK is the one; pick it up.
  - Answer with it.
notes: >
  On the seminar tables lie three things that could hide a clicker: a grey cardigan (over the clicker), a
  stack of handouts (over a USB stick) and a second stack of handouts (over nothing). The seminar room is
  north of the corridor, out of view of the start in the lobby. Held: the robot must bring the clicker back.
