id: bikecoop_flat_tyre
instruction: I've got a flat and I can't get the tyre off the rim. Can you bring me something to help?
type: functional
env: bikecoop.yaml
success: {kind: held, objects: [tire_lever_1]}
oracle_steps:
  - Query the map for "tire lever".
  - Go south to the wooden workbench with a steel frame nearer the parts store door; a set of three blue
    plastic tire levers lies on it next to a black steel chain breaker tool.
  - The levers are printed PARK TOOL TL-1.2; grasp them.
  - Answer with the tire levers.
notes: The object that serves the purpose (prying a tyre bead off a rim) is not named; the folded tyre in the parts store and the tools on the other bench are distractors.
