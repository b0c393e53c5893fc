id: garage_green_paint
instruction: Find me the paint for the outside of the fence, the forest green one.
type: disambiguation
env: garage.yaml
success: {kind: answer, objects: [paint_can_1]}
oracle_steps:
  - Query the map for "paint can".
  - Go to the grey shelving in the storeroom and inspect the white paint cans on its middle shelf.
  - The can whose label reads EXTERIOR GLOSS — FOREST GREEN is the one; answer with it.
