name: home
description: >-
  A small apartment (10 x 8 m): a living room in the south-west with a sofa, coffee
  table, TV and bookshelf; a kitchen in the south-east with a counter, fridge and a
  small table; a hallway along the north with a hall table and the family's bags; and
  a utility closet in the north-east with shelving, a washing machine and cleaning
  things.
bounds: [0, 0, 10, 8]
surfaces: {floor: light oak wooden floor, wall: white painted wall}
walls:
  # outer walls
  - {from: [0, 0], to: [10, 0]}
  - {from: [10, 0], to: [10, 8]}
  - {from: [10, 8], to: [0, 8]}
  - {from: [0, 8], to: [0, 0]}
  # living room | kitchen, door at y 2.0..3.4
  - {from: [6, 0], to: [6, 2]}
  - {from: [6, 3.4], to: [6, 5]}
  # living room + kitchen | hallway + closet, door from the living room at x 4.4..5.8
  - {from: [0, 5], to: [4.4, 5]}
  - {from: [5.8, 5], to: [10, 5]}
  # hallway | utility closet, door at y 6.0..7.4
  - {from: [7, 5], to: [7, 6]}
  - {from: [7, 7.4], to: [7, 8]}
areas:
  - {name: living_room, rect: [0, 0, 6, 5]}
  - {name: kitchen, rect: [6, 0, 10, 5], appearance: grey ceramic floor tiles, color: "#c8c8c4"}
  - {name: hallway, rect: [0, 5, 7, 8]}
  - {name: utility_closet, rect: [7, 5, 10, 8], appearance: grey vinyl floor, color: "#b0b0b0"}
