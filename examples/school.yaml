name: school
description: >
  A secondary school wing (20 x 12 m): a corridor along the south with lockers, a notice
  board and a bin; a classroom to the north-west with student desks, a teacher's desk, a
  whiteboard, bookshelves and a projector cart; and a science prep room to the north-east
  with lab benches, a fume cupboard, a chemical shelf, a sink, a first-aid box and a fire
  extinguisher. Both rooms open onto the corridor and onto each other.
bounds: [0, 0, 20, 12]
surfaces: {floor: grey vinyl floor, wall: cream painted wall}
walls:
  - {from: [0, 0], to: [20, 0]}
  - {from: [20, 0], to: [20, 12]}
  - {from: [20, 12], to: [0, 12]}
  - {from: [0, 12], to: [0, 0]}
  # corridor wall (y = 3): classroom door x 4..5.4, prep-room door x 14..15.4
  - {from: [0, 3], to: [4, 3]}
  - {from: [5.4, 3], to: [14, 3]}
  - {from: [15.4, 3], to: [20, 3]}
  # classroom | prep room (x = 11): connecting door y 7..8.4
  - {from: [11, 3], to: [11, 7]}
  - {from: [11, 8.4], to: [11, 12]}
areas:
  - {name: corridor, rect: [0, 0, 20, 3]}
  - {name: classroom, rect: [0, 3, 11, 12]}
  - {name: prep_room, rect: [11, 3, 20, 12], color: "#e4e8ec"}
