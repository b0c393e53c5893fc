name: tiny
description: A 6 x 4 m room with two barrels, one under a tarp, and a table.
bounds: [0, 0, 6, 4]
surfaces: {floor: grey concrete floor, wall: white painted wall}
walls:
  - {from: [0, 0], to: [6, 0]}
  - {from: [6, 0], to: [6, 4]}
  - {from: [6, 4], to: [0, 4]}
  - {from: [0, 4], to: [0, 0]}
areas:
  - {name: room, rect: [0, 0, 6, 4]}
robot_start: {x: 1.0, y: 2.0, yaw_deg: 0}
objects:
  - name: barrel_1
    category: barrel
    shape: {type: cylinder, radius: 0.3, height: 0.9}
    pose: {x: 4.5, y: 1.0}
    color: blue
    appearance: blue plastic barrel
    details: "label reads: CONTENTS: TAP WATER"
  - name: barrel_2
    category: barrel
    shape: {type: cylinder, radius: 0.3, height: 0.9}
    pose: {x: 4.5, y: 3.0}
    color: blue
    appearance: blue plastic barrel
    details: "label reads: DANGER: CORROSIVE ACID"
  - name: tarp_1
    category: tarp
    shape: {type: box, size: [0.8, 0.8, 1.0]}
    pose: {x: 4.5, y: 3.0}
    color: olive
    appearance: green canvas tarp draped over something
    graspable: true
    movable: true
    covers: barrel_2
  - name: table_1
    category: table
    shape:
      type: composite
      parts:
        - {type: box, size: [1.2, 0.6, 0.05], offset: [0, 0, 0.7]}
        - {type: box, size: [0.05, 0.05, 0.7], offset: [-0.55, -0.25, 0]}
        - {type: box, size: [0.05, 0.05, 0.7], offset: [0.55, -0.25, 0]}
        - {type: box, size: [0.05, 0.05, 0.7], offset: [-0.55, 0.25, 0]}
        - {type: box, size: [0.05, 0.05, 0.7], offset: [0.55, 0.25, 0]}
    pose: {x: 2.5, y: 0.6}
    color: brown
    appearance: wooden table
    supports: true
  - name: mug_1
    category: mug
    shape: {type: cylinder, radius: 0.05, height: 0.1}
    pose: {x: 2.5, y: 0.6}
    on: table_1
    color: red
    appearance: red ceramic mug
    details: "printed text: WORLD'S BEST ROBOTICIST"
    graspable: true
    movable: true
