id: shop_till_rolls
instruction: The till is nearly out of paper. Find me the box of spare till rolls.
type: occlusion
env: shop.yaml
success: {kind: answer, objects: [box_4]}
oracle_steps:
  - Query the map for "cardboard box".
  - Go to the stockroom at the east end of the shop, through the door north of the office.
  - Inspect the cardboard boxes stacked by the east wall and those on the grey steel shelving; their labels read CRISPS, THICK BLEACH, CARRIER BAGS and PRICE LABELS, so rule them out.
  - Go to the upturned blue plastic crate by the office wall, grasp it and place it on the floor.
  - Inspect the cardboard box that was under it; its label reads TILL ROLLS. Answer with it.
notes: The till-roll box is hidden under an upturned crate in the stockroom; four visible look-alike boxes carry other labels.