robot_start: {x: 2.0, y: 1.5, yaw_deg: 0}
objects:
  # ================================================================ corridor
  - name: locker_1
    category: locker
    shape: {type: box, size: [0.5, 0.45, 1.8]}
    pose: {x: 7.0, y: 0.35}
    color: "#2f5f9f"
    appearance: tall blue metal school locker
    details: "a name tag reads: J. OKAFOR 10B"
  - name: locker_2
    category: locker
    shape: {type: box, size: [0.5, 0.45, 1.8]}
    pose: {x: 7.75, y: 0.35}
    color: "#2f5f9f"
    appearance: tall blue metal school locker
    details: "a name tag reads: S. LINDQVIST 10B"
  - name: notice_board_1
    category: notice board
    shape: {type: box, size: [1.2, 0.04, 0.9]}
    pose: {x: 11.5, y: 0.1, z: 1.1}
    color: "#b5835a"
    appearance: cork notice board with papers pinned to it
    details: "the headline poster reads: SCIENCE FAIR — FRIDAY, HALL"
  - name: bin_1
    category: bin
    shape: {type: cylinder, radius: 0.25, height: 0.7}
    pose: {x: 18.5, y: 0.45}
    color: darkgreen
    appearance: green plastic rubbish bin
  # ================================================================ classroom
  - name: whiteboard_1
    category: whiteboard
    shape: {type: box, size: [2.4, 0.04, 1.2]}
    pose: {x: 5.0, y: 11.89, z: 0.9}
    color: white
    appearance: white wall-mounted whiteboard
    details: "written in the corner: HOMEWORK DUE THURSDAY"
  - name: teacher_desk_1
    category: desk
    shape:
      type: composite
      parts:
        - {type: box, size: [1.6, 0.8, 0.05], offset: [0, 0, 0.72]}
        - {type: box, size: [0.4, 0.75, 0.72], offset: [-0.6, 0, 0]}
        - {type: box, size: [0.05, 0.75, 0.72], offset: [0.775, 0, 0]}
    pose: {x: 5.0, y: 10.4}
    color: "#8b6a45"
    appearance: large wooden teacher's desk with drawers
    supports: true
  - name: stapler_1
    category: stapler
    shape: {type: box, size: [0.05, 0.17, 0.06]}
    pose: {x: 4.4, y: 10.25}
    on: teacher_desk_1
    color: black
    appearance: black office stapler
    graspable: true
    movable: true
  - name: calculator_1
    category: calculator
    shape: {type: box, size: [0.09, 0.16, 0.02]}
    pose: {x: 4.75, y: 10.25}
    on: teacher_desk_1
    color: "#303030"
    appearance: dark grey scientific calculator
    details: "printed on it: CASIO fx-83GT"
    graspable: true
    movable: true
  - name: remote_1
    category: remote control
    shape: {type: box, size: [0.05, 0.17, 0.025]}
    pose: {x: 4.4, y: 10.6}
    on: teacher_desk_1
    color: black
    appearance: black remote control
    details: "printed on it: EPSON PROJECTOR"
    graspable: true
    movable: true
  - name: marker_1
    category: marker
    shape: {type: box, size: [0.02, 0.14, 0.02]}
    pose: {x: 5.2, y: 10.25}
    on: teacher_desk_1
    color: black
    appearance: black marker pen
    details: "label on the barrel reads: PERMANENT MARKER — NOT FOR WHITEBOARDS"
    graspable: true
    movable: true
  - name: marker_2
    category: marker
    shape: {type: box, size: [0.02, 0.14, 0.02]}
    pose: {x: 5.5, y: 10.25}
    on: teacher_desk_1
    color: black
    appearance: black marker pen
    details: "label on the barrel reads: DRY WIPE — WHITEBOARD MARKER"
    graspable: true
    movable: true
  - name: projector_cart_1
    category: projector cart
    shape:
      type: composite
      parts:
        - {type: box, size: [0.6, 0.5, 0.04], offset: [0, 0, 0.8]}
        - {type: box, size: [0.6, 0.5, 0.04], offset: [0, 0, 0.15]}
        - {type: box, size: [0.04, 0.04, 0.8], offset: [-0.28, -0.23, 0]}
        - {type: box, size: [0.04, 0.04, 0.8], offset: [0.28, -0.23, 0]}
        - {type: box, size: [0.04, 0.04, 0.8], offset: [-0.28, 0.23, 0]}
        - {type: box, size: [0.04, 0.04, 0.8], offset: [0.28, 0.23, 0]}
    pose: {x: 9.3, y: 9.8}
    color: "#606870"
    appearance: grey metal projector cart on wheels
    supports: true
  - name: projector_1
    category: projector
    shape: {type: box, size: [0.3, 0.25, 0.1]}
    pose: {x: 9.3, y: 9.8}
    on: projector_cart_1
    color: white
    appearance: white video projector
    graspable: true
    movable: true
  - &student_desk
    name: desk_1
    category: desk
    shape:
      type: composite
      parts:
        - {type: box, size: [1.2, 0.6, 0.04], offset: [0, 0, 0.72]}
        - {type: box, size: [0.04, 0.04, 0.72], offset: [-0.56, -0.26, 0]}
        - {type: box, size: [0.04, 0.04, 0.72], offset: [0.56, -0.26, 0]}
        - {type: box, size: [0.04, 0.04, 0.72], offset: [-0.56, 0.26, 0]}
        - {type: box, size: [0.04, 0.04, 0.72], offset: [0.56, 0.26, 0]}
    pose: {x: 3.0, y: 5.5}
    color: "#c8a878"
    appearance: light wooden student desk
    supports: true
  - {<<: *student_desk, name: desk_2, pose: {x: 7.0, y: 5.5}}
  - {<<: *student_desk, name: desk_3, pose: {x: 3.0, y: 8.0}}
  - {<<: *student_desk, name: desk_4, pose: {x: 7.0, y: 8.0}}
  - &student_chair
    name: chair_1
    category: chair
    shape:
      type: composite
      parts:
        - {type: box, size: [0.45, 0.45, 0.04], offset: [0, 0, 0.45]}
        - {type: box, size: [0.45, 0.04, 0.4], offset: [0, -0.205, 0.49]}
        - {type: box, size: [0.04, 0.04, 0.45], offset: [-0.2, -0.2, 0]}
        - {type: box, size: [0.04, 0.04, 0.45], offset: [0.2, -0.2, 0]}
        - {type: box, size: [0.04, 0.04, 0.45], offset: [-0.2, 0.2, 0]}
        - {type: box, size: [0.04, 0.04, 0.45], offset: [0.2, 0.2, 0]}
    pose: {x: 3.0, y: 4.75}
    color: "#2060a0"
    appearance: blue plastic school chair
    movable: true
  - {<<: *student_chair, name: chair_2, pose: {x: 7.0, y: 4.75}}
  - {<<: *student_chair, name: chair_3, pose: {x: 3.0, y: 7.25}}
  - {<<: *student_chair, name: chair_4, pose: {x: 7.0, y: 7.25}}
  - &bookshelf
    name: bookshelf_1
    category: bookshelf
    shape:
      type: composite
      parts:
        - {type: box, size: [0.35, 1.6, 0.03], offset: [0, 0, 0.05]}
        - {type: box, size: [0.35, 1.6, 0.03], offset: [0, 0, 0.6]}
        - {type: box, size: [0.35, 1.6, 0.03], offset: [0, 0, 1.15]}
        - {type: box, size: [0.35, 1.6, 0.03], offset: [0, 0, 1.7]}
        - {type: box, size: [0.35, 0.03, 1.8], offset: [0, -0.8, 0]}
        - {type: box, size: [0.35, 0.03, 1.8], offset: [0, 0.8, 0]}
        - {type: box, size: [0.02, 1.6, 1.8], offset: [-0.165, 0, 0]}
    pose: {x: 0.3, y: 6.5}
    color: "#9b7b4f"
    appearance: wooden bookshelf filled with books
    supports: true
  - {<<: *bookshelf, name: bookshelf_2, pose: {x: 0.3, y: 9.5}}
  # ================================================================ science prep room
  - name: sink_1
    category: sink
    shape:
      type: composite
      parts:
        - {type: box, size: [1.0, 0.6, 0.85]}
        - {type: box, size: [1.0, 0.6, 0.05], offset: [0, 0, 0.85], color: silver}
        - {type: box, size: [0.04, 0.04, 0.3], offset: [0, 0.25, 0.9], color: silver}
    pose: {x: 12.4, y: 11.55}
    color: white
    appearance: stainless steel sink with a tap on a white cabinet
  - name: lab_bench_1
    category: lab bench
    shape:
      type: composite
      parts:
        - {type: box, size: [3.0, 0.75, 0.86]}
        - {type: box, size: [3.0, 0.8, 0.04], offset: [0, 0, 0.86], color: "#202020"}
    pose: {x: 15.5, y: 11.45}
    color: "#d0d4d8"
    appearance: laboratory bench with a black worktop
    supports: true
  - name: kettle_1
    category: kettle
    shape: {type: cylinder, radius: 0.09, height: 0.24}
    pose: {x: 14.4, y: 11.4}
    on: lab_bench_1
    color: white
    appearance: white electric kettle
    graspable: true
    movable: true
  - &beaker
    name: beaker_1
    category: beaker
    shape: {type: cylinder, radius: 0.04, height: 0.11}
    pose: {x: 15.4, y: 11.4}
    on: lab_bench_1
    color: "#d8eef4"
    appearance: clear glass beaker
    details: "white printed graduations up to 250 ml"
    graspable: true
    movable: true
  - {<<: *beaker, name: beaker_2, pose: {x: 15.8, y: 11.4},
     details: "white printed graduations up to 250 ml; a blue residue at the bottom"}
  - name: lab_bench_2
    category: lab bench
    shape:
      type: composite
      parts:
        - {type: box, size: [2.4, 0.85, 0.86]}
        - {type: box, size: [2.4, 0.9, 0.04], offset: [0, 0, 0.86], color: "#202020"}
    pose: {x: 15.5, y: 6.8}
    color: "#d0d4d8"
    appearance: laboratory bench with a black worktop
    supports: true
  - name: balance_1
    category: weighing scale
    shape: {type: box, size: [0.25, 0.3, 0.1]}
    pose: {x: 14.9, y: 6.8}
    on: lab_bench_2
    color: "#e0e0e0"
    appearance: white digital weighing scale
    details: "printed on the display: 0.00 g — max 200 g, d = 0.01 g"
    graspable: true
    movable: true
  - name: dust_cover_1
    category: dust cover
    shape: {type: box, size: [0.4, 0.45, 0.2]}
    pose: {x: 14.9, y: 6.8}
    on: lab_bench_2
    color: "#7a8a9a"
    appearance: grey plastic dust cover draped over something
    graspable: true
    movable: true
    covers: balance_1
  - name: bunsen_burner_1
    category: bunsen burner
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.05, height: 0.02}
        - {type: cylinder, radius: 0.012, height: 0.14, offset: [0, 0, 0.02]}
    pose: {x: 16.2, y: 6.8}
    on: lab_bench_2
    color: "#505050"
    appearance: metal bunsen burner
    graspable: true
    movable: true
  - name: fume_cupboard_1
    category: fume cupboard
    shape:
      type: composite
      parts:
        - {type: box, size: [0.8, 1.2, 0.9]}
        - {type: box, size: [0.8, 1.2, 1.0], offset: [0, 0, 0.9], color: "#c8dce4"}
    pose: {x: 19.5, y: 8.0}
    color: white
    appearance: white fume cupboard with a glass front sash
  - name: chemical_shelf_1
    category: shelving unit
    shape:
      type: composite
      parts:
        - {type: box, size: [2.0, 0.5, 0.03], offset: [0, 0, 0.4]}
        - {type: box, size: [2.0, 0.5, 0.03], offset: [0, 0, 1.0]}
        - {type: box, size: [2.0, 0.5, 0.03], offset: [0, 0, 1.6]}
        - {type: box, size: [0.04, 0.5, 1.9], offset: [-1.0, 0, 0]}
        - {type: box, size: [0.04, 0.5, 1.9], offset: [1.0, 0, 0]}
    pose: {x: 17.5, y: 3.45}
    color: grey
    appearance: grey steel shelving unit
    supports: true
  - &bottle
    name: bottle_1
    category: bottle
    shape: {type: cylinder, radius: 0.045, height: 0.2}
    pose: {x: 17.05, y: 3.45, z: 1.03}
    on: chemical_shelf_1
    color: "#6b3a1a"
    appearance: brown glass reagent bottle
    details: "label reads: HYDROCHLORIC ACID 1 M — IRRITANT"
    graspable: true
    movable: true
  - {<<: *bottle, name: bottle_2, pose: {x: 17.65, y: 3.45, z: 1.03},
     details: "label reads: SODIUM HYDROXIDE 1 M — CORROSIVE"}
  - {<<: *bottle, name: bottle_3, pose: {x: 18.25, y: 3.45, z: 1.03},
     details: "label reads: ETHANOL — HIGHLY FLAMMABLE"}
  - &jar
    name: jar_1
    category: jar
    shape: {type: cylinder, radius: 0.06, height: 0.14}
    pose: {x: 16.75, y: 3.45, z: 0.43}
    on: chemical_shelf_1
    color: white
    appearance: white plastic jar with a screw lid
    details: "label reads: COPPER(II) SULFATE PENTAHYDRATE — HARMFUL"
    graspable: true
    movable: true
  - {<<: *jar, name: jar_2, pose: {x: 17.35, y: 3.45, z: 0.43},
     details: "label reads: SODIUM HYDROGENCARBONATE (BICARBONATE OF SODA) — for neutralising acid spills"}
  - {<<: *jar, name: jar_3, pose: {x: 17.95, y: 3.45, z: 0.43},
     details: "label reads: CITRIC ACID — IRRITANT"}
  - name: first_aid_box_1
    category: first aid box
    shape: {type: box, size: [0.4, 0.12, 0.3]}
    pose: {x: 18.6, y: 11.86, z: 1.3}
    color: "#1e8a3c"
    appearance: green first aid box with a white cross
    details: "label reads: FIRST AID — EYE WASH INSIDE"
  - name: fire_extinguisher_1
    category: fire extinguisher
    shape: {type: cylinder, radius: 0.09, height: 0.6}
    pose: {x: 11.4, y: 4.0}
    color: red
    appearance: red fire extinguisher
    details: "label reads: CO2 — FOR ELECTRICAL FIRES"
