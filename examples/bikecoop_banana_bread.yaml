id: bikecoop_banana_bread
instruction: Is there any banana bread left? Could you find it for me?
type: occlusion
env: bikecoop.yaml
success: {kind: answer, objects: [cake_2]}
oracle_steps:
  - Query the map for "sliced loaf cake on a white plate".
  - Go north into the cafe to the wooden cafe counter; two sliced loaf cakes on white plates stand on it,
    their tags reading LEMON DRIZZLE - 2.50 and CARROT & WALNUT - 2.80, so rule them out.
  - A red and white checkered tea towel is draped over something at the end of the counter; grasp the
    tea towel and place it on the counter beside it.
  - Inspect the loaf cake that was under it; its tag reads BANANA BREAD - 2.50 - LAST ONE TODAY.
  - Answer with that loaf cake.
notes: The last banana bread is kept under a tea towel; the two visible loaf cakes look the same from afar.
