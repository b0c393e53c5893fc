id: bikecoop_weigh_parcel
instruction: Before I post this box of parts, is there anything around that'll tell me how heavy it is?
type: functional
env: bikecoop.yaml
success: {kind: answer, objects: [scale_1]}
oracle_steps:
  - Query the map for "digital scale".
  - Go east through the hallway into the office, to the wooden office desk against its far wall; a flat
    silver digital scale with a weighing platform stands on it next to a grey laptop.
  - Its label reads MAX 30 KG - PARCELS, so it can weigh the box.
  - Answer with the digital scale.
notes: The scale is never named; it is in the office, two rooms from the start.
