id: restaurant_ladle
instruction: That ladle's been washed — put it where the clean things go to drip dry.
type: functional
env: restaurant.yaml
success: {kind: placed, objects: [ladle_1], near: dish_rack_1, radius: 1.0}
oracle_steps:
  - Query the map for "ladle".
  - Go to the stainless steel soup ladle on the prep table in the east half of the kitchen;
    it has no label to read. Grasp it.
  - Query the map for "dish rack"; the wooden dining tables are not it.
  - Go to the stainless steel dish drying rack with plates against the kitchen's north wall,
    east of the door to the dry store.
  - Place the ladle on the dish rack and answer with the ladle.
notes: The destination is given by its function (drip dry), i.e. the dish rack, not the shelving or a prep table.
