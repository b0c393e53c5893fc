# The outside of an office park (~1,000 m²): a parking lot, a lawn with trees and a
# picnic table, a sidewalk along the main building's façade, a loading dock beside a
# second building and a small paved plaza. Building façades are 6 m walls.
#
#   y=25 +---------------------------+------------------------+
#        | main building (no entry)  |  plaza                 |
#   y=20 +===========façade==========+                        |
#        | sidewalk                  |  path   ===façade======+ y=14
#   y=17.5                           |         | east building|
#        | lawn (trees, crates)      |         |              |
#   y=13 |                           | loading |              |
#        | parking lot               | dock    |              |
#   y=0  +---------------------------+---------+--------------+
#        x=0                        26         33            40
name: outdoor
description: >-
  The grounds of an office park, about 1,000 m²: a parking lot with cars and two white
  vans, a lawn with trees, benches, crates and a picnic table, a sidewalk in front of
  the main building, a loading dock with barrels and a dumpster, and a paved plaza.
outdoor: true
bounds: [0, 0, 40, 25]
grid_resolution: 0.2
surfaces:
  floor: concrete pavement
  wall: building facade
  floor_color: "#a7a59f"
  wall_color: "#b9826a"
walls:
  # main building, south and east façades (brick)
  - {from: [0, 20], to: [26, 20], thickness: 0.3, height: 6.0, color: "#a8644a"}
  - {from: [26, 20], to: [26, 25], thickness: 0.3, height: 6.0, color: "#a8644a"}
  # east building, west and north façades (concrete)
  - {from: [33, 0], to: [33, 14], thickness: 0.3, height: 6.0, color: "#c9c4b8"}
  - {from: [33, 14], to: [40, 14], thickness: 0.3, height: 6.0, color: "#c9c4b8"}
areas:
  - {name: parking_lot, rect: [0, 0, 26, 13], appearance: asphalt, color: "#3c3d40"}
  - {name: lawn, rect: [0, 13, 26, 17.5], appearance: grass, color: "#4f8a3a"}
  - {name: sidewalk, rect: [0, 17.5, 26, 20], appearance: concrete sidewalk, color: "#c4c1b9"}
  - {name: loading_dock, rect: [26, 0, 33, 10], appearance: stained concrete, color: "#8f8c86"}
  - {name: path, rect: [26, 10, 33, 14], appearance: brick paver path, color: "#9c6b55"}
  - {name: plaza, rect: [26, 14, 40, 25], appearance: paved plaza, color: "#b8b2a6"}
  - {name: main_building, rect: [0, 20, 26, 25], appearance: building interior, color: "#6e5a50"}
  - {name: east_building, rect: [33, 0, 40, 14], appearance: building interior,
     color: "#7d7a74"}
robot_start: {x: 13.0, y: 18.6, yaw_deg: -90}

