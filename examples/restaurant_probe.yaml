id: restaurant_probe
instruction: Somebody's hidden the probe again — I need to check the chicken's cooked through.
type: occlusion
env: restaurant.yaml
success: {kind: answer, objects: [thermometer_1]}
oracle_steps:
  - Query the map for "thermometer"; nothing on view matches it.
  - Query the map for "tea towel".
  - Go to the white cotton tea towel draped over something on the stainless steel prep table
    nearer the kitchen door, west of the kitchen's centre.
  - Grasp the tea towel and place it on the prep table beside where it lay.
  - Inspect the digital probe thermometer that was under it; its sticker reads
    KITCHEN PROBE — SANITISE AFTER USE, so it is the one.
  - Answer with that thermometer.
notes: The "probe" is the kitchen probe thermometer; it lies under a tea towel on a prep table.
