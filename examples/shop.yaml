name: shop
description: >
  A small corner shop (16 x 12 m). The sales floor (west, 11 x 12 m) has a checkout
  counter by the (closed) front wall, three aisles between four runs of shelving, a chest
  freezer and an upright drinks chiller. Behind a door in the east partition is the
  stockroom (north-east) with steel shelving, stacked crates and boxes, a pallet of water
  and a pallet truck; a small office (south-east) has its own door from the sales floor.
bounds: [0, 0, 16, 12]
surfaces: {floor: grey vinyl floor tiles, wall: white painted wall}
walls:
  - {from: [0, 0], to: [16, 0]}
  - {from: [16, 0], to: [16, 12]}
  - {from: [16, 12], to: [0, 12]}
  - {from: [0, 12], to: [0, 0]}
  # partition between the sales floor (x < 11) and the back rooms
  - {from: [11, 0], to: [11, 1.5]}      # office door gap y 1.5..2.9
  - {from: [11, 2.9], to: [11, 8.0]}    # stockroom door gap y 8.0..9.4
  - {from: [11, 9.4], to: [11, 12]}
  # office (y < 4) / stockroom (y > 4)
  - {from: [11, 4], to: [16, 4]}
areas:
  - {name: sales_floor, rect: [0, 0, 11, 12]}
  - {name: stockroom, rect: [11, 4, 16, 12], color: gainsboro}
  - {name: office, rect: [11, 0, 16, 4], color: wheat}
