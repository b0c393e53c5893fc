id: lab_jansport_bag
instruction: Bring me the Jansport bag.
type: disambiguation
env: lab
success: {kind: held, objects: [backpack_2]}
oracle_steps:
  - Query the map for "bag".
  - Most candidates are along the west wall of the main lab. Go to the black backpacks
    there and inspect each one for a Jansport logo.
  - The black backpack nearer the duffel bag has a Jansport logo on its front pocket;
    the other one has only a university patch.
  - Grasp the Jansport backpack.
  - Answer that you are holding the Jansport bag.
notes: >-
  Bags that look alike to the map: two black backpacks, a black rolling suitcase, a
  black duffel bag, a grey backpack by the desks and a black jacket on a chair near
  the bags. Only the details reveal the brand. Success needs the bag in hand.