robot_start: {x: 4.8, y: 2.0, yaw_deg: 180}
objects:
  # ------------------------------------------------------------------ living room
  - name: sofa_1
    category: sofa
    shape:
      type: composite
      parts:
        - {type: box, size: [2.0, 0.9, 0.45], offset: [0, 0, 0]}          # seat
        - {type: box, size: [2.0, 0.2, 0.4], offset: [0, -0.35, 0.45]}    # back
        - {type: box, size: [0.2, 0.7, 0.2], offset: [-0.9, 0.1, 0.45]}   # arm
        - {type: box, size: [0.2, 0.7, 0.2], offset: [0.9, 0.1, 0.45]}    # arm
    pose: {x: 3.0, y: 0.55}
    color: "#4a5560"
    appearance: dark grey fabric three-seat sofa
    supports: true
  - name: blanket_1
    category: blanket
    shape: {type: box, size: [0.6, 0.5, 0.12]}
    pose: {x: 3.4, y: 0.7, z: 0.45}
    on: sofa_1
    color: "#b8b0a8"
    appearance: rumpled light grey knit blanket lying in a heap on the sofa
    graspable: true
    movable: true
    covers: remote_2
  - name: remote_2
    category: remote control
    shape: {type: box, size: [0.05, 0.18, 0.02]}
    pose: {x: 3.4, y: 0.7, z: 0.45}
    on: sofa_1
    color: black
    appearance: black remote control
    details: "buttons labelled NETFLIX, INPUT and VOL; a sticker on the back reads: LIVING ROOM TV"
    graspable: true
    movable: true
  - name: coffee_table_1
    category: coffee table
    shape:
      type: composite
      parts:
        - {type: box, size: [1.1, 0.6, 0.04], offset: [0, 0, 0.41]}
        - {type: box, size: [0.05, 0.05, 0.41], offset: [-0.5, -0.25, 0]}
        - {type: box, size: [0.05, 0.05, 0.41], offset: [0.5, -0.25, 0]}
        - {type: box, size: [0.05, 0.05, 0.41], offset: [-0.5, 0.25, 0]}
        - {type: box, size: [0.05, 0.05, 0.41], offset: [0.5, 0.25, 0]}
    pose: {x: 3.0, y: 2.2}
    color: "#a07850"
    appearance: low wooden coffee table
    supports: true
  - name: remote_1
    category: remote control
    shape: {type: box, size: [0.05, 0.16, 0.02]}
    pose: {x: 3.35, y: 2.3}
    on: coffee_table_1
    color: white
    appearance: white remote control with a small display
    details: "the display shows 22 °C and a snowflake; buttons labelled MODE, FAN and TEMP; the brand reads DAIKIN (it is for the air conditioner)"
    graspable: true
    movable: true
  - name: mug_3
    category: mug
    shape: {type: cylinder, radius: 0.045, height: 0.1}
    pose: {x: 2.7, y: 2.1}
    on: coffee_table_1
    color: white
    appearance: white ceramic mug
    details: "printed on the side: a grumpy cartoon cat and the words MONDAYS, UGH"
    graspable: true
    movable: true
  - name: book_1
    category: book
    shape: {type: box, size: [0.15, 0.22, 0.03]}
    pose: {x: 2.95, y: 2.3}
    on: coffee_table_1
    color: "#2c4f8c"
    appearance: paperback book with a blue cover
    details: "the cover reads: THE OVERSTORY, Richard Powers; a bus ticket sticks out as a bookmark"
    graspable: true
    movable: true
  - name: tv_stand_1
    category: tv stand
    shape: {type: box, size: [1.6, 0.4, 0.5]}
    pose: {x: 3.0, y: 4.7}
    color: "#3a3a3a"
    appearance: low black TV cabinet
    supports: true
  - name: tv_1
    category: television
    shape: {type: box, size: [1.2, 0.06, 0.72]}
    pose: {x: 3.0, y: 4.75}
    on: tv_stand_1
    color: "#111111"
    appearance: large black flat-screen TV
    details: "a small logo under the screen reads: SAMSUNG"
  - name: bookshelf_1
    category: bookshelf
    shape:
      type: composite
      parts:
        - {type: box, size: [0.3, 0.03, 1.8], offset: [0, -0.5, 0]}       # side
        - {type: box, size: [0.3, 0.03, 1.8], offset: [0, 0.5, 0]}        # side
        - {type: box, size: [0.02, 1.0, 1.8], offset: [-0.14, 0, 0]}      # back
        - {type: box, size: [0.3, 1.0, 0.03], offset: [0, 0, 0.05]}
        - {type: box, size: [0.3, 1.0, 0.03], offset: [0, 0, 0.47]}
        - {type: box, size: [0.3, 1.0, 0.03], offset: [0, 0, 0.9]}
        - {type: box, size: [0.3, 1.0, 0.03], offset: [0, 0, 1.33]}
        - {type: box, size: [0.3, 1.0, 0.03], offset: [0, 0, 1.77]}
    pose: {x: 0.25, y: 3.0}
    color: white
    appearance: tall white bookshelf
    supports: true
  - name: book_2
    category: book
    shape: {type: box, size: [0.22, 0.04, 0.28]}
    pose: {x: 0.27, y: 3.1, z: 0.93}
    on: bookshelf_1
    color: "#c0392b"
    appearance: red hardback book
    details: "the spine reads: THE SILVER SPOON — ITALIAN COOKBOOK"
    graspable: true
    movable: true
  - name: armchair_1
    category: armchair
    shape:
      type: composite
      parts:
        - {type: box, size: [0.8, 0.8, 0.42], offset: [0, 0, 0]}
        - {type: box, size: [0.8, 0.15, 0.45], offset: [0, -0.325, 0.42]}
    pose: {x: 1.0, y: 1.5}
    color: "#7a5c3a"
    appearance: brown leather armchair
    supports: true
  # ------------------------------------------------------------------ kitchen
  - name: counter_1
    category: kitchen counter
    shape:
      type: composite
      parts:
        - {type: box, size: [0.58, 3.0, 0.86], offset: [0, 0, 0], color: white}
        - {type: box, size: [0.6, 3.0, 0.04], offset: [0, 0, 0.86], color: "#707070"}
    pose: {x: 9.6, y: 2.0}
    color: white
    appearance: white kitchen counter with a grey stone worktop
    supports: true
  - name: fridge_1
    category: fridge
    shape: {type: box, size: [0.7, 0.7, 1.8]}
    pose: {x: 9.55, y: 4.25}
    color: "#d8d8d8"
    appearance: tall silver fridge
    details: "a magnet holds a shopping list: milk, eggs, coffee beans"
  - name: kettle_1
    category: kettle
    shape: {type: cylinder, radius: 0.09, height: 0.22}
    pose: {x: 9.6, y: 0.8}
    on: counter_1
    color: silver
    appearance: stainless steel electric kettle
    graspable: true
    movable: true
  - name: coffee_machine_1
    category: coffee machine
    shape: {type: box, size: [0.3, 0.25, 0.38]}
    pose: {x: 9.65, y: 1.3}
    on: counter_1
    color: "#202020"
    appearance: black espresso machine
  - name: bottle_1
    category: bottle
    shape: {type: cylinder, radius: 0.04, height: 0.3}
    pose: {x: 9.6, y: 2.55}
    on: counter_1
    color: "#2f4f2f"
    appearance: dark green glass bottle
    details: "label reads: EXTRA VIRGIN OLIVE OIL, 750 ml"
    graspable: true
    movable: true
  - name: bottle_2
    category: bottle
    shape: {type: cylinder, radius: 0.04, height: 0.3}
    pose: {x: 9.6, y: 2.8}
    on: counter_1
    color: "#2f4f2f"
    appearance: dark green glass bottle
    details: "label reads: RIOJA RESERVA 2018, red wine; the cork is half pushed back in"
    graspable: true
    movable: true
  - name: kitchen_table_1
    category: table
    shape:
      type: composite
      parts:
        - {type: box, size: [1.2, 0.8, 0.04], offset: [0, 0, 0.71]}
        - {type: box, size: [0.05, 0.05, 0.71], offset: [-0.55, -0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.71], offset: [0.55, -0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.71], offset: [-0.55, 0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.71], offset: [0.55, 0.35, 0]}
    pose: {x: 7.5, y: 3.9}
    color: "#e0d0b0"
    appearance: small light wooden kitchen table
    supports: true
  - name: mug_1
    category: mug
    shape: {type: cylinder, radius: 0.045, height: 0.1}
    pose: {x: 7.3, y: 3.75}
    on: kitchen_table_1
    color: white
    appearance: white ceramic mug
    details: "printed on the side: a yellow tram and the word LISBOA"
    graspable: true
    movable: true
  - name: mug_2
    category: mug
    shape: {type: cylinder, radius: 0.045, height: 0.1}
    pose: {x: 7.65, y: 3.8}
    on: kitchen_table_1
    color: white
    appearance: white ceramic mug
    details: "printed on the side: I ♥ NY"
    graspable: true
    movable: true
  - name: chair_1
    category: chair
    shape:
      type: composite
      parts:
        - {type: box, size: [0.45, 0.45, 0.45], offset: [0, 0, 0]}
        - {type: box, size: [0.05, 0.45, 0.45], offset: [-0.2, 0, 0.45]}
    pose: {x: 6.55, y: 3.9}
    color: "#e0d0b0"
    appearance: light wooden kitchen chair
    supports: true
  # ------------------------------------------------------------------ hallway
  - name: hall_table_1
    category: hall table
    shape:
      type: composite
      parts:
        - {type: box, size: [1.0, 0.35, 0.04], offset: [0, 0, 0.76]}
        - {type: box, size: [0.04, 0.04, 0.76], offset: [-0.46, -0.14, 0]}
        - {type: box, size: [0.04, 0.04, 0.76], offset: [0.46, -0.14, 0]}
        - {type: box, size: [0.04, 0.04, 0.76], offset: [-0.46, 0.14, 0]}
        - {type: box, size: [0.04, 0.04, 0.76], offset: [0.46, 0.14, 0]}
    pose: {x: 1.2, y: 7.7}
    color: "#5a3a22"
    appearance: narrow dark wooden hall table
    supports: true
  - name: keys_1
    category: keys
    shape: {type: box, size: [0.08, 0.04, 0.02]}
    pose: {x: 1.0, y: 7.7}
    on: hall_table_1
    color: silver
    appearance: bunch of keys on a ring
    details: "a black car key fob with a VW logo and a red plastic tag that reads: HOME"
    graspable: true
    movable: true
  - name: phone_1
    category: phone
    shape: {type: box, size: [0.075, 0.155, 0.01]}
    pose: {x: 1.4, y: 7.65}
    on: hall_table_1
    color: black
    appearance: black smartphone
    details: "a crack across the screen protector; the lock screen shows 3 missed calls"
    graspable: true
    movable: true
  - name: backpack_1
    category: backpack
    shape: {type: box, size: [0.35, 0.2, 0.45]}
    pose: {x: 0.3, y: 5.5}
    color: "#1c1c1c"
    appearance: black backpack
    details: "an embroidered name tag reads: NOAH; a school timetable sticks out of the front pocket"
    graspable: true
    movable: true
  - name: backpack_2
    category: backpack
    shape: {type: box, size: [0.35, 0.2, 0.45]}
    pose: {x: 0.3, y: 6.2}
    color: "#1c1c1c"
    appearance: black backpack
    details: "a luggage tag reads: M. KOWALSKI; a laptop sleeve shows through the open zip"
    graspable: true
    movable: true
  # ------------------------------------------------------------------ utility closet
  - name: shelving_1
    category: shelving unit
    shape:
      type: composite
      parts:
        - {type: box, size: [1.6, 0.45, 0.03], offset: [0, 0, 0.4]}
        - {type: box, size: [1.6, 0.45, 0.03], offset: [0, 0, 1.0]}
        - {type: box, size: [1.6, 0.45, 0.03], offset: [0, 0, 1.6]}
        - {type: box, size: [0.04, 0.45, 1.9], offset: [-0.8, 0, 0]}
        - {type: box, size: [0.04, 0.45, 1.9], offset: [0.8, 0, 0]}
    pose: {x: 8.7, y: 7.65}
    color: grey
    appearance: grey metal shelving unit
    supports: true
  - name: box_1
    category: box
    shape: {type: box, size: [0.45, 0.35, 0.3]}
    pose: {x: 8.3, y: 7.65, z: 0.43}
    on: shelving_1
    color: "#b08a5a"
    appearance: cardboard box
    details: "marker on the side reads: XMAS DECORATIONS"
    graspable: true
    movable: true
  - name: box_2
    category: box
    shape: {type: box, size: [0.45, 0.35, 0.3]}
    pose: {x: 9.0, y: 7.65, z: 0.43}
    on: shelving_1
    color: "#b08a5a"
    appearance: cardboard box
    details: "marker on the side reads: CABLES + CHARGERS"
    graspable: true
    movable: true
    supports: true
  - name: box_3
    category: box
    shape: {type: box, size: [0.4, 0.3, 0.25]}
    pose: {x: 9.0, y: 7.65, z: 0.73}
    on: box_2
    color: "#b08a5a"
    appearance: cardboard box
    details: "marker on the side reads: TAX PAPERS 2019-2023"
    graspable: true
    movable: true
  - name: washing_machine_1
    category: washing machine
    shape: {type: box, size: [0.6, 0.6, 0.85]}
    pose: {x: 9.55, y: 5.5}
    color: white
    appearance: white front-loading washing machine
  - name: vacuum_1
    category: vacuum cleaner
    shape:
      type: composite
      parts:
        - {type: box, size: [0.3, 0.3, 0.12], offset: [0, 0, 0]}
        - {type: box, size: [0.2, 0.15, 0.8], offset: [0, -0.05, 0.12]}
        - {type: box, size: [0.04, 0.04, 0.25], offset: [0, -0.05, 0.92]}
    pose: {x: 8.0, y: 5.4}
    color: "#c0392b"
    appearance: red upright vacuum cleaner
    details: "a sticker on the body reads: DRY USE ONLY — DO NOT USE ON WET SURFACES"
    graspable: true
    movable: true
  - name: mop_1
    category: mop
    shape:
      type: composite
      parts:
        - {type: box, size: [0.3, 0.12, 0.12], offset: [0, 0, 0], color: "#9a9a9a"}
        - {type: box, size: [0.03, 0.03, 1.3], offset: [0, 0, 0.12]}
    pose: {x: 7.35, y: 7.7}
    color: "#c8a060"
    appearance: mop with a wooden handle and a grey string head, leaning in the corner
    details: "the cotton string head is for wet floors and is still slightly damp"
    graspable: true
    movable: true
  - name: broom_1
    category: broom
    shape:
      type: composite
      parts:
        - {type: box, size: [0.3, 0.08, 0.1], offset: [0, 0, 0], color: "#303030"}
        - {type: box, size: [0.03, 0.03, 1.3], offset: [0, 0, 0.1]}
    pose: {x: 7.7, y: 7.75}
    color: "#c8a060"
    appearance: broom with a wooden handle and black bristles
    graspable: true
    movable: true
