# University library & makerspace wing, level 2 (36 x 18 m = 648 m2).
# A long corridor runs west-east; the lobby with the help desk and a cafe corner is at its west end.
# South of the corridor: reading room, makerspace 2.04 (with a storage cage behind it), toilets.
# North of it: seminar room 2.10, group study 2.11, print & copy 2.12, staff office 2.13, stairwell.
# The cleaning closet closes the corridor's east end.
name: campus
description: "Level 2 of a university library and makerspace wing (36 x 18 m). From the lobby (help desk, self-service kiosk) and its cafe corner a long corridor runs east. South of it lie the reading room with four bookshelf ranges and reading tables, the makerspace with 3D printers, workbenches, an electronics bench and a laser cutter, a wire storage cage reached only through the makerspace, and the toilets; north of it the seminar room, a group study room, the print and copy room, the library staff office and the stairwell. A cleaning closet closes the corridor's east end."
bounds: [0, 0, 36, 18]
surfaces: {floor: grey linoleum floor, wall: white painted wall}
walls:
  # outer walls
  - {from: [0.0, 0.0], to: [36.0, 0.0]}
  - {from: [36.0, 0.0], to: [36.0, 18.0]}
  - {from: [36.0, 18.0], to: [0.0, 18.0]}
  - {from: [0.0, 18.0], to: [0.0, 0.0]}
  # south rooms' corridor wall; doors: reading room 4-5.4 (from the lobby) and 11.5-12.9, makerspace 18-19.8, toilets 31-32.4
  - {from: [0.0, 7.5], to: [4.0, 7.5]}
  - {from: [5.4, 7.5], to: [11.5, 7.5]}
  - {from: [12.9, 7.5], to: [18.0, 7.5]}
  - {from: [19.8, 7.5], to: [31.0, 7.5]}
  - {from: [32.4, 7.5], to: [36.0, 7.5]}
  # reading room | makerspace
  - {from: [14.0, 0.0], to: [14.0, 7.5]}
  # makerspace | storage cage (wire mesh), gate at y 3-4.4
  - {from: [25.0, 0.0], to: [25.0, 3.0], color: silver, thickness: 0.1}
  - {from: [25.0, 4.4], to: [25.0, 7.5], color: silver, thickness: 0.1}
  # storage cage | toilets
  - {from: [29.5, 0.0], to: [29.5, 7.5]}
  # toilet cubicle partitions
  - {from: [31.95, 0.0], to: [31.95, 1.9], thickness: 0.05, height: 2.0, color: lightgrey}
  - {from: [34.05, 0.0], to: [34.05, 1.9], thickness: 0.05, height: 2.0, color: lightgrey}
  # cleaning closet at the corridor's end, door at y 8.3-9.7
  - {from: [33.0, 7.5], to: [33.0, 8.3]}
  - {from: [33.0, 9.7], to: [33.0, 10.5]}
  # north rooms' corridor wall; doors: seminar 14-15.4, group study 18.5-19.9, copy 22.5-23.9, staff 26.5-27.9, stairs 31.2-32.8
  - {from: [8.0, 10.5], to: [14.0, 10.5]}
  - {from: [15.4, 10.5], to: [18.5, 10.5]}
  - {from: [19.9, 10.5], to: [22.5, 10.5]}
  - {from: [23.9, 10.5], to: [26.5, 10.5]}
  - {from: [27.9, 10.5], to: [31.2, 10.5]}
  - {from: [32.8, 10.5], to: [36.0, 10.5]}
  # north rooms' partitions
  - {from: [8.0, 10.5], to: [8.0, 18.0]}
  - {from: [17.0, 10.5], to: [17.0, 18.0]}
  - {from: [21.5, 10.5], to: [21.5, 18.0]}
  - {from: [25.5, 10.5], to: [25.5, 18.0]}
  - {from: [30.5, 10.5], to: [30.5, 18.0]}
areas:
  - {name: lobby, rect: [0.0, 7.5, 8.0, 14.0], appearance: "grey stone tile floor", color: gainsboro}
  - {name: cafe_corner, rect: [0.0, 14.0, 8.0, 18.0], appearance: "oak wooden floor", color: wheat}
  - {name: reading_room, rect: [0.0, 0.0, 14.0, 7.5], appearance: "dark blue carpet floor", color: lightsteelblue}
  - {name: makerspace, rect: [14.0, 0.0, 25.0, 7.5], appearance: "grey epoxy floor", color: silver}
  - {name: storage_cage, rect: [25.0, 0.0, 29.5, 7.5], appearance: "grey concrete floor", color: darkgrey}
  - {name: toilets, rect: [29.5, 0.0, 36.0, 7.5], appearance: "white tiled floor", color: lightcyan}
  - {name: corridor, rect: [8.0, 7.5, 33.0, 10.5], appearance: "grey linoleum floor", color: lightgrey}
  - {name: cleaning_closet, rect: [33.0, 7.5, 36.0, 10.5], appearance: "grey concrete floor", color: darkgrey}
  - {name: seminar_room, rect: [8.0, 10.5, 17.0, 18.0], appearance: "grey carpet floor", color: thistle}
  - {name: group_study_room, rect: [17.0, 10.5, 21.5, 18.0], appearance: "grey carpet floor", color: plum}
  - {name: copy_room, rect: [21.5, 10.5, 25.5, 18.0], appearance: "grey linoleum floor", color: khaki}
  - {name: staff_office, rect: [25.5, 10.5, 30.5, 18.0], appearance: "grey carpet floor", color: palegreen}
  - {name: stairwell, rect: [30.5, 10.5, 36.0, 18.0], appearance: "grey concrete floor", color: lightgrey}
