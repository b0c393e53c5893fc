id: firestation_chainsaw_fuel
instruction: The chainsaw's run dry. Bring me the right fuel for it.
type: functional
env: firestation.yaml
robot_start: {x: 11.8, y: 15.6, yaw_deg: 90}
success: {kind: held, objects: [jerry_can_2]}
oracle_steps:
  - Query the map for "jerry can".
  - Go to the yellow plastic spill pallet south-west, against the west wall of the
    apparatus bay beside the first fire engine; red metal jerry cans stand on it.
  - Inspect the labels of the red jerry cans; UNLEADED PETROL and DIESEL are ruled out.
  - The jerry can whose label reads 2-STROKE MIX 50:1 — SAWS AND BLOWERS ONLY is the
    one; grasp it and answer with it.
notes: >-
  The robot starts in the workshop facing the workbench with the orange chainsaw (its
  sticker reads USE 50:1 FUEL MIX). The three identical red jerry cans stand on the
  spill pallet in the apparatus bay, out of view; only the labels differ.
