id: fernholm_orchard_fungicide
instruction: Find me the fungicide we use on the apple trees.
type: occlusion
env: fernholm.yaml
success: {kind: answer, objects: [drum_3]}
oracle_steps:
  - Query the map for "drum".
  - Head east across the gravel track and through the machinery yard to the chemical
    store at the end of the farm buildings, entered by its own door from the yard.
  - Go to the yellow spill kit bin in the chemical store; blue plastic drums
    stand in a row against the store's south wall, and a green canvas tarp is draped over
    something at the end of the row.
  - Inspect the labels of the uncovered blue plastic drums; the ones whose labels read
    SEAWEED LIQUID FEED — 200 L and GLYPHOSATE HERBICIDE — HARMFUL are ruled out.
  - Grasp the green canvas tarp at the end of the row of blue drums and place it on the
    floor.
  - Inspect the label of the blue plastic drum that was under it; it reads COPPER
    OXYCHLORIDE FUNGICIDE — FOR APPLE AND PEAR TREES. Answer with that drum.
notes: >-
  The chemical store is about 101 m from the start, entered only from the machinery yard.
  The black oil drum in the workshop (HYDRAULIC OIL) is another drum. A blue plastic tarp
  in the hay barn hides sacks of sheep feed, a decoy cover; the drum under the green tarp
  must be uncovered, or the answer resolves to the tarp.