robot_start: {x: 5.0, y: 9.0, yaw_deg: 0}   # in the lobby, looking down the corridor
objects:
  # ------------------------------------------------------------
  # lobby (x 0-8, y 7.5-14): main entrance, library help desk, self-service kiosk
  - name: entrance_door_1
    category: door
    shape: {type: box, size: [0.04, 1.6, 2.2]}
    pose: {x: 0.1, y: 9.0}
    color: lightblue
    appearance: "glass double entrance door"
    details: "sign on the glass reads: MAIN ENTRANCE — LIBRARY & MAKERSPACE WING, LEVEL 2 (BRIDGE LINK)"
  - name: help_desk_1
    category: "help desk"
    shape: {type: composite, parts: [{type: box, size: [2.4, 0.7, 0.05], offset: [0.0, 0.0, 1.0]}, {type: box, size: [2.4, 0.08, 1.0], offset: [0.0, 0.31, 0.0]}, {type: box, size: [0.06, 0.7, 1.0], offset: [-1.17, 0.0, 0.0]}, {type: box, size: [0.06, 0.7, 1.0], offset: [1.17, 0.0, 0.0]}]}
    pose: {x: 1.0, y: 11.5, yaw_deg: 90}
    color: white
    appearance: "white library help desk counter"
    details: "sign on the front reads: LIBRARY HELP DESK — ASK HERE; a bell and a card reader sit on it"
    supports: true
  - name: directory_sign_1
    category: sign
    shape: {type: box, size: [0.03, 0.8, 0.6]}
    pose: {x: 0.1, y: 13.4, z: 1.3}
    color: navy
    appearance: "building directory sign"
    details: "sign reads: LEVEL 2 — READING ROOM · 2.04 MAKERSPACE · 2.10 SEMINAR ROOM · 2.11 GROUP STUDY · 2.12 PRINT & COPY · TOILETS · BYTE CAFÉ"
  - name: kiosk_1
    category: kiosk
    shape: {type: composite, parts: [{type: box, size: [0.5, 0.4, 1.0]}, {type: box, size: [0.45, 0.06, 0.35], offset: [0.0, -0.05, 1.0], color: black}]}
    pose: {x: 1.0, y: 7.85}
    color: lightgrey
    appearance: "self-service library kiosk with a touch screen"
    details: "screen reads: SELF-SERVICE LOANS — SCAN YOUR STUDENT CARD"
  - name: book_return_1
    category: "book return box"
    shape: {type: box, size: [0.5, 0.5, 1.0]}
    pose: {x: 2.2, y: 7.9}
    color: slategrey
    appearance: "grey metal book return box with a slot"
    details: "label reads: BOOK RETURNS — NO DVDs, NO LAPTOPS"
  - name: sign_reading_room_1
    category: sign
    shape: {type: box, size: [0.5, 0.03, 0.3]}
    pose: {x: 3.4, y: 7.6, z: 1.4}
    color: navy
    appearance: "door sign"
    details: "sign reads: READING ROOM — QUIET STUDY, PLEASE"
  - name: sofa_1
    category: sofa
    shape: {type: composite, parts: [{type: box, size: [1.8, 0.8, 0.42]}, {type: box, size: [1.8, 0.18, 0.4], offset: [0.0, 0.31, 0.42]}, {type: box, size: [0.15, 0.8, 0.2], offset: [-0.825, 0.0, 0.42]}, {type: box, size: [0.15, 0.8, 0.2], offset: [0.825, 0.0, 0.42]}]}
    pose: {x: 5.0, y: 13.4}
    color: grey
    appearance: "grey fabric sofa"
  # ------------------------------------------------------------
  # cafe corner (x 0-8, y 14-18), open to the lobby
  - name: cafe_counter_1
    category: counter
    shape: {type: composite, parts: [{type: box, size: [3.0, 0.7, 0.05], offset: [0.0, 0.0, 0.95]}, {type: box, size: [2.9, 0.6, 0.95]}]}
    pose: {x: 3.5, y: 17.5}
    color: peru
    appearance: "wooden café counter"
    details: "a card reader and a tip jar stand by the till"
    supports: true
  - name: cafe_sign_1
    category: sign
    shape: {type: box, size: [1.2, 0.03, 0.3]}
    pose: {x: 3.5, y: 17.9, z: 1.7}
    color: darkred
    appearance: "café name sign"
    details: "sign reads: BYTE CAFÉ — OPEN 8:00–16:00"
  - name: coffee_machine_1
    category: "coffee machine"
    shape: {type: box, size: [0.45, 0.4, 0.45]}
    pose: {x: 2.6, y: 17.55}
    on: cafe_counter_1
    color: black
    appearance: "black espresso coffee machine"
  - name: menu_board_1
    category: "menu board"
    shape: {type: box, size: [0.03, 0.9, 0.6]}
    pose: {x: 7.88, y: 15.5, z: 1.3}
    color: black
    appearance: "black chalkboard menu"
    details: "board reads: BYTE CAFÉ — FLAT WHITE 3.20 · TEA 2.10 · CROISSANT 2.50 · NO CASH"
  - name: cafe_table_1
    category: table
    shape: {type: composite, parts: [{type: cylinder, radius: 0.25, height: 0.02}, {type: cylinder, radius: 0.04, height: 0.7, offset: [0.0, 0.0, 0.02]}, {type: cylinder, radius: 0.4, height: 0.04, offset: [0.0, 0.0, 0.72]}]}
    pose: {x: 2.0, y: 15.3}
    color: white
    appearance: "small round café table"
    supports: true
  - name: cafe_table_2
    category: table
    shape: {type: composite, parts: [{type: cylinder, radius: 0.25, height: 0.02}, {type: cylinder, radius: 0.04, height: 0.7, offset: [0.0, 0.0, 0.02]}, {type: cylinder, radius: 0.4, height: 0.04, offset: [0.0, 0.0, 0.72]}]}
    pose: {x: 5.6, y: 15.3}
    color: white
    appearance: "small round café table"
    supports: true
  - name: cafe_chair_1
    category: chair
    shape: {type: composite, parts: [{type: box, size: [0.45, 0.45, 0.05], offset: [0.0, 0.0, 0.42]}, {type: box, size: [0.05, 0.45, 0.45], offset: [-0.2, 0.0, 0.47]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, 0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, 0.19, 0.0]}]}
    pose: {x: 1.3, y: 15.3, yaw_deg: 0}
    color: black
    appearance: "black metal café chair"
  - name: cafe_chair_2
    category: chair
    shape: {type: composite, parts: [{type: box, size: [0.45, 0.45, 0.05], offset: [0.0, 0.0, 0.42]}, {type: box, size: [0.05, 0.45, 0.45], offset: [-0.2, 0.0, 0.47]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, 0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, 0.19, 0.0]}]}
    pose: {x: 6.3, y: 15.3, yaw_deg: 180}
    color: black
    appearance: "black metal café chair"
  - name: water_bottle_3
    category: "water bottle"
    shape: {type: cylinder, radius: 0.037, height: 0.25}
    pose: {x: 2.15, y: 15.25}
    on: cafe_table_1
    color: silver
    appearance: "stainless steel water bottle"
    details: "a sticker reads: CAMPUS FUN RUN 2023; there is no name on it"
    graspable: true
    movable: true
  - name: bin_1
    category: bin
    shape: {type: cylinder, radius: 0.22, height: 0.8}
    pose: {x: 7.5, y: 17.5}
    color: green
    appearance: "green recycling bin"
    details: "label reads: RECYCLING — CANS, BOTTLES, PAPER CUPS"
  # ------------------------------------------------------------
  # reading room (x 0-14, y 0-7.5): reading tables, four bookshelf ranges
  - name: reading_table_1
    category: table
    shape: {type: composite, parts: [{type: box, size: [1.8, 0.9, 0.04], offset: [0.0, 0.0, 0.68]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.845, -0.395, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.845, 0.395, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.845, -0.395, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.845, 0.395, 0.0]}]}
    pose: {x: 2.0, y: 1.6}
    color: burlywood
    appearance: "long wooden reading table"
    supports: true
  - name: reading_chair_1
    category: chair
    shape: {type: composite, parts: [{type: box, size: [0.45, 0.45, 0.05], offset: [0.0, 0.0, 0.42]}, {type: box, size: [0.05, 0.45, 0.45], offset: [-0.2, 0.0, 0.47]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, 0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, 0.19, 0.0]}]}
    pose: {x: 2.0, y: 0.85, yaw_deg: 90}
    color: sienna
    appearance: "wooden chair"
  - name: reading_table_2
    category: table
    shape: {type: composite, parts: [{type: box, size: [1.8, 0.9, 0.04], offset: [0.0, 0.0, 0.68]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.845, -0.395, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.845, 0.395, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.845, -0.395, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.845, 0.395, 0.0]}]}
    pose: {x: 5.0, y: 1.6}
    color: burlywood
    appearance: "long wooden reading table"
    supports: true
  - name: reading_chair_2
    category: chair
    shape: {type: composite, parts: [{type: box, size: [0.45, 0.45, 0.05], offset: [0.0, 0.0, 0.42]}, {type: box, size: [0.05, 0.45, 0.45], offset: [-0.2, 0.0, 0.47]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, 0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, 0.19, 0.0]}]}
    pose: {x: 5.0, y: 0.85, yaw_deg: 90}
    color: sienna
    appearance: "wooden chair"
  - name: reading_table_3
    category: table
    shape: {type: composite, parts: [{type: box, size: [1.8, 0.9, 0.04], offset: [0.0, 0.0, 0.68]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.845, -0.395, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.845, 0.395, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.845, -0.395, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.845, 0.395, 0.0]}]}
    pose: {x: 2.0, y: 5.0}
    color: burlywood
    appearance: "long wooden reading table"
    supports: true
  - name: reading_chair_3
    category: chair
    shape: {type: composite, parts: [{type: box, size: [0.45, 0.45, 0.05], offset: [0.0, 0.0, 0.42]}, {type: box, size: [0.05, 0.45, 0.45], offset: [-0.2, 0.0, 0.47]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, 0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, 0.19, 0.0]}]}
    pose: {x: 2.0, y: 4.25, yaw_deg: 90}
    color: sienna
    appearance: "wooden chair"
  - name: reading_table_4
    category: table
    shape: {type: composite, parts: [{type: box, size: [1.8, 0.9, 0.04], offset: [0.0, 0.0, 0.68]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.845, -0.395, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.845, 0.395, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.845, -0.395, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.845, 0.395, 0.0]}]}
    pose: {x: 5.0, y: 5.0}
    color: burlywood
    appearance: "long wooden reading table"
    supports: true
  - name: reading_chair_4
    category: chair
    shape: {type: composite, parts: [{type: box, size: [0.45, 0.45, 0.05], offset: [0.0, 0.0, 0.42]}, {type: box, size: [0.05, 0.45, 0.45], offset: [-0.2, 0.0, 0.47]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, 0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, 0.19, 0.0]}]}
    pose: {x: 5.0, y: 4.25, yaw_deg: 90}
    color: sienna
    appearance: "wooden chair"
  - name: desk_lamp_1
    category: "desk lamp"
    shape: {type: composite, parts: [{type: box, size: [0.15, 0.12, 0.03]}, {type: cylinder, radius: 0.012, height: 0.3, offset: [0.0, 0.0, 0.03]}, {type: box, size: [0.3, 0.12, 0.1], offset: [0.0, 0.0, 0.3], color: darkgreen}]}
    pose: {x: 2.0, y: 1.95}
    on: reading_table_1
    color: gold
    appearance: "green glass banker's desk lamp"
  - name: water_bottle_2
    category: "water bottle"
    shape: {type: cylinder, radius: 0.037, height: 0.25}
    pose: {x: 2.6, y: 1.45}
    on: reading_table_1
    color: silver
    appearance: "stainless steel water bottle"
    details: "a sticker reads: SAVE THE BEES; there is no name on it"
    graspable: true
    movable: true
  - name: water_bottle_1
    category: "water bottle"
    shape: {type: cylinder, radius: 0.037, height: 0.25}
    pose: {x: 5.6, y: 5.15}
    on: reading_table_4
    color: silver
    appearance: "stainless steel water bottle"
    details: "a name sticker reads: PRIYA S. — IF FOUND PLEASE RETURN TO THE HELP DESK"
    graspable: true
    movable: true
  - name: laptop_1
    category: laptop
    shape: {type: box, size: [0.33, 0.23, 0.02]}
    pose: {x: 1.6, y: 5.0}
    on: reading_table_3
    color: silver
    appearance: "silver laptop"
    details: "a sticker on the lid reads: I ♥ PYTHON"
    graspable: true
    movable: true
  - name: bookshelf_1
    category: bookshelf
    shape: {type: composite, parts: [{type: box, size: [3.0, 0.4, 0.08]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 0.45]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 0.85]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 1.25]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 1.65]}, {type: box, size: [0.03, 0.4, 2.0], offset: [-1.485, 0.0, 0.0]}, {type: box, size: [0.03, 0.4, 2.0], offset: [1.485, 0.0, 0.0]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 1.97]}]}
    pose: {x: 8.6, y: 3.0, yaw_deg: 90}
    color: saddlebrown
    appearance: "tall wooden bookshelf full of books"
    details: "end panel reads: 000–199 COMPUTING, INFORMATION, PHILOSOPHY"
    supports: true
  - name: bookshelf_2
    category: bookshelf
    shape: {type: composite, parts: [{type: box, size: [3.0, 0.4, 0.08]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 0.45]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 0.85]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 1.25]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 1.65]}, {type: box, size: [0.03, 0.4, 2.0], offset: [-1.485, 0.0, 0.0]}, {type: box, size: [0.03, 0.4, 2.0], offset: [1.485, 0.0, 0.0]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 1.97]}]}
    pose: {x: 10.4, y: 3.0, yaw_deg: 90}
    color: saddlebrown
    appearance: "tall wooden bookshelf full of books"
    details: "end panel reads: 500–599 MATHEMATICS & NATURAL SCIENCES"
    supports: true
  - name: bookshelf_3
    category: bookshelf
    shape: {type: composite, parts: [{type: box, size: [3.0, 0.4, 0.08]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 0.45]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 0.85]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 1.25]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 1.65]}, {type: box, size: [0.03, 0.4, 2.0], offset: [-1.485, 0.0, 0.0]}, {type: box, size: [0.03, 0.4, 2.0], offset: [1.485, 0.0, 0.0]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 1.97]}]}
    pose: {x: 12.2, y: 3.0, yaw_deg: 90}
    color: saddlebrown
    appearance: "tall wooden bookshelf full of books"
    details: "end panel reads: 600–699 ENGINEERING & TECHNOLOGY"
    supports: true
  - name: bookshelf_4
    category: bookshelf
    shape: {type: composite, parts: [{type: box, size: [3.0, 0.4, 0.08]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 0.45]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 0.85]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 1.25]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 1.65]}, {type: box, size: [0.03, 0.4, 2.0], offset: [-1.485, 0.0, 0.0]}, {type: box, size: [0.03, 0.4, 2.0], offset: [1.485, 0.0, 0.0]}, {type: box, size: [3.0, 0.4, 0.03], offset: [0.0, 0.0, 1.97]}]}
    pose: {x: 13.7, y: 3.0, yaw_deg: 90}
    color: saddlebrown
    appearance: "tall wooden bookshelf full of books"
    details: "end panel reads: REFERENCE — NOT FOR LOAN"
    supports: true
  - name: book_1
    category: book
    shape: {type: box, size: [0.17, 0.05, 0.24]}
    pose: {x: 8.5, y: 2.0, z: 0.88}
    on: bookshelf_1
    color: royalblue
    appearance: "blue hardcover book"
    details: "spine reads: PROBABILISTIC ROBOTICS — THRUN, BURGARD, FOX"
    graspable: true
    movable: true
  - name: book_2
    category: book
    shape: {type: box, size: [0.17, 0.05, 0.24]}
    pose: {x: 10.3, y: 3.0, z: 1.28}
    on: bookshelf_2
    color: royalblue
    appearance: "blue hardcover book"
    details: "spine reads: CALCULUS: EARLY TRANSCENDENTALS — STEWART"
    graspable: true
    movable: true
  - name: book_3
    category: book
    shape: {type: box, size: [0.17, 0.05, 0.24]}
    pose: {x: 12.1, y: 2.4, z: 0.88}
    on: bookshelf_3
    color: firebrick
    appearance: "red paperback book"
    details: "spine reads: MAKE: ELECTRONICS — PLATT"
    graspable: true
    movable: true
  - name: book_4
    category: book
    shape: {type: box, size: [0.17, 0.05, 0.24]}
    pose: {x: 13.7, y: 4.0, z: 1.28}
    on: bookshelf_4
    color: black
    appearance: "large black reference book"
    details: "spine reads: OXFORD ENGLISH DICTIONARY VOL. 3; a red sticker reads: REFERENCE ONLY"
    graspable: true
    movable: true
  - name: book_trolley_1
    category: "book trolley"
    shape: {type: composite, parts: [{type: box, size: [1.0, 0.45, 0.03], offset: [0.0, 0.0, 0.15]}, {type: box, size: [1.0, 0.45, 0.03], offset: [0.0, 0.0, 0.55]}, {type: box, size: [1.0, 0.45, 0.03], offset: [0.0, 0.0, 0.95]}, {type: box, size: [0.03, 0.45, 1.0], offset: [-0.485, 0.0, 0.0]}, {type: box, size: [0.03, 0.45, 1.0], offset: [0.485, 0.0, 0.0]}]}
    pose: {x: 7.2, y: 6.5}
    color: grey
    appearance: "grey metal book trolley with sloped shelves"
    details: "label reads: RETURNS TO BE SHELVED"
    supports: true
  - name: step_stool_1
    category: "step stool"
    shape: {type: cylinder, radius: 0.22, height: 0.42}
    pose: {x: 11.3, y: 5.2}
    color: red
    appearance: "red round kick step stool"
    movable: true
  - name: quiet_sign_1
    category: sign
    shape: {type: box, size: [0.5, 0.03, 0.3]}
    pose: {x: 7.0, y: 0.1, z: 1.5}
    color: navy
    appearance: "information sign"
    details: "sign reads: SILENT STUDY ZONE — PHONES ON SILENT, NO FOOD"
  # ------------------------------------------------------------
  # makerspace 2.04 (x 14-25, y 0-7.5): 3D printers, workbenches, electronics bench, laser cutter
  - name: printer_table_1
    category: table
    shape: {type: composite, parts: [{type: box, size: [3.6, 0.8, 0.06], offset: [0.0, 0.0, 0.69]}, {type: box, size: [0.07, 0.07, 0.69], offset: [-1.735, -0.335, 0.0]}, {type: box, size: [0.07, 0.07, 0.69], offset: [-1.735, 0.335, 0.0]}, {type: box, size: [0.07, 0.07, 0.69], offset: [1.735, -0.335, 0.0]}, {type: box, size: [0.07, 0.07, 0.69], offset: [1.735, 0.335, 0.0]}, {type: box, size: [3.45, 0.7, 0.04], offset: [0.0, 0.0, 0.2]}]}
    pose: {x: 17.0, y: 0.55}
    color: dimgrey
    appearance: "sturdy grey steel table"
    supports: true
  - name: printer_1
    category: "3D printer"
    shape: {type: composite, parts: [{type: box, size: [0.5, 0.5, 0.1]}, {type: box, size: [0.04, 0.04, 0.45], offset: [-0.23, -0.23, 0.1]}, {type: box, size: [0.04, 0.04, 0.45], offset: [-0.23, 0.23, 0.1]}, {type: box, size: [0.04, 0.04, 0.45], offset: [0.23, -0.23, 0.1]}, {type: box, size: [0.04, 0.04, 0.45], offset: [0.23, 0.23, 0.1]}, {type: box, size: [0.32, 0.32, 0.02], offset: [0.0, 0.0, 0.22], color: silver}, {type: box, size: [0.5, 0.5, 0.05], offset: [0.0, 0.0, 0.55]}]}
    pose: {x: 15.9, y: 0.55}
    on: printer_table_1
    color: black
    appearance: "black desktop 3D printer"
    details: "screen reads: PRINT COMPLETE — 100 %, REMOVE PART; asset tag reads: MKR-3DP-01"
  - name: printer_2
    category: "3D printer"
    shape: {type: composite, parts: [{type: box, size: [0.5, 0.5, 0.1]}, {type: box, size: [0.04, 0.04, 0.45], offset: [-0.23, -0.23, 0.1]}, {type: box, size: [0.04, 0.04, 0.45], offset: [-0.23, 0.23, 0.1]}, {type: box, size: [0.04, 0.04, 0.45], offset: [0.23, -0.23, 0.1]}, {type: box, size: [0.04, 0.04, 0.45], offset: [0.23, 0.23, 0.1]}, {type: box, size: [0.32, 0.32, 0.02], offset: [0.0, 0.0, 0.22], color: silver}, {type: box, size: [0.5, 0.5, 0.05], offset: [0.0, 0.0, 0.55]}]}
    pose: {x: 17.0, y: 0.55}
    on: printer_table_1
    color: black
    appearance: "black desktop 3D printer"
    details: "screen reads: ERROR — FILAMENT RUNOUT, PRINT PAUSED AT 63 %; asset tag reads: MKR-3DP-02"
  - name: printer_3
    category: "3D printer"
    shape: {type: composite, parts: [{type: box, size: [0.5, 0.5, 0.1]}, {type: box, size: [0.04, 0.04, 0.45], offset: [-0.23, -0.23, 0.1]}, {type: box, size: [0.04, 0.04, 0.45], offset: [-0.23, 0.23, 0.1]}, {type: box, size: [0.04, 0.04, 0.45], offset: [0.23, -0.23, 0.1]}, {type: box, size: [0.04, 0.04, 0.45], offset: [0.23, 0.23, 0.1]}, {type: box, size: [0.32, 0.32, 0.02], offset: [0.0, 0.0, 0.22], color: silver}, {type: box, size: [0.5, 0.5, 0.05], offset: [0.0, 0.0, 0.55]}]}
    pose: {x: 18.1, y: 0.55}
    on: printer_table_1
    color: black
    appearance: "black desktop 3D printer"
    details: "screen reads: PRINTING — 41 %, 2 H 10 MIN LEFT; asset tag reads: MKR-3DP-03"
  - name: printer_table_2
    category: table
    shape: {type: composite, parts: [{type: box, size: [1.6, 0.7, 0.06], offset: [0.0, 0.0, 0.69]}, {type: box, size: [0.07, 0.07, 0.69], offset: [-0.735, -0.285, 0.0]}, {type: box, size: [0.07, 0.07, 0.69], offset: [-0.735, 0.285, 0.0]}, {type: box, size: [0.07, 0.07, 0.69], offset: [0.735, -0.285, 0.0]}, {type: box, size: [0.07, 0.07, 0.69], offset: [0.735, 0.285, 0.0]}, {type: box, size: [1.45, 0.6, 0.04], offset: [0.0, 0.0, 0.2]}]}
    pose: {x: 21.0, y: 0.5}
    color: dimgrey
    appearance: "sturdy grey steel table"
    supports: true
  - name: resin_printer_1
    category: "3D printer"
    shape: {type: composite, parts: [{type: box, size: [0.3, 0.3, 0.2]}, {type: box, size: [0.28, 0.28, 0.25], offset: [0.0, 0.0, 0.2], color: orange}]}
    pose: {x: 20.6, y: 0.5}
    on: printer_table_2
    color: grey
    appearance: "grey resin 3D printer with an orange lid"
    details: "screen reads: IDLE; a note taped to it reads: BOOKED FOR DR. OKAFOR'S LAB — DO NOT MOVE"
  - name: drill_press_1
    category: "drill press"
    shape: {type: composite, parts: [{type: box, size: [0.4, 0.5, 0.05]}, {type: cylinder, radius: 0.04, height: 1.5, offset: [0.0, 0.15, 0.05]}, {type: box, size: [0.3, 0.45, 0.3], offset: [0.0, 0.05, 1.2]}, {type: box, size: [0.3, 0.3, 0.03], offset: [0.0, -0.05, 0.7]}]}
    pose: {x: 23.9, y: 0.8}
    color: firebrick
    appearance: "red pillar drill press"
    details: "label reads: EYE PROTECTION MUST BE WORN"
  - name: filament_shelf_1
    category: "shelving unit"
    shape: {type: composite, parts: [{type: box, size: [2.0, 0.5, 0.08]}, {type: box, size: [2.0, 0.5, 0.03], offset: [0.0, 0.0, 0.4]}, {type: box, size: [2.0, 0.5, 0.03], offset: [0.0, 0.0, 0.9]}, {type: box, size: [2.0, 0.5, 0.03], offset: [0.0, 0.0, 1.4]}, {type: box, size: [0.03, 0.5, 1.8], offset: [-0.985, 0.0, 0.0]}, {type: box, size: [0.03, 0.5, 1.8], offset: [0.985, 0.0, 0.0]}, {type: box, size: [2.0, 0.5, 0.03], offset: [0.0, 0.0, 1.77]}]}
    pose: {x: 14.4, y: 5.0, yaw_deg: 90}
    color: grey
    appearance: "grey steel shelving unit"
    details: "label reads: FILAMENT — PLA / PETG / TPU"
    supports: true
  - name: filament_spool_1
    category: "filament spool"
    shape: {type: cylinder, radius: 0.1, height: 0.07}
    pose: {x: 14.4, y: 4.4, z: 0.93}
    on: filament_shelf_1
    color: white
    appearance: "white spool of 3D printer filament"
    details: "label reads: PLA 1.75 MM — WHITE, 1 KG"
    graspable: true
    movable: true
  - name: filament_spool_2
    category: "filament spool"
    shape: {type: cylinder, radius: 0.1, height: 0.07}
    pose: {x: 14.4, y: 4.8, z: 0.93}
    on: filament_shelf_1
    color: black
    appearance: "black spool of 3D printer filament"
    details: "label reads: PETG 1.75 MM — BLACK, 1 KG"
    graspable: true
    movable: true
  - name: filament_spool_3
    category: "filament spool"
    shape: {type: cylinder, radius: 0.1, height: 0.07}
    pose: {x: 14.4, y: 5.2, z: 0.93}
    on: filament_shelf_1
    color: orange
    appearance: "orange spool of 3D printer filament"
    details: "label reads: PLA 1.75 MM — ORANGE, 1 KG"
    graspable: true
    movable: true
  - name: electronics_bench_1
    category: workbench
    shape: {type: composite, parts: [{type: box, size: [2.4, 0.8, 0.06], offset: [0.0, 0.0, 0.84]}, {type: box, size: [0.07, 0.07, 0.84], offset: [-1.135, -0.335, 0.0]}, {type: box, size: [0.07, 0.07, 0.84], offset: [-1.135, 0.335, 0.0]}, {type: box, size: [0.07, 0.07, 0.84], offset: [1.135, -0.335, 0.0]}, {type: box, size: [0.07, 0.07, 0.84], offset: [1.135, 0.335, 0.0]}, {type: box, size: [2.25, 0.7, 0.04], offset: [0.0, 0.0, 0.2]}]}
    pose: {x: 16.0, y: 6.95}
    color: lightslategrey
    appearance: "electronics workbench with a grey antistatic mat"
    details: "sign reads: ELECTRONICS BENCH — SWITCH OFF IRONS AFTER USE"
    supports: true
  - name: soldering_station_1
    category: "soldering station"
    shape: {type: composite, parts: [{type: box, size: [0.18, 0.14, 0.1]}, {type: cylinder, radius: 0.03, height: 0.12, offset: [0.13, 0.0, 0.0], color: silver}, {type: box, size: [0.02, 0.02, 0.16], offset: [0.13, 0.0, 0.08], color: black}]}
    pose: {x: 15.3, y: 6.85}
    on: electronics_bench_1
    color: dimgrey
    appearance: "soldering station with a soldering iron in its stand"
    details: "label reads: TEMP 350 °C — LEAD-FREE SOLDER ONLY; a reel of solder wire and a wet sponge sit beside it"
  - name: glue_gun_1
    category: "glue gun"
    shape: {type: box, size: [0.2, 0.05, 0.17]}
    pose: {x: 15.9, y: 6.85}
    on: electronics_bench_1
    color: royalblue
    appearance: "blue hot glue gun"
    details: "label reads: HOT MELT GLUE GUN 60 W — FOR CRAFT USE, NOT CONDUCTIVE"
    graspable: true
    movable: true
  - name: heat_gun_1
    category: "heat gun"
    shape: {type: box, size: [0.25, 0.08, 0.2]}
    pose: {x: 16.4, y: 6.85}
    on: electronics_bench_1
    color: darkorange
    appearance: "orange heat gun"
    details: "label reads: HEAT GUN 2000 W — FOR HEAT-SHRINK AND PAINT STRIPPING"
    graspable: true
    movable: true
  - name: oscilloscope_1
    category: oscilloscope
    shape: {type: box, size: [0.35, 0.2, 0.18]}
    pose: {x: 16.9, y: 7.05}
    on: electronics_bench_1
    color: grey
    appearance: "grey digital oscilloscope"
    details: "screen shows a square wave at 1 kHz"
  - name: workbench_1
    category: workbench
    shape: {type: composite, parts: [{type: box, size: [2.4, 1.0, 0.06], offset: [0.0, 0.0, 0.84]}, {type: box, size: [0.07, 0.07, 0.84], offset: [-1.135, -0.435, 0.0]}, {type: box, size: [0.07, 0.07, 0.84], offset: [-1.135, 0.435, 0.0]}, {type: box, size: [0.07, 0.07, 0.84], offset: [1.135, -0.435, 0.0]}, {type: box, size: [0.07, 0.07, 0.84], offset: [1.135, 0.435, 0.0]}, {type: box, size: [2.25, 0.9, 0.04], offset: [0.0, 0.0, 0.2]}]}
    pose: {x: 17.5, y: 3.8}
    color: tan
    appearance: "wooden workbench"
    supports: true
  - name: workbench_2
    category: workbench
    shape: {type: composite, parts: [{type: box, size: [2.4, 1.0, 0.06], offset: [0.0, 0.0, 0.84]}, {type: box, size: [0.07, 0.07, 0.84], offset: [-1.135, -0.435, 0.0]}, {type: box, size: [0.07, 0.07, 0.84], offset: [-1.135, 0.435, 0.0]}, {type: box, size: [0.07, 0.07, 0.84], offset: [1.135, -0.435, 0.0]}, {type: box, size: [0.07, 0.07, 0.84], offset: [1.135, 0.435, 0.0]}, {type: box, size: [2.25, 0.9, 0.04], offset: [0.0, 0.0, 0.2]}]}
    pose: {x: 21.5, y: 3.8}
    color: tan
    appearance: "wooden workbench"
    supports: true
  - name: stool_1
    category: stool
    shape: {type: composite, parts: [{type: cylinder, radius: 0.2, height: 0.03}, {type: cylinder, radius: 0.03, height: 0.6, offset: [0.0, 0.0, 0.03]}, {type: cylinder, radius: 0.18, height: 0.05, offset: [0.0, 0.0, 0.63]}]}
    pose: {x: 17.5, y: 2.8}
    color: black
    appearance: "black metal stool"
  - name: stool_2
    category: stool
    shape: {type: composite, parts: [{type: cylinder, radius: 0.2, height: 0.03}, {type: cylinder, radius: 0.03, height: 0.6, offset: [0.0, 0.0, 0.03]}, {type: cylinder, radius: 0.18, height: 0.05, offset: [0.0, 0.0, 0.63]}]}
    pose: {x: 21.5, y: 2.8}
    color: black
    appearance: "black metal stool"
  - name: water_bottle_4
    category: "water bottle"
    shape: {type: cylinder, radius: 0.037, height: 0.25}
    pose: {x: 17.0, y: 3.6}
    on: workbench_1
    color: silver
    appearance: "stainless steel water bottle"
    details: "a sticker reads: MAKERSPACE CREW; there is no name on it"
    graspable: true
    movable: true
  - name: crate_1
    category: crate
    shape: {type: box, size: [0.45, 0.35, 0.28]}
    pose: {x: 21.0, y: 3.9}
    on: workbench_2
    color: grey
    appearance: "upturned grey plastic crate"
    graspable: true
    movable: true
    covers: screw_box_1
  - name: screw_box_1
    category: "screw box"
    shape: {type: box, size: [0.2, 0.12, 0.06]}
    pose: {x: 21.0, y: 3.9}
    on: workbench_2
    color: lightgrey
    appearance: "small clear plastic box of screws"
    details: "label reads: M3 × 10 MM SOCKET HEAD SCREWS — 200 PCS"
    graspable: true
    movable: true
  - name: laser_cutter_1
    category: "laser cutter"
    shape: {type: composite, parts: [{type: box, size: [1.4, 0.9, 0.85]}, {type: box, size: [1.2, 0.7, 0.15], offset: [0.0, 0.0, 0.85], color: darkorange}]}
    pose: {x: 23.6, y: 6.7}
    color: dimgrey
    appearance: "large grey laser cutter with an orange lid"
    details: "warning label reads: CLASS 4 LASER — NEVER LEAVE UNATTENDED WHILE CUTTING"
  - name: cage_sign_1
    category: sign
    shape: {type: box, size: [0.03, 0.5, 0.3]}
    pose: {x: 24.9, y: 4.7, z: 1.4}
    color: red
    appearance: "door sign"
    details: "sign reads: STORAGE CAGE — AUTHORISED MAKERSPACE STAFF ONLY"
  # ------------------------------------------------------------
  # storage cage (x 25-29.5, y 0-7.5): entered only from the makerspace; dust-sheeted machines
  - name: cage_shelf_1
    category: "shelving unit"
    shape: {type: composite, parts: [{type: box, size: [2.0, 0.5, 0.08]}, {type: box, size: [2.0, 0.5, 0.03], offset: [0.0, 0.0, 0.4]}, {type: box, size: [2.0, 0.5, 0.03], offset: [0.0, 0.0, 0.9]}, {type: box, size: [2.0, 0.5, 0.03], offset: [0.0, 0.0, 1.4]}, {type: box, size: [0.03, 0.5, 1.8], offset: [-0.985, 0.0, 0.0]}, {type: box, size: [0.03, 0.5, 1.8], offset: [0.985, 0.0, 0.0]}, {type: box, size: [2.0, 0.5, 0.03], offset: [0.0, 0.0, 1.77]}]}
    pose: {x: 29.1, y: 1.5, yaw_deg: 90}
    color: grey
    appearance: "grey steel shelving unit"
    supports: true
  - name: cage_shelf_2
    category: "shelving unit"
    shape: {type: composite, parts: [{type: box, size: [2.0, 0.5, 0.08]}, {type: box, size: [2.0, 0.5, 0.03], offset: [0.0, 0.0, 0.4]}, {type: box, size: [2.0, 0.5, 0.03], offset: [0.0, 0.0, 0.9]}, {type: box, size: [2.0, 0.5, 0.03], offset: [0.0, 0.0, 1.4]}, {type: box, size: [0.03, 0.5, 1.8], offset: [-0.985, 0.0, 0.0]}, {type: box, size: [0.03, 0.5, 1.8], offset: [0.985, 0.0, 0.0]}, {type: box, size: [2.0, 0.5, 0.03], offset: [0.0, 0.0, 1.77]}]}
    pose: {x: 29.1, y: 4.0, yaw_deg: 90}
    color: grey
    appearance: "grey steel shelving unit"
    supports: true
  - name: storage_box_1
    category: "storage box"
    shape: {type: box, size: [0.4, 0.55, 0.3]}
    pose: {x: 29.1, y: 1.0, z: 0.93}
    on: cage_shelf_1
    color: lightgrey
    appearance: "clear plastic storage box"
    details: "label reads: ARDUINO STARTER KITS × 12"
    graspable: true
    movable: true
  - name: storage_box_2
    category: "storage box"
    shape: {type: box, size: [0.4, 0.55, 0.3]}
    pose: {x: 29.1, y: 2.0, z: 0.93}
    on: cage_shelf_1
    color: lightgrey
    appearance: "clear plastic storage box"
    details: "label reads: SPARE NOZZLES & HOTENDS 0.4 MM"
    graspable: true
    movable: true
  - name: storage_box_3
    category: "storage box"
    shape: {type: box, size: [0.4, 0.55, 0.3]}
    pose: {x: 29.1, y: 3.5, z: 0.43}
    on: cage_shelf_2
    color: lightgrey
    appearance: "clear plastic storage box"
    details: "label reads: VR HEADSETS — SIGN OUT AT HELP DESK"
    graspable: true
    movable: true
  - name: printer_4
    category: "3D printer"
    shape: {type: composite, parts: [{type: box, size: [0.5, 0.5, 0.1]}, {type: box, size: [0.04, 0.04, 0.45], offset: [-0.23, -0.23, 0.1]}, {type: box, size: [0.04, 0.04, 0.45], offset: [-0.23, 0.23, 0.1]}, {type: box, size: [0.04, 0.04, 0.45], offset: [0.23, -0.23, 0.1]}, {type: box, size: [0.04, 0.04, 0.45], offset: [0.23, 0.23, 0.1]}, {type: box, size: [0.32, 0.32, 0.02], offset: [0.0, 0.0, 0.22], color: silver}, {type: box, size: [0.5, 0.5, 0.05], offset: [0.0, 0.0, 0.55]}]}
    pose: {x: 26.0, y: 6.6}
    color: black
    appearance: "black desktop 3D printer"
    details: "a tag reads: SPARE — MKR-3DP-04, TESTED OK, READY FOR USE"
    movable: true
  - name: dust_sheet_1
    category: "dust sheet"
    shape: {type: box, size: [0.7, 0.7, 0.7]}
    pose: {x: 26.0, y: 6.6}
    color: whitesmoke
    appearance: "white cotton dust sheet draped over something"
    graspable: true
    movable: true
    covers: printer_4
  - name: sewing_machine_1
    category: "sewing machine"
    shape: {type: composite, parts: [{type: box, size: [0.45, 0.2, 0.08]}, {type: box, size: [0.1, 0.2, 0.3], offset: [0.17, 0.0, 0.08]}, {type: box, size: [0.4, 0.15, 0.08], offset: [0.02, 0.0, 0.3]}]}
    pose: {x: 27.15, y: 6.6}
    color: white
    appearance: "white sewing machine"
    details: "label reads: HEAVY DUTY — FOR COSTUME CLUB"
    graspable: true
    movable: true
  - name: dust_sheet_2
    category: "dust sheet"
    shape: {type: box, size: [0.6, 0.4, 0.45]}
    pose: {x: 27.15, y: 6.6}
    color: lightsteelblue
    appearance: "pale blue dust sheet draped over something"
    graspable: true
    movable: true
    covers: sewing_machine_1
  - name: cnc_mill_1
    category: "CNC mill"
    shape: {type: composite, parts: [{type: box, size: [0.5, 0.5, 0.1]}, {type: box, size: [0.1, 0.5, 0.45], offset: [-0.2, 0.0, 0.1]}, {type: box, size: [0.15, 0.15, 0.25], offset: [0.0, 0.0, 0.3]}]}
    pose: {x: 28.2, y: 6.6}
    color: grey
    appearance: "small grey desktop CNC milling machine"
    details: "a tag reads: OUT OF SERVICE — SPINDLE BEARING WORN"
  - name: moving_blanket_1
    category: "moving blanket"
    shape: {type: box, size: [0.7, 0.7, 0.7]}
    pose: {x: 28.2, y: 6.6}
    color: dimgrey
    appearance: "grey quilted moving blanket draped over something"
    graspable: true
    movable: true
    covers: cnc_mill_1
  - name: chair_stack_1
    category: chair
    shape: {type: box, size: [0.5, 0.5, 1.2]}
    pose: {x: 25.6, y: 1.0}
    color: darkgrey
    appearance: "stack of grey plastic chairs"
  - name: flatbed_trolley_1
    category: trolley
    shape: {type: composite, parts: [{type: box, size: [0.9, 0.6, 0.05], offset: [0.0, 0.0, 0.15]}, {type: cylinder, radius: 0.06, height: 0.12, offset: [-0.35, -0.22, 0.0]}, {type: cylinder, radius: 0.06, height: 0.12, offset: [0.35, 0.22, 0.0]}, {type: box, size: [0.04, 0.6, 0.9], offset: [-0.43, 0.0, 0.2]}]}
    pose: {x: 26.8, y: 1.2}
    color: royalblue
    appearance: "blue flatbed platform trolley"
    details: "label reads: MAX LOAD 300 KG"
    movable: true
    supports: true
  # ------------------------------------------------------------
  # toilets (x 29.5-36, y 0-7.5): three cubicles along the south wall, two washbasins
  - name: toilet_1
    category: toilet
    shape: {type: composite, parts: [{type: box, size: [0.38, 0.55, 0.42]}, {type: box, size: [0.4, 0.18, 0.38], offset: [0.0, -0.2, 0.42]}]}
    pose: {x: 30.9, y: 0.45}
    color: white
    appearance: "white ceramic toilet"
  - name: toilet_2
    category: toilet
    shape: {type: composite, parts: [{type: box, size: [0.38, 0.55, 0.42]}, {type: box, size: [0.4, 0.18, 0.38], offset: [0.0, -0.2, 0.42]}]}
    pose: {x: 33.0, y: 0.45}
    color: white
    appearance: "white ceramic toilet"
  - name: toilet_3
    category: toilet
    shape: {type: composite, parts: [{type: box, size: [0.38, 0.55, 0.42]}, {type: box, size: [0.4, 0.18, 0.38], offset: [0.0, -0.2, 0.42]}]}
    pose: {x: 35.0, y: 0.45}
    color: white
    appearance: "white ceramic toilet"
  - name: washbasin_1
    category: washbasin
    shape: {type: composite, parts: [{type: cylinder, radius: 0.09, height: 0.7}, {type: box, size: [0.45, 0.55, 0.18], offset: [0.0, 0.0, 0.7]}]}
    pose: {x: 29.85, y: 4.6}
    color: white
    appearance: "white ceramic washbasin"
    details: "a push tap; a soap dispenser above reads: ANTIBACTERIAL HAND WASH"
  - name: washbasin_2
    category: washbasin
    shape: {type: composite, parts: [{type: cylinder, radius: 0.09, height: 0.7}, {type: box, size: [0.45, 0.55, 0.18], offset: [0.0, 0.0, 0.7]}]}
    pose: {x: 29.85, y: 5.7}
    color: white
    appearance: "white ceramic washbasin"
    details: "a push tap; a sticker reads: DRINKING WATER IS IN THE CORRIDOR"
  - name: mirror_1
    category: mirror
    shape: {type: box, size: [0.02, 1.8, 0.8]}
    pose: {x: 29.6, y: 5.15, z: 1.15}
    color: lightcyan
    appearance: "large wall mirror"
  - name: sign_toilets_1
    category: sign
    shape: {type: box, size: [0.5, 0.03, 0.3]}
    pose: {x: 30.4, y: 7.6, z: 1.4}
    color: navy
    appearance: "door sign"
    details: "sign reads: TOILETS — ALL GENDER, ACCESSIBLE CUBICLE INSIDE"
  # ------------------------------------------------------------
  # cleaning closet (x 33-36, y 7.5-10.5): at the east end of the corridor
  - name: closet_shelf_1
    category: "shelving unit"
    shape: {type: composite, parts: [{type: box, size: [1.6, 0.45, 0.08]}, {type: box, size: [1.6, 0.45, 0.03], offset: [0.0, 0.0, 0.45]}, {type: box, size: [1.6, 0.45, 0.03], offset: [0.0, 0.0, 0.95]}, {type: box, size: [1.6, 0.45, 0.03], offset: [0.0, 0.0, 1.45]}, {type: box, size: [0.03, 0.45, 1.8], offset: [-0.785, 0.0, 0.0]}, {type: box, size: [0.03, 0.45, 1.8], offset: [0.785, 0.0, 0.0]}, {type: box, size: [1.6, 0.45, 0.03], offset: [0.0, 0.0, 1.77]}]}
    pose: {x: 35.65, y: 9.0, yaw_deg: 90}
    color: grey
    appearance: "grey steel shelving unit"
    supports: true
  - name: spray_bottle_1
    category: "spray bottle"
    shape: {type: composite, parts: [{type: cylinder, radius: 0.04, height: 0.2}, {type: box, size: [0.03, 0.05, 0.07], offset: [0.0, 0.0, 0.2]}]}
    pose: {x: 35.65, y: 8.5, z: 0.98}
    on: closet_shelf_1
    color: white
    appearance: "white plastic spray bottle"
    details: "label reads: GLASS & MIRROR CLEANER"
    graspable: true
    movable: true
  - name: spray_bottle_2
    category: "spray bottle"
    shape: {type: composite, parts: [{type: cylinder, radius: 0.04, height: 0.2}, {type: box, size: [0.03, 0.05, 0.07], offset: [0.0, 0.0, 0.2]}]}
    pose: {x: 35.65, y: 8.8, z: 0.98}
    on: closet_shelf_1
    color: white
    appearance: "white plastic spray bottle"
    details: "label reads: DISINFECTANT — TOILETS & SINKS"
    graspable: true
    movable: true
  - name: towel_pack_1
    category: "paper towel"
    shape: {type: box, size: [0.3, 0.4, 0.25]}
    pose: {x: 35.65, y: 9.5, z: 0.48}
    on: closet_shelf_1
    color: white
    appearance: "pack of paper towel rolls"
    details: "label reads: KITCHEN ROLL × 6"
    graspable: true
    movable: true
  - name: mop_bucket_1
    category: "mop bucket"
    shape: {type: composite, parts: [{type: cylinder, radius: 0.2, height: 0.35}, {type: box, size: [0.15, 0.25, 0.15], offset: [0.0, 0.0, 0.35]}]}
    pose: {x: 33.8, y: 10.05}
    color: gold
    appearance: "yellow mop bucket with a wringer"
    movable: true
  - name: mop_1
    category: mop
    shape: {type: composite, parts: [{type: box, size: [0.03, 0.03, 1.3], offset: [0.0, 0.0, 0.1]}, {type: cylinder, radius: 0.1, height: 0.15, color: white}]}
    pose: {x: 34.4, y: 10.28}
    color: tan
    appearance: "cotton string mop with a long handle"
    details: "the mop head is still damp"
    graspable: true
    movable: true
  - name: broom_1
    category: broom
    shape: {type: composite, parts: [{type: box, size: [0.03, 0.03, 1.3], offset: [0.0, 0.0, 0.05]}, {type: box, size: [0.3, 0.06, 0.08], color: black}]}
    pose: {x: 34.9, y: 10.32}
    color: tan
    appearance: "broom with a wooden handle"
    graspable: true
    movable: true
  - name: wet_floor_sign_1
    category: "wet floor sign"
    shape: {type: box, size: [0.3, 0.15, 0.62]}
    pose: {x: 34.0, y: 7.8}
    color: yellow
    appearance: "yellow folding wet floor sign"
    details: "sign reads: CAUTION — WET FLOOR, with a slipping-figure pictogram"
    graspable: true
    movable: true
  - name: vacuum_1
    category: "vacuum cleaner"
    shape: {type: box, size: [0.4, 0.3, 0.35]}
    pose: {x: 34.9, y: 7.85}
    color: red
    appearance: "red canister vacuum cleaner"
    movable: true
  # ------------------------------------------------------------
  # corridor (x 8-33, y 7.5-10.5)
  - name: corridor_bench_1
    category: bench
    shape: {type: box, size: [1.5, 0.4, 0.45]}
    pose: {x: 9.5, y: 7.8}
    color: peru
    appearance: "wooden bench"
  - name: notice_board_1
    category: "notice board"
    shape: {type: box, size: [1.2, 0.03, 0.9]}
    pose: {x: 11.0, y: 10.4, z: 1.1}
    color: burlywood
    appearance: "cork notice board with pinned posters"
    details: "posters read: ROBOTICS CLUB — WEDNESDAYS 6 PM · OPEN DAY SATURDAY · LOST: GREY CARDIGAN"
  - name: sign_seminar_1
    category: sign
    shape: {type: box, size: [0.5, 0.03, 0.3]}
    pose: {x: 13.4, y: 10.4, z: 1.4}
    color: navy
    appearance: "door sign"
    details: "sign reads: 2.10 SEMINAR ROOM — BOOKABLE, 24 SEATS"
  - name: sign_makerspace_1
    category: sign
    shape: {type: box, size: [0.5, 0.03, 0.3]}
    pose: {x: 17.4, y: 7.6, z: 1.4}
    color: navy
    appearance: "door sign"
    details: "sign reads: 2.04 MAKERSPACE — SAFETY GLASSES REQUIRED BEYOND THIS POINT"
  - name: sign_group_study_1
    category: sign
    shape: {type: box, size: [0.4, 0.03, 0.3]}
    pose: {x: 18.0, y: 10.4, z: 1.4}
    color: navy
    appearance: "door sign"
    details: "sign reads: 2.11 GROUP STUDY — BOOK AT THE HELP DESK"
  - name: drinking_fountain_1
    category: "drinking fountain"
    shape: {type: box, size: [0.4, 0.3, 1.0]}
    pose: {x: 21.0, y: 10.25}
    color: silver
    appearance: "steel drinking fountain"
    details: "label reads: CHILLED DRINKING WATER — BOTTLE REFILL"
  - name: sign_copy_room_1
    category: sign
    shape: {type: box, size: [0.4, 0.03, 0.3]}
    pose: {x: 22.2, y: 10.4, z: 1.4}
    color: navy
    appearance: "door sign"
    details: "sign reads: 2.12 PRINT & COPY ROOM"
  - name: lockers_1
    category: locker
    shape: {type: composite, parts: [{type: box, size: [0.5, 0.5, 1.8], offset: [-1.25, 0.0, 0.0]}, {type: box, size: [0.5, 0.5, 1.8], offset: [-0.75, 0.0, 0.0]}, {type: box, size: [0.5, 0.5, 1.8], offset: [-0.25, 0.0, 0.0]}, {type: box, size: [0.5, 0.5, 1.8], offset: [0.25, 0.0, 0.0]}, {type: box, size: [0.5, 0.5, 1.8], offset: [0.75, 0.0, 0.0]}, {type: box, size: [0.5, 0.5, 1.8], offset: [1.25, 0.0, 0.0]}]}
    pose: {x: 22.5, y: 7.85}
    color: slategrey
    appearance: "bank of grey metal lockers"
    details: "numbers 201–206; a sticker reads: MAKERSPACE MEMBERS"
  - name: sign_staff_1
    category: sign
    shape: {type: box, size: [0.4, 0.03, 0.3]}
    pose: {x: 28.5, y: 10.4, z: 1.4}
    color: navy
    appearance: "door sign"
    details: "sign reads: 2.13 LIBRARY STAFF OFFICE — STAFF ONLY"
  - name: vending_machine_1
    category: "vending machine"
    shape: {type: box, size: [1.0, 0.8, 1.8]}
    pose: {x: 29.6, y: 10.0}
    color: darkred
    appearance: "snack vending machine with a glass front"
    details: "crisps, chocolate bars and bottled water behind the glass; a sticker reads: CARD ONLY"
  - name: sign_stairs_1
    category: sign
    shape: {type: box, size: [0.4, 0.03, 0.3]}
    pose: {x: 30.9, y: 10.4, z: 1.6}
    color: green
    appearance: "green exit sign"
    details: "sign reads: FIRE EXIT — STAIRS AND LIFT"
  - name: sign_closet_1
    category: sign
    shape: {type: box, size: [0.03, 0.3, 0.3]}
    pose: {x: 32.9, y: 10.1, z: 1.4}
    color: navy
    appearance: "door sign"
    details: "sign reads: CLEANER'S STORE — STAFF ONLY"
  # ------------------------------------------------------------
  # seminar room 2.10 (x 8-17, y 10.5-18): four tables facing the projector screen
  - name: seminar_table_1
    category: table
    shape: {type: composite, parts: [{type: box, size: [1.6, 0.6, 0.04], offset: [0.0, 0.0, 0.68]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.745, -0.245, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.745, 0.245, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.745, -0.245, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.745, 0.245, 0.0]}]}
    pose: {x: 10.0, y: 13.0}
    color: white
    appearance: "white laminate seminar table"
    supports: true
  - name: seminar_chair_1
    category: chair
    shape: {type: composite, parts: [{type: box, size: [0.45, 0.45, 0.05], offset: [0.0, 0.0, 0.42]}, {type: box, size: [0.05, 0.45, 0.45], offset: [-0.2, 0.0, 0.47]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, 0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, 0.19, 0.0]}]}
    pose: {x: 10.0, y: 12.42, yaw_deg: 90}
    color: royalblue
    appearance: "blue plastic chair"
  - name: seminar_table_2
    category: table
    shape: {type: composite, parts: [{type: box, size: [1.6, 0.6, 0.04], offset: [0.0, 0.0, 0.68]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.745, -0.245, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.745, 0.245, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.745, -0.245, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.745, 0.245, 0.0]}]}
    pose: {x: 12.6, y: 13.0}
    color: white
    appearance: "white laminate seminar table"
    supports: true
  - name: seminar_chair_2
    category: chair
    shape: {type: composite, parts: [{type: box, size: [0.45, 0.45, 0.05], offset: [0.0, 0.0, 0.42]}, {type: box, size: [0.05, 0.45, 0.45], offset: [-0.2, 0.0, 0.47]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, 0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, 0.19, 0.0]}]}
    pose: {x: 12.6, y: 12.42, yaw_deg: 90}
    color: royalblue
    appearance: "blue plastic chair"
  - name: seminar_table_3
    category: table
    shape: {type: composite, parts: [{type: box, size: [1.6, 0.6, 0.04], offset: [0.0, 0.0, 0.68]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.745, -0.245, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.745, 0.245, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.745, -0.245, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.745, 0.245, 0.0]}]}
    pose: {x: 10.0, y: 15.4}
    color: white
    appearance: "white laminate seminar table"
    supports: true
  - name: seminar_chair_3
    category: chair
    shape: {type: composite, parts: [{type: box, size: [0.45, 0.45, 0.05], offset: [0.0, 0.0, 0.42]}, {type: box, size: [0.05, 0.45, 0.45], offset: [-0.2, 0.0, 0.47]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, 0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, 0.19, 0.0]}]}
    pose: {x: 10.0, y: 14.82, yaw_deg: 90}
    color: royalblue
    appearance: "blue plastic chair"
  - name: seminar_table_4
    category: table
    shape: {type: composite, parts: [{type: box, size: [1.6, 0.6, 0.04], offset: [0.0, 0.0, 0.68]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.745, -0.245, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.745, 0.245, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.745, -0.245, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.745, 0.245, 0.0]}]}
    pose: {x: 12.6, y: 15.4}
    color: white
    appearance: "white laminate seminar table"
    supports: true
  - name: seminar_chair_4
    category: chair
    shape: {type: composite, parts: [{type: box, size: [0.45, 0.45, 0.05], offset: [0.0, 0.0, 0.42]}, {type: box, size: [0.05, 0.45, 0.45], offset: [-0.2, 0.0, 0.47]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, 0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, 0.19, 0.0]}]}
    pose: {x: 12.6, y: 14.82, yaw_deg: 90}
    color: royalblue
    appearance: "blue plastic chair"
  - name: projector_screen_1
    category: "projector screen"
    shape: {type: box, size: [2.5, 0.04, 1.5]}
    pose: {x: 12.0, y: 17.88, z: 1.0}
    color: white
    appearance: "white projector screen"
  - name: lectern_1
    category: lectern
    shape: {type: box, size: [0.6, 0.5, 1.1]}
    pose: {x: 15.5, y: 16.8}
    color: saddlebrown
    appearance: "wooden lectern"
    details: "a label reads: HDMI AND USB-C CABLES IN THE DRAWER"
    supports: true
  - name: whiteboard_1
    category: whiteboard
    shape: {type: box, size: [0.03, 2.0, 1.2]}
    pose: {x: 8.1, y: 14.0, z: 0.9}
    color: white
    appearance: "large whiteboard"
    details: "written on it: EXAM REVIEW — BRING CALCULATORS"
  - name: cardigan_1
    category: cardigan
    shape: {type: box, size: [0.4, 0.32, 0.08]}
    pose: {x: 13.1, y: 13.05}
    on: seminar_table_2
    color: grey
    appearance: "grey knitted cardigan"
    graspable: true
    movable: true
    covers: clicker_1
  - name: clicker_1
    category: "presentation clicker"
    shape: {type: box, size: [0.12, 0.04, 0.025]}
    pose: {x: 13.1, y: 13.05}
    on: seminar_table_2
    color: black
    appearance: "small black presentation clicker remote"
    details: "a label on the back reads: SEMINAR ROOM 2.10 — RETURN TO HELP DESK"
    graspable: true
    movable: true
  - name: handouts_1
    category: handout
    shape: {type: box, size: [0.3, 0.22, 0.05]}
    pose: {x: 13.1, y: 15.4}
    on: seminar_table_4
    color: white
    appearance: "stack of printed handouts"
    graspable: true
    movable: true
    covers: usb_stick_1
  - name: usb_stick_1
    category: "USB stick"
    shape: {type: box, size: [0.06, 0.02, 0.01]}
    pose: {x: 13.1, y: 15.4}
    on: seminar_table_4
    color: blue
    appearance: "small blue USB stick"
    details: "label reads: 32 GB — K. LEE THESIS BACKUP"
    graspable: true
    movable: true
  - name: handouts_2
    category: handout
    shape: {type: box, size: [0.3, 0.22, 0.05]}
    pose: {x: 9.4, y: 13.0}
    on: seminar_table_1
    color: white
    appearance: "stack of printed handouts"
    details: "top page reads: WEEK 7 — KALMAN FILTERS"
    graspable: true
    movable: true
  - name: water_bottle_5
    category: "water bottle"
    shape: {type: cylinder, radius: 0.037, height: 0.25}
    pose: {x: 9.5, y: 15.45}
    on: seminar_table_3
    color: silver
    appearance: "stainless steel water bottle"
    details: "a name sticker reads: TOM H."
    graspable: true
    movable: true
  # ------------------------------------------------------------
  # group study room 2.11 (x 17-21.5, y 10.5-18)
  - name: study_table_1
    category: table
    shape: {type: composite, parts: [{type: box, size: [2.0, 1.0, 0.04], offset: [0.0, 0.0, 0.68]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.945, -0.445, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.945, 0.445, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.945, -0.445, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.945, 0.445, 0.0]}]}
    pose: {x: 19.25, y: 15.0}
    color: burlywood
    appearance: "large wooden group study table"
    supports: true
  - name: study_chair_1
    category: chair
    shape: {type: composite, parts: [{type: box, size: [0.45, 0.45, 0.05], offset: [0.0, 0.0, 0.42]}, {type: box, size: [0.05, 0.45, 0.45], offset: [-0.2, 0.0, 0.47]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, 0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, 0.19, 0.0]}]}
    pose: {x: 19.25, y: 13.95, yaw_deg: 90}
    color: royalblue
    appearance: "blue plastic chair"
  - name: study_chair_2
    category: chair
    shape: {type: composite, parts: [{type: box, size: [0.45, 0.45, 0.05], offset: [0.0, 0.0, 0.42]}, {type: box, size: [0.05, 0.45, 0.45], offset: [-0.2, 0.0, 0.47]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [-0.19, 0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, -0.19, 0.0]}, {type: box, size: [0.04, 0.04, 0.42], offset: [0.19, 0.19, 0.0]}]}
    pose: {x: 19.25, y: 16.05, yaw_deg: -90}
    color: royalblue
    appearance: "blue plastic chair"
  - name: tv_1
    category: television
    shape: {type: box, size: [1.2, 0.05, 0.7]}
    pose: {x: 19.25, y: 17.87, z: 1.1}
    color: black
    appearance: "black flat-screen television"
    details: "screen reads: CONNECT WITH THE HDMI CABLE ON THE TABLE"
  - name: whiteboard_2
    category: whiteboard
    shape: {type: box, size: [0.03, 1.6, 1.1]}
    pose: {x: 17.1, y: 13.0, z: 0.9}
    color: white
    appearance: "large whiteboard"
    details: "written on it: GROUP 4 — ROBOT ARM PROJECT, DUE FRIDAY"
  - name: water_bottle_6
    category: "water bottle"
    shape: {type: cylinder, radius: 0.037, height: 0.25}
    pose: {x: 19.8, y: 14.8}
    on: study_table_1
    color: silver
    appearance: "stainless steel water bottle"
    details: "a name sticker reads: MAYA R."
    graspable: true
    movable: true
  # ------------------------------------------------------------
  # print & copy room 2.12 (x 21.5-25.5, y 10.5-18)
  - name: photocopier_1
    category: photocopier
    shape: {type: composite, parts: [{type: box, size: [0.7, 0.7, 0.9]}, {type: box, size: [0.6, 0.5, 0.25], offset: [0.0, 0.05, 0.9], color: lightgrey}]}
    pose: {x: 24.9, y: 16.6}
    color: grey
    appearance: "large grey photocopier"
    details: "display reads: READY — A4 / A3; asset tag LIB-MFD-02"
  - name: copy_table_1
    category: table
    shape: {type: composite, parts: [{type: box, size: [1.6, 0.7, 0.04], offset: [0.0, 0.0, 0.68]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.745, -0.295, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.745, 0.295, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.745, -0.295, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.745, 0.295, 0.0]}]}
    pose: {x: 21.95, y: 15.0, yaw_deg: 90}
    color: lightgrey
    appearance: "grey work table"
    supports: true
  - name: laser_printer_1
    category: printer
    shape: {type: box, size: [0.45, 0.4, 0.3]}
    pose: {x: 21.95, y: 14.6}
    on: copy_table_1
    color: white
    appearance: "white laser printer"
    details: "display reads: TONER LOW — 8 %"
  - name: guillotine_1
    category: guillotine
    shape: {type: box, size: [0.35, 0.5, 0.08]}
    pose: {x: 21.95, y: 15.4}
    on: copy_table_1
    color: dimgrey
    appearance: "paper guillotine with a long blade arm"
    details: "label reads: KEEP FINGERS CLEAR OF THE BLADE"
    graspable: true
    movable: true
  - name: paper_box_1
    category: "paper box"
    shape: {type: box, size: [0.45, 0.3, 0.27]}
    pose: {x: 23.7, y: 17.5}
    color: tan
    appearance: "cardboard box of printer paper"
    details: "label reads: A4 80 GSM — 5 REAMS"
    graspable: true
    movable: true
    supports: true
  - name: paper_box_2
    category: "paper box"
    shape: {type: box, size: [0.45, 0.3, 0.27]}
    pose: {x: 23.7, y: 17.5, z: 0.27}
    on: paper_box_1
    color: tan
    appearance: "cardboard box of printer paper"
    details: "label reads: A3 80 GSM — 5 REAMS"
    graspable: true
    movable: true
  - name: paper_box_3
    category: "paper box"
    shape: {type: box, size: [0.45, 0.3, 0.27]}
    pose: {x: 23.0, y: 17.5}
    color: tan
    appearance: "cardboard box of printer paper"
    details: "label reads: A4 160 GSM WHITE CARD — 5 PACKS"
    graspable: true
    movable: true
  # ------------------------------------------------------------
  # library staff office 2.13 (x 25.5-30.5, y 10.5-18)
  - name: desk_1
    category: desk
    shape: {type: composite, parts: [{type: box, size: [1.4, 0.7, 0.04], offset: [0.0, 0.0, 0.68]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.645, -0.295, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [-0.645, 0.295, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.645, -0.295, 0.0]}, {type: box, size: [0.05, 0.05, 0.68], offset: [0.645, 0.295, 0.0]}]}
    pose: {x: 27.8, y: 17.4}
    color: white
    appearance: "white office desk"
    supports: true
  - name: office_chair_2
    category: "office chair"
    shape: {type: composite, parts: [{type: cylinder, radius: 0.3, height: 0.05}, {type: cylinder, radius: 0.03, height: 0.45, offset: [0.0, 0.0, 0.05]}, {type: box, size: [0.5, 0.5, 0.08], offset: [0.0, 0.0, 0.45]}, {type: box, size: [0.06, 0.46, 0.5], offset: [-0.22, 0.0, 0.53]}]}
    pose: {x: 27.8, y: 16.6, yaw_deg: 90}
    color: black
    appearance: "black swivel office chair"
  - name: monitor_1
    category: monitor
    shape: {type: composite, parts: [{type: box, size: [0.2, 0.15, 0.02]}, {type: box, size: [0.04, 0.03, 0.15], offset: [0.0, 0.0, 0.02]}, {type: box, size: [0.55, 0.03, 0.33], offset: [0.0, 0.0, 0.15]}]}
    pose: {x: 27.8, y: 17.6}
    on: desk_1
    color: black
    appearance: "black computer monitor"
  - name: mug_1
    category: mug
    shape: {type: cylinder, radius: 0.045, height: 0.1}
    pose: {x: 28.3, y: 17.3}
    on: desk_1
    color: white
    appearance: "white ceramic mug"
    details: "printed text: SHH! LIBRARIAN AT WORK"
    graspable: true
    movable: true
  - name: filing_cabinet_1
    category: "filing cabinet"
    shape: {type: box, size: [0.5, 0.6, 1.3]}
    pose: {x: 30.05, y: 12.0}
    color: grey
    appearance: "grey metal filing cabinet"
    details: "drawer labels read: INVOICES · LOANS 2024 · STAFF ROTA"
  # ------------------------------------------------------------
  # stairwell (x 30.5-36, y 10.5-18): stairs and lift
  - name: staircase_1
    category: staircase
    shape: {type: composite, parts: [{type: box, size: [1.4, 0.3, 0.17], offset: [0.0, -1.2, 0.0]}, {type: box, size: [1.4, 0.3, 0.34], offset: [0.0, -0.9, 0.0]}, {type: box, size: [1.4, 0.3, 0.51], offset: [0.0, -0.6, 0.0]}, {type: box, size: [1.4, 0.3, 0.68], offset: [0.0, -0.3, 0.0]}, {type: box, size: [1.4, 0.3, 0.85]}, {type: box, size: [1.4, 0.3, 1.02], offset: [0.0, 0.3, 0.0]}, {type: box, size: [1.4, 0.3, 1.19], offset: [0.0, 0.6, 0.0]}, {type: box, size: [1.4, 0.3, 1.36], offset: [0.0, 0.9, 0.0]}, {type: box, size: [1.4, 1.2, 1.36], offset: [0.0, 1.65, 0.0]}, {type: box, size: [0.04, 2.4, 0.9], offset: [-0.72, -0.15, 1.0], color: silver}]}
    pose: {x: 34.6, y: 14.0}
    color: darkgrey
    appearance: "concrete staircase with a metal handrail"
    details: "sign on the first step reads: LEVEL 3 ↑ · LEVEL 0 EXIT ↓"
  - name: lift_1
    category: lift
    shape: {type: box, size: [1.1, 0.05, 2.1]}
    pose: {x: 31.6, y: 17.87}
    color: silver
    appearance: "stainless steel lift doors"
    details: "sign beside it reads: LIFT — LEVELS 0 TO 4; IN A FIRE USE THE STAIRS"
  - name: evacuation_chair_1
    category: "evacuation chair"
    shape: {type: box, size: [0.3, 0.5, 1.1]}
    pose: {x: 30.8, y: 16.0}
    color: gold
    appearance: "folded yellow evacuation chair"
    details: "label reads: EVAC CHAIR — TRAINED STAFF ONLY"
