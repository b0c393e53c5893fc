id: home_water_spill
instruction: I just knocked a glass of water over on the kitchen floor. Can you get me something to clean it up?
type: functional
env: home.yaml
success: {kind: answer, objects: [mop_1]}
oracle_steps:
  - Query the map for "mop".
  - If nothing is found, drive through the hallway to the utility closet at its east end.
  - Go to the corner just inside the closet door, where a mop and a broom lean beside the grey shelving, and inspect them.
  - The broom and the red vacuum cleaner (its sticker says dry use only) are no good for water; the mop with the string head is.
  - Answer with the mop.
notes: Needs the purpose (soak up water) to pick the mop over the broom and the dry-only vacuum cleaner.
