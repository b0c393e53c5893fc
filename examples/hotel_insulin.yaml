id: hotel_insulin_cold
instruction: The guest in 102 needs to keep her insulin pens cold overnight. Is there somewhere in her room?
type: functional
env: hotel.yaml
success: {kind: answer, objects: [minibar_1]}
oracle_steps:
  - Query the map for "fridge".
  - Go to the small black boxes against the east wall of room 102, the middle guest room
    north of the corridor, and inspect them.
  - The black safe has a keypad whose display reads ENTER PIN; it does not cool, so rule it out.
  - The minibar fridge, whose sticker reads MINIBAR — KEEP BELOW 5 °C, keeps things cold;
    answer with it.
notes: >-
  A minibar fridge and an in-room safe, both small black boxes, stand against the east
  wall of room 102. Only the fridge cools; the difference is in their details.
