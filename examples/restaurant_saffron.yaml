id: restaurant_saffron
instruction: I'm starting the paella — bring me the spice that turns the rice golden, it's in the back.
type: disambiguation
env: restaurant.yaml
success: {kind: held, objects: [jar_3]}
oracle_steps:
  - Query the map for "jar".
  - Go through the kitchen to the dry store north-east of the dining room and to the grey
    shelving unit against its north wall; three small glass spice jars with black lids stand
    side by side on its middle shelf.
  - Inspect the jars' labels; SMOKED PAPRIKA and GROUND CUMIN are not it.
  - The jar whose label reads SAFFRON THREADS — SPANISH, 2 G is the one; grasp it.
  - Bring it back to where you started (the person waits there), put it down and answer with it.
notes: Three identical spice jars; only the label tells saffron apart. The instruction names its function (colours the paella rice), not the spice.
