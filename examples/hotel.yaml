name: hotel
description: >-
  One floor of a small hotel (22 x 12 m). A corridor runs east-west across the middle.
  North of it: guest room 101 (west), guest room 102 (middle) and the housekeeping /
  linen room (east). South of it: an open lounge by the lift (west); the lift shaft,
  stairs and plant room fill the closed service core to the east.
bounds: [0, 0, 22, 12]
surfaces:
  floor: beige hotel carpet
  wall: cream painted wall
  floor_color: "#c8b89a"
  wall_color: "#efe8d8"
walls:
  # outer walls
  - {from: [0, 0], to: [22, 0]}
  - {from: [22, 0], to: [22, 12]}
  - {from: [22, 12], to: [0, 12]}
  - {from: [0, 12], to: [0, 0]}
  # north side of the corridor (y = 7), doors: 101 at x 5.6..7.0, 102 at 8.0..9.4,
  # housekeeping at 16.0..17.4
  - {from: [0, 7], to: [5.6, 7]}
  - {from: [7.0, 7], to: [8.0, 7]}
  - {from: [9.4, 7], to: [16.0, 7]}
  - {from: [17.4, 7], to: [22, 7]}
  # partitions between the rooms
  - {from: [7.5, 7], to: [7.5, 12]}
  - {from: [15, 7], to: [15, 12]}
  # closed service core (lift shaft, stairs) south-east of the corridor
  - {from: [11, 5], to: [22, 5], color: "#d8d0c0"}
  - {from: [11, 0], to: [11, 5], color: "#d8d0c0"}
areas:
  - {name: room_101, rect: [0, 7, 7.5, 12], color: "#b8a888"}
  - {name: room_102, rect: [7.5, 7, 15, 12], color: "#b0a890"}
  - {name: housekeeping_room, rect: [15, 7, 22, 12], appearance: grey vinyl floor, color: "#a8a8a8"}
  - {name: corridor, rect: [0, 5, 22, 7], color: "#8c2f3a"}
  - {name: lounge, rect: [0, 0, 11, 5], color: "#c8b89a"}
  - {name: service_core, rect: [11, 0, 22, 5], color: "#707070"}
