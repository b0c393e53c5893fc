id: firestation_birthday_cake
instruction: The crew hid the chief's birthday cake so he wouldn't see it. Put it out on the mess table for the party.
type: occlusion
env: firestation.yaml
success: {kind: placed, objects: [cake_1], near: mess_table_1, radius: 1.0}
oracle_steps:
  - Query the map for "cake".
  - Query the map for "tea towel".
  - Go to the white kitchen counter with a wooden worktop east of the corridor; two
    white and blue checked tea towels lie draped over things on it.
  - The round chocolate cake in plain view on the white kitchen island has a note
    reading FOR SATURDAY'S CHARITY BAKE SALE — HANDS OFF!, so rule it out.
  - Grasp the tea towel nearer the wooden knife block and place it on the floor.
  - Inspect the round chocolate cake that was under it; its icing reads HAPPY BIRTHDAY
    CHIEF! 30 YEARS.
  - Grasp that cake and place it on the long wooden dining table.
  - Answer with the cake.
notes: >-
  The birthday cake is under a tea towel on the kitchen counter; the other tea towel
  covers a loaf of bread, and an identical uncovered cake on the island is for a bake
  sale. The mess table is through the wide opening east of the kitchen. The grey wool
  blankets in the dormitory also score for "tea towel".
