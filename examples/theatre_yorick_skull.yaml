id: theatre_yorick_skull
instruction: Can you find the skull we use for Hamlet? There are a few of them lying around.
type: disambiguation
env: theatre.yaml
success: {kind: answer, objects: [skull_1]}
oracle_steps:
  - Query the map for "skull".
  - Go to the grey steel shelving unit full of props in the room east of the wings; three off-white plastic prop skulls sit on its middle shelf.
  - Inspect the masking tape label on each skull. Rule out the one whose label reads "MACBETH - WITCHES' CAULDRON" and the one whose label reads "HALLOWEEN FUNDRAISER - NOT FOR SHOWS".
  - Answer with the skull whose label reads "HAMLET - ACT V - YORICK".
notes: Three identical prop skulls on one shelf; only the masking tape labels tell them apart.
