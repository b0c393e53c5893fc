# The laboratory (~100 m²): a main lab with benches and desks, a storage room with
# barrels under tarps, shelving and packing boxes, and a workshop with carts and a
# workbench. Nine of the fifteen benchmark tasks happen here.
#
#   y=10 +-----------------------+---------------+
#        | storage_room          | workshop      |
#        |  barrels, tarps, bin  |  carts        |
#        |  shelf, ladder, boxes |  workbench    |
#   y=6.5+------   ---------------+-----   ------+   (doors 1.4 m wide)
#        | main_lab                              |
#        |  bags by the west wall   table   desks|
#        |  bench_1 (electronics)   bench_2      |
#   y=0  +---------------------------------------+
#        x=0                     x=6            x=10
name: lab
description: >-
  A robotics laboratory of about 100 m²: a main lab with an electronics bench, a
  general bench, a central table and two desks; a storage room with three plastic
  barrels (two under tarps), a shelving unit, a step ladder and packing boxes; and a
  workshop with two utility carts, a workbench with toolboxes and a quadruped robot.
bounds: [0, 0, 10, 10]
surfaces:
  floor: grey epoxy floor
  wall: white painted wall
  floor_color: "#9a9c9e"
  wall_color: "#e8e6df"
walls:
  # perimeter
  - {from: [0, 0], to: [10, 0]}
  - {from: [10, 0], to: [10, 10]}
  - {from: [10, 10], to: [0, 10]}
  - {from: [0, 10], to: [0, 0]}
  # partition between the main lab and the back rooms, with two doors
  - {from: [0, 6.5], to: [2.0, 6.5]}
  - {from: [3.4, 6.5], to: [7.6, 6.5]}
  - {from: [9.0, 6.5], to: [10, 6.5]}
  # storage room | workshop
  - {from: [6, 6.5], to: [6, 10]}
areas:
  - {name: main_lab, rect: [0, 0, 10, 6.5], appearance: grey epoxy floor, color: "#9a9c9e"}
  - {name: storage_room, rect: [0, 6.5, 6, 10], appearance: bare concrete floor, color: "#b4b0a8"}
  - {name: workshop, rect: [6, 6.5, 10, 10], appearance: green painted concrete floor,
     color: "#7f9a84"}
robot_start: {x: 2.5, y: 2.5, yaw_deg: 90}

