name: field
description: An open 70 x 20 m field; a silo stands far off, beyond the depth camera's range, and a bench near the start.
outdoor: true
bounds: [0, 0, 70, 20]
surfaces: {floor: mown grass, wall: brick wall}
areas:
  - {name: meadow, rect: [0, 0, 40, 20], appearance: mown grass lawn}
  - {name: farm_yard, rect: [40, 0, 70, 20], appearance: concrete yard, color: silver}
robot_start: {x: 2.0, y: 10.0, yaw_deg: 0}
objects:
  - name: silo_1
    category: silo
    shape: {type: cylinder, radius: 2.0, height: 9.0}
    pose: {x: 60.0, y: 10.0}
    color: silver
    appearance: grey steel grain silo
  - name: bench_1
    category: bench
    shape: {type: box, size: [1.6, 0.5, 0.5]}
    pose: {x: 5.0, y: 12.0}
    color: brown
    appearance: wooden park bench
