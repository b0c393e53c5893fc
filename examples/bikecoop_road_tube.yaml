id: bikecoop_road_tube
instruction: I need a new tube for my road bike, the tyre's a 700 by 28. Can you grab me one?
type: disambiguation
env: bikecoop.yaml
success: {kind: held, objects: [inner_tube_1]}
oracle_steps:
  - Query the map for "inner tube box".
  - Go east through the door into the parts store, to the grey steel shelving unit along its far wall
    next to the door; four small black-and-white cardboard inner tube boxes stand side by side on its
    middle shelf.
  - Inspect the labels; the boxes whose labels read 26x1.95-2.125 SCHRADER 40MM - MTB,
    20x1.75 SCHRADER - KIDS / BMX and 700x35-43C PRESTA 48MM - TOURING / GRAVEL do not fit a
    700x28 tyre, so rule them out.
  - The box whose label reads 700x25-32C PRESTA 48MM - ROAD covers a 28 mm tyre; grasp it.
  - Answer with that inner tube box.
notes: Four identical tube boxes that only their labels tell apart; the 700x35-43C box is the near miss.
