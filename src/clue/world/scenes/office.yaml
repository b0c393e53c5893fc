# One floor of an office building (~250 m²): ten rooms off a 2 m corridor that runs
# the length of the floor. Doors are 1.4 m gaps in the corridor walls.
#
#   y=10 +--------+---------+------------+---------+--------+
#        | lobby  | off_103 | meeting_b  | copy    | storage|
#   y=6  +        +--   ----+--   -------+--   ----+--   --+
#        |                 corridor                          |
#   y=4  +---   --+----   --+---    -----+---   ---+---   --+
#        | off_101| off_102 | kitchen    | meeting_a| mail   |
#   y=0  +--------+---------+------------+---------+--------+
#        x=0      5         10           15        20       25
name: office
description: >-
  One floor of an office building, about 250 m²: a lobby with a reception desk, three
  offices, a kitchen, two meeting rooms, a copy room, a mail room and a storage room,
  all off a long corridor. A notice on an easel in the lobby is hidden under a cloth.
bounds: [0, 0, 25, 10]
surfaces:
  floor: grey carpet
  wall: beige painted wall
  floor_color: "#8c8f96"
  wall_color: "#e9e1cf"
walls:
  # perimeter
  - {from: [0, 0], to: [25, 0]}
  - {from: [25, 0], to: [25, 10]}
  - {from: [25, 10], to: [0, 10]}
  - {from: [0, 10], to: [0, 0]}
  # corridor, south side (doors at x 3.0-4.4, 8.0-9.4, 11-13, 17.0-18.4, 22.0-23.4)
  - {from: [0, 4], to: [3.0, 4]}
  - {from: [4.4, 4], to: [8.0, 4]}
  - {from: [9.4, 4], to: [11.0, 4]}
  - {from: [13.0, 4], to: [17.0, 4]}
  - {from: [18.4, 4], to: [22.0, 4]}
  - {from: [23.4, 4], to: [25, 4]}
  # corridor, north side (lobby open x 1-5; doors at 8.0-9.4, 12.0-13.4, 18.0-19.4, 22.5-23.9)
  - {from: [0, 6], to: [1.0, 6]}
  - {from: [5.0, 6], to: [8.0, 6]}
  - {from: [9.4, 6], to: [12.0, 6]}
  - {from: [13.4, 6], to: [18.0, 6]}
  - {from: [19.4, 6], to: [22.5, 6]}
  - {from: [23.9, 6], to: [25, 6]}
  # room dividers, south
  - {from: [5, 0], to: [5, 4]}
  - {from: [10, 0], to: [10, 4]}
  - {from: [15, 0], to: [15, 4]}
  - {from: [20, 0], to: [20, 4]}
  # room dividers, north
  - {from: [6, 6], to: [6, 10]}
  - {from: [11, 6], to: [11, 10]}
  - {from: [17, 6], to: [17, 10]}
  - {from: [21, 6], to: [21, 10]}
areas:
  - {name: corridor, rect: [0, 4, 25, 6], appearance: grey carpet, color: "#8c8f96"}
  - {name: office_101, rect: [0, 0, 5, 4], appearance: blue carpet, color: "#6f7fa0"}
  - {name: office_102, rect: [5, 0, 10, 4], appearance: blue carpet, color: "#6f7fa0"}
  - {name: kitchen, rect: [10, 0, 15, 4], appearance: white tiled floor, color: "#dcdcd6"}
  - {name: meeting_room_a, rect: [15, 0, 20, 4], appearance: dark green carpet,
     color: "#4f6b58"}
  - {name: mail_room, rect: [20, 0, 25, 4], appearance: grey linoleum floor, color: "#a9a9a3"}
  - {name: lobby, rect: [0, 6, 6, 10], appearance: light wooden floor, color: "#c8a878"}
  - {name: office_103, rect: [6, 6, 11, 10], appearance: blue carpet, color: "#6f7fa0"}
  - {name: meeting_room_b, rect: [11, 6, 17, 10], appearance: dark green carpet,
     color: "#4f6b58"}
  - {name: copy_room, rect: [17, 6, 21, 10], appearance: grey linoleum floor, color: "#a9a9a3"}
  - {name: storage_room, rect: [21, 6, 25, 10], appearance: bare concrete floor,
     color: "#b4b0a8"}
robot_start: {x: 2.0, y: 5.0, yaw_deg: 0}

