id: vetclinic_stop_licking
instruction: This spaniel keeps licking at his stitches. Find me something that'll stop him.
type: functional
env: vetclinic.yaml
success: {kind: answer, objects: [cone_collar_1]}
oracle_steps:
  - Query the map for "cone collar".
  - Query the map for "muzzle".
  - Go east to the second exam room and look at the white metal cabinet by its east wall,
    where a translucent plastic cone collar for dogs stands; its tag reads
    ELIZABETHAN COLLAR 25 CM - PREVENTS LICKING OF WOUNDS AND STITCHES.
  - The black nylon dog muzzle on the counter in the first exam room only stops biting; its tag reads
    SIZE M - STOPS BITING DURING HANDLING; DOG CAN STILL REACH ITS BODY, so rule it out.
  - Answer with the cone collar.
notes: >
  The robot has to infer that a cone (Elizabethan) collar stops a dog reaching its wound. The muzzle
  and the purple bandage roll are plausible but wrong.
