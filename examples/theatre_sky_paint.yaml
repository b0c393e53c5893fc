id: theatre_sky_paint
instruction: Bring me the paint for the sky backdrop, would you? It should be in the shop.
type: disambiguation
env: theatre.yaml
success: {kind: held, objects: [paint_can_2]}
oracle_steps:
  - Query the map for "paint can".
  - Go to the sturdy wooden workbench against the south wall of the workshop, south-east of the wings; three gallon paint cans with drips down the side stand on it.
  - Inspect each can's lid label. Rule out the can whose label reads "FLAT BLACK - STAGE FLOOR" and the can whose label reads "BARN RED - OUR TOWN FLATS".
  - Grasp the can whose label reads "SCENIC SKY BLUE - BACKDROP" and bring it back.
  - Answer with that paint can.
notes: Three identical paint cans; only the lid labels differ. Held task, the robot must bring the can back.
