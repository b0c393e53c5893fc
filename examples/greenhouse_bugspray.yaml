id: greenhouse_bugspray
instruction: The aphids are back on the peppers. Where's the sprayer with the bug killer in it?
type: disambiguation
env: greenhouse.yaml
success: {kind: answer, objects: [sprayer_1]}
oracle_steps:
  - Query the map for "sprayer".
  - Go to the grey steel shelving unit against the east wall of the potting shed and
    inspect the yellow pressure sprayers on its bottom shelf; two stand side by side.
  - The one whose label reads WEEDKILLER — GLYPHOSATE, NOT FOR CROPS must not go near the
    peppers; rule it out.
  - The one whose label reads BUG SPRAY — ORGANIC INSECTICIDE is the one; answer with it.
notes: >
  Two identical yellow pump sprayers 0.8 m apart on the same shelf; only the labels tell
  them apart, and picking the wrong one would kill the plants. The white hand mister in
  the glasshouse (WATER ONLY) is a third sprayer-like thing.
