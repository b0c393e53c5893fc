id: school_covered_scale
instruction: I need to weigh out five grams of copper sulfate for the Year 9 practical. Where did I put the thing for that? I covered it up to keep the dust off.
type: occlusion
env: school.yaml
success: {kind: answer, objects: [balance_1]}
oracle_steps:
  - Query the map for "weighing scale"; if nothing is found, query for "dust cover".
  - Go to the grey plastic dust cover on the island lab bench in the middle of the science prep room, north-east of the start.
  - Grasp the dust cover and place it on the floor.
  - Inspect the white digital weighing scale that was under it; its display reads 0.00 g — max 200 g.
  - The scale whose display reads 0.00 g — max 200 g is the one; answer with it.
notes: The balance is hidden under a dust cover; nothing else in the scene weighs things.
