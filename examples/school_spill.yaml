id: school_acid_spill
instruction: A pupil's just spilt some acid on the bench. What on the chemical shelf do I use to neutralise it safely?
type: functional
env: school.yaml
success: {kind: answer, objects: [jar_2]}
oracle_steps:
  - Query the map for "jar".
  - Go to the grey steel shelving unit against the south wall of the science prep room and inspect the white plastic jars on its bottom shelf.
  - The jar whose label reads SODIUM HYDROGENCARBONATE (BICARBONATE OF SODA) is the one; the others read COPPER(II) SULFATE PENTAHYDRATE and CITRIC ACID, so rule them out.
  - Answer with the bicarbonate jar; it does not need to be picked up.
notes: Three identical jars; a weak base (sodium hydrogencarbonate) neutralises an acid spill, only its label says so. The reagent bottles above (acid, alkali, ethanol) are distractors.
