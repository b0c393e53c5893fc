name: restaurant
description: >-
  A small restaurant (20 x 12 m): a dining room with four tables, a bar counter, a host
  stand and a coat stand; a commercial kitchen with steel prep tables, a range, two
  fridges, shelving, a dish rack and bins; and a dry store behind the kitchen.
bounds: [0, 0, 20, 12]
surfaces: {floor: grey tiled floor, wall: cream painted plaster wall}
walls:
  - {from: [0, 0], to: [20, 0]}
  - {from: [20, 0], to: [20, 12]}
  - {from: [20, 12], to: [0, 12]}
  - {from: [0, 12], to: [0, 0]}
  # dining room | kitchen + dry store, door gap y 4..5.4
  - {from: [11, 0], to: [11, 4]}
  - {from: [11, 5.4], to: [11, 12]}
  # kitchen | dry store, door gap x 15..16.4
  - {from: [11, 8], to: [15, 8]}
  - {from: [16.4, 8], to: [20, 8]}
areas:
  - {name: dining_room, rect: [0, 0, 11, 12], appearance: dark wooden floor, color: "#8b6a4a"}
  - {name: kitchen, rect: [11, 0, 20, 8], appearance: grey tiled floor}
  - {name: dry_store, rect: [11, 8, 20, 12], appearance: grey concrete floor, color: "#9a9a9a"}
