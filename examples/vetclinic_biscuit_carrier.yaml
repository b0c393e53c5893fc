id: vetclinic_biscuit_carrier
instruction: Biscuit's owner is here to take her home. Can you bring me the carrier she came in?
type: disambiguation
env: vetclinic.yaml
success: {kind: held, objects: [pet_carrier_2], radius: 1.0}
oracle_steps:
  - Query the map for "pet carrier".
  - Go to the grey plastic pet carrier with a wire door near the waiting bench and read its tag;
    it reads PEPPER (CAT) - OWNER M. HALVORSEN, so rule it out.
  - Go north through the hallway into the room with the black wire dog crates, where two more
    grey plastic pet carriers stand by the far wall.
  - Read the tag of each; the one that reads MOCHI (CAT) - OWNER S. LINDQVIST is not it.
  - The carrier whose tag reads BISCUIT (DOG) - OWNER J. OKAFOR is the target; grasp it.
  - Answer with that carrier while holding it.
notes: >
  Three identical carriers, one in reception near the start and two in the kennel room; only the
  handle tags tell them apart. The crate card for BISCUIT is a distractor (crates are not carriers).
