id: clinic_medium_gloves
instruction: Could you bring me a box of medium gloves?
type: disambiguation
env: clinic.yaml
success: {kind: held, objects: [glove_box_2]}
oracle_steps:
  - Query the map for "glove box".
  - Go to the supply room, the room north of the corridor at its west end, and stand in front of the chrome wire shelving unit on the west half of its north wall.
  - Three identical blue glove boxes stand side by side on its middle shelf; inspect each label up close.
  - The box whose label reads SIZE M (MEDIUM) is the one; the others are SIZE S and SIZE L.
  - Grasp that box and answer with it.
notes: >
  Three identical boxes 10 cm apart; only the printed size tells them apart. The
  person waits at the robot's start in the corridor.
