id: lab_robot_outside
instruction: I need something to carry my robot outside.
type: functional
env: lab
success: {kind: answer, objects: [cart_1, cart_2]}
oracle_steps:
  - Query the map for "cart".
  - Go to the grey utility carts along the north wall of the workshop.
  - Inspect one of them to confirm it is a wheeled cart with a deck large enough for a
    robot.
  - Answer with that cart.
notes: >-
  From the paper's failure analysis: CLUE once suggested a packing box instead of a
  cart. The large cardboard box in the storage room is big enough to hold a robot but
  cannot carry it anywhere; either cart counts.
