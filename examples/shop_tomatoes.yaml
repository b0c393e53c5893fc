id: shop_chopped_tomatoes
instruction: Can you grab me a tin of chopped tomatoes?
type: disambiguation
env: shop.yaml
success: {kind: held, objects: [tin_3]}
oracle_steps:
  - Query the map for "tin".
  - Go to the white shelving unit in the middle of the aisles and inspect the tins with red labels on its middle shelf; three stand in a row.
  - The tins whose labels read BAKED BEANS IN TOMATO SAUCE and RED KIDNEY BEANS are not it; rule them out.
  - The tin whose label reads CHOPPED TOMATOES is the one; pick it up and answer with it.
notes: Three identical red-labelled tins 0.3 m apart on one shelf; only the labels tell them apart.
