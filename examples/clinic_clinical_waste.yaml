id: clinic_clinical_waste
instruction: I've just taken off a dressing soaked with blood. Where does it go?
type: functional
env: clinic.yaml
success: {kind: answer, objects: [bin_1]}
oracle_steps:
  - Query the map for "bin".
  - Go to the patient room, south of the corridor, and to the two pedal bins, a yellow one and a black one, standing against its east wall.
  - Inspect both lids; the black one reads GENERAL WASTE — NO CLINICAL ITEMS, so rule it out.
  - The yellow one reads CLINICAL WASTE — INFECTIOUS; blood-soaked dressings are infectious clinical waste, so it is the one.
  - Do not use the yellow sharps bin on the steel trolley in the south-east corner of the room; it is for needles only.
  - Answer with the yellow pedal bin.
notes: >
  Needs knowing which waste stream a blood-contaminated dressing belongs to; the
  sharps bin is the nearby wrong answer.
