id: firestation_officer_radio
instruction: The Engine 2 officer's radio isn't in the charger. Can you find it?
type: occlusion
env: firestation.yaml
success: {kind: answer, objects: [radio_4]}
oracle_steps:
  - Query the map for "radio".
  - Go to the single beds east of the corridor, north of the kitchen; a crumpled grey
    wool blanket lies on one of them.
  - Grasp the crumpled grey wool blanket and place it on the floor.
  - Inspect the black handheld two-way radio that was under it; its label reads ENGINE 2
    — OFFICER.
  - The radios standing in the black multi-bay charger in the watch room read ENGINE 1
    — OFFICER, ENGINE 1 — DRIVER and ENGINE 2 — DRIVER; rule them out.
  - Answer with the radio that was under the blanket.
notes: >-
  The missing radio lies on a dormitory bed under a crumpled blanket (the other beds
  carry folded blankets of the same grey wool). Three identical radios stand in the
  charger in the watch room, whose empty fourth bay is labelled E2 OFFICER.