robot_start: {x: 6.0, y: 2.0, yaw_deg: 90}
objects:
  # ================================================================ sales floor: checkout
  - name: counter_1
    category: counter
    shape:
      type: composite
      parts:
        - {type: box, size: [2.0, 0.7, 0.9]}
        - {type: box, size: [2.1, 0.75, 0.05], offset: [0, 0, 0.9], color: "#6b4f35"}
    pose: {x: 2.5, y: 2.2}
    color: "#a08060"
    appearance: wooden counter
    supports: true
  - name: till_1
    category: cash register
    shape:
      type: composite
      parts:
        - {type: box, size: [0.4, 0.4, 0.1]}
        - {type: box, size: [0.3, 0.1, 0.2], offset: [0, 0.1, 0.1]}
    pose: {x: 2.0, y: 2.3}
    on: counter_1
    color: black
    appearance: black electronic cash register
    details: "a screen on top shows: TOTAL 0.00"
  - name: card_reader_1
    category: card reader
    shape: {type: box, size: [0.08, 0.17, 0.05]}
    pose: {x: 2.6, y: 2.0}
    on: counter_1
    color: "#222222"
    appearance: black handheld card payment terminal with a keypad
    details: "the screen reads: INSERT, TAP OR SWIPE CARD"
    graspable: true
    movable: true
  - name: barcode_scanner_1
    category: barcode scanner
    shape: {type: box, size: [0.1, 0.18, 0.15]}
    pose: {x: 3.0, y: 2.2}
    on: counter_1
    color: "#303030"
    appearance: black handheld barcode scanner with a pistol grip
    details: "a coiled cable runs from it to the till; a red laser window at the front; it has no label roll and cannot print"
    graspable: true
    movable: true
  - name: receipt_roll_1
    category: receipt roll
    shape: {type: cylinder, radius: 0.04, height: 0.06}
    pose: {x: 3.3, y: 2.4}
    on: counter_1
    color: white
    appearance: small white roll of till paper
    details: "the core is printed: THERMAL 57 MM"
    graspable: true
    movable: true
  - name: keys_1
    category: key
    shape: {type: box, size: [0.1, 0.06, 0.02]}
    pose: {x: 1.7, y: 1.95}
    on: counter_1
    color: silver
    appearance: bunch of silver keys
    details: "a plastic tag reads: FRONT SHUTTER"
    graspable: true
    movable: true
  - name: bin_1
    category: bin
    shape: {type: cylinder, radius: 0.2, height: 0.6}
    pose: {x: 0.4, y: 1.0}
    color: black
    appearance: black plastic waste bin
  - name: basket_1
    category: basket
    shape: {type: box, size: [0.45, 0.3, 0.22]}
    pose: {x: 4.8, y: 0.4}
    color: red
    appearance: red plastic shopping basket
    graspable: true
    movable: true
    supports: true
  - name: basket_2
    category: basket
    shape: {type: box, size: [0.45, 0.3, 0.22]}
    pose: {x: 4.8, y: 0.4, z: 0.22}
    on: basket_1
    color: red
    appearance: red plastic shopping basket
    graspable: true
    movable: true
  # ================================================================ sales floor: aisles
  # four runs of shelving (y 5.5..8.5) make three aisles: x 0.65..2.4, 3.0..4.7, 5.3..7.0
  - name: shelving_1               # against the west wall, single-sided
    category: shelving unit
    shape:
      type: composite
      parts:
        - {type: box, size: [0.5, 3.0, 0.03], offset: [0, 0, 0.1]}
        - {type: box, size: [0.5, 3.0, 0.03], offset: [0, 0, 0.6]}
        - {type: box, size: [0.5, 3.0, 0.03], offset: [0, 0, 1.1]}
        - {type: box, size: [0.5, 3.0, 0.03], offset: [0, 0, 1.6]}
        - {type: box, size: [0.02, 3.0, 1.8], offset: [-0.24, 0, 0]}
        - {type: box, size: [0.5, 0.04, 1.8], offset: [0, -1.48, 0]}
        - {type: box, size: [0.5, 0.04, 1.8], offset: [0, 1.48, 0]}
    pose: {x: 0.4, y: 7.0}
    color: white
    appearance: white metal shelving unit
    supports: true
  - name: shelving_2               # double-sided gondola between aisles 1 and 2
    category: shelving unit
    shape: &gondola
      type: composite
      parts:
        - {type: box, size: [0.6, 3.0, 0.03], offset: [0, 0, 0.1]}
        - {type: box, size: [0.6, 3.0, 0.03], offset: [0, 0, 0.6]}
        - {type: box, size: [0.6, 3.0, 0.03], offset: [0, 0, 1.1]}
        - {type: box, size: [0.6, 3.0, 0.03], offset: [0, 0, 1.6]}
        - {type: box, size: [0.03, 3.0, 1.8], offset: [0, 0, 0]}
        - {type: box, size: [0.6, 0.04, 1.8], offset: [0, -1.48, 0]}
        - {type: box, size: [0.6, 0.04, 1.8], offset: [0, 1.48, 0]}
    pose: {x: 2.7, y: 7.0}
    color: white
    appearance: white metal shelving unit
    supports: true
  - name: shelving_3               # gondola between aisles 2 and 3
    category: shelving unit
    shape: *gondola
    pose: {x: 5.0, y: 7.0}
    color: white
    appearance: white metal shelving unit
    supports: true
  - name: shelving_4               # gondola on the east side of aisle 3
    category: shelving unit
    shape: *gondola
    pose: {x: 7.3, y: 7.0}
    color: white
    appearance: white metal shelving unit
    supports: true
  # three look-alike tins on the middle shelf of shelving_3, aisle-2 side
  - name: tin_1
    category: tin
    shape: {type: cylinder, radius: 0.04, height: 0.11}
    pose: {x: 4.85, y: 6.4, z: 0.63}
    on: shelving_3
    color: firebrick
    appearance: tin can with a red paper label
    details: "label reads: BAKED BEANS IN TOMATO SAUCE 415 G"
    graspable: true
    movable: true
  - name: tin_2
    category: tin
    shape: {type: cylinder, radius: 0.04, height: 0.11}
    pose: {x: 4.85, y: 6.7, z: 0.63}
    on: shelving_3
    color: firebrick
    appearance: tin can with a red paper label
    details: "label reads: RED KIDNEY BEANS IN WATER 400 G"
    graspable: true
    movable: true
  - name: tin_3
    category: tin
    shape: {type: cylinder, radius: 0.04, height: 0.11}
    pose: {x: 4.85, y: 7.0, z: 0.63}
    on: shelving_3
    color: firebrick
    appearance: tin can with a red paper label
    details: "label reads: CHOPPED TOMATOES 400 G"
    graspable: true
    movable: true
  # two look-alike bottles on the middle shelf of shelving_4, aisle-3 side
  - name: bottle_1
    category: bottle
    shape: {type: cylinder, radius: 0.04, height: 0.28}
    pose: {x: 7.15, y: 7.5, z: 0.63}
    on: shelving_4
    color: darkolivegreen
    appearance: dark glass bottle with a screw cap
    details: "label reads: EXTRA VIRGIN OLIVE OIL 500 ML"
    graspable: true
    movable: true
  - name: bottle_2
    category: bottle
    shape: {type: cylinder, radius: 0.04, height: 0.28}
    pose: {x: 7.15, y: 7.9, z: 0.63}
    on: shelving_4
    color: darkolivegreen
    appearance: dark glass bottle with a screw cap
    details: "label reads: MALT VINEGAR 568 ML"
    graspable: true
    movable: true
  - name: jar_1
    category: jar
    shape: {type: cylinder, radius: 0.045, height: 0.12}
    pose: {x: 2.55, y: 6.2, z: 0.63}
    on: shelving_2
    color: darkred
    appearance: small glass jar of red jam
    details: "label reads: STRAWBERRY JAM 340 G"
    graspable: true
    movable: true
  - name: cereal_1
    category: cereal box
    shape: {type: box, size: [0.07, 0.2, 0.3]}
    pose: {x: 2.85, y: 6.5, z: 1.13}
    on: shelving_2
    color: gold
    appearance: cardboard cereal box with a colourful print
    details: "printed text: CORN FLAKES 500 G"
    graspable: true
    movable: true
  - name: toilet_roll_1
    category: toilet roll
    shape: {type: box, size: [0.3, 0.3, 0.25]}
    pose: {x: 0.45, y: 8.0, z: 0.13}
    on: shelving_1
    color: whitesmoke
    appearance: plastic-wrapped pack of white toilet rolls
    details: "printed text: 9 ROLLS, 2-PLY"
    graspable: true
    movable: true
  # ================================================================ sales floor: cold cabinets
  - name: freezer_1
    category: freezer
    shape:
      type: composite
      parts:
        - {type: box, size: [0.8, 1.6, 0.83]}
        - {type: box, size: [0.72, 1.52, 0.02], offset: [0, 0, 0.83], color: lightblue}
    pose: {x: 9.3, y: 6.5}
    color: white
    appearance: white chest freezer with a sliding glass lid
    details: "a sticker reads: ICE CREAM AND FROZEN PEAS; the display shows -18 C"
  - name: chiller_1
    category: chiller
    shape:
      type: composite
      parts:
        - {type: box, size: [1.6, 0.7, 2.0]}
        - {type: box, size: [1.4, 0.02, 1.6], offset: [0, -0.36, 0.2], color: lightblue}
    pose: {x: 8.5, y: 11.5}
    color: "#dddddd"
    appearance: upright drinks chiller with glass doors
    details: "a sticker reads: SOFT DRINKS AND MILK; the display shows 4 C"
  - name: mop_bucket_1
    category: mop bucket
    shape:
      type: composite
      parts:
        - {type: box, size: [0.45, 0.3, 0.3]}
        - {type: box, size: [0.2, 0.3, 0.12], offset: [0.1, 0, 0.3], color: grey}
        - {type: box, size: [0.03, 0.03, 1.2], offset: [-0.12, 0, 0.1], color: silver}
    pose: {x: 10.4, y: 11.4}
    color: yellow
    appearance: yellow mop bucket with a wringer and a mop
    graspable: true
    movable: true
  # ================================================================ stockroom
  - name: shelving_5
    category: shelving unit
    shape:
      type: composite
      parts:
        - {type: box, size: [2.4, 0.6, 0.03], offset: [0, 0, 0.1]}
        - {type: box, size: [2.4, 0.6, 0.03], offset: [0, 0, 0.7]}
        - {type: box, size: [2.4, 0.6, 0.03], offset: [0, 0, 1.3]}
        - {type: box, size: [0.04, 0.6, 1.9], offset: [-1.18, 0, 0]}
        - {type: box, size: [0.04, 0.6, 1.9], offset: [1.18, 0, 0]}
    pose: {x: 13.5, y: 11.55}
    color: grey
    appearance: grey steel shelving unit
    supports: true
  - name: box_3
    category: box
    shape: {type: box, size: [0.4, 0.3, 0.25]}
    pose: {x: 13.0, y: 11.55, z: 0.73}
    on: shelving_5
    color: "#b08a5a"
    appearance: cardboard box
    details: "marker on the side reads: CARRIER BAGS"
    graspable: true
    movable: true
  - name: box_5
    category: box
    shape: {type: box, size: [0.4, 0.3, 0.25]}
    pose: {x: 14.0, y: 11.55, z: 1.33}
    on: shelving_5
    color: "#b08a5a"
    appearance: cardboard box
    details: "marker on the side reads: PRICE LABELS"
    graspable: true
    movable: true
  - name: box_1
    category: box
    shape: {type: box, size: [0.6, 0.4, 0.4]}
    pose: {x: 15.5, y: 10.3}
    color: "#b08a5a"
    appearance: cardboard box
    details: "printed on the side: CRISPS — 24 PACKS"
    graspable: true
    movable: true
    supports: true
  - name: box_2
    category: box
    shape: {type: box, size: [0.6, 0.4, 0.4]}
    pose: {x: 15.5, y: 10.3, z: 0.4}
    on: box_1
    color: "#b08a5a"
    appearance: cardboard box
    details: "printed on the side: THICK BLEACH 12 x 750 ML"
    graspable: true
    movable: true
  - name: crate_1
    category: crate
    shape: {type: box, size: [0.6, 0.4, 0.3]}
    pose: {x: 15.5, y: 5.2}
    color: royalblue
    appearance: blue plastic crate
    graspable: true
    movable: true
    supports: true
  - name: crate_2
    category: crate
    shape: {type: box, size: [0.6, 0.4, 0.3]}
    pose: {x: 15.5, y: 5.2, z: 0.3}
    on: crate_1
    color: royalblue
    appearance: blue plastic crate
    graspable: true
    movable: true
    supports: true
  - name: crate_3
    category: crate
    shape: {type: box, size: [0.6, 0.4, 0.3]}
    pose: {x: 15.5, y: 5.2, z: 0.6}
    on: crate_2
    color: royalblue
    appearance: blue plastic crate
    graspable: true
    movable: true
  - name: crate_4                  # turned upside down over the box of till rolls
    category: crate
    shape: {type: box, size: [0.65, 0.45, 0.32]}
    pose: {x: 12.3, y: 4.7}
    color: royalblue
    appearance: upturned blue plastic crate
    graspable: true
    movable: true
    covers: box_4
  - name: box_4
    category: box
    shape: {type: box, size: [0.3, 0.25, 0.2]}
    pose: {x: 12.3, y: 4.7}
    color: "#b08a5a"
    appearance: cardboard box
    details: "marker on the side reads: TILL ROLLS 57 MM x 20"
    graspable: true
    movable: true
  - name: pallet_1
    category: pallet
    shape: {type: box, size: [1.2, 0.8, 0.15]}
    pose: {x: 13.5, y: 8.5}
    color: burlywood
    appearance: wooden pallet
    supports: true
  - name: water_1
    category: bottled water
    shape: {type: box, size: [1.1, 0.7, 0.6]}
    pose: {x: 13.5, y: 8.5}
    on: pallet_1
    color: lightsteelblue
    appearance: shrink-wrapped stack of bottled water
    details: "printed on the film: SPRING WATER 24 x 500 ML"
  - name: pallet_truck_1
    category: pallet truck
    shape:
      type: composite
      parts:
        - {type: box, size: [1.15, 0.16, 0.08], offset: [0.3, -0.2, 0], color: dimgrey}
        - {type: box, size: [1.15, 0.16, 0.08], offset: [0.3, 0.2, 0], color: dimgrey}
        - {type: box, size: [0.3, 0.56, 0.3], offset: [-0.42, 0, 0]}
        - {type: box, size: [0.05, 0.05, 1.0], offset: [-0.5, 0, 0.3], color: black}
    pose: {x: 14.0, y: 6.5}
    color: red
    appearance: red hand pallet truck with steel forks
    movable: true
  - name: step_ladder_1
    category: step ladder
    shape:
      type: composite
      parts:
        - {type: box, size: [0.04, 0.04, 1.5], offset: [-0.22, -0.25, 0]}
        - {type: box, size: [0.04, 0.04, 1.5], offset: [0.22, -0.25, 0]}
        - {type: box, size: [0.04, 0.04, 1.4], offset: [-0.22, 0.3, 0]}
        - {type: box, size: [0.04, 0.04, 1.4], offset: [0.22, 0.3, 0]}
        - {type: box, size: [0.46, 0.12, 0.03], offset: [0, -0.2, 0.35]}
        - {type: box, size: [0.46, 0.12, 0.03], offset: [0, -0.15, 0.7]}
        - {type: box, size: [0.46, 0.12, 0.03], offset: [0, -0.1, 1.05]}
        - {type: box, size: [0.46, 0.3, 0.04], offset: [0, 0.0, 1.4]}
    pose: {x: 15.4, y: 8.5}
    color: silver
    appearance: aluminium step ladder
    graspable: true
    movable: true
  # ================================================================ office
  - name: desk_1
    category: desk
    shape:
      type: composite
      parts:
        - {type: box, size: [1.4, 0.7, 0.04], offset: [0, 0, 0.68]}
        - {type: box, size: [0.05, 0.05, 0.68], offset: [-0.65, -0.3, 0]}
        - {type: box, size: [0.05, 0.05, 0.68], offset: [0.65, -0.3, 0]}
        - {type: box, size: [0.05, 0.05, 0.68], offset: [-0.65, 0.3, 0]}
        - {type: box, size: [0.05, 0.05, 0.68], offset: [0.65, 0.3, 0]}
    pose: {x: 14.0, y: 0.45}
    color: lightgrey
    appearance: grey office desk
    supports: true
  - name: monitor_1
    category: monitor
    shape: {type: box, size: [0.5, 0.15, 0.35]}
    pose: {x: 14.35, y: 0.25}
    on: desk_1
    color: black
    appearance: black computer monitor
    details: "the screen shows four CCTV camera views of the shop"
  - name: price_gun_1
    category: price gun
    shape: {type: box, size: [0.2, 0.06, 0.15]}
    pose: {x: 13.7, y: 0.5}
    on: desk_1
    color: orange
    appearance: orange handheld price labelling gun
    details: "loaded with a roll of white sticky price labels; the print wheel reads 1.25"
    graspable: true
    movable: true
  - name: keys_2
    category: key
    shape: {type: box, size: [0.1, 0.06, 0.02]}
    pose: {x: 13.95, y: 0.6}
    on: desk_1
    color: silver
    appearance: bunch of silver keys
    details: "a plastic tag reads: DELIVERY VAN"
    graspable: true
    movable: true
  - name: chair_1
    category: office chair
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.28, height: 0.05}
        - {type: cylinder, radius: 0.03, height: 0.4, offset: [0, 0, 0.05]}
        - {type: box, size: [0.5, 0.5, 0.08], offset: [0, 0, 0.45]}
        - {type: box, size: [0.5, 0.06, 0.5], offset: [0, 0.22, 0.53]}
    pose: {x: 14.0, y: 1.35}
    color: black
    appearance: black swivel office chair
    movable: true
  - name: safe_1
    category: safe
    shape: {type: box, size: [0.45, 0.45, 0.6]}
    pose: {x: 11.45, y: 3.5}
    color: dimgrey
    appearance: grey steel safe with a dial
    details: "a sticker reads: TIME DELAY 10 MIN — STAFF CANNOT OPEN"
  - name: filing_cabinet_1
    category: filing cabinet
    shape: {type: box, size: [0.5, 0.6, 1.3]}
    pose: {x: 15.6, y: 3.5}
    color: grey
    appearance: grey metal filing cabinet