robot_start: {x: 4.8, y: 1.5, yaw_deg: 90}
objects:
  # ================================================================ dining room
  - name: host_stand_1
    category: host stand
    shape:
      type: composite
      parts:
        - {type: box, size: [0.6, 0.45, 1.05]}
        - {type: box, size: [0.7, 0.5, 0.04], offset: [0, 0, 1.05]}
    pose: {x: 1.0, y: 1.0}
    color: "#5a3a22"
    appearance: dark wooden host stand podium
    supports: true
  - name: tablet_1
    category: tablet
    shape: {type: box, size: [0.25, 0.18, 0.02]}
    pose: {x: 0.85, y: 1.0}
    on: host_stand_1
    color: black
    appearance: black tablet computer
    details: "the screen shows: RESERVATIONS — FRIDAY, 14 COVERS AT 8 PM"
    graspable: true
    movable: true
  - name: phone_1
    category: phone
    shape: {type: box, size: [0.06, 0.16, 0.04]}
    pose: {x: 1.2, y: 1.0}
    on: host_stand_1
    color: "#333333"
    appearance: black cordless phone
    graspable: true
    movable: true
  - name: coat_stand_1
    category: coat stand
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.25, height: 0.04}
        - {type: cylinder, radius: 0.03, height: 1.8}
        - {type: box, size: [0.5, 0.04, 0.04], offset: [0, 0, 1.65]}
        - {type: box, size: [0.04, 0.5, 0.04], offset: [0, 0, 1.65]}
    pose: {x: 0.6, y: 11.3}
    color: "#4a2f1a"
    appearance: wooden coat stand with hooks
  - name: table_1
    category: table
    shape: &table
      type: composite
      parts:
        - {type: box, size: [1.2, 0.8, 0.04], offset: [0, 0, 0.72]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [-0.55, -0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [0.55, -0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [-0.55, 0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [0.55, 0.35, 0]}
    pose: {x: 3.0, y: 4.0}
    color: "#7a5230"
    appearance: wooden dining table
    supports: true
  - name: table_2
    category: table
    shape: *table
    pose: {x: 3.0, y: 8.0}
    color: "#7a5230"
    appearance: wooden dining table
    supports: true
  - name: table_3
    category: table
    shape: *table
    pose: {x: 7.0, y: 4.0}
    color: "#7a5230"
    appearance: wooden dining table
    supports: true
  - name: table_4
    category: table
    shape: *table
    pose: {x: 7.0, y: 8.0}
    color: "#7a5230"
    appearance: wooden dining table
    supports: true
  - name: chair_1
    category: chair
    shape: &chair
      type: composite
      parts:
        - {type: box, size: [0.44, 0.44, 0.04], offset: [0, 0, 0.45]}
        - {type: box, size: [0.44, 0.04, 0.5], offset: [0, -0.2, 0.49]}
        - {type: box, size: [0.04, 0.04, 0.45], offset: [-0.2, -0.2, 0]}
        - {type: box, size: [0.04, 0.04, 0.45], offset: [0.2, -0.2, 0]}
        - {type: box, size: [0.04, 0.04, 0.45], offset: [-0.2, 0.2, 0]}
        - {type: box, size: [0.04, 0.04, 0.45], offset: [0.2, 0.2, 0]}
    pose: {x: 3.0, y: 3.15}
    color: "#3a2a1a"
    appearance: dark wooden dining chair
  - name: chair_2
    category: chair
    shape: *chair
    pose: {x: 3.0, y: 8.85, yaw_deg: 180}
    color: "#3a2a1a"
    appearance: dark wooden dining chair
  - name: chair_3
    category: chair
    shape: *chair
    pose: {x: 7.0, y: 3.15}
    color: "#3a2a1a"
    appearance: dark wooden dining chair
  - name: chair_4
    category: chair
    shape: *chair
    pose: {x: 7.0, y: 8.85, yaw_deg: 180}
    color: "#3a2a1a"
    appearance: dark wooden dining chair
  - name: shaker_1
    category: salt shaker
    shape: {type: cylinder, radius: 0.025, height: 0.09}
    pose: {x: 2.85, y: 4.0}
    on: table_1
    color: white
    appearance: small glass salt shaker with a steel cap
    details: "the cap is stamped with the letter S"
    graspable: true
    movable: true
  - name: shaker_2
    category: salt shaker
    shape: {type: cylinder, radius: 0.025, height: 0.09}
    pose: {x: 3.15, y: 4.0}
    on: table_1
    color: white
    appearance: small glass salt shaker with a steel cap
    details: "the cap is stamped with the letter P; it holds ground black pepper"
    graspable: true
    movable: true
  - name: bar_counter_1
    category: bar counter
    shape:
      type: composite
      parts:
        - {type: box, size: [3.0, 0.55, 1.0]}
        - {type: box, size: [3.1, 0.65, 0.05], offset: [0, 0, 1.0]}
    pose: {x: 7.5, y: 11.3}
    color: "#4a2f1a"
    appearance: long dark wooden bar counter
    supports: true
  - name: bottle_1
    category: bottle
    shape: {type: cylinder, radius: 0.04, height: 0.3}
    pose: {x: 6.6, y: 11.25}
    on: bar_counter_1
    color: darkgreen
    appearance: green glass bottle
    details: "label reads: EXTRA VIRGIN OLIVE OIL"
    graspable: true
    movable: true
  - name: bottle_2
    category: bottle
    shape: {type: cylinder, radius: 0.04, height: 0.3}
    pose: {x: 7.0, y: 11.25}
    on: bar_counter_1
    color: darkgreen
    appearance: green glass bottle
    details: "label reads: RED WINE VINEGAR"
    graspable: true
    movable: true
  - name: notepad_1
    category: notepad
    shape: {type: box, size: [0.15, 0.2, 0.02]}
    pose: {x: 8.3, y: 11.2}
    on: bar_counter_1
    color: white
    appearance: small white paper notepad
    details: "handwritten: TABLE 4 — NO NUTS"
    graspable: true
    movable: true
  # ================================================================ kitchen
  - name: range_1
    category: range
    shape:
      type: composite
      parts:
        - {type: box, size: [1.2, 0.8, 0.9]}
        - {type: box, size: [1.2, 0.05, 0.3], offset: [0, -0.375, 0.9]}
    pose: {x: 13.0, y: 0.5}
    color: silver
    appearance: stainless steel gas cooking range with burners
    supports: true
  - name: pot_1
    category: pot
    shape: {type: cylinder, radius: 0.16, height: 0.22}
    pose: {x: 12.7, y: 0.6, z: 0.9}
    on: range_1
    color: silver
    appearance: large steel stock pot
    graspable: true
    movable: true
  - name: prep_table_1
    category: prep table
    shape: &prep
      type: composite
      parts:
        - {type: box, size: [1.8, 0.7, 0.04], offset: [0, 0, 0.88]}
        - {type: box, size: [1.7, 0.6, 0.03], offset: [0, 0, 0.2]}
        - {type: box, size: [0.04, 0.04, 0.88], offset: [-0.86, -0.31, 0]}
        - {type: box, size: [0.04, 0.04, 0.88], offset: [0.86, -0.31, 0]}
        - {type: box, size: [0.04, 0.04, 0.88], offset: [-0.86, 0.31, 0]}
        - {type: box, size: [0.04, 0.04, 0.88], offset: [0.86, 0.31, 0]}
    pose: {x: 14.2, y: 4.0}
    color: silver
    appearance: stainless steel kitchen prep table
    supports: true
  - name: prep_table_2
    category: prep table
    shape: *prep
    pose: {x: 17.6, y: 4.0}
    color: silver
    appearance: stainless steel kitchen prep table
    supports: true
  - name: cutting_board_1
    category: cutting board
    shape: {type: box, size: [0.45, 0.3, 0.02]}
    pose: {x: 13.7, y: 4.0}
    on: prep_table_1
    color: white
    appearance: white plastic cutting board
    graspable: true
    movable: true
  - name: thermometer_1
    category: thermometer
    shape: {type: box, size: [0.18, 0.04, 0.03]}
    pose: {x: 14.6, y: 4.0}
    on: prep_table_1
    color: "#dddddd"
    appearance: digital probe thermometer with a steel spike
    details: "display reads: 74 °C; sticker: KITCHEN PROBE — SANITISE AFTER USE"
    graspable: true
    movable: true
  - name: tea_towel_1
    category: tea towel
    shape: {type: box, size: [0.32, 0.22, 0.06]}
    pose: {x: 14.6, y: 4.0}
    on: prep_table_1
    color: "#e8e0d0"
    appearance: white cotton tea towel draped over something
    graspable: true
    movable: true
    covers: thermometer_1
  - name: ladle_1
    category: ladle
    shape: {type: box, size: [0.35, 0.09, 0.06]}
    pose: {x: 17.3, y: 4.0}
    on: prep_table_2
    color: silver
    appearance: stainless steel soup ladle
    graspable: true
    movable: true
  - name: mixing_bowl_1
    category: bowl
    shape: {type: cylinder, radius: 0.14, height: 0.12}
    pose: {x: 18.0, y: 4.05}
    on: prep_table_2
    color: silver
    appearance: steel mixing bowl
    graspable: true
    movable: true
  - name: fridge_1
    category: fridge
    shape: {type: box, size: [0.75, 0.8, 2.0]}
    pose: {x: 19.45, y: 1.0}
    color: silver
    appearance: tall stainless steel commercial fridge
    details: "a label on the door reads: DAIRY & DESSERTS"
  - name: fridge_2
    category: fridge
    shape: {type: box, size: [0.75, 0.8, 2.0]}
    pose: {x: 19.45, y: 2.1}
    color: silver
    appearance: tall stainless steel commercial fridge
    details: "a label on the door reads: RAW MEAT & FISH ONLY"
  - name: shelving_1
    category: shelving unit
    shape: &shelving
      type: composite
      parts:
        - {type: box, size: [2.0, 0.45, 0.03], offset: [0, 0, 0.4]}
        - {type: box, size: [2.0, 0.45, 0.03], offset: [0, 0, 1.0]}
        - {type: box, size: [2.0, 0.45, 0.03], offset: [0, 0, 1.6]}
        - {type: box, size: [0.04, 0.45, 1.9], offset: [-1.0, 0, 0]}
        - {type: box, size: [0.04, 0.45, 1.9], offset: [1.0, 0, 0]}
    pose: {x: 13.0, y: 7.6}
    color: grey
    appearance: grey steel shelving unit
    supports: true
  - name: container_1
    category: food container
    shape: {type: box, size: [0.3, 0.25, 0.2]}
    pose: {x: 12.5, y: 7.6, z: 1.03}
    on: shelving_1
    color: "#eeeeee"
    appearance: clear plastic food container with a white lid
    details: "a tape label reads: CASTER SUGAR"
    graspable: true
    movable: true
  - name: container_2
    category: food container
    shape: {type: box, size: [0.3, 0.25, 0.2]}
    pose: {x: 13.3, y: 7.6, z: 1.03}
    on: shelving_1
    color: "#eeeeee"
    appearance: clear plastic food container with a white lid
    details: "a tape label reads: PLAIN FLOUR"
    graspable: true
    movable: true
  - name: dish_rack_1
    category: dish rack
    shape:
      type: composite
      parts:
        - {type: box, size: [1.0, 0.45, 0.03], offset: [0, 0, 0.8]}
        - {type: box, size: [1.0, 0.45, 0.03], offset: [0, 0, 1.3]}
        - {type: box, size: [0.04, 0.45, 1.6], offset: [-0.5, 0, 0]}
        - {type: box, size: [0.04, 0.45, 1.6], offset: [0.5, 0, 0]}
    pose: {x: 18.3, y: 7.6}
    color: silver
    appearance: stainless steel dish drying rack with plates
    supports: true
  - name: bin_1
    category: bin
    shape: {type: cylinder, radius: 0.25, height: 0.75}
    pose: {x: 11.45, y: 6.6}
    color: darkgreen
    appearance: green plastic kitchen bin with a lid
    details: "a sticker on the lid reads: FOOD WASTE — COMPOST"
  - name: bin_2
    category: bin
    shape: {type: cylinder, radius: 0.25, height: 0.75}
    pose: {x: 11.45, y: 7.4}
    color: darkgreen
    appearance: green plastic kitchen bin with a lid
    details: "a sticker on the lid reads: GENERAL WASTE — NO FOOD"
  # ================================================================ dry store
  - name: shelving_2
    category: shelving unit
    shape: *shelving
    pose: {x: 14.0, y: 11.6}
    color: grey
    appearance: grey steel shelving unit
    supports: true
  - name: jar_1
    category: jar
    shape: {type: cylinder, radius: 0.05, height: 0.12}
    pose: {x: 13.4, y: 11.6, z: 1.03}
    on: shelving_2
    color: "#c8c8b0"
    appearance: small glass spice jar with a black lid
    details: "label reads: SMOKED PAPRIKA"
    graspable: true
    movable: true
  - name: jar_2
    category: jar
    shape: {type: cylinder, radius: 0.05, height: 0.12}
    pose: {x: 13.9, y: 11.6, z: 1.03}
    on: shelving_2
    color: "#c8c8b0"
    appearance: small glass spice jar with a black lid
    details: "label reads: GROUND CUMIN"
    graspable: true
    movable: true
  - name: jar_3
    category: jar
    shape: {type: cylinder, radius: 0.05, height: 0.12}
    pose: {x: 14.4, y: 11.6, z: 1.03}
    on: shelving_2
    color: "#c8c8b0"
    appearance: small glass spice jar with a black lid
    details: "label reads: SAFFRON THREADS — SPANISH, 2 G"
    graspable: true
    movable: true
  - name: sack_1
    category: sack
    shape: {type: box, size: [0.5, 0.35, 0.3]}
    pose: {x: 17.8, y: 11.5}
    color: "#e0d8c0"
    appearance: white woven sack
    details: "printed text: PAELLA RICE — BOMBA, 10 KG"
    graspable: true
    movable: true
  - name: sack_2
    category: sack
    shape: {type: box, size: [0.5, 0.35, 0.3]}
    pose: {x: 18.6, y: 11.5}
    color: "#e0d8c0"
    appearance: white woven sack
    details: "printed text: BASMATI RICE, 10 KG"
    graspable: true
    movable: true
  - name: crate_1
    category: crate
    shape: {type: box, size: [0.55, 0.4, 0.36]}
    pose: {x: 12.3, y: 9.3}
    color: "#2060b0"
    appearance: upturned blue plastic crate
    graspable: true
    movable: true
    covers: bucket_1
  - name: bucket_1
    category: bucket
    shape: {type: cylinder, radius: 0.15, height: 0.3}
    pose: {x: 12.3, y: 9.3}
    color: yellow
    appearance: yellow mop bucket
    graspable: true
    movable: true
