id: vetclinic_suture_kit
instruction: Where's the suture kit? I need it for the next patient.
type: occlusion
env: vetclinic.yaml
success: {kind: answer, objects: [suture_kit_1]}
oracle_steps:
  - Query the map for "box".
  - Go east to the first exam room and read the small white cardboard box on the counter with the
    sink; its label reads STERILE GAUZE SWABS 10 x 10 CM - 100 PACK, so rule it out.
  - Go to the second exam room, where a green surgical towel draped over something lies on the
    counter with the sink.
  - Grasp the green surgical towel and place it on the counter.
  - Read the label of the small white cardboard box that was under it; it reads
    SUTURE KIT - STERILE, SINGLE USE - 3-0 ABSORBABLE.
  - Answer with that box.
notes: >
  The suture kit is hidden under a surgical towel; an identical-looking gauze box is in plain view
  in the other exam room.