objects:
  # ------------------------------------------------------------------ office 101
  - name: desk_1
    category: desk
    shape: &desk
      type: composite
      parts:
        - {type: box, size: [1.4, 0.7, 0.04], offset: [0, 0, 0.72]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [-0.65, -0.3, 0]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [0.65, -0.3, 0]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [-0.65, 0.3, 0]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [0.65, 0.3, 0]}
    pose: {x: 1.5, y: 0.5}
    color: "#d9c8a9"
    appearance: light wooden desk
    supports: true
  - name: chair_1
    category: chair
    shape: &office_chair
      type: composite
      parts:
        - {type: cylinder, radius: 0.3, height: 0.08, color: black}
        - {type: cylinder, radius: 0.04, height: 0.37, offset: [0, 0, 0.08], color: grey}
        - {type: box, size: [0.5, 0.5, 0.08], offset: [0, 0, 0.45]}
        - {type: box, size: [0.45, 0.06, 0.5], offset: [0, 0.22, 0.53]}
    pose: {x: 1.5, y: 1.3}
    color: black
    appearance: black office chair
    details: a swivel office chair on five caster wheels
    movable: true
    supports: true
  - name: mug_1
    category: mug
    shape: &mug {type: cylinder, radius: 0.045, height: 0.1}
    pose: {x: 1.9, y: 0.5}
    on: desk_1
    color: white
    appearance: white ceramic mug
    details: "printed text: I LOVE MONDAYS"
    graspable: true
    movable: true
  - name: pen_cup_1
    category: cup
    shape: {type: cylinder, radius: 0.04, height: 0.11}
    pose: {x: 1.1, y: 0.6}
    on: desk_1
    color: white
    appearance: white ceramic cup holding pens
    details: a pen holder with three ballpoint pens and a pair of scissors; no handle
    graspable: true
    movable: true
  - name: bookshelf_1
    category: bookshelf
    shape: &bookshelf {type: box, size: [0.4, 1.2, 1.8]}
    pose: {x: 0.3, y: 2.5}
    color: brown
    appearance: wooden bookshelf
    details: binders labelled 2019 to 2024 and a row of paperbacks
  - name: plant_1
    category: plant
    shape: &plant
      type: composite
      parts:
        - {type: cylinder, radius: 0.2, height: 0.4, color: "#8b4a2b"}
        - {type: cylinder, radius: 0.3, height: 0.7, offset: [0, 0, 0.4]}
    pose: {x: 4.5, y: 0.5}
    color: darkgreen
    appearance: potted plant
    details: a rubber plant in a terracotta pot

  # ------------------------------------------------------------------ office 102
  - name: desk_2
    category: desk
    shape: *desk
    pose: {x: 6.5, y: 0.5}
    color: "#d9c8a9"
    appearance: light wooden desk
    supports: true
  - name: monitor_1
    category: monitor
    shape: {type: box, size: [0.55, 0.18, 0.4]}
    pose: {x: 6.5, y: 0.35}
    on: desk_2
    color: black
    appearance: black computer monitor
    details: a 24-inch monitor showing a screensaver
  - name: chair_2
    category: chair
    shape: *office_chair
    pose: {x: 6.5, y: 1.3}
    color: black
    appearance: black office chair
    details: a swivel office chair on five caster wheels
    movable: true
    supports: true
  - name: filing_cabinet_1
    category: cabinet
    shape: {type: box, size: [0.5, 0.6, 1.3]}
    pose: {x: 9.6, y: 0.4}
    color: grey
    appearance: grey metal filing cabinet
    details: four drawers labelled A-F, G-M, N-S, T-Z

  # ------------------------------------------------------------------ kitchen
  - name: counter_1
    category: counter
    shape: {type: box, size: [3.5, 0.6, 0.9]}
    pose: {x: 12.25, y: 0.4}
    color: "#eeeeea"
    appearance: white kitchen counter
    supports: true
  - name: coffee_machine_1
    category: coffee machine
    shape: {type: box, size: [0.3, 0.35, 0.4]}
    pose: {x: 11.0, y: 0.4}
    on: counter_1
    color: black
    appearance: black coffee machine
    details: an espresso machine; a note on it reads "DESCALE ME"
  - name: mug_2
    category: mug
    shape: *mug
    pose: {x: 12.2, y: 0.5}
    on: counter_1
    color: white
    appearance: white ceramic mug
    details: a plain white mug with no writing; small chip on the rim
    graspable: true
    movable: true
  - name: microwave_1
    category: microwave
    shape: {type: box, size: [0.5, 0.4, 0.3]}
    pose: {x: 13.4, y: 0.4}
    on: counter_1
    color: silver
    appearance: silver microwave
  - name: fridge_1
    category: fridge
    shape: {type: box, size: [0.7, 0.7, 1.8]}
    pose: {x: 14.55, y: 1.6}
    color: white
    appearance: white refrigerator
    details: "a note on the door reads: LABEL YOUR FOOD"
  - name: kitchen_table_1
    category: table
    shape:
      type: composite
      parts:
        - {type: box, size: [1.2, 0.8, 0.04], offset: [0, 0, 0.72]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [-0.55, -0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [0.55, -0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [-0.55, 0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [0.55, 0.35, 0]}
    pose: {x: 12.3, y: 2.4}
    color: white
    appearance: small white table
    supports: true
  - name: bin_1
    category: bin
    shape: {type: cylinder, radius: 0.2, height: 0.65}
    pose: {x: 10.4, y: 3.5}
    color: grey
    appearance: grey trash bin
    details: a pedal bin with a sign reading "LANDFILL"
  - name: sign_3
    category: sign
    shape: {type: box, size: [0.9, 0.03, 0.6]}
    pose: {x: 13.8, y: 3.9, z: 1.2}
    color: "#b08a5a"
    appearance: cork notice board with papers pinned to it
    details: "a notice reads: FRIDGE CLEAN-OUT EVERY FRIDAY AT 5 PM"

  # ------------------------------------------------------------------ meeting room A
  - name: meeting_table_1
    category: table
    shape: &meeting_table
      type: composite
      parts:
        - {type: box, size: [2.4, 1.1, 0.05], offset: [0, 0, 0.72]}
        - {type: box, size: [0.4, 0.4, 0.72], offset: [-0.7, 0, 0]}
        - {type: box, size: [0.4, 0.4, 0.72], offset: [0.7, 0, 0]}
    pose: {x: 17.5, y: 1.6}
    color: "#6b4a2f"
    appearance: long dark wooden table
    supports: true
  - name: chair_4
    category: chair
    shape: *office_chair
    pose: {x: 16.7, y: 2.7}
    color: black
    appearance: black office chair
    details: a swivel office chair on five caster wheels
    movable: true
    supports: true
  - name: chair_5
    category: chair
    shape: *office_chair
    pose: {x: 18.4, y: 2.7}
    color: black
    appearance: black office chair
    details: a swivel office chair on five caster wheels
    movable: true
    supports: true
  - name: whiteboard_1
    category: whiteboard
    shape: {type: box, size: [1.8, 0.03, 1.2]}
    pose: {x: 17.5, y: 0.11, z: 0.9}
    color: white
    appearance: white wall-mounted whiteboard
    details: "written in marker: Q3 ROADMAP — SHIP THE DEMO"

  # ------------------------------------------------------------------ mail room
  - name: mail_shelf_1
    category: shelf
    shape: {type: box, size: [2.0, 0.4, 1.6]}
    pose: {x: 22.5, y: 0.3}
    color: brown
    appearance: wooden pigeonhole shelf
    details: rows of mail slots, each labelled with a name
  - name: hand_truck_1
    category: hand truck
    shape:
      type: composite
      parts:
        - {type: box, size: [0.45, 0.25, 0.02], offset: [0, -0.05, 0]}
        - {type: box, size: [0.04, 0.04, 1.2], offset: [-0.2, 0.1, 0]}
        - {type: box, size: [0.04, 0.04, 1.2], offset: [0.2, 0.1, 0]}
        - {type: box, size: [0.44, 0.04, 0.04], offset: [0, 0.1, 1.16]}
        - {type: cylinder, radius: 0.12, height: 0.08, offset: [-0.27, 0.12, 0], color: black}
        - {type: cylinder, radius: 0.12, height: 0.08, offset: [0.27, 0.12, 0], color: black}
    pose: {x: 20.7, y: 2.2}
    color: red
    appearance: red metal hand truck
    details: >-
      a two-wheeled hand truck with a steel nose plate for sliding under boxes; sticker
      reads "MAX LOAD 250 kg"
    movable: true
  - name: packing_box_1
    category: box
    shape: {type: box, size: [0.6, 0.6, 0.6]}
    pose: {x: 24.3, y: 3.3}
    color: tan
    appearance: cardboard box
    details: "label reads: OUTGOING MAIL — PICKUP 4 PM"
    movable: true

  # ------------------------------------------------------------------ lobby
  - name: reception_desk_1
    category: desk
    shape: {type: box, size: [2.6, 0.7, 1.05]}
    pose: {x: 3.0, y: 8.6}
    color: "#5a3b26"
    appearance: dark wooden reception desk
    supports: true
  - name: chair_3
    category: chair
    shape: *office_chair
    pose: {x: 3.0, y: 9.45, yaw_deg: 180}
    color: black
    appearance: black office chair
    details: a swivel office chair on five caster wheels
    movable: true
    supports: true
  - name: sofa_1
    category: sofa
    shape:
      type: composite
      parts:
        - {type: box, size: [0.9, 2.0, 0.45]}
        - {type: box, size: [0.2, 2.0, 0.4], offset: [-0.35, 0, 0.45]}
    pose: {x: 0.55, y: 7.5}
    color: "#3c5a7a"
    appearance: blue fabric sofa
    supports: true
  - name: plant_2
    category: plant
    shape: *plant
    pose: {x: 5.5, y: 9.5}
    color: darkgreen
    appearance: potted plant
    details: a tall fern in a terracotta pot
  - name: sign_2
    category: sign
    shape:
      type: composite
      parts:
        - {type: box, size: [0.04, 0.04, 1.5], offset: [-0.25, -0.15, 0], color: brown}
        - {type: box, size: [0.04, 0.04, 1.5], offset: [0.25, -0.15, 0], color: brown}
        - {type: box, size: [0.04, 0.04, 1.4], offset: [0, 0.18, 0], color: brown}
        - {type: box, size: [0.6, 0.03, 0.8], offset: [0, -0.1, 0.6]}
    pose: {x: 5.2, y: 7.0, yaw_deg: 90}
    color: white
    appearance: white poster board on an easel
    details: >-
      the poster reads: TODAY 2 PM — LAB SAFETY TRAINING IN MEETING ROOM B.
      ATTENDANCE REQUIRED.
  - name: cover_1
    category: cloth
    shape: {type: box, size: [0.55, 0.7, 1.6]}
    pose: {x: 5.2, y: 7.0}
    color: grey
    appearance: grey cloth draped over something tall and flat
    details: a grey dust sheet hanging over a flat rectangular shape on legs
    graspable: true
    movable: true
    covers: sign_2

  # ------------------------------------------------------------------ corridor
  - name: sign_1
    category: sign
    shape:
      type: composite
      parts:
        - {type: box, size: [0.55, 0.05, 0.65], offset: [0, -0.12, 0]}
        - {type: box, size: [0.55, 0.05, 0.65], offset: [0, 0.12, 0]}
    pose: {x: 10.5, y: 5.65}
    color: yellow
    appearance: yellow plastic A-frame sign
    details: "reads: CAUTION — WET FLOOR"
    movable: true
  - name: water_cooler_1
    category: water cooler
    shape: {type: box, size: [0.35, 0.35, 1.25]}
    pose: {x: 16.0, y: 5.7}
    color: white
    appearance: white water cooler
    details: a water cooler with a half-empty blue bottle on top
  - name: bin_2
    category: bin
    shape: {type: cylinder, radius: 0.2, height: 0.65}
    pose: {x: 24.6, y: 5.5}
    color: blue
    appearance: blue recycling bin
    details: "label reads: PAPER ONLY"

  # ------------------------------------------------------------------ office 103
  - name: desk_3
    category: desk
    shape: *desk
    pose: {x: 8.5, y: 9.5}
    color: "#d9c8a9"
    appearance: light wooden desk
    supports: true
  - name: chair_6
    category: chair
    shape: *office_chair
    pose: {x: 8.3, y: 8.7, yaw_deg: 180}
    color: black
    appearance: black office chair
    details: a swivel office chair on five caster wheels
    movable: true
    supports: true
  - name: mug_3
    category: mug
    shape: *mug
    pose: {x: 9.0, y: 9.3}
    on: desk_3
    color: white
    appearance: white ceramic mug
    details: "the name DANA is printed on the side in blue letters"
    graspable: true
    movable: true
  - name: bookshelf_2
    category: bookshelf
    shape: *bookshelf
    pose: {x: 10.6, y: 8.0}
    color: brown
    appearance: wooden bookshelf
    details: robotics textbooks and a framed photo of a robot

  # ------------------------------------------------------------------ meeting room B
  - name: meeting_table_2
    category: table
    shape: *meeting_table
    pose: {x: 14.0, y: 8.3}
    color: "#6b4a2f"
    appearance: long dark wooden table
    supports: true
  - name: chair_7
    category: chair
    shape: *office_chair
    pose: {x: 13.3, y: 7.2, yaw_deg: 180}
    color: black
    appearance: black office chair
    details: a swivel office chair on five caster wheels
    movable: true
    supports: true
  - name: chair_8
    category: chair
    shape: *office_chair
    pose: {x: 14.7, y: 7.2, yaw_deg: 180}
    color: black
    appearance: black office chair
    details: a swivel office chair on five caster wheels
    movable: true
    supports: true
  - name: mug_4
    category: mug
    shape: *mug
    pose: {x: 13.5, y: 8.2}
    on: meeting_table_2
    color: white
    appearance: white ceramic mug
    details: "printed logo: ACME ROBOTICS"
    graspable: true
    movable: true
  - name: tv_1
    category: television
    shape: {type: box, size: [1.2, 0.05, 0.7]}
    pose: {x: 14.0, y: 9.89, z: 1.2}
    color: black
    appearance: black flat-screen television
    details: the screen is off

  # ------------------------------------------------------------------ copy room
  - name: printer_1
    category: printer
    shape: &printer {type: box, size: [0.6, 0.6, 1.1]}
    pose: {x: 17.6, y: 9.5}
    color: lightgrey
    appearance: large grey office printer
    details: "label reads: COLOR LASERJET — 3RD FLOOR"
  - name: printer_2
    category: printer
    shape: *printer
    pose: {x: 18.7, y: 9.5}
    color: lightgrey
    appearance: large grey office printer
    details: "label reads: BLACK AND WHITE ONLY. A note taped on: OUT OF TONER"
  - name: paper_box_1
    category: box
    shape: &paper_box {type: box, size: [0.45, 0.3, 0.28]}
    pose: {x: 20.4, y: 7.0, yaw_deg: 90}
    color: "#e6dcc3"
    appearance: cardboard box
    details: "printed: COPY PAPER — 5 REAMS — 12.5 kg"
    graspable: true
    movable: true
  - name: paper_box_2
    category: box
    shape: *paper_box
    pose: {x: 20.4, y: 7.7, yaw_deg: 90}
    color: "#e6dcc3"
    appearance: cardboard box
    details: "printed: COPY PAPER — 5 REAMS — 12.5 kg"
    graspable: true
    movable: true
  - name: paper_box_3
    category: box
    shape: *paper_box
    pose: {x: 20.4, y: 8.4, yaw_deg: 90}
    color: "#e6dcc3"
    appearance: cardboard box
    details: "printed: COPY PAPER — 5 REAMS — 12.5 kg"
    graspable: true
    movable: true

  # ------------------------------------------------------------------ storage room
  - name: trolley_1
    category: trolley
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.06, height: 0.1, offset: [-0.42, -0.24, 0], color: black}
        - {type: cylinder, radius: 0.06, height: 0.1, offset: [0.42, -0.24, 0], color: black}
        - {type: cylinder, radius: 0.06, height: 0.1, offset: [-0.42, 0.24, 0], color: black}
        - {type: cylinder, radius: 0.06, height: 0.1, offset: [0.42, 0.24, 0], color: black}
        - {type: box, size: [1.0, 0.6, 0.04], offset: [0, 0, 0.1]}
        - {type: box, size: [0.03, 0.03, 0.8], offset: [-0.48, -0.27, 0.14]}
        - {type: box, size: [0.03, 0.03, 0.8], offset: [-0.48, 0.27, 0.14]}
        - {type: box, size: [0.03, 0.57, 0.03], offset: [-0.48, 0, 0.92]}
    pose: {x: 22.3, y: 9.35}
    color: blue
    appearance: blue platform trolley
    details: >-
      a flatbed platform trolley with a steel deck, a folding handle and four caster
      wheels; sticker reads "MAX LOAD 300 kg"
    movable: true
    supports: true
  - name: shelving_1
    category: shelf
    shape: {type: box, size: [0.5, 2.0, 2.0]}
    pose: {x: 24.6, y: 8.0}
    color: silver
    appearance: tall metal shelving unit
    details: shelves of toner cartridges and spare keyboards
    supports: true
  - name: packing_box_2
    category: box
    shape: {type: box, size: [0.6, 0.5, 0.5]}
    pose: {x: 23.4, y: 9.5}
    color: tan
    appearance: cardboard box
    details: an empty cardboard box, flattened lid
    movable: true