objects:
  # ------------------------------------------------------------------ parking lot, north row
  - name: car_1
    category: car
    shape: &car
      type: composite
      parts:
        - {type: box, size: [0.22, 0.65, 0.55], offset: [-0.8, -1.4, 0], color: black}
        - {type: box, size: [0.22, 0.65, 0.55], offset: [0.8, -1.4, 0], color: black}
        - {type: box, size: [0.22, 0.65, 0.55], offset: [-0.8, 1.4, 0], color: black}
        - {type: box, size: [0.22, 0.65, 0.55], offset: [0.8, 1.4, 0], color: black}
        - {type: box, size: [1.8, 4.5, 0.75], offset: [0, 0, 0.25]}
        - {type: box, size: [1.6, 2.4, 0.5], offset: [0, -0.2, 1.0], color: "#2b3440"}
    pose: {x: 4.0, y: 10.3}
    color: red
    appearance: red sedan
    details: a four-door sedan; parking permit on the dashboard reads "P-1142"
  - name: car_2
    category: car
    shape: *car
    pose: {x: 7.0, y: 10.3}
    color: silver
    appearance: silver sedan
    details: a four-door sedan with a roof rack; no permit visible
  - name: van_1
    category: van
    shape: &van
      type: composite
      parts:
        - {type: box, size: [0.24, 0.7, 0.65], offset: [-0.85, -1.7, 0], color: black}
        - {type: box, size: [0.24, 0.7, 0.65], offset: [0.85, -1.7, 0], color: black}
        - {type: box, size: [0.24, 0.7, 0.65], offset: [-0.85, 1.7, 0], color: black}
        - {type: box, size: [0.24, 0.7, 0.65], offset: [0.85, 1.7, 0], color: black}
        - {type: box, size: [2.0, 5.2, 1.9], offset: [0, 0, 0.3]}
    pose: {x: 10.0, y: 10.3}
    color: white
    appearance: white van
    details: "lettering on the side reads: QUICKFIX PLUMBING & HEATING — 24 H SERVICE"
  - name: car_3
    category: car
    shape: *car
    pose: {x: 13.0, y: 10.3}
    color: navy
    appearance: dark blue sedan
    details: a hatchback with a child seat in the back
  - name: car_4
    category: car
    shape: *car
    pose: {x: 19.0, y: 10.3}
    color: white
    appearance: white sedan
    details: "a bumper sticker reads: I BRAKE FOR ROBOTS"
  # ------------------------------------------------------------------ parking lot, south row
  - name: car_5
    category: car
    shape: *car
    pose: {x: 4.0, y: 2.9}
    color: black
    appearance: black sedan
    details: a sedan with tinted windows
  - name: van_2
    category: van
    shape: *van
    pose: {x: 10.0, y: 2.9}
    color: white
    appearance: white van
    details: >-
      lettering on the side reads: ROBOTICS INSTITUTE — FIELD ROBOTICS LAB; the rear
      doors have a fold-down loading ramp
  - name: car_6
    category: car
    shape: *car
    pose: {x: 16.0, y: 2.9}
    color: grey
    appearance: grey sedan
    details: an electric hatchback; its charging port door is closed
  - name: pay_station_1
    category: pay station
    shape: &post_box {type: box, size: [0.35, 0.3, 1.5]}
    pose: {x: 1.2, y: 6.6}
    color: darkgrey
    appearance: grey metal post with a small screen
    details: "the screen reads: PAY FOR PARKING HERE — ZONE 4. Coin slot and card reader."
  - name: ev_charger_1
    category: charger
    shape: *post_box
    pose: {x: 22.0, y: 12.6}
    color: darkgrey
    appearance: grey metal post with a small screen
    details: >-
      a charging cable with a plug hangs from a hook on its side; label reads: EV
      CHARGING STATION — LEVEL 2, 7 kW. The screen shows AVAILABLE.
  - name: lamp_post_1
    category: lamp post
    shape: &lamp_post
      type: composite
      parts:
        - {type: cylinder, radius: 0.1, height: 5.0}
        - {type: box, size: [0.6, 0.3, 0.15], offset: [0, 0, 5.0]}
    pose: {x: 1.0, y: 13.2}
    color: darkgrey
    appearance: black lamp post
  - name: lamp_post_2
    category: lamp post
    shape: *lamp_post
    pose: {x: 16.0, y: 13.2}
    color: darkgrey
    appearance: black lamp post
  - name: lamp_post_3
    category: lamp post
    shape: *lamp_post
    pose: {x: 25.0, y: 6.6}
    color: darkgrey
    appearance: black lamp post
  - name: cone_1
    category: cone
    shape: &cone
      type: composite
      parts:
        - {type: box, size: [0.36, 0.36, 0.03], color: black}
        - {type: cylinder, radius: 0.15, height: 0.35, offset: [0, 0, 0.03]}
        - {type: cylinder, radius: 0.08, height: 0.3, offset: [0, 0, 0.38]}
    pose: {x: 22.0, y: 2.0}
    color: orange
    appearance: orange traffic cone
    graspable: true
    movable: true
  - name: cone_2
    category: cone
    shape: *cone
    pose: {x: 22.8, y: 2.0}
    color: orange
    appearance: orange traffic cone
    graspable: true
    movable: true

  # ------------------------------------------------------------------ lawn
  - name: tree_1
    category: tree
    shape: &tree
      type: composite
      parts:
        - {type: cylinder, radius: 0.2, height: 2.5, color: brown}
        - {type: cylinder, radius: 1.4, height: 2.5, offset: [0, 0, 2.5]}
    pose: {x: 3.0, y: 15.2}
    color: darkgreen
    appearance: tree
  - name: tree_2
    category: tree
    shape: *tree
    pose: {x: 9.0, y: 15.5}
    color: darkgreen
    appearance: tree
  - name: tree_3
    category: tree
    shape: *tree
    pose: {x: 17.0, y: 15.2}
    color: darkgreen
    appearance: tree
  - name: tree_4
    category: tree
    shape: *tree
    pose: {x: 23.5, y: 15.5}
    color: darkgreen
    appearance: tree
  - name: picnic_table_1
    category: picnic table
    shape:
      type: composite
      parts:
        - {type: box, size: [1.8, 0.8, 0.05], offset: [0, 0, 0.72]}
        - {type: box, size: [1.8, 0.3, 0.05], offset: [0, -0.65, 0.42]}
        - {type: box, size: [1.8, 0.3, 0.05], offset: [0, 0.65, 0.42]}
        - {type: box, size: [0.08, 1.6, 0.42], offset: [-0.75, 0, 0]}
        - {type: box, size: [0.08, 1.6, 0.42], offset: [0.75, 0, 0]}
    pose: {x: 20.0, y: 15.2}
    color: brown
    appearance: wooden picnic table
    supports: true
  - name: crate_1
    category: crate
    shape: &crate {type: box, size: [0.6, 0.45, 0.35]}
    pose: {x: 12.5, y: 14.3}
    color: black
    appearance: upside-down black plastic crate
    details: an upside-down plastic milk crate resting on something low and flat
    graspable: true
    movable: true
    covers: valve_box_1
  - name: valve_box_1
    category: valve box
    shape: &valve_box {type: box, size: [0.4, 0.3, 0.12]}
    pose: {x: 12.5, y: 14.3}
    color: "#2f6b3a"
    appearance: green plastic valve box
    details: >-
      the lid reads: IRRIGATION — MAIN SHUT-OFF VALVE. A lever valve is visible
      through a slot in the lid.
  - name: crate_2
    category: crate
    shape: *crate
    pose: {x: 6.0, y: 14.0}
    color: black
    appearance: upside-down black plastic crate
    details: an upside-down plastic milk crate; grass underneath, nothing else
    graspable: true
    movable: true
  - name: sprinkler_1
    category: sprinkler
    shape: {type: cylinder, radius: 0.05, height: 0.12}
    pose: {x: 14.5, y: 16.0}
    color: black
    appearance: small black sprinkler head
    details: a pop-up lawn sprinkler head, wet around the base

  # ------------------------------------------------------------------ sidewalk
  - name: bench_1
    category: bench
    shape: &park_bench
      type: composite
      parts:
        - {type: box, size: [1.6, 0.45, 0.05], offset: [0, 0, 0.42]}
        - {type: box, size: [1.6, 0.05, 0.4], offset: [0, 0.2, 0.47]}
        - {type: box, size: [0.06, 0.45, 0.42], offset: [-0.7, 0, 0], color: black}
        - {type: box, size: [0.06, 0.45, 0.42], offset: [0.7, 0, 0], color: black}
    pose: {x: 6.0, y: 19.3}
    color: brown
    appearance: wooden park bench
    supports: true
  - name: bench_2
    category: bench
    shape: *park_bench
    pose: {x: 17.0, y: 19.3}
    color: brown
    appearance: wooden park bench
    supports: true
  - name: bin_1
    category: bin
    shape: &outdoor_bin {type: cylinder, radius: 0.3, height: 1.0}
    pose: {x: 9.5, y: 19.4}
    color: darkgreen
    appearance: green outdoor bin
    details: "label reads: LANDFILL"
  - name: bin_2
    category: bin
    shape: *outdoor_bin
    pose: {x: 10.3, y: 19.4}
    color: blue
    appearance: blue outdoor bin
    details: "label reads: RECYCLING — CANS AND BOTTLES"
  - name: valve_box_2
    category: valve box
    shape: *valve_box
    pose: {x: 1.5, y: 19.5}
    color: "#2f6b3a"
    appearance: green plastic valve box
    details: "the lid reads: WATER METER — CITY WATER DEPT. DO NOT COVER."
  - name: planter_1
    category: planter
    shape: &planter {type: box, size: [1.2, 0.8, 0.6]}
    pose: {x: 3.5, y: 19.4}
    color: "#7a7066"
    appearance: concrete planter with flowers
  - name: planter_2
    category: planter
    shape: *planter
    pose: {x: 22.5, y: 19.4}
    color: "#7a7066"
    appearance: concrete planter with flowers
  - name: fire_hydrant_1
    category: fire hydrant
    shape: {type: cylinder, radius: 0.15, height: 0.8}
    pose: {x: 25.4, y: 17.0}
    color: red
    appearance: red fire hydrant
    details: "a tag on it reads: FIRE DEPT USE ONLY"

  # ------------------------------------------------------------------ loading dock
  - name: dumpster_1
    category: dumpster
    shape: {type: box, size: [2.0, 1.5, 1.4]}
    pose: {x: 31.6, y: 1.2}
    color: darkgreen
    appearance: green dumpster
  - name: barrel_1
    category: barrel
    shape: &barrel {type: cylinder, radius: 0.3, height: 0.9}
    pose: {x: 27.5, y: 0.8}
    color: blue
    appearance: blue plastic barrel
    details: "label reads: RAINWATER — FOR IRRIGATION"
  - name: barrel_2
    category: barrel
    shape: *barrel
    pose: {x: 28.4, y: 0.8}
    color: blue
    appearance: blue plastic barrel
    details: "label reads: USED MOTOR OIL — HAZARDOUS WASTE"
  - name: pallet_1
    category: pallet
    shape: {type: box, size: [1.2, 1.0, 0.15]}
    pose: {x: 30.0, y: 5.0}
    color: tan
    appearance: wooden pallet
    supports: true
  - name: packing_box_1
    category: box
    shape: {type: box, size: [0.8, 0.6, 0.6]}
    pose: {x: 30.0, y: 5.0}
    on: pallet_1
    color: tan
    appearance: cardboard box
    details: "shipping label reads: DELIVER TO: FACILITIES — BUILDING 2"
    movable: true
  - name: electrical_box_1
    category: electrical box
    shape: {type: box, size: [1.0, 0.5, 1.3]}
    pose: {x: 32.3, y: 11.0}
    color: "#3d5a45"
    appearance: green metal electrical box
    details: "a sticker reads: DANGER — HIGH VOLTAGE. KEEP OUT."

  # ------------------------------------------------------------------ plaza
  - name: sculpture_1
    category: sculpture
    shape: {type: cylinder, radius: 0.8, height: 2.5}
    pose: {x: 35.0, y: 19.5}
    color: silver
    appearance: steel sculpture
    details: "plaque reads: CONVERGENCE, 2011"
  - name: bench_3
    category: bench
    shape: *park_bench
    pose: {x: 35.0, y: 22.5, yaw_deg: 180}
    color: brown
    appearance: wooden park bench
    supports: true
  - name: bike_rack_1
    category: bike rack
    shape:
      type: composite
      parts:
        - {type: box, size: [0.05, 0.6, 0.8], offset: [-0.75, 0, 0]}
        - {type: box, size: [0.05, 0.6, 0.8], offset: [-0.25, 0, 0]}
        - {type: box, size: [0.05, 0.6, 0.8], offset: [0.25, 0, 0]}
        - {type: box, size: [0.05, 0.6, 0.8], offset: [0.75, 0, 0]}
    pose: {x: 29.0, y: 21.0}
    color: silver
    appearance: metal bike rack
    details: four empty hoops
