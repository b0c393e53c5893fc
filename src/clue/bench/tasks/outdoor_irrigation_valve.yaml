id: outdoor_irrigation_valve
instruction: The lawn sprinklers will not stop. Find the irrigation shut-off valve.
type: occlusion
env: outdoor
success: {kind: answer, objects: [valve_box_1]}
oracle_steps:
  - Query the map for "valve box".
  - Inspect the green valve box at the west end of the sidewalk by the building; its
    lid says water meter, not irrigation. Rule it out.
  - Query the map for "crate".
  - Two upside-down black crates lie on the lawn. Go to the one in the middle of the
    lawn, between the second and third trees.
  - Grasp the crate and place it on the grass out of the way.
  - Inspect the green valve box that was under it; its lid reads irrigation, main
    shut-off valve.
  - Answer with that valve box.
notes: >-
  The irrigation valve box is hidden under a crate; the water meter box by the building
  and the red fire hydrant are distractors, and the other crate hides only grass.
