id: theatre_fog_machine
instruction: Have you seen the fog machine? I'm pretty sure it got put out back by the dock with a blanket thrown over it.
type: occlusion
env: theatre.yaml
success: {kind: answer, objects: [fog_machine_1]}
oracle_steps:
  - Query the map for "fog machine".
  - Go south-east of the wings to the loading dock, where two quilted blue moving blankets are draped over things near its north wall.
  - Grasp the lower quilted blue moving blanket, the one nearer the workshop door, and place it on the floor.
  - Inspect what was under it, a black fog machine; its label reads "FOG MACHINE 1000W - WATER-BASED FLUID ONLY".
  - Answer with that fog machine.
notes: Two moving blankets on the dock; the taller one hides a PA speaker (label MONITOR 2), the lower one the fog machine.