robot_start: {x: 3.0, y: 6.0, yaw_deg: 0}
objects:
  # ================================================================ room 101 (west)
  - name: bed_1
    category: bed
    shape: &double_bed
      type: composite
      parts:
        - {type: box, size: [1.6, 2.0, 0.5], offset: [0, 0, 0]}                      # mattress and base
        - {type: box, size: [1.7, 0.08, 1.1], offset: [0, 0.96, 0], color: "#6b4a2f"}  # headboard
    pose: {x: 3.0, y: 10.9}
    color: "#f2f0ea"
    appearance: double bed with white sheets
    supports: true
  - name: nightstand_1
    category: nightstand
    shape: &nightstand {type: box, size: [0.45, 0.4, 0.55]}
    pose: {x: 1.75, y: 11.6}
    color: "#6b4a2f"
    appearance: small wooden nightstand
    supports: true
  - name: nightstand_2
    category: nightstand
    shape: *nightstand
    pose: {x: 4.25, y: 11.6}
    color: "#6b4a2f"
    appearance: small wooden nightstand
    supports: true
  - name: lamp_1
    category: lamp
    shape: &table_lamp
      type: composite
      parts:
        - {type: cylinder, radius: 0.06, height: 0.3, offset: [0, 0, 0], color: "#b08d57"}
        - {type: cylinder, radius: 0.14, height: 0.2, offset: [0, 0, 0.3]}
    pose: {x: 1.7, y: 11.65}
    on: nightstand_1
    color: "#f4eedc"
    appearance: lamp with a cream fabric shade
  - name: remote_1
    category: remote control
    shape: &remote {type: box, size: [0.05, 0.17, 0.02]}
    pose: {x: 1.9, y: 11.5}
    on: nightstand_1
    color: black
    appearance: black remote control
    graspable: true
    movable: true
  - name: lamp_2
    category: lamp
    shape: *table_lamp
    pose: {x: 4.25, y: 11.65}
    on: nightstand_2
    color: "#f4eedc"
    appearance: lamp with a cream fabric shade
  - name: desk_1
    category: desk
    shape:
      type: composite
      parts:
        - {type: box, size: [0.6, 1.4, 0.04], offset: [0, 0, 0.71]}
        - {type: box, size: [0.56, 0.04, 0.71], offset: [0, -0.66, 0]}
        - {type: box, size: [0.56, 0.04, 0.71], offset: [0, 0.66, 0]}
    pose: {x: 0.45, y: 9.0}
    color: "#6b4a2f"
    appearance: wooden writing desk
    supports: true
  - name: telephone_1
    category: phone
    shape: {type: box, size: [0.2, 0.18, 0.1]}
    pose: {x: 0.45, y: 9.45}
    on: desk_1
    color: white
    appearance: white landline phone
    details: "a card under the keypad reads: RECEPTION 0 — ROOM SERVICE 5"
  - name: key_card_1
    category: key card
    shape: {type: box, size: [0.09, 0.055, 0.01]}
    pose: {x: 0.5, y: 8.6}
    on: desk_1
    color: "#d4af37"
    appearance: gold plastic hotel key card
    details: "printed text: HOTEL MERIDIAN — ROOM 101"
    graspable: true
    movable: true
  - name: luggage_rack_1
    category: luggage rack
    shape:
      type: composite
      parts:
        - {type: box, size: [0.5, 0.9, 0.04], offset: [0, 0, 0.46]}
        - {type: box, size: [0.03, 0.03, 0.46], offset: [-0.22, -0.42, 0]}
        - {type: box, size: [0.03, 0.03, 0.46], offset: [0.22, -0.42, 0]}
        - {type: box, size: [0.03, 0.03, 0.46], offset: [-0.22, 0.42, 0]}
        - {type: box, size: [0.03, 0.03, 0.46], offset: [0.22, 0.42, 0]}
    pose: {x: 7.05, y: 10.3}
    color: "#8a6a45"
    appearance: folding wooden luggage rack
    supports: true
  - name: suitcase_1
    category: suitcase
    shape: {type: box, size: [0.45, 0.7, 0.25]}
    pose: {x: 7.05, y: 10.3}
    on: luggage_rack_1
    color: navy
    appearance: navy blue hard-shell suitcase
    details: "a luggage tag reads: R. OKAFOR — LAGOS"
    graspable: true
    movable: true
  # ================================================================ room 102 (middle)
  - name: bed_2
    category: bed
    shape: *double_bed
    pose: {x: 11.0, y: 10.9}
    color: "#f2f0ea"
    appearance: double bed with white sheets
    supports: true
  - name: nightstand_3
    category: nightstand
    shape: *nightstand
    pose: {x: 9.75, y: 11.6}
    color: "#6b4a2f"
    appearance: small wooden nightstand
    supports: true
  - name: nightstand_4
    category: nightstand
    shape: *nightstand
    pose: {x: 12.25, y: 11.6}
    color: "#6b4a2f"
    appearance: small wooden nightstand
    supports: true
  - name: lamp_3
    category: lamp
    shape: *table_lamp
    pose: {x: 9.75, y: 11.65}
    on: nightstand_3
    color: "#f4eedc"
    appearance: lamp with a cream fabric shade
  - name: lamp_4
    category: lamp
    shape: *table_lamp
    pose: {x: 12.2, y: 11.7}
    on: nightstand_4
    color: "#f4eedc"
    appearance: lamp with a cream fabric shade
  - name: water_bottle_1
    category: water bottle
    shape: &bottle {type: cylinder, radius: 0.035, height: 0.22}
    pose: {x: 12.42, y: 11.48}
    on: nightstand_4
    color: lightblue
    appearance: clear plastic water bottle
    details: "label reads: STILL MINERAL WATER 500 ML — COMPLIMENTARY"
    graspable: true
    movable: true
  - name: towel_1                      # thrown on the bed, hiding the guest's phone
    category: towel
    shape: {type: box, size: [0.45, 0.35, 0.08]}
    pose: {x: 11.3, y: 10.2, z: 0.5}
    on: bed_2
    color: white
    appearance: crumpled white bath towel
    graspable: true
    movable: true
    covers: smartphone_1
  - name: smartphone_1
    category: phone
    shape: {type: box, size: [0.075, 0.15, 0.01]}
    pose: {x: 11.3, y: 10.2, z: 0.5}
    on: bed_2
    color: black
    appearance: black smartphone
    details: "rose-gold case; the lock screen reads: ANNA L. — 3 MISSED CALLS"
    graspable: true
    movable: true
  - name: dresser_1
    category: dresser
    shape: {type: box, size: [0.5, 1.6, 0.75]}
    pose: {x: 14.65, y: 9.0}
    color: "#6b4a2f"
    appearance: low wooden dresser with drawers
    supports: true
  - name: tv_1
    category: television
    shape: {type: box, size: [0.1, 1.0, 0.6]}
    pose: {x: 14.75, y: 9.0}
    on: dresser_1
    color: black
    appearance: black flat-screen television
  - name: minibar_1
    category: minibar fridge
    shape: {type: box, size: [0.45, 0.45, 0.55]}
    pose: {x: 14.65, y: 10.6}
    color: "#202020"
    appearance: small black minibar fridge
    details: >-
      a glass door with cans and small bottles on a chilled shelf behind it; a sticker
      reads: MINIBAR — KEEP BELOW 5 °C
  - name: safe_1
    category: safe
    shape: {type: box, size: [0.4, 0.4, 0.35]}
    pose: {x: 14.65, y: 11.45}
    color: "#202020"
    appearance: black electronic safe
    details: >-
      a solid steel door with a digital keypad and no cooling; the display reads:
      ENTER PIN
  # ================================================================ housekeeping / linen room (east)
  - name: shelving_1
    category: shelving unit
    shape:
      type: composite
      parts:
        - {type: box, size: [2.0, 0.5, 0.03], offset: [0, 0, 0.4]}
        - {type: box, size: [2.0, 0.5, 0.03], offset: [0, 0, 1.0]}
        - {type: box, size: [2.0, 0.5, 0.03], offset: [0, 0, 1.6]}
        - {type: box, size: [0.04, 0.5, 1.9], offset: [-1.0, 0, 0]}
        - {type: box, size: [0.04, 0.5, 1.9], offset: [1.0, 0, 0]}
    pose: {x: 19.0, y: 11.6}
    color: silver
    appearance: chrome wire shelving unit
    supports: true
  - name: towel_stack_1
    category: towels
    shape: &towel_stack {type: box, size: [0.4, 0.3, 0.25]}
    pose: {x: 18.5, y: 11.6, z: 1.03}
    on: shelving_1
    color: white
    appearance: stack of folded white towels
    details: "a paper band reads: BATH TOWELS x 10"
    graspable: true
    movable: true
  - name: towel_stack_2
    category: towels
    shape: *towel_stack
    pose: {x: 19.3, y: 11.6, z: 1.03}
    on: shelving_1
    color: white
    appearance: stack of folded white towels
    details: "a paper band reads: HAND TOWELS x 20"
    graspable: true
    movable: true
  - name: toilet_rolls_1
    category: toilet paper
    shape: {type: box, size: [0.4, 0.3, 0.3]}
    pose: {x: 18.6, y: 11.6, z: 0.43}
    on: shelving_1
    color: white
    appearance: plastic-wrapped pack of toilet paper rolls
    graspable: true
    movable: true
  - name: cart_1
    category: housekeeping cart
    shape:
      type: composite
      parts:
        - {type: box, size: [1.2, 0.5, 0.04], offset: [0, 0, 0.15]}
        - {type: box, size: [1.2, 0.5, 0.04], offset: [0, 0, 0.9]}
        - {type: box, size: [0.04, 0.04, 0.94], offset: [-0.58, -0.23, 0]}
        - {type: box, size: [0.04, 0.04, 0.94], offset: [0.58, -0.23, 0]}
        - {type: box, size: [0.04, 0.04, 0.94], offset: [-0.58, 0.23, 0]}
        - {type: box, size: [0.04, 0.04, 0.94], offset: [0.58, 0.23, 0]}
        - {type: box, size: [0.3, 0.5, 0.6], offset: [0.75, 0, 0.25], color: "#e0e0e0"}   # laundry bag
    pose: {x: 20.0, y: 8.6}
    color: "#4a4a4a"
    appearance: grey housekeeping cart with a laundry bag
    graspable: false
    movable: true
    supports: true
  - name: towel_stack_3
    category: towels
    shape: {type: box, size: [0.4, 0.3, 0.2]}
    pose: {x: 19.7, y: 8.6}
    on: cart_1
    color: white
    appearance: stack of folded white towels
    graspable: true
    movable: true
  - name: shampoo_1
    category: shampoo bottle
    shape: &mini_bottle {type: cylinder, radius: 0.025, height: 0.12}
    pose: {x: 20.25, y: 8.45}
    on: cart_1
    color: "#e8d8b0"
    appearance: small toiletry bottle
    details: "label reads: SHAMPOO — ARGAN OIL 30 ML"
    graspable: true
    movable: true
  - name: shampoo_2
    category: shampoo bottle
    shape: *mini_bottle
    pose: {x: 20.5, y: 8.75}
    on: cart_1
    color: "#e8d8b0"
    appearance: small toiletry bottle
    details: "label reads: CONDITIONER — ARGAN OIL 30 ML"
    graspable: true
    movable: true
  - name: ironing_board_1
    category: ironing board
    shape:
      type: composite
      parts:
        - {type: box, size: [1.2, 0.35, 0.03], offset: [0, 0, 0.85]}
        - {type: box, size: [0.04, 0.3, 0.85], offset: [-0.35, 0, 0], color: silver}
        - {type: box, size: [0.04, 0.3, 0.85], offset: [0.35, 0, 0], color: silver}
    pose: {x: 17.0, y: 9.6}
    color: "#7a8a9a"
    appearance: ironing board with a grey cover
    movable: true
    supports: true
  - name: iron_1
    category: iron
    shape: {type: box, size: [0.25, 0.12, 0.14]}
    pose: {x: 17.35, y: 9.6}
    on: ironing_board_1
    color: white
    appearance: white steam iron
    graspable: true
    movable: true
  - name: hamper_1
    category: laundry hamper
    shape: {type: cylinder, radius: 0.25, height: 0.6}
    pose: {x: 21.55, y: 7.5}
    color: "#c8b080"
    appearance: wicker laundry hamper
    movable: true
  # ================================================================ lounge by the lift (south-west)
  - name: sofa_1
    category: sofa
    shape:
      type: composite
      parts:
        - {type: box, size: [2.0, 0.85, 0.45], offset: [0, 0, 0]}
        - {type: box, size: [2.0, 0.2, 0.85], offset: [0, -0.33, 0]}
    pose: {x: 4.0, y: 0.55}
    color: "#5a6470"
    appearance: grey fabric sofa
    supports: true
  - name: coffee_table_1
    category: coffee table
    shape:
      type: composite
      parts:
        - {type: box, size: [1.1, 0.6, 0.04], offset: [0, 0, 0.4]}
        - {type: box, size: [0.04, 0.04, 0.4], offset: [-0.5, -0.25, 0]}
        - {type: box, size: [0.04, 0.04, 0.4], offset: [0.5, -0.25, 0]}
        - {type: box, size: [0.04, 0.04, 0.4], offset: [-0.5, 0.25, 0]}
        - {type: box, size: [0.04, 0.04, 0.4], offset: [0.5, 0.25, 0]}
    pose: {x: 4.0, y: 1.75}
    color: "#3a2a1a"
    appearance: low dark wooden coffee table
    supports: true
  - name: water_bottle_2
    category: water bottle
    shape: *bottle
    pose: {x: 4.3, y: 1.75}
    on: coffee_table_1
    color: lightblue
    appearance: clear plastic water bottle
    details: "label reads: SPARKLING WATER 500 ML"
    graspable: true
    movable: true
  - name: armchair_1
    category: armchair
    shape: &armchair
      type: composite
      parts:
        - {type: box, size: [0.8, 0.8, 0.45], offset: [0, 0, 0]}
        - {type: box, size: [0.15, 0.8, 0.85], offset: [-0.33, 0, 0]}
    pose: {x: 2.2, y: 2.1}
    color: "#7a3040"
    appearance: red velvet armchair
  - name: armchair_2
    category: armchair
    shape: *armchair
    pose: {x: 5.8, y: 2.1, yaw_deg: 180}
    color: "#7a3040"
    appearance: red velvet armchair
  - name: plant_1
    category: potted plant
    shape: &big_plant
      type: composite
      parts:
        - {type: cylinder, radius: 0.25, height: 0.4, offset: [0, 0, 0], color: "#303030"}
        - {type: cylinder, radius: 0.35, height: 0.9, offset: [0, 0, 0.4]}
    pose: {x: 0.5, y: 0.5}
    color: "#2e7d32"
    appearance: tall green potted plant
  - name: plant_2
    category: potted plant
    shape: *big_plant
    pose: {x: 10.4, y: 0.5}
    color: "#2e7d32"
    appearance: tall green potted plant
  - name: elevator_1
    category: elevator
    shape: {type: box, size: [0.04, 1.2, 2.1]}
    pose: {x: 10.9, y: 2.5}
    color: silver
    appearance: brushed steel elevator doors
    details: "a display above the doors reads: 3"
  - name: luggage_trolley_1
    category: luggage trolley
    shape:
      type: composite
      parts:
        - {type: box, size: [1.0, 0.6, 0.06], offset: [0, 0, 0.1]}
        - {type: box, size: [0.04, 0.04, 1.8], offset: [-0.48, 0, 0]}
        - {type: box, size: [0.04, 0.04, 1.8], offset: [0.48, 0, 0]}
        - {type: box, size: [1.0, 0.04, 0.04], offset: [0, 0, 1.8]}
    pose: {x: 9.0, y: 4.0}
    color: "#c9a227"
    appearance: brass hotel luggage trolley
    movable: true
    supports: true
  - name: suitcase_2
    category: suitcase
    shape: &upright_suitcase {type: box, size: [0.45, 0.25, 0.7]}
    pose: {x: 8.8, y: 4.0, z: 0.16}
    on: luggage_trolley_1
    color: navy
    appearance: navy blue hard-shell suitcase
    details: "a luggage tag reads: T. BECKER — FRANKFURT"
    graspable: true
    movable: true
  - name: suitcase_3
    category: suitcase
    shape: *upright_suitcase
    pose: {x: 10.1, y: 4.0}
    color: navy
    appearance: navy blue hard-shell suitcase
    details: "a luggage tag reads: A. LINDQVIST — STOCKHOLM ARLANDA"
    graspable: true
    movable: true
