id: vetclinic_rock_salt
instruction: It's supposed to freeze tonight. Can you find the salt for the path out back?
type: occlusion
env: vetclinic.yaml
success: {kind: answer, objects: [sack_1]}
oracle_steps:
  - Query the map for "sack".
  - Go north-east through the kennel room's back door, across the yard and into the wooden shed.
  - Read the uncovered white woven plastic sack by the shed's west wall; its label reads
    PEAT-FREE MULTI-PURPOSE COMPOST 40 L, so rule it out.
  - Grasp the blue plastic tarp draped over something near the shed's east wall and place it on
    the floor.
  - Read the sack that was under it; it reads ROCK SALT DE-ICER 25 KG - FOR PATHS AND DRIVEWAYS.
  - Answer with that sack.
notes: >
  The rock salt is under a tarp in the shed at the far end of the yard; an identical compost sack
  stands in plain view.
