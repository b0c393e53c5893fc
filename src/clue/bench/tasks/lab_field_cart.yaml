id: lab_field_cart
instruction: >-
  I need something to transport equipment for field experiments. Ideally with a perch
  for my laptop.
type: functional
env: lab
success: {kind: answer, objects: [cart_2]}
oracle_steps:
  - Query the map for "cart".
  - Two grey utility carts stand along the north wall of the workshop. Go to them.
  - Inspect the western cart; it is a flat single-deck cart with no upper shelf.
  - Inspect the eastern cart; it has a top shelf at waist height, wide enough for a
    laptop.
  - Answer with the eastern cart.
notes: >-
  From the paper's task list. Both carts can transport equipment; only the two-tier
  cart has a perch for the laptop. The quadruped robot and the packing boxes nearby
  are not transport.
