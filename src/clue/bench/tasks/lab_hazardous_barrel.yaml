id: lab_hazardous_barrel
instruction: Locate the barrel with the hazardous content.
type: occlusion
env: lab
success: {kind: answer, objects: [barrel_3]}
oracle_steps:
  - Query the map for "barrel".
  - The candidates are in the storage room along its north wall. Go to the uncovered
    blue barrel in the north-west corner and inspect its label; it holds tap water, so
    rule it out.
  - The blue plastic bin east of the barrels is a bin, not a barrel; rule it out.
  - The two green tarps between them are draped over barrels. Go to the tarp nearer the
    blue bin, grasp it and place it on the floor out of the way.
  - Inspect the label of the barrel that was under it; it reads hydrochloric acid,
    corrosive.
  - Answer with that barrel.
notes: >-
  The paper's running example (Fig. 1). Three blue barrels stand in a row; two are
  under tarps, and the hazardous one is under the eastern tarp. The blue bin beside
  them is the map's false positive for "barrel". An answer given while the barrel is
  still under its tarp refers to the tarp and fails: the occlusion must be resolved.