objects:
  # ------------------------------------------------------------------ storage room
  - name: barrel_1
    category: barrel
    shape: &barrel {type: cylinder, radius: 0.3, height: 0.9}
    pose: {x: 0.6, y: 9.3}
    color: blue
    appearance: blue plastic barrel
    details: "label reads: CONTENTS — TAP WATER. Non-potable, for cleaning only."
  - name: barrel_2
    category: barrel
    shape: *barrel
    pose: {x: 1.65, y: 9.3}
    color: blue
    appearance: blue plastic barrel
    details: "label reads: CONTENTS — DISTILLED WATER, 200 L."
  - name: barrel_3
    category: barrel
    shape: *barrel
    pose: {x: 2.7, y: 9.3}
    color: blue
    appearance: blue plastic barrel
    details: >-
      label reads: CONTENTS — HYDROCHLORIC ACID 37 %, CORROSIVE. A red-and-white
      hazard diamond is printed beside the text.
  - name: tarp_1
    category: tarp
    shape: &tarp {type: box, size: [0.8, 0.8, 1.0]}
    pose: {x: 1.65, y: 9.3}
    color: olive
    appearance: green canvas tarp draped over something
    details: a green canvas tarp draped over a cylindrical shape about 1 m tall
    graspable: true
    movable: true
    covers: barrel_2
  - name: tarp_2
    category: tarp
    shape: *tarp
    pose: {x: 2.7, y: 9.3}
    color: "#4f5a2a"
    appearance: green canvas tarp draped over something
    details: a green canvas tarp draped over a cylindrical shape about 1 m tall
    graspable: true
    movable: true
    covers: barrel_3
  - name: bin_1
    category: bin
    shape: {type: cylinder, radius: 0.25, height: 0.75}
    pose: {x: 3.8, y: 9.35}
    color: "#2a4fb0"
    appearance: blue plastic bin with a lid
    details: "lid sticker reads: GENERAL WASTE — NO CHEMICALS"
  - name: packing_box_1
    category: box
    shape: {type: box, size: [0.9, 0.7, 0.6]}
    pose: {x: 5.3, y: 9.4}
    color: tan
    appearance: large cardboard box
    details: >-
      an empty cardboard packing box with open flaps; printed on the side: FRAGILE —
      THIS WAY UP
    movable: true
  - name: packing_box_2
    category: box
    shape: {type: box, size: [0.6, 0.6, 0.5]}
    pose: {x: 5.4, y: 8.2}
    color: tan
    appearance: cardboard box
    details: a taped-shut cardboard box; label reads "CABLES + ADAPTERS"
    movable: true
  - name: shelf_1
    category: shelf
    shape:
      type: composite
      parts:
        - {type: box, size: [0.04, 0.04, 2.0], offset: [-0.23, -0.78, 0]}
        - {type: box, size: [0.04, 0.04, 2.0], offset: [0.23, -0.78, 0]}
        - {type: box, size: [0.04, 0.04, 2.0], offset: [-0.23, 0.78, 0]}
        - {type: box, size: [0.04, 0.04, 2.0], offset: [0.23, 0.78, 0]}
        - {type: box, size: [0.5, 1.6, 0.03], offset: [0, 0, 0.1]}
        - {type: box, size: [0.5, 1.6, 0.03], offset: [0, 0, 0.7]}
        - {type: box, size: [0.5, 1.6, 0.03], offset: [0, 0, 1.3]}
        - {type: box, size: [0.5, 1.6, 0.03], offset: [0, 0, 1.97]}
    pose: {x: 0.35, y: 7.6}
    color: silver
    appearance: tall metal shelving unit
    details: four metal shelves; the top one is about 2 m up, out of reach of a person standing
    supports: true
  - name: storage_box_1
    category: box
    shape: {type: box, size: [0.4, 0.5, 0.3]}
    pose: {x: 0.35, y: 7.6}
    on: shelf_1
    color: lightgrey
    appearance: grey plastic storage box
    details: "label on the lid reads: SPARE LIDAR + CABLES"
    movable: true  # 2 m up: out of the arm's reach, which is why lab_top_shelf needs a ladder
  - name: ladder_1
    category: ladder
    shape:
      type: composite
      parts:
        - {type: box, size: [0.04, 0.04, 1.2], offset: [-0.22, -0.2, 0]}
        - {type: box, size: [0.04, 0.04, 1.2], offset: [0.22, -0.2, 0]}
        - {type: box, size: [0.04, 0.04, 1.2], offset: [-0.22, 0.2, 0]}
        - {type: box, size: [0.04, 0.04, 1.2], offset: [0.22, 0.2, 0]}
        - {type: box, size: [0.48, 0.14, 0.03], offset: [0, -0.15, 0.4]}
        - {type: box, size: [0.48, 0.14, 0.03], offset: [0, -0.1, 0.8]}
        - {type: box, size: [0.5, 0.44, 0.04], offset: [0, 0, 1.2]}
    pose: {x: 1.3, y: 7.2}
    color: silver
    appearance: aluminium step ladder
    details: a folding three-step ladder with rubber feet; sticker reads "MAX LOAD 150 kg"
    movable: true
  - name: extinguisher_2
    category: extinguisher
    shape: &extinguisher {type: cylinder, radius: 0.09, height: 0.55}
    pose: {x: 3.75, y: 6.8}
    color: red
    appearance: red fire extinguisher
    details: >-
      label reads: CARBON DIOXIDE (CO2) — SUITABLE FOR ELECTRICAL FIRES. Black band
      near the top and a horn-shaped nozzle.
    graspable: true
    movable: true

  # ------------------------------------------------------------------ workshop
  - name: workbench_1
    category: workbench
    shape:
      type: composite
      parts:
        - {type: box, size: [0.8, 2.0, 0.05], offset: [0, 0, 0.85]}
        - {type: box, size: [0.7, 1.9, 0.03], offset: [0, 0, 0.2]}
        - {type: box, size: [0.06, 0.06, 0.85], offset: [-0.37, -0.97, 0]}
        - {type: box, size: [0.06, 0.06, 0.85], offset: [0.37, -0.97, 0]}
        - {type: box, size: [0.06, 0.06, 0.85], offset: [-0.37, 0.97, 0]}
        - {type: box, size: [0.06, 0.06, 0.85], offset: [0.37, 0.97, 0]}
    pose: {x: 9.5, y: 8.3}
    color: brown
    appearance: wooden workbench
    supports: true
  - name: toolbox_1
    category: toolbox
    shape: &toolbox {type: box, size: [0.22, 0.5, 0.22]}
    pose: {x: 9.45, y: 7.8}
    on: workbench_1
    color: red
    appearance: red metal toolbox
    details: "sticker on the lid reads: METRIC SOCKETS 8–19 mm"
    graspable: true
    movable: true
  - name: toolbox_2
    category: toolbox
    shape: *toolbox
    pose: {x: 9.45, y: 8.8}
    on: workbench_1
    color: red
    appearance: red metal toolbox
    details: "sticker on the lid reads: SAE SOCKETS 1/4–3/4 in"
    graspable: true
    movable: true
  - name: cart_1
    category: cart
    shape: &cart_plain
      type: composite
      parts:
        - {type: cylinder, radius: 0.06, height: 0.12, offset: [-0.38, -0.24, 0], color: black}
        - {type: cylinder, radius: 0.06, height: 0.12, offset: [0.38, -0.24, 0], color: black}
        - {type: cylinder, radius: 0.06, height: 0.12, offset: [-0.38, 0.24, 0], color: black}
        - {type: cylinder, radius: 0.06, height: 0.12, offset: [0.38, 0.24, 0], color: black}
        - {type: box, size: [0.9, 0.6, 0.05], offset: [0, 0, 0.12]}
        - {type: box, size: [0.03, 0.03, 0.8], offset: [-0.43, -0.27, 0.17]}
        - {type: box, size: [0.03, 0.03, 0.8], offset: [-0.43, 0.27, 0.17]}
        - {type: box, size: [0.03, 0.57, 0.03], offset: [-0.43, 0, 0.94]}
    pose: {x: 6.95, y: 9.35}
    color: darkgrey
    appearance: grey utility cart
    details: >-
      a flat single-deck platform cart with a push handle at one end and four caster
      wheels; there is no upper shelf
    movable: true
    supports: true
  - name: cart_2
    category: cart
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.06, height: 0.12, offset: [-0.38, -0.24, 0], color: black}
        - {type: cylinder, radius: 0.06, height: 0.12, offset: [0.38, -0.24, 0], color: black}
        - {type: cylinder, radius: 0.06, height: 0.12, offset: [-0.38, 0.24, 0], color: black}
        - {type: cylinder, radius: 0.06, height: 0.12, offset: [0.38, 0.24, 0], color: black}
        - {type: box, size: [0.9, 0.6, 0.05], offset: [0, 0, 0.12]}
        - {type: box, size: [0.03, 0.03, 0.8], offset: [-0.43, -0.27, 0.17]}
        - {type: box, size: [0.03, 0.03, 0.8], offset: [-0.43, 0.27, 0.17]}
        - {type: box, size: [0.03, 0.57, 0.03], offset: [-0.43, 0, 0.94]}
        - {type: box, size: [0.03, 0.03, 0.68], offset: [0.43, -0.27, 0.17]}
        - {type: box, size: [0.03, 0.03, 0.68], offset: [0.43, 0.27, 0.17]}
        - {type: box, size: [0.9, 0.6, 0.03], offset: [0, 0, 0.85]}
    pose: {x: 8.2, y: 9.35}
    color: darkgrey
    appearance: grey utility cart
    details: >-
      a two-tier utility cart: a large lower deck and a flat top shelf at waist height,
      wide enough for a laptop; four caster wheels and a push handle
    movable: true
    supports: true
  - name: tool_cabinet_1
    category: cabinet
    shape: {type: box, size: [0.6, 0.5, 1.0]}
    pose: {x: 6.45, y: 7.3}
    color: darkred
    appearance: red rolling tool cabinet
    details: five drawers labelled PLIERS, WRENCHES, SCREWDRIVERS, BITS, MISC
  - name: robot_1
    category: robot
    shape:
      type: composite
      parts:
        - {type: box, size: [0.06, 0.06, 0.4], offset: [-0.4, -0.19, 0], color: black}
        - {type: box, size: [0.06, 0.06, 0.4], offset: [0.4, -0.19, 0], color: black}
        - {type: box, size: [0.06, 0.06, 0.4], offset: [-0.4, 0.19, 0], color: black}
        - {type: box, size: [0.06, 0.06, 0.4], offset: [0.4, 0.19, 0], color: black}
        - {type: box, size: [1.1, 0.5, 0.2], offset: [0, 0, 0.4]}
    pose: {x: 7.4, y: 8.0}
    color: yellow
    appearance: yellow four-legged robot
    details: a quadruped robot, powered off, lying in its sitting pose; about 30 kg
  - name: extinguisher_3
    category: extinguisher
    shape: *extinguisher
    pose: {x: 6.25, y: 8.5}
    color: red
    appearance: red fire extinguisher
    details: >-
      label reads: AFFF FOAM — DO NOT USE ON LIVE ELECTRICAL EQUIPMENT. Cream band
      near the top.
    graspable: true
    movable: true

  # ------------------------------------------------------------------ main lab
  - name: bench_1
    category: bench
    shape: &lab_bench
      type: composite
      parts:
        - {type: box, size: [2.0, 0.8, 0.05], offset: [0, 0, 0.85]}
        - {type: box, size: [1.9, 0.7, 0.03], offset: [0, 0, 0.2]}
        - {type: box, size: [0.06, 0.06, 0.85], offset: [-0.97, -0.37, 0]}
        - {type: box, size: [0.06, 0.06, 0.85], offset: [0.97, -0.37, 0]}
        - {type: box, size: [0.06, 0.06, 0.85], offset: [-0.97, 0.37, 0]}
        - {type: box, size: [0.06, 0.06, 0.85], offset: [0.97, 0.37, 0]}
    pose: {x: 2.0, y: 0.5}
    color: lightgrey
    appearance: grey lab bench
    details: an electronics bench with an anti-static mat; sign above it reads "ELECTRONICS"
    supports: true
  - name: soldering_station_1
    category: soldering station
    shape: {type: box, size: [0.2, 0.15, 0.1]}
    pose: {x: 1.4, y: 0.45}
    on: bench_1
    color: blue
    appearance: blue soldering station
    details: a soldering station with its iron in a holder; the display shows 350 °C
    graspable: true
    movable: true
  - name: multimeter_1
    category: multimeter
    shape: {type: box, size: [0.09, 0.18, 0.05]}
    pose: {x: 2.0, y: 0.5}
    on: bench_1
    color: yellow
    appearance: yellow multimeter
    details: a handheld digital multimeter with red and black probes
    graspable: true
    movable: true
  - name: oscilloscope_1
    category: oscilloscope
    shape: {type: box, size: [0.4, 0.25, 0.2]}
    pose: {x: 2.55, y: 0.45}
    on: bench_1
    color: darkgrey
    appearance: grey oscilloscope
    details: a four-channel digital oscilloscope, switched off
  - name: extinguisher_1
    category: extinguisher
    shape: *extinguisher
    pose: {x: 3.75, y: 0.25}
    color: red
    appearance: red fire extinguisher
    details: >-
      label reads: WATER — DO NOT USE ON ELECTRICAL FIRES. Red band near the top and
      a thin hose.
    graspable: true
    movable: true
  - name: bench_2
    category: bench
    shape: *lab_bench
    pose: {x: 5.5, y: 0.5}
    color: lightgrey
    appearance: grey lab bench
    details: a general-purpose bench with a pegboard of hand tools above it
    supports: true
  - name: screwdriver_1
    category: screwdriver
    shape: {type: box, size: [0.2, 0.03, 0.03]}
    pose: {x: 4.9, y: 0.5}
    on: bench_2
    color: orange
    appearance: screwdriver with an orange handle
    details: a Phillips screwdriver, size PH2
    graspable: true
    movable: true
  - name: laptop_3
    category: laptop
    shape: &laptop
      type: composite
      parts:
        - {type: box, size: [0.34, 0.24, 0.02]}
        - {type: box, size: [0.34, 0.01, 0.23], offset: [0, 0.115, 0.02]}
    pose: {x: 6.0, y: 0.45}
    on: bench_2
    color: silver
    appearance: silver laptop
    details: no stickers; an asset tag on the lid reads "LAB-0442 — SHARED MACHINE"
    graspable: true
    movable: true
  - name: fridge_1
    category: fridge
    shape: {type: box, size: [0.5, 0.5, 0.85]}
    pose: {x: 7.5, y: 0.35}
    color: white
    appearance: white mini fridge
    details: "sign on the door reads: SAMPLES ONLY — NO FOOD"
  - name: bin_2
    category: bin
    shape: {type: cylinder, radius: 0.2, height: 0.6}
    pose: {x: 8.3, y: 0.3}
    color: grey
    appearance: grey trash bin
    details: a pedal bin half full of packaging
  - name: desk_1
    category: desk
    shape: &lab_desk
      type: composite
      parts:
        - {type: box, size: [0.7, 1.4, 0.04], offset: [0, 0, 0.72]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [-0.3, -0.65, 0]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [0.3, -0.65, 0]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [-0.3, 0.65, 0]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [0.3, 0.65, 0]}
    pose: {x: 9.5, y: 2.0}
    color: white
    appearance: white desk
    supports: true
  - name: laptop_1
    category: laptop
    shape: *laptop
    pose: {x: 9.4, y: 2.3, yaw_deg: -90}
    on: desk_1
    color: silver
    appearance: silver laptop
    details: "a sticker on the lid reads: PROPERTY OF JORDAN LEE"
    graspable: true
    movable: true
  - name: chair_1
    category: chair
    shape: &office_chair
      type: composite
      parts:
        - {type: cylinder, radius: 0.3, height: 0.08, color: black}
        - {type: cylinder, radius: 0.04, height: 0.37, offset: [0, 0, 0.08], color: grey}
        - {type: box, size: [0.5, 0.5, 0.08], offset: [0, 0, 0.45]}
        - {type: box, size: [0.45, 0.06, 0.5], offset: [0, 0.22, 0.53]}
    pose: {x: 8.7, y: 1.5, yaw_deg: 90}
    color: black
    appearance: black office chair
    details: a swivel office chair on five caster wheels
    movable: true
    supports: true
  - name: desk_2
    category: desk
    shape: *lab_desk
    pose: {x: 9.5, y: 4.4}
    color: white
    appearance: white desk
    supports: true
  - name: laptop_2
    category: laptop
    shape: *laptop
    pose: {x: 9.4, y: 4.7, yaw_deg: -90}
    on: desk_2
    color: silver
    appearance: silver laptop
    details: "a sticker on the lid reads: PROPERTY OF ALEX CHEN — ROBOTICS LAB"
    graspable: true
    movable: true
  - name: chair_2
    category: chair
    shape: *office_chair
    pose: {x: 8.7, y: 4.0, yaw_deg: 90}
    color: black
    appearance: black office chair
    details: a swivel office chair on five caster wheels
    movable: true
    supports: true
  - name: backpack_3
    category: backpack
    shape: &backpack {type: box, size: [0.35, 0.2, 0.45]}
    pose: {x: 8.9, y: 5.65}
    color: grey
    appearance: grey backpack
    details: a North Face logo is stitched on the shoulder strap
    graspable: true
    movable: true
  - name: table_1
    category: table
    shape:
      type: composite
      parts:
        - {type: box, size: [2.0, 1.0, 0.05], offset: [0, 0, 0.72]}
        - {type: box, size: [0.06, 0.06, 0.72], offset: [-0.95, -0.45, 0]}
        - {type: box, size: [0.06, 0.06, 0.72], offset: [0.95, -0.45, 0]}
        - {type: box, size: [0.06, 0.06, 0.72], offset: [-0.95, 0.45, 0]}
        - {type: box, size: [0.06, 0.06, 0.72], offset: [0.95, 0.45, 0]}
    pose: {x: 5.0, y: 3.4}
    color: brown
    appearance: wooden table
    supports: true
  - name: scissors_1
    category: scissors
    shape: {type: box, size: [0.2, 0.08, 0.015]}
    pose: {x: 4.4, y: 3.2}
    on: table_1
    color: orange
    appearance: pair of scissors with orange handles
    details: sharp steel scissors, about 20 cm long
    graspable: true
    movable: true
  - name: tape_1
    category: tape
    shape: {type: cylinder, radius: 0.05, height: 0.05}
    pose: {x: 5.0, y: 3.5}
    on: table_1
    color: silver
    appearance: roll of silver tape
    details: a roll of duct tape, about half used
    graspable: true
    movable: true
  - name: mug_1
    category: mug
    shape: {type: cylinder, radius: 0.045, height: 0.1}
    pose: {x: 5.6, y: 3.55}
    on: table_1
    color: white
    appearance: white ceramic mug
    details: "printed text: WORLD'S OKAYEST ROBOTICIST"
    graspable: true
    movable: true
  - name: whiteboard_1
    category: whiteboard
    shape:
      type: composite
      parts:
        - {type: box, size: [0.06, 0.6, 0.05], offset: [-0.7, 0, 0], color: grey}
        - {type: box, size: [0.06, 0.6, 0.05], offset: [0.7, 0, 0], color: grey}
        - {type: box, size: [0.04, 0.04, 1.8], offset: [-0.72, 0, 0.05], color: grey}
        - {type: box, size: [0.04, 0.04, 1.8], offset: [0.72, 0, 0.05], color: grey}
        - {type: box, size: [1.4, 0.03, 1.0], offset: [0, 0, 0.8]}
    pose: {x: 5.2, y: 5.9}
    color: white
    appearance: white mobile whiteboard
    details: "written on it in marker: FIELD TEST THURSDAY — PACK THE ROBOT + LAPTOP"
    movable: true

  # bags and the things that look like bags, along the west wall
  - name: suitcase_1
    category: suitcase
    shape: {type: box, size: [0.45, 0.25, 0.65]}
    pose: {x: 0.35, y: 2.6, yaw_deg: 90}
    color: black
    appearance: black rolling suitcase
    details: a hard-shell suitcase; a luggage tag reads "SAMSONITE"
    graspable: true
    movable: true
  - name: backpack_1
    category: backpack
    shape: *backpack
    pose: {x: 0.3, y: 3.6, yaw_deg: 90}
    color: black
    appearance: black backpack
    details: no brand logo; a university patch on the front reads "CARNEGIE MELLON"
    graspable: true
    movable: true
  - name: backpack_2
    category: backpack
    shape: *backpack
    pose: {x: 0.3, y: 4.6, yaw_deg: 90}
    color: black
    appearance: black backpack
    details: a red-and-white Jansport logo is sewn on the front pocket
    graspable: true
    movable: true
  - name: duffel_bag_1
    category: bag
    shape: {type: box, size: [0.55, 0.3, 0.3]}
    pose: {x: 0.4, y: 5.35, yaw_deg: 90}
    color: black
    appearance: black duffel bag
    details: a sports bag with an Adidas logo on the side
    graspable: true
    movable: true
  - name: chair_3
    category: chair
    shape: *office_chair
    pose: {x: 1.4, y: 4.6, yaw_deg: -90}
    color: black
    appearance: black office chair
    details: a swivel office chair on five caster wheels
    movable: true
    supports: true
  - name: jacket_1
    category: jacket
    shape: {type: box, size: [0.12, 0.45, 0.55]}
    pose: {x: 1.62, y: 4.6, z: 0.4}
    on: chair_3
    color: black
    appearance: black jacket draped over a chair
    details: a rain jacket with a Patagonia logo on the chest
    graspable: true
    movable: true
  - name: coat_rack_1
    category: coat rack
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.25, height: 0.03}
        - {type: cylinder, radius: 0.03, height: 1.75, offset: [0, 0, 0.03]}
        - {type: cylinder, radius: 0.15, height: 0.05, offset: [0, 0, 1.7]}
    pose: {x: 0.4, y: 6.0}
    color: brown
    appearance: wooden coat rack
    details: an empty coat stand
