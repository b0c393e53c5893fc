id: greenhouse_secateurs
instruction: I've lost my good secateurs. I was potting on in the shed this morning, so they must be in there somewhere.
type: occlusion
env: greenhouse.yaml
success: {kind: answer, objects: [secateurs_1]}
oracle_steps:
  - Query the map for "secateurs".
  - Go to the grey steel shelving unit in the potting shed, north-east of the glasshouse, and
    inspect the red-handled secateurs on its middle shelf; their tag reads BROKEN — DO NOT
    USE, so rule them out.
  - Go to the wooden potting bench against the north wall of the shed; a crumpled grey rag
    lies on it next to the seed packets.
  - Grasp the rag and place it on the floor.
  - Inspect the secateurs that were under it; the handle is engraved J. HARGREAVES.
  - Answer with them.
notes: >
  The owner's secateurs are hidden under a rag on the potting bench; an identical-looking
  broken pair sits in plain view on the shelving, so the first secateurs found are the
  wrong ones.
