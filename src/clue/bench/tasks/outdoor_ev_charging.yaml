id: outdoor_ev_charging
instruction: My electric car is almost out of battery. Where can I charge it?
type: functional
env: outdoor
success: {kind: answer, objects: [ev_charger_1]}
oracle_steps:
  - Query the map for "charging station".
  - Two grey posts with small screens stand at the edges of the parking lot. Inspect the
    one at the west end of the aisle; it is a parking pay station. Rule it out.
  - Go to the post at the east end of the north row, by the lawn, and inspect it; a
    charging cable hangs from it and its label reads EV charging station.
  - Answer with the charging station.
notes: >-
  The charger and the pay station look the same from a distance; the cable and label
  are only visible up close. The green electrical box and the lamp posts are further
  distractors.
