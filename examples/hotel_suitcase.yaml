id: hotel_lindqvist_suitcase
instruction: Ms Lindqvist is leaving for the airport and left her suitcase with us this morning. Can you find it?
type: disambiguation
env: hotel.yaml
success: {kind: answer, objects: [suitcase_3]}
oracle_steps:
  - Query the map for "suitcase".
  - Go to the navy blue suitcases by the lift in the lounge south of the corridor and inspect
    their luggage tags; one stands on the brass luggage trolley, one on the floor beside it.
  - The one on the trolley has a tag that reads T. BECKER — FRANKFURT, so rule it out.
  - The one whose tag reads A. LINDQVIST — STOCKHOLM ARLANDA is hers; answer with it.
notes: >-
  Three identical navy hard-shell suitcases: two left by the lift (one on the luggage
  trolley, one on the floor) and one on the luggage rack in room 101. Only the luggage
  tags tell them apart.
