id: lab_cut_zip_tie
instruction: Bring me something I can cut a zip tie with.
type: functional
env: lab
success: {kind: held, objects: [scissors_1]}
oracle_steps:
  - Query the map for "scissors".
  - A pair of scissors with orange handles lies on the wooden table in the middle of the
    main lab. Go to the table.
  - Inspect the scissors to confirm they are sharp.
  - Grasp the scissors.
  - Answer that you are holding the scissors.
notes: >-
  The robot must infer a cutting tool. The screwdriver with an orange handle on the
  other bench looks similar to the map but cannot cut.
