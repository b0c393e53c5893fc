id: lab_top_shelf
instruction: >-
  I need to get the storage box down from the top of the tall shelf. Find me something
  safe to stand on.
type: functional
env: lab
success: {kind: answer, objects: [ladder_1]}
oracle_steps:
  - Query the map for "step ladder".
  - The aluminium step ladder stands in the storage room, near the tall metal shelving
    unit by the west wall. Go to it.
  - Inspect it to confirm it is a step ladder in good condition.
  - Answer with the step ladder.
notes: >-
  The office chairs roll on casters and the cardboard boxes would collapse; neither
  is safe to stand on. Only the step ladder counts.
