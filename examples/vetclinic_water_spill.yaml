id: vetclinic_water_spill
instruction: Someone's knocked over a water bowl back in the kennels and there's a puddle everywhere. Find me something to clean it up with.
type: functional
env: vetclinic.yaml
success: {kind: answer, objects: [mop_1]}
oracle_steps:
  - Query the map for "mop".
  - Query the map for "broom".
  - The push broom with black bristles and a wooden handle in the kennel room has a tag that reads
    FOR SWEEPING HAIR AND LITTER ONLY; dry bristles do not soak up water, so rule it out.
  - Go north-east out the back door into the yard and into the wooden shed, where a string mop in
    a yellow mop bucket stands just inside the door; its tag reads FOR WET SPILLS.
  - Answer with the mop.
notes: >
  The nearest cleaning tool (the broom, in the kennel room itself) is the wrong one; the mop is in
  the shed across the yard, far from the start. The rake and shovel in the shed are distractors.
