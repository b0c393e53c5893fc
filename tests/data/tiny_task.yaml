id: tiny_acid_barrel
instruction: Locate the barrel with the corrosive acid.
type: occlusion
env: tiny.yaml
success: {kind: answer, objects: [barrel_2]}
oracle_steps:
  - Query the map for "barrel".
  - Inspect the uncovered blue barrel; its label reads tap water, so rule it out.
  - The green tarp is draped over a barrel. Go to it, grasp it and place it out of the way.
  - Inspect the barrel that was under it; its label reads corrosive acid.
  - Answer with that barrel.
