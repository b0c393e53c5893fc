id: vetclinic_cat_wormer
instruction: Could you grab me the worming tablets for cats?
type: disambiguation
env: vetclinic.yaml
success: {kind: held, objects: [medicine_bottle_2], radius: 1.0}
oracle_steps:
  - Query the map for "medicine bottle".
  - Go north-east to the grey metal shelving unit against the north wall of the pharmacy store,
    where three white plastic pill bottles stand on the middle shelf.
  - Read the labels; the one reading CARPROFEN 75 MG CHEWABLE TABLETS - DOGS ONLY - PAIN RELIEF and
    the one reading AMOXICILLIN 250 MG TABLETS - ANTIBIOTIC - DOGS AND CATS are ruled out.
  - The bottle whose label reads PRAZIQUANTEL / PYRANTEL WORMER TABLETS - FOR CATS is the target;
    grasp it.
  - Answer with that bottle while holding it.
notes: >
  Three identical pill bottles side by side; the blue spray bottles in the exam rooms also look
  like bottles to the map and must be ruled out by their labels if visited.
