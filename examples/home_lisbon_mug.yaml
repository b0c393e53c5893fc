id: home_lisbon_mug
instruction: Can you find my mug from the Lisbon trip?
type: disambiguation
env: home.yaml
success: {kind: answer, objects: [mug_1]}
oracle_steps:
  - Query the map for "mug".
  - Go to the small wooden table in the kitchen and inspect the two white mugs on it.
  - The mug whose print shows a yellow tram and the word LISBOA is the one; answer with it.
  - If neither is, inspect the white mug on the coffee table in the living room.
notes: Three identical white mugs (two on the kitchen table, one on the living-room coffee table); only the print, readable up close, tells them apart.
