name: garage
description: A two-bay garage workshop (16 x 10 m) with a storeroom at the back.
bounds: [0, 0, 16, 10]
surfaces: {floor: oil-stained grey concrete floor, wall: pale yellow painted brick wall}
walls:
  - {from: [0, 0], to: [16, 0]}
  - {from: [16, 0], to: [16, 10]}
  - {from: [16, 10], to: [0, 10]}
  - {from: [0, 10], to: [0, 0]}
  # storeroom along the back (y 7..10), door gap at x 7..8.5
  - {from: [0, 7], to: [7, 7]}
  - {from: [8.5, 7], to: [16, 7]}
areas:
  - {name: workshop, rect: [0, 0, 16, 7]}
  - {name: storeroom, rect: [0, 7, 16, 10]}
robot_start: {x: 8.0, y: 1.5, yaw_deg: 90}
objects:
  # ---------------------------------------------------------------- bay 1: a car
  - name: car_1
    category: car
    shape:
      type: composite
      parts:
        - {type: box, size: [4.2, 1.8, 0.8], offset: [0, 0, 0.3]}
        - {type: box, size: [2.2, 1.6, 0.6], offset: [-0.2, 0, 1.1]}
    pose: {x: 3.5, y: 3.5}
    color: "#8a1c1c"
    appearance: dark red hatchback car
    details: "a licence plate reads: GR-4471"
  - name: jack_1
    category: jack
    shape: {type: box, size: [0.7, 0.3, 0.2]}
    pose: {x: 6.2, y: 2.4}
    color: red
    appearance: red hydraulic floor jack
    graspable: true
    movable: true
  # ---------------------------------------------------------------- bay 2: workbench wall
  - name: workbench_1
    category: workbench
    shape:
      type: composite
      parts:
        - {type: box, size: [2.4, 0.7, 0.06], offset: [0, 0, 0.9]}
        - {type: box, size: [2.3, 0.6, 0.05], offset: [0, 0, 0.2]}
        - {type: box, size: [0.06, 0.06, 0.9], offset: [-1.15, -0.3, 0]}
        - {type: box, size: [0.06, 0.06, 0.9], offset: [1.15, -0.3, 0]}
        - {type: box, size: [0.06, 0.06, 0.9], offset: [-1.15, 0.3, 0]}
        - {type: box, size: [0.06, 0.06, 0.9], offset: [1.15, 0.3, 0]}
    pose: {x: 12.0, y: 0.5}
    color: "#9b7b4f"
    appearance: heavy wooden workbench
    supports: true
  - name: toolbox_1
    category: toolbox
    shape: {type: box, size: [0.5, 0.25, 0.25]}
    pose: {x: 11.3, y: 0.5}
    on: workbench_1
    color: red
    appearance: red metal toolbox
    details: "a sticker reads: METRIC SOCKETS"
    graspable: true
    movable: true
  - name: toolbox_2
    category: toolbox
    shape: {type: box, size: [0.5, 0.25, 0.25]}
    pose: {x: 11.85, y: 0.5}
    on: workbench_1
    color: red
    appearance: red metal toolbox
    details: "a sticker reads: IMPERIAL SOCKETS"
    graspable: true
    movable: true
  - name: drill_1
    category: drill
    shape: {type: box, size: [0.22, 0.08, 0.2]}
    pose: {x: 12.6, y: 0.55}
    on: workbench_1
    color: yellow
    appearance: yellow cordless drill
    graspable: true
    movable: true
  - name: tape_measure_1
    category: tape measure
    shape: {type: cylinder, radius: 0.04, height: 0.05}
    pose: {x: 13.0, y: 0.45}
    on: workbench_1
    color: yellow
    appearance: small yellow tape measure
    graspable: true
    movable: true
  - name: vice_1
    category: vice
    shape: {type: box, size: [0.2, 0.2, 0.18]}
    pose: {x: 13.1, y: 0.65}
    on: workbench_1
    color: "#3b5b8c"
    appearance: blue cast-iron bench vice
  - name: clock_1
    category: clock
    shape: {type: box, size: [0.36, 0.04, 0.36]}
    pose: {x: 12.0, y: 0.1, z: 1.9}
    color: white
    appearance: round white wall clock
    details: the hands show ten past four
  - name: compressor_1
    category: air compressor
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.25, height: 0.6, offset: [0, 0, 0.1]}
        - {type: box, size: [0.3, 0.3, 0.25], offset: [0, 0, 0.7]}
    pose: {x: 15.3, y: 1.0}
    color: "#c03030"
    appearance: red air compressor with a pressure gauge
  - name: tire_1
    category: tire
    shape: {type: cylinder, radius: 0.33, height: 0.22}
    pose: {x: 15.3, y: 3.0}
    color: black
    appearance: black rubber car tire lying flat
    graspable: true
    movable: true
    supports: true
  - name: tire_2
    category: tire
    shape: {type: cylinder, radius: 0.33, height: 0.22}
    pose: {x: 15.3, y: 3.0, z: 0.22}
    on: tire_1
    color: black
    appearance: black rubber car tire lying flat
    graspable: true
    movable: true
  - name: bucket_1
    category: bucket
    shape: {type: cylinder, radius: 0.15, height: 0.3}
    pose: {x: 10.0, y: 5.2}
    color: orange
    appearance: orange plastic bucket
    graspable: true
    movable: true
  - name: broom_1
    category: broom
    shape: {type: box, size: [0.05, 0.05, 1.3]}
    pose: {x: 0.3, y: 6.6}
    color: "#c8a060"
    appearance: broom with a wooden handle leaning on the wall
  - name: bin_1
    category: bin
    shape: {type: cylinder, radius: 0.25, height: 0.7}
    pose: {x: 0.4, y: 0.4}
    color: darkgreen
    appearance: green metal trash bin
  # ---------------------------------------------------------------- storeroom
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
    pose: {x: 2.5, y: 9.6}
    color: grey
    appearance: grey steel shelving unit
    supports: true
  - name: paint_can_1
    category: paint can
    shape: {type: cylinder, radius: 0.09, height: 0.2}
    pose: {x: 2.0, y: 9.6, z: 1.03}
    color: white
    appearance: white metal paint can
    details: "a label reads: EXTERIOR GLOSS — FOREST GREEN"
    graspable: true
    movable: true
  - name: paint_can_2
    category: paint can
    shape: {type: cylinder, radius: 0.09, height: 0.2}
    pose: {x: 2.4, y: 9.6, z: 1.03}
    color: white
    appearance: white metal paint can
    details: "a label reads: INTERIOR MATT — OFF WHITE"
    graspable: true
    movable: true
  - name: helmet_1
    category: helmet
    shape: {type: box, size: [0.25, 0.3, 0.2]}
    pose: {x: 3.2, y: 9.6, z: 0.43}
    color: yellow
    appearance: yellow hard hat
    graspable: true
    movable: true
  - name: box_1
    category: box
    shape: {type: box, size: [0.6, 0.4, 0.4]}
    pose: {x: 6.0, y: 9.5}
    color: "#b08a5a"
    appearance: cardboard box
    details: "marker on the side reads: XMAS LIGHTS"
    graspable: true
    movable: true
    supports: true
  - name: box_2
    category: box
    shape: {type: box, size: [0.6, 0.4, 0.4]}
    pose: {x: 6.0, y: 9.5, z: 0.4}
    on: box_1
    color: "#b08a5a"
    appearance: cardboard box
    details: "marker on the side reads: WINTER TYRES BOLTS"
    graspable: true
    movable: true
  - name: bicycle_1
    category: bicycle
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.33, height: 0.04, offset: [-0.5, 0, 0.33]}
        - {type: cylinder, radius: 0.33, height: 0.04, offset: [0.5, 0, 0.33]}
        - {type: box, size: [1.0, 0.05, 0.05], offset: [0, 0, 0.6]}
        - {type: box, size: [0.05, 0.05, 0.5], offset: [0, 0, 0.4]}
    pose: {x: 11.0, y: 9.2}
    color: "#2f6fb0"
    appearance: blue bicycle
  - name: ladder_1
    category: ladder
    shape: {type: box, size: [0.5, 0.1, 2.0]}
    pose: {x: 14.5, y: 9.8}
    color: silver
    appearance: aluminium step ladder leaning on the wall
  - name: sack_1
    category: sack
    shape: {type: box, size: [0.5, 0.35, 0.25]}
    pose: {x: 9.5, y: 7.7}
    color: "#d8c8a0"
    appearance: white sack of cement
    details: "printed text: PORTLAND CEMENT 25 KG"
    graspable: true
    movable: true
  - name: tarp_1
    category: tarp
    shape: {type: box, size: [0.9, 0.7, 0.6]}
    pose: {x: 13.0, y: 8.3}
    color: "#2a4f8a"
    appearance: blue plastic tarp draped over something
    graspable: true
    movable: true
    covers: mower_1
  - name: mower_1
    category: lawn mower
    shape: {type: box, size: [0.8, 0.6, 0.5]}
    pose: {x: 13.0, y: 8.3}
    color: green
    appearance: green petrol lawn mower
