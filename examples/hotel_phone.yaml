id: hotel_lost_phone
instruction: Anna from room 102 just called from the airport, she thinks she left her phone in the room. Can you check?
type: occlusion
env: hotel.yaml
success: {kind: answer, objects: [smartphone_1]}
oracle_steps:
  - Query the map for "phone".
  - Go to the double bed in room 102, the middle guest room north of the corridor; a crumpled
    white bath towel lies on it.
  - Grasp the towel and place it on the floor.
  - Inspect the black smartphone that was under it; its lock screen reads ANNA L. — 3 MISSED CALLS.
  - Answer with that smartphone.
notes: >-
  The guest's smartphone lies on the bed in room 102 under a bath towel. The white
  landline phone on the desk in room 101 is the other "phone" in the scene.
