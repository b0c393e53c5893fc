# Written from docs/scenes.md alone by someone who had not seen the code (with a small script of
# their own, not shipped); the YAML is the scene.
name: fernholm
description: "Fernholm Agricultural Research Station, 220 x 200 m, beside a river. An asphalt car park and the office and laboratory building (soil lab, reception, meeting room, seed store, kitchen, staff office, sample cold room) stand by the main gravel track; behind them a staff garden, a greenhouse with a potting shed, a sheep paddock and a compost yard. Across the track: the farm buildings (machinery shed, workshop, tool store, chemical store) with a machinery yard, a hay barn and barn yard, an irrigation pond, vegetable trial plots with a weather station, barley and wheat trial fields, an orchard with beehives, a picnic lawn, a boat yard, a slipway with a jetty, a boathouse, and a riverside path."
outdoor: true
bounds: [0, 0, 220, 200]
grid_resolution: 0.2
surfaces: {floor: short green grass, floor_color: yellowgreen, wall: weathered brick building facade, wall_color: burlywood}
robot_start: {x: 30, y: 33.5, yaw_deg: 0}
walls:
  - {from: [0.2, 38], to: [24.2, 38], thickness: 0.3, height: 6}
  - {from: [25.8, 38], to: [50, 38], thickness: 0.3, height: 6}
  - {from: [50, 38], to: [50, 50.2], thickness: 0.3, height: 6}
  - {from: [50, 51.8], to: [50, 64], thickness: 0.3, height: 6}
  - {from: [0.2, 64], to: [20.2, 64], thickness: 0.3, height: 6}
  - {from: [21.8, 64], to: [50, 64], thickness: 0.3, height: 6}
  - {from: [0.2, 38], to: [0.2, 64], thickness: 0.3, height: 6}
  - {from: [0.2, 49], to: [9, 49], thickness: 0.15, height: 3}
  - {from: [10.4, 49], to: [24.3, 49], thickness: 0.15, height: 3}
  - {from: [25.7, 49], to: [40.3, 49], thickness: 0.15, height: 3}
  - {from: [41.7, 49], to: [50, 49], thickness: 0.15, height: 3}
  - {from: [0.2, 53], to: [6.3, 53], thickness: 0.15, height: 3}
  - {from: [7.7, 53], to: [19.3, 53], thickness: 0.15, height: 3}
  - {from: [20.7, 53], to: [32.3, 53], thickness: 0.15, height: 3}
  - {from: [33.7, 53], to: [44.3, 53], thickness: 0.15, height: 3}
  - {from: [45.7, 53], to: [50, 53], thickness: 0.15, height: 3}
  - {from: [18, 38], to: [18, 49], thickness: 0.15, height: 3}
  - {from: [32, 38], to: [32, 49], thickness: 0.15, height: 3}
  - {from: [14, 53], to: [14, 64], thickness: 0.15, height: 3}
  - {from: [26, 53], to: [26, 64], thickness: 0.15, height: 3}
  - {from: [40, 53], to: [40, 64], thickness: 0.15, height: 3}
  - {from: [68, 0.2], to: [140, 0.2], thickness: 0.3, height: 6.5}
  - {from: [68, 0.2], to: [68, 10.2], thickness: 0.3, height: 6.5}
  - {from: [68, 11.8], to: [68, 24], thickness: 0.3, height: 6.5}
  - {from: [68, 24], to: [73, 24], thickness: 0.3, height: 6.5}
  - {from: [79, 24], to: [89, 24], thickness: 0.3, height: 6.5}
  - {from: [95, 24], to: [110, 24], thickness: 0.3, height: 6.5}
  - {from: [114, 24], to: [131.2, 24], thickness: 0.3, height: 6.5}
  - {from: [132.8, 24], to: [140, 24], thickness: 0.3, height: 6.5}
  - {from: [140, 0.2], to: [140, 24], thickness: 0.3, height: 7.5}
  - {from: [104, 0.2], to: [104, 16], thickness: 0.2, height: 4}
  - {from: [104, 17.6], to: [104, 24], thickness: 0.2, height: 4}
  - {from: [124, 0.2], to: [124, 5], thickness: 0.2, height: 4}
  - {from: [124, 6.6], to: [124, 24], thickness: 0.2, height: 4}
  - {from: [124, 12], to: [140, 12], thickness: 0.2, height: 4}
  - {from: [140, 0.2], to: [193.8, 0.2], thickness: 0.3, height: 7.5}
  - {from: [193.8, 0.2], to: [193.8, 10.2], thickness: 0.3, height: 7.5}
  - {from: [193.8, 11.8], to: [193.8, 22], thickness: 0.3, height: 7.5}
  - {from: [140, 22], to: [158, 22], thickness: 0.3, height: 7.5}
  - {from: [166, 22], to: [182.2, 22], thickness: 0.3, height: 7.5}
  - {from: [183.8, 22], to: [193.8, 22], thickness: 0.3, height: 7.5}
  - {from: [0.2, 100], to: [25.2, 100], thickness: 0.2, height: 4.5, color: lightcyan}
  - {from: [26.8, 100], to: [40, 100], thickness: 0.2, height: 4.5, color: lightcyan}
  - {from: [0.2, 122], to: [40, 122], thickness: 0.2, height: 4.5, color: lightcyan}
  - {from: [0.2, 100], to: [0.2, 122], thickness: 0.2, height: 4.5, color: lightcyan}
  - {from: [40, 100], to: [40, 110.2], thickness: 0.2, height: 4.5, color: lightcyan}
  - {from: [40, 111.8], to: [40, 122], thickness: 0.2, height: 4.5, color: lightcyan}
  - {from: [10, 100], to: [10, 110.3], thickness: 0.15, height: 4.5, color: rosybrown}
  - {from: [10, 111.7], to: [10, 122], thickness: 0.15, height: 4.5, color: rosybrown}
  - {from: [184, 170], to: [189, 170], thickness: 0.3, height: 6, color: sienna}
  - {from: [195, 170], to: [201.8, 170], thickness: 0.3, height: 6, color: sienna}
  - {from: [184, 170], to: [184, 180.2], thickness: 0.3, height: 6, color: sienna}
  - {from: [184, 181.8], to: [184, 199.8], thickness: 0.3, height: 6, color: sienna}
  - {from: [201.8, 170], to: [201.8, 199.8], thickness: 0.3, height: 6, color: sienna}
  - {from: [184, 199.8], to: [201.8, 199.8], thickness: 0.3, height: 6, color: sienna}
  - {from: [184, 192], to: [192.3, 192], thickness: 0.15, height: 3, color: sienna}
  - {from: [193.7, 192], to: [201.8, 192], thickness: 0.15, height: 3, color: sienna}
areas:
  - {name: car_park, rect: [0, 0, 60, 30], appearance: "asphalt car park", color: dimgray}
  - {name: office_forecourt, rect: [0, 30, 60, 38], appearance: "grey paving slabs", color: silver}
  - {name: soil_lab, rect: [0, 38, 18, 49], appearance: "grey vinyl floor", color: lightsteelblue}
  - {name: reception, rect: [18, 38, 32, 49], appearance: "polished stone floor", color: wheat}
  - {name: meeting_room, rect: [32, 38, 50, 49], appearance: "blue carpet", color: lightblue}
  - {name: office_corridor, rect: [0, 49, 50, 53], appearance: "grey vinyl floor", color: gainsboro}
  - {name: seed_store, rect: [0, 53, 14, 64], appearance: "grey concrete floor", color: lightgrey}
  - {name: staff_kitchen, rect: [14, 53, 26, 64], appearance: "beige tiled floor", color: moccasin}
  - {name: staff_office, rect: [26, 53, 40, 64], appearance: "blue carpet", color: lightblue}
  - {name: sample_cold_room, rect: [40, 53, 50, 64], appearance: "white epoxy floor", color: aliceblue}
  - {name: bins_and_bike_yard, rect: [50, 38, 60, 64], appearance: "concrete yard", color: darkgray}
  - {name: staff_garden, rect: [0, 64, 60, 100], appearance: "mown grass lawn", color: yellowgreen}
  - {name: potting_shed, rect: [0, 100, 10, 122], appearance: "brick floor", color: rosybrown}
  - {name: glasshouse, rect: [10, 100, 40, 122], appearance: "gravel floor", color: honeydew}
  - {name: greenhouse_yard, rect: [40, 100, 60, 122], appearance: "gravel yard", color: tan}
  - {name: sheep_paddock, rect: [0, 122, 60, 165], appearance: "grazed grass pasture", color: olivedrab}
  - {name: compost_yard, rect: [0, 165, 60, 200], appearance: "muddy concrete yard", color: peru}
  - {name: main_track, rect: [60, 0, 68, 200], appearance: "gravel track", color: khaki}
  - {name: machinery_shed, rect: [68, 0, 104, 24], appearance: "oil-stained concrete floor", color: gray}
  - {name: farm_workshop, rect: [104, 0, 124, 24], appearance: "oil-stained concrete floor", color: slategray}
  - {name: tool_store, rect: [124, 0, 140, 12], appearance: "concrete floor", color: lightslategray}
  - {name: chemical_store, rect: [124, 12, 140, 24], appearance: "painted concrete floor", color: cadetblue}
  - {name: machinery_yard, rect: [68, 24, 140, 50], appearance: "concrete yard", color: darkgray}
  - {name: hay_barn, rect: [140, 0, 194, 22], appearance: "straw-strewn concrete floor", color: goldenrod}
  - {name: barn_yard, rect: [140, 22, 194, 50], appearance: "concrete yard", color: silver}
  - {name: irrigation_pond, rect: [68, 50, 120, 95], appearance: "rough grass", color: mediumseagreen}
  - {name: vegetable_trial_plots, rect: [120, 50, 194, 95], appearance: "tilled brown soil", color: sienna}
  - {name: cross_track, rect: [68, 95, 194, 101], appearance: "dirt track", color: burlywood}
  - {name: barley_trial_field, rect: [68, 101, 130, 150], appearance: "green barley crop", color: greenyellow}
  - {name: wheat_trial_field, rect: [68, 150, 130, 200], appearance: "golden wheat crop", color: gold}
  - {name: orchard, rect: [130, 101, 194, 160], appearance: "orchard grass", color: lightgreen}
  - {name: picnic_lawn, rect: [130, 160, 166, 200], appearance: "mown grass lawn", color: palegreen}
  - {name: boat_yard, rect: [166, 160, 184, 200], appearance: "gravel yard", color: tan}
  - {name: slipway, rect: [184, 160, 202, 170], appearance: "concrete slipway", color: lightgray}
  - {name: boathouse, rect: [184, 170, 202, 192], appearance: "wooden plank floor", color: burlywood}
  - {name: boathouse_store, rect: [184, 192, 202, 200], appearance: "wooden plank floor", color: bisque}
  - {name: riverside_path, rect: [194, 0, 202, 160], appearance: "gravel footpath", color: wheat}
  - {name: river, rect: [202, 0, 220, 200], appearance: "river water", color: steelblue}
objects:
  - name: car_1
    category: "car"
    shape:
      type: composite
      parts:
        - {type: box, size: [4.3, 1.8, 0.75], offset: [0, 0, 0.3]}
        - {type: box, size: [2.3, 1.6, 0.6], offset: [-0.2, 0, 1.05]}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [1.35, 0.78, 0], color: black}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [1.35, -0.78, 0], color: black}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [-1.35, 0.78, 0], color: black}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [-1.35, -0.78, 0], color: black}
    pose: {x: 6, y: 8, yaw_deg: 90}
    color: white
    appearance: "white hatchback car"
    details: "the number plate reads: SR19 KTV; a parking permit on the windscreen reads STAFF 014"
  - name: car_2
    category: "car"
    shape:
      type: composite
      parts:
        - {type: box, size: [4.3, 1.8, 0.75], offset: [0, 0, 0.3]}
        - {type: box, size: [2.3, 1.6, 0.6], offset: [-0.2, 0, 1.05]}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [1.35, 0.78, 0], color: black}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [1.35, -0.78, 0], color: black}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [-1.35, 0.78, 0], color: black}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [-1.35, -0.78, 0], color: black}
    pose: {x: 9.5, y: 8, yaw_deg: 90}
    color: white
    appearance: "white hatchback car"
    details: "the number plate reads: SR21 HBN; a visitor pass on the dashboard reads VISITOR — SOIL LAB"
  - name: car_3
    category: "car"
    shape:
      type: composite
      parts:
        - {type: box, size: [4.8, 1.85, 0.8], offset: [0, 0, 0.3]}
        - {type: box, size: [3, 1.65, 0.6], offset: [-0.2, 0, 1.1]}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [1.6, 0.805, 0], color: black}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [1.6, -0.805, 0], color: black}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [-1.6, 0.805, 0], color: black}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [-1.6, -0.805, 0], color: black}
    pose: {x: 16, y: 8, yaw_deg: 90}
    color: silver
    appearance: "silver estate car"
    details: "the number plate reads: KX17 PLD; a roof rack is fitted"
  - name: car_4
    category: "car"
    shape:
      type: composite
      parts:
        - {type: box, size: [4.7, 2, 1], offset: [0, 0, 0.3]}
        - {type: box, size: [2.8, 1.8, 0.75], offset: [-0.2, 0, 1.3]}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [1.55, 0.88, 0], color: black}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [1.55, -0.88, 0], color: black}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [-1.55, 0.88, 0], color: black}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [-1.55, -0.88, 0], color: black}
    pose: {x: 22.5, y: 8, yaw_deg: 90}
    color: midnightblue
    appearance: "dark blue SUV car"
    details: "the number plate reads: FN68 WRC"
  - name: car_5
    category: "car"
    shape:
      type: composite
      parts:
        - {type: box, size: [4.3, 1.8, 0.75], offset: [0, 0, 0.3]}
        - {type: box, size: [2.3, 1.6, 0.6], offset: [-0.2, 0, 1.05]}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [1.35, 0.78, 0], color: black}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [1.35, -0.78, 0], color: black}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [-1.35, 0.78, 0], color: black}
        - {type: box, size: [0.62, 0.22, 0.62], offset: [-1.35, -0.78, 0], color: black}
    pose: {x: 6, y: 22, yaw_deg: -90}
    color: firebrick
    appearance: "red hatchback car"
    details: "the number plate reads: SR15 OZE"
  - name: minibus_1
    category: "minibus"
    shape:
      type: composite
      parts:
        - {type: box, size: [6, 2, 2.2], offset: [0, 0, 0.35]}
        - {type: box, size: [0.8, 0.25, 0.8], offset: [1.9, 0.9, 0], color: black}
        - {type: box, size: [0.8, 0.25, 0.8], offset: [1.9, -0.9, 0], color: black}
        - {type: box, size: [0.8, 0.25, 0.8], offset: [-1.9, 0.9, 0], color: black}
        - {type: box, size: [0.8, 0.25, 0.8], offset: [-1.9, -0.9, 0], color: black}
    pose: {x: 15, y: 22, yaw_deg: -90}
    color: white
    appearance: "white minibus"
    details: "lettering on the side reads: FERNHOLM RESEARCH STATION — FIELD TEAM"
  - name: lamp_post_1
    category: "lamp post"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.1, height: 6}
        - {type: box, size: [0.6, 0.25, 0.15], offset: [0.25, 0, 6]}
    pose: {x: 30, y: 15}
    color: gray
    appearance: "tall grey street lamp post"
  - name: lamp_post_2
    category: "lamp post"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.1, height: 6}
        - {type: box, size: [0.6, 0.25, 0.15], offset: [0.25, 0, 6]}
    pose: {x: 48, y: 15}
    color: gray
    appearance: "tall grey street lamp post"
  - name: sign_1
    category: "sign"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.08, 0.08, 2], offset: [0, 0, 0], color: gray}
        - {type: box, size: [1, 0.04, 0.7], offset: [0, 0.06, 1.3]}
    pose: {x: 56, y: 4}
    color: royalblue
    appearance: "blue car park sign on a post"
    details: "the sign reads: VISITOR PARKING — PLEASE REPORT TO RECEPTION"
  - name: bin_1
    category: "bin"
    shape: {type: cylinder, radius: 0.3, height: 0.9}
    pose: {x: 36, y: 28.5}
    color: black
    appearance: "black metal litter bin"
  - name: flagpole_1
    category: "flagpole"
    shape: {type: cylinder, radius: 0.06, height: 8}
    pose: {x: 44, y: 34}
    color: white
    appearance: "white flagpole"
  - name: sign_2
    category: "sign"
    shape:
      type: composite
      parts:
        - {type: box, size: [2.6, 0.3, 1.3], color: darkgreen}
        - {type: box, size: [2.8, 0.4, 0.15], color: gray}
    pose: {x: 10, y: 33}
    color: darkgreen
    appearance: "dark green entrance sign"
    details: "gold lettering reads: FERNHOLM AGRICULTURAL RESEARCH STATION — ALL VISITORS REPORT TO RECEPTION"
  - name: bench_1
    category: "bench"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.8, 0.45, 0.05], offset: [0, 0, 0.42]}
        - {type: box, size: [0.06, 0.4, 0.42], offset: [-0.8, 0, 0], color: black}
        - {type: box, size: [0.06, 0.4, 0.42], offset: [0.8, 0, 0], color: black}
        - {type: box, size: [1.8, 0.05, 0.4], offset: [0, 0.2, 0.5]}
    pose: {x: 17, y: 36.8}
    color: saddlebrown
    appearance: "wooden park bench"
  - name: bench_2
    category: "bench"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.8, 0.45, 0.05], offset: [0, 0, 0.42]}
        - {type: box, size: [0.06, 0.4, 0.42], offset: [-0.8, 0, 0], color: black}
        - {type: box, size: [0.06, 0.4, 0.42], offset: [0.8, 0, 0], color: black}
        - {type: box, size: [1.8, 0.05, 0.4], offset: [0, 0.2, 0.5]}
    pose: {x: 33, y: 36.8}
    color: saddlebrown
    appearance: "wooden park bench"
  - name: planter_1
    category: "planter"
    shape: {type: cylinder, radius: 0.5, height: 0.7}
    pose: {x: 21.8, y: 36.8}
    color: darkgray
    appearance: "large concrete planter with shrubs"
  - name: planter_2
    category: "planter"
    shape: {type: cylinder, radius: 0.5, height: 0.7}
    pose: {x: 28.2, y: 36.8}
    color: darkgray
    appearance: "large concrete planter with shrubs"
  - name: reception_desk_1
    category: "reception desk"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.8, 3, 1.05]}
        - {type: box, size: [1, 3.2, 0.05], offset: [0, 0, 1.05]}
    pose: {x: 21.5, y: 44}
    color: burlywood
    appearance: "light wooden reception desk"
    supports: true
  - name: visitor_book_1
    category: "book"
    shape: {type: box, size: [0.3, 0.22, 0.03]}
    pose: {x: 21.5, y: 43.3}
    color: navy
    appearance: "open visitor book"
    details: "the heading reads: VISITORS — SIGN IN AND OUT"
    graspable: true
    movable: true
    on: reception_desk_1
  - name: sofa_1
    category: "sofa"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.9, 2, 0.45]}
        - {type: box, size: [0.2, 2, 0.4], offset: [0.35, 0, 0.45]}
    pose: {x: 30.5, y: 42}
    color: gray
    appearance: "grey fabric sofa"
    supports: true
  - name: water_cooler_1
    category: "water cooler"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.18, height: 1}
        - {type: cylinder, radius: 0.14, height: 0.4, offset: [0, 0, 1], color: lightblue}
    pose: {x: 19, y: 48}
    color: white
    appearance: "water cooler with a blue bottle"
  - name: notice_board_1
    category: "notice board"
    shape: {type: box, size: [0.04, 1.2, 0.9]}
    pose: {x: 18.1, y: 44, z: 1.2}
    color: peru
    appearance: "cork notice board"
    details: "pinned notes read: FIRE ASSEMBLY POINT — CAR PARK. BOAT BOOKINGS: SEE TAGS ON THE BOATS."
  - name: lab_bench_1
    category: "lab bench"
    shape:
      type: composite
      parts:
        - {type: box, size: [4, 0.9, 0.05], offset: [0, 0, 0.88]}
        - {type: box, size: [3.9, 0.8, 0.85], color: white}
    pose: {x: 6, y: 42}
    color: black
    appearance: "white laboratory bench with a black worktop"
    supports: true
  - name: lab_bench_2
    category: "lab bench"
    shape:
      type: composite
      parts:
        - {type: box, size: [4, 0.9, 0.05], offset: [0, 0, 0.88]}
        - {type: box, size: [3.9, 0.8, 0.85], color: white}
    pose: {x: 6, y: 46}
    color: black
    appearance: "white laboratory bench with a black worktop"
    supports: true
  - name: microscope_1
    category: "microscope"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.25, 0.3, 0.05]}
        - {type: box, size: [0.06, 0.06, 0.35], offset: [0, -0.1, 0.05]}
        - {type: box, size: [0.08, 0.25, 0.08], offset: [0, 0, 0.3]}
    pose: {x: 4.6, y: 42}
    color: black
    appearance: "black laboratory microscope"
    graspable: true
    movable: true
    on: lab_bench_1
  - name: balance_1
    category: "scale"
    shape: {type: box, size: [0.35, 0.3, 0.12]}
    pose: {x: 7.2, y: 42}
    color: white
    appearance: "white digital weighing scale"
    details: "the display reads 0.000 g"
    on: lab_bench_1
  - name: sample_jar_1
    category: "sample jar"
    shape: {type: cylinder, radius: 0.05, height: 0.15}
    pose: {x: 4.2, y: 46}
    color: sienna
    appearance: "glass sample jar of brown soil"
    details: "the label reads: PLOT B3 — 0-30 CM"
    graspable: true
    movable: true
    on: lab_bench_2
  - name: sample_jar_2
    category: "sample jar"
    shape: {type: cylinder, radius: 0.05, height: 0.15}
    pose: {x: 5.2, y: 46}
    color: sienna
    appearance: "glass sample jar of brown soil"
    details: "the label reads: POND SEDIMENT — CORE 2"
    graspable: true
    movable: true
    on: lab_bench_2
  - name: drying_oven_1
    category: "oven"
    shape: {type: box, size: [0.8, 0.7, 1]}
    pose: {x: 15.5, y: 39}
    color: silver
    appearance: "stainless steel laboratory drying oven"
    details: "a plate reads: DRYING OVEN 105 °C — SOIL MOISTURE"
  - name: cool_box_1
    category: "cool box"
    shape: {type: box, size: [0.6, 0.4, 0.4]}
    pose: {x: 13, y: 47.8}
    color: royalblue
    appearance: "blue plastic cool box"
    details: "a label reads: SOIL SAMPLES — KEEP BELOW 4 °C"
    graspable: true
    movable: true
  - name: cool_box_2
    category: "cool box"
    shape: {type: box, size: [0.6, 0.4, 0.4]}
    pose: {x: 14.2, y: 47.8}
    color: royalblue
    appearance: "blue plastic cool box"
    details: "a label reads: LUNCH — NOT FOR SAMPLES"
    graspable: true
    movable: true
  - name: meeting_table_1
    category: "table"
    shape:
      type: composite
      parts:
        - {type: box, size: [4, 1.4, 0.04], offset: [0, 0, 0.71]}
        - {type: box, size: [0.05, 0.05, 0.71], offset: [-1.95, -0.65, 0]}
        - {type: box, size: [0.05, 0.05, 0.71], offset: [-1.95, 0.65, 0]}
        - {type: box, size: [0.05, 0.05, 0.71], offset: [1.95, -0.65, 0]}
        - {type: box, size: [0.05, 0.05, 0.71], offset: [1.95, 0.65, 0]}
    pose: {x: 41, y: 43.5}
    color: burlywood
    appearance: "long wooden meeting table"
    supports: true
  - name: chair_1
    category: "chair"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.45, 0.45, 0.05], offset: [0, 0, 0.43]}
        - {type: box, size: [0.45, 0.05, 0.45], offset: [0, 0.2, 0.48]}
        - {type: box, size: [0.06, 0.06, 0.43], offset: [0, 0, 0], color: black}
    pose: {x: 40, y: 42.3}
    color: black
    appearance: "black office chair"
  - name: chair_2
    category: "chair"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.45, 0.45, 0.05], offset: [0, 0, 0.43]}
        - {type: box, size: [0.45, 0.05, 0.45], offset: [0, 0.2, 0.48]}
        - {type: box, size: [0.06, 0.06, 0.43], offset: [0, 0, 0], color: black}
    pose: {x: 42, y: 44.7, yaw_deg: 180}
    color: black
    appearance: "black office chair"
  - name: tv_1
    category: "television"
    shape: {type: box, size: [0.08, 1.3, 0.75]}
    pose: {x: 49.78, y: 43.5, z: 1.3}
    color: black
    appearance: "black flat-screen television"
  - name: fire_extinguisher_1
    category: "fire extinguisher"
    shape: {type: cylinder, radius: 0.08, height: 0.55}
    pose: {x: 12, y: 52.82, z: 0.6}
    color: red
    appearance: "red fire extinguisher"
    details: "the label reads: CO2 — FOR ELECTRICAL FIRES"
  - name: shelving_1
    category: "shelving unit"
    shape:
      type: composite
      parts:
        - {type: box, size: [3, 0.6, 0.03], offset: [0, 0, 0.4]}
        - {type: box, size: [3, 0.6, 0.03], offset: [0, 0, 1]}
        - {type: box, size: [3, 0.6, 0.03], offset: [0, 0, 1.6]}
        - {type: box, size: [0.04, 0.6, 1.9], offset: [-1.5, 0, 0]}
        - {type: box, size: [0.04, 0.6, 1.9], offset: [1.5, 0, 0]}
    pose: {x: 4, y: 63.4}
    color: gray
    appearance: "grey steel shelving unit"
    supports: true
  - name: shelving_2
    category: "shelving unit"
    shape:
      type: composite
      parts:
        - {type: box, size: [3, 0.6, 0.03], offset: [0, 0, 0.4]}
        - {type: box, size: [3, 0.6, 0.03], offset: [0, 0, 1]}
        - {type: box, size: [3, 0.6, 0.03], offset: [0, 0, 1.6]}
        - {type: box, size: [0.04, 0.6, 1.9], offset: [-1.5, 0, 0]}
        - {type: box, size: [0.04, 0.6, 1.9], offset: [1.5, 0, 0]}
    pose: {x: 10, y: 63.4}
    color: gray
    appearance: "grey steel shelving unit"
    supports: true
  - name: seed_box_1
    category: "seed box"
    shape: {type: box, size: [0.5, 0.4, 0.35]}
    pose: {x: 3.2, y: 63.4, z: 0.43}
    color: tan
    appearance: "cardboard box of seed"
    details: "the label reads: WINTER WHEAT — VAR. SKYFALL — TRIAL W"
    graspable: true
    movable: true
    on: shelving_1
  - name: seed_box_2
    category: "seed box"
    shape: {type: box, size: [0.5, 0.4, 0.35]}
    pose: {x: 4.6, y: 63.4, z: 1.03}
    color: tan
    appearance: "cardboard box of seed"
    details: "the label reads: SPRING BARLEY — VAR. LAUREATE — TRIAL B"
    graspable: true
    movable: true
    on: shelving_1
  - name: seed_box_3
    category: "seed box"
    shape: {type: box, size: [0.5, 0.4, 0.35]}
    pose: {x: 9.2, y: 63.4, z: 0.43}
    color: tan
    appearance: "cardboard box of seed"
    details: "the label reads: FIELD BEANS — VAR. TUNDRA"
    graspable: true
    movable: true
    on: shelving_2
  - name: sack_1
    category: "sack"
    shape: {type: box, size: [0.5, 0.35, 0.7]}
    pose: {x: 2, y: 56}
    color: whitesmoke
    appearance: "white paper seed sack"
    details: "printed text: SPRING BARLEY SEED — 25 KG — TREATED"
    graspable: true
    movable: true
  - name: sack_2
    category: "sack"
    shape: {type: box, size: [0.5, 0.35, 0.7]}
    pose: {x: 2, y: 57}
    color: whitesmoke
    appearance: "white paper seed sack"
    details: "printed text: GRASS LEY MIX — 20 KG"
    graspable: true
    movable: true
  - name: kitchen_counter_1
    category: "kitchen counter"
    shape: {type: box, size: [0.6, 4, 0.9]}
    pose: {x: 14.45, y: 58.5}
    color: white
    appearance: "white kitchen counter with a sink"
    supports: true
  - name: kettle_1
    category: "kettle"
    shape: {type: cylinder, radius: 0.09, height: 0.22}
    pose: {x: 14.45, y: 57.2}
    color: silver
    appearance: "stainless steel electric kettle"
    graspable: true
    movable: true
    on: kitchen_counter_1
  - name: mug_1
    category: "mug"
    shape: {type: cylinder, radius: 0.05, height: 0.1}
    pose: {x: 14.45, y: 58.2}
    color: red
    appearance: "red ceramic mug"
    details: "printed text: SOIL IS NOT DIRT"
    graspable: true
    movable: true
    on: kitchen_counter_1
  - name: fridge_1
    category: "fridge"
    shape: {type: box, size: [0.7, 0.7, 1.8]}
    pose: {x: 25.5, y: 63.4}
    color: white
    appearance: "tall white fridge"
  - name: kitchen_table_1
    category: "table"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.2, 0.8, 0.04], offset: [0, 0, 0.7]}
        - {type: box, size: [0.05, 0.05, 0.7], offset: [-0.55, -0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.7], offset: [-0.55, 0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.7], offset: [0.55, -0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.7], offset: [0.55, 0.35, 0]}
    pose: {x: 20, y: 58}
    color: white
    appearance: "small white kitchen table"
    supports: true
  - name: desk_1
    category: "desk"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.6, 0.8, 0.04], offset: [0, 0, 0.68]}
        - {type: box, size: [0.05, 0.05, 0.68], offset: [-0.75, -0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.68], offset: [-0.75, 0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.68], offset: [0.75, -0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.68], offset: [0.75, 0.35, 0]}
    pose: {x: 29, y: 62.6}
    color: white
    appearance: "white office desk"
    supports: true
  - name: monitor_1
    category: "computer monitor"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.2, 0.15, 0.1]}
        - {type: box, size: [0.55, 0.04, 0.35], offset: [0, 0, 0.1]}
    pose: {x: 29, y: 62.8}
    color: black
    appearance: "black computer monitor"
    on: desk_1
  - name: office_chair_1
    category: "chair"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.45, 0.45, 0.05], offset: [0, 0, 0.43]}
        - {type: box, size: [0.45, 0.05, 0.45], offset: [0, 0.2, 0.48]}
        - {type: box, size: [0.06, 0.06, 0.43], offset: [0, 0, 0], color: black}
    pose: {x: 29, y: 61.4, yaw_deg: 180}
    color: black
    appearance: "black office chair"
  - name: desk_2
    category: "desk"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.6, 0.8, 0.04], offset: [0, 0, 0.68]}
        - {type: box, size: [0.05, 0.05, 0.68], offset: [-0.75, -0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.68], offset: [-0.75, 0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.68], offset: [0.75, -0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.68], offset: [0.75, 0.35, 0]}
    pose: {x: 36.5, y: 62.6}
    color: white
    appearance: "white office desk"
    supports: true
  - name: monitor_2
    category: "computer monitor"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.2, 0.15, 0.1]}
        - {type: box, size: [0.55, 0.04, 0.35], offset: [0, 0, 0.1]}
    pose: {x: 36.5, y: 62.8}
    color: black
    appearance: "black computer monitor"
    on: desk_2
  - name: office_chair_2
    category: "chair"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.45, 0.45, 0.05], offset: [0, 0, 0.43]}
        - {type: box, size: [0.45, 0.05, 0.45], offset: [0, 0.2, 0.48]}
        - {type: box, size: [0.06, 0.06, 0.43], offset: [0, 0, 0], color: black}
    pose: {x: 36.5, y: 61.4, yaw_deg: 180}
    color: black
    appearance: "black office chair"
  - name: lab_fridge_1
    category: "fridge"
    shape: {type: box, size: [0.7, 0.7, 1.9]}
    pose: {x: 42, y: 63.4}
    color: white
    appearance: "white laboratory fridge with a glass door"
    details: "a label reads: SOIL CORES — 4 °C"
  - name: chest_freezer_1
    category: "freezer"
    shape: {type: box, size: [0.7, 1.5, 0.9]}
    pose: {x: 48, y: 60}
    color: white
    appearance: "white chest freezer"
    details: "a label reads: -20 °C PLANT TISSUE SAMPLES"
  - name: bike_rack_1
    category: "bicycle rack"
    shape: {type: box, size: [0.1, 3, 0.7]}
    pose: {x: 57, y: 58}
    color: silver
    appearance: "galvanised steel bicycle rack"
  - name: bicycle_1
    category: "bicycle"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.04, 0.66, 0.66], offset: [0, -0.5, 0], color: black}
        - {type: box, size: [0.04, 0.66, 0.66], offset: [0, 0.5, 0], color: black}
        - {type: box, size: [0.05, 1, 0.05], offset: [0, 0, 0.6]}
        - {type: box, size: [0.05, 0.05, 0.5], offset: [0, 0, 0.4]}
    pose: {x: 56.4, y: 57.2}
    color: darkgreen
    appearance: "green bicycle"
  - name: bicycle_2
    category: "bicycle"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.04, 0.66, 0.66], offset: [0, -0.5, 0], color: black}
        - {type: box, size: [0.04, 0.66, 0.66], offset: [0, 0.5, 0], color: black}
        - {type: box, size: [0.05, 1, 0.05], offset: [0, 0, 0.6]}
        - {type: box, size: [0.05, 0.05, 0.5], offset: [0, 0, 0.4]}
    pose: {x: 56.4, y: 58.8}
    color: black
    appearance: "black bicycle"
  - name: wheelie_bin_1
    category: "wheelie bin"
    shape: {type: box, size: [0.7, 0.6, 1.05]}
    pose: {x: 58.6, y: 41}
    color: darkgreen
    appearance: "green wheelie bin"
    details: "a sticker on the lid reads: GENERAL WASTE"
  - name: wheelie_bin_2
    category: "wheelie bin"
    shape: {type: box, size: [0.7, 0.6, 1.05]}
    pose: {x: 58.6, y: 42.3}
    color: royalblue
    appearance: "blue wheelie bin"
    details: "a sticker on the lid reads: RECYCLING — PAPER, CANS, PLASTIC"
  - name: wheelie_bin_3
    category: "wheelie bin"
    shape: {type: box, size: [0.7, 0.6, 1.05]}
    pose: {x: 58.6, y: 43.6}
    color: saddlebrown
    appearance: "brown wheelie bin"
    details: "a sticker on the lid reads: GARDEN WASTE ONLY"
  - name: picnic_table_1
    category: "picnic table"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.8, 0.8, 0.05], offset: [0, 0, 0.72]}
        - {type: box, size: [1.8, 0.3, 0.05], offset: [0, 0.65, 0.42]}
        - {type: box, size: [1.8, 0.3, 0.05], offset: [0, -0.65, 0.42]}
        - {type: box, size: [0.08, 1.6, 0.42], offset: [-0.7, 0, 0]}
        - {type: box, size: [0.08, 1.6, 0.42], offset: [0.7, 0, 0]}
        - {type: box, size: [0.08, 0.08, 0.3], offset: [-0.7, 0, 0.42]}
        - {type: box, size: [0.08, 0.08, 0.3], offset: [0.7, 0, 0.42]}
    pose: {x: 15, y: 80}
    color: peru
    appearance: "wooden picnic table with benches"
    supports: true
  - name: picnic_table_2
    category: "picnic table"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.8, 0.8, 0.05], offset: [0, 0, 0.72]}
        - {type: box, size: [1.8, 0.3, 0.05], offset: [0, 0.65, 0.42]}
        - {type: box, size: [1.8, 0.3, 0.05], offset: [0, -0.65, 0.42]}
        - {type: box, size: [0.08, 1.6, 0.42], offset: [-0.7, 0, 0]}
        - {type: box, size: [0.08, 1.6, 0.42], offset: [0.7, 0, 0]}
        - {type: box, size: [0.08, 0.08, 0.3], offset: [-0.7, 0, 0.42]}
        - {type: box, size: [0.08, 0.08, 0.3], offset: [0.7, 0, 0.42]}
    pose: {x: 30, y: 84}
    color: peru
    appearance: "wooden picnic table with benches"
    supports: true
  - name: thermos_1
    category: "thermos flask"
    shape: {type: cylinder, radius: 0.05, height: 0.3}
    pose: {x: 30.3, y: 84.1}
    color: darkgreen
    appearance: "green thermos flask"
    graspable: true
    movable: true
    on: picnic_table_2
  - name: tree_1
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.3, height: 3, color: saddlebrown}
        - {type: cylinder, radius: 3, height: 4, offset: [0, 0, 3], color: forestgreen}
    pose: {x: 8, y: 92}
    color: forestgreen
    appearance: "large oak tree"
  - name: tree_2
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.3, height: 3, color: saddlebrown}
        - {type: cylinder, radius: 3, height: 4, offset: [0, 0, 3], color: forestgreen}
    pose: {x: 40, y: 74}
    color: forestgreen
    appearance: "large oak tree"
  - name: tree_3
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.3, height: 3, color: saddlebrown}
        - {type: cylinder, radius: 3, height: 4, offset: [0, 0, 3], color: forestgreen}
    pose: {x: 54, y: 92}
    color: forestgreen
    appearance: "large oak tree"
  - name: bench_3
    category: "bench"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.8, 0.45, 0.05], offset: [0, 0, 0.42]}
        - {type: box, size: [0.06, 0.4, 0.42], offset: [-0.8, 0, 0], color: black}
        - {type: box, size: [0.06, 0.4, 0.42], offset: [0.8, 0, 0], color: black}
        - {type: box, size: [1.8, 0.05, 0.4], offset: [0, 0.2, 0.5]}
    pose: {x: 38, y: 96}
    color: saddlebrown
    appearance: "wooden park bench"
  - name: bbq_1
    category: "barbecue"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.08, height: 0.6, color: black}
        - {type: cylinder, radius: 0.3, height: 0.35, offset: [0, 0, 0.6]}
    pose: {x: 22, y: 88}
    color: black
    appearance: "black kettle barbecue grill"
  - name: staging_1
    category: "staging bench"
    shape:
      type: composite
      parts:
        - {type: box, size: [12, 1.2, 0.05], offset: [0, 0, 0.8]}
        - {type: box, size: [0.06, 1.1, 0.8], offset: [-5.9, 0, 0]}
        - {type: box, size: [0.06, 1.1, 0.8], offset: [5.9, 0, 0]}
        - {type: box, size: [0.06, 1.1, 0.8], offset: [0, 0, 0]}
    pose: {x: 17.5, y: 104.6}
    color: silver
    appearance: "aluminium greenhouse staging bench"
    supports: true
  - name: staging_2
    category: "staging bench"
    shape:
      type: composite
      parts:
        - {type: box, size: [10, 1.2, 0.05], offset: [0, 0, 0.8]}
        - {type: box, size: [0.06, 1.1, 0.8], offset: [-4.9, 0, 0]}
        - {type: box, size: [0.06, 1.1, 0.8], offset: [4.9, 0, 0]}
        - {type: box, size: [0.06, 1.1, 0.8], offset: [0, 0, 0]}
    pose: {x: 33.5, y: 104.6}
    color: silver
    appearance: "aluminium greenhouse staging bench"
    supports: true
  - name: staging_3
    category: "staging bench"
    shape:
      type: composite
      parts:
        - {type: box, size: [12, 1.2, 0.05], offset: [0, 0, 0.8]}
        - {type: box, size: [0.06, 1.1, 0.8], offset: [-5.9, 0, 0]}
        - {type: box, size: [0.06, 1.1, 0.8], offset: [5.9, 0, 0]}
        - {type: box, size: [0.06, 1.1, 0.8], offset: [0, 0, 0]}
    pose: {x: 17.5, y: 117.4}
    color: silver
    appearance: "aluminium greenhouse staging bench"
    supports: true
  - name: staging_4
    category: "staging bench"
    shape:
      type: composite
      parts:
        - {type: box, size: [10, 1.2, 0.05], offset: [0, 0, 0.8]}
        - {type: box, size: [0.06, 1.1, 0.8], offset: [-4.9, 0, 0]}
        - {type: box, size: [0.06, 1.1, 0.8], offset: [4.9, 0, 0]}
        - {type: box, size: [0.06, 1.1, 0.8], offset: [0, 0, 0]}
    pose: {x: 33.5, y: 117.4}
    color: silver
    appearance: "aluminium greenhouse staging bench"
    supports: true
  - name: seed_tray_1
    category: "seed tray"
    shape: {type: box, size: [0.35, 0.55, 0.08]}
    pose: {x: 13.5, y: 104.6}
    color: green
    appearance: "black plastic seed tray of seedlings"
    details: "a plant tag reads: TOMATO 'MONEYMAKER' — SOWN 12 MAR"
    graspable: true
    movable: true
    on: staging_1
  - name: seed_tray_2
    category: "seed tray"
    shape: {type: box, size: [0.35, 0.55, 0.08]}
    pose: {x: 31, y: 104.6}
    color: green
    appearance: "black plastic seed tray of seedlings"
    details: "a plant tag reads: LETTUCE 'LITTLE GEM' — NITROGEN TRIAL"
    graspable: true
    movable: true
    on: staging_2
  - name: seed_tray_3
    category: "seed tray"
    shape: {type: box, size: [0.35, 0.55, 0.08]}
    pose: {x: 20.5, y: 117.4}
    color: green
    appearance: "black plastic seed tray of seedlings"
    details: "a plant tag reads: WINTER WHEAT — GERMINATION TEST 1"
    graspable: true
    movable: true
    on: staging_3
  - name: watering_can_1
    category: "watering can"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.13, height: 0.3}
        - {type: box, size: [0.35, 0.04, 0.04], offset: [0.22, 0, 0.22]}
    pose: {x: 23, y: 109}
    color: green
    appearance: "green plastic watering can"
    graspable: true
    movable: true
  - name: watering_can_2
    category: "watering can"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.13, height: 0.3}
        - {type: box, size: [0.35, 0.04, 0.04], offset: [0.22, 0, 0.22]}
    pose: {x: 27.5, y: 113.2}
    color: green
    appearance: "green plastic watering can"
    graspable: true
    movable: true
  - name: hose_reel_1
    category: "hose reel"
    shape: {type: cylinder, radius: 0.3, height: 0.8}
    pose: {x: 38.8, y: 102}
    color: green
    appearance: "green garden hose reel"
  - name: potting_bench_1
    category: "potting bench"
    shape:
      type: composite
      parts:
        - {type: box, size: [4, 0.8, 0.05], offset: [0, 0, 0.88]}
        - {type: box, size: [4, 0.05, 0.5], offset: [0, 0.38, 0.93]}
        - {type: box, size: [0.06, 0.7, 0.88], offset: [-1.9, 0, 0]}
        - {type: box, size: [0.06, 0.7, 0.88], offset: [1.9, 0, 0]}
    pose: {x: 5, y: 121.35}
    color: burlywood
    appearance: "wooden potting bench"
    supports: true
  - name: plant_pots_1
    category: "plant pot"
    shape: {type: cylinder, radius: 0.12, height: 0.35}
    pose: {x: 4, y: 121.3}
    color: chocolate
    appearance: "stack of terracotta plant pots"
    graspable: true
    movable: true
    on: potting_bench_1
  - name: secateurs_1
    category: "secateurs"
    shape: {type: box, size: [0.2, 0.06, 0.03]}
    pose: {x: 5.6, y: 121.2}
    color: red
    appearance: "red-handled secateurs"
    graspable: true
    movable: true
    on: potting_bench_1
  - name: compost_sack_1
    category: "compost sack"
    shape: {type: box, size: [0.7, 0.45, 0.25]}
    pose: {x: 1.2, y: 102.5}
    color: darkgreen
    appearance: "plastic sack of potting compost"
    details: "printed text: PEAT-FREE MULTI-PURPOSE COMPOST 50 L"
    graspable: true
    movable: true
  - name: compost_sack_2
    category: "compost sack"
    shape: {type: box, size: [0.7, 0.45, 0.25]}
    pose: {x: 1.2, y: 103.5}
    color: darkgreen
    appearance: "plastic sack of potting compost"
    details: "printed text: PEAT-FREE MULTI-PURPOSE COMPOST 50 L"
    graspable: true
    movable: true
  - name: water_tank_1
    category: "water tank"
    shape: {type: box, size: [1.2, 1, 1.2]}
    pose: {x: 55, y: 118.5}
    color: white
    appearance: "white plastic water tank in a steel cage"
    details: "a stencil reads: RAINWATER — NOT FOR DRINKING"
  - name: wheelbarrow_1
    category: "wheelbarrow"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.8, 0.6, 0.3], offset: [0, 0, 0.4]}
        - {type: box, size: [0.35, 0.08, 0.35], offset: [0.55, 0, 0], color: black}
        - {type: box, size: [0.6, 0.04, 0.04], offset: [-0.6, 0.25, 0.6]}
        - {type: box, size: [0.6, 0.04, 0.04], offset: [-0.6, -0.25, 0.6]}
    pose: {x: 48, y: 104}
    color: green
    appearance: "green metal wheelbarrow"
    movable: true
  - name: compost_bin_1
    category: "compost bin"
    shape: {type: box, size: [0.8, 0.8, 1]}
    pose: {x: 56, y: 103}
    color: black
    appearance: "black plastic compost bin"
  - name: fence_1
    category: "fence"
    shape: {type: box, size: [58.9, 0.1, 1.1]}
    pose: {x: 30, y: 123}
    color: peru
    appearance: "wooden post-and-rail fence"
  - name: fence_2
    category: "fence"
    shape: {type: box, size: [58.9, 0.1, 1.1]}
    pose: {x: 30, y: 164.5}
    color: peru
    appearance: "wooden post-and-rail fence"
  - name: fence_3
    category: "fence"
    shape: {type: box, size: [0.1, 16.9, 1.1]}
    pose: {x: 59.5, y: 131.5}
    color: peru
    appearance: "wooden post-and-rail fence"
  - name: fence_4
    category: "fence"
    shape: {type: box, size: [0.1, 20.4, 1.1]}
    pose: {x: 59.5, y: 154.25}
    color: peru
    appearance: "wooden post-and-rail fence"
  - name: sheep_1
    category: "sheep"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.1, 0.5, 0.5], offset: [0, 0, 0.35]}
        - {type: box, size: [0.3, 0.22, 0.28], offset: [0.65, 0, 0.65], color: black}
        - {type: box, size: [0.07, 0.07, 0.35], offset: [-0.4, -0.15, 0], color: black}
        - {type: box, size: [0.07, 0.07, 0.35], offset: [-0.4, 0.15, 0], color: black}
        - {type: box, size: [0.07, 0.07, 0.35], offset: [0.4, -0.15, 0], color: black}
        - {type: box, size: [0.07, 0.07, 0.35], offset: [0.4, 0.15, 0], color: black}
    pose: {x: 20, y: 135, yaw_deg: 30}
    color: white
    appearance: "white woolly sheep"
  - name: sheep_2
    category: "sheep"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.1, 0.5, 0.5], offset: [0, 0, 0.35]}
        - {type: box, size: [0.3, 0.22, 0.28], offset: [0.65, 0, 0.65], color: black}
        - {type: box, size: [0.07, 0.07, 0.35], offset: [-0.4, -0.15, 0], color: black}
        - {type: box, size: [0.07, 0.07, 0.35], offset: [-0.4, 0.15, 0], color: black}
        - {type: box, size: [0.07, 0.07, 0.35], offset: [0.4, -0.15, 0], color: black}
        - {type: box, size: [0.07, 0.07, 0.35], offset: [0.4, 0.15, 0], color: black}
    pose: {x: 24, y: 140, yaw_deg: -20}
    color: white
    appearance: "white woolly sheep"
  - name: sheep_3
    category: "sheep"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.1, 0.5, 0.5], offset: [0, 0, 0.35]}
        - {type: box, size: [0.3, 0.22, 0.28], offset: [0.65, 0, 0.65], color: black}
        - {type: box, size: [0.07, 0.07, 0.35], offset: [-0.4, -0.15, 0], color: black}
        - {type: box, size: [0.07, 0.07, 0.35], offset: [-0.4, 0.15, 0], color: black}
        - {type: box, size: [0.07, 0.07, 0.35], offset: [0.4, -0.15, 0], color: black}
        - {type: box, size: [0.07, 0.07, 0.35], offset: [0.4, 0.15, 0], color: black}
    pose: {x: 40, y: 150, yaw_deg: 80}
    color: white
    appearance: "white woolly sheep"
  - name: water_trough_1
    category: "water trough"
    shape: {type: box, size: [0.6, 2, 0.5]}
    pose: {x: 57, y: 130}
    color: silver
    appearance: "galvanised steel water trough"
  - name: hay_rack_1
    category: "hay feeder"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.5, 1.5, 0.3], offset: [0, 0, 0.3]}
        - {type: box, size: [1.5, 0.05, 0.8], offset: [0, 0.72, 0.6]}
        - {type: box, size: [1.5, 0.05, 0.8], offset: [0, -0.72, 0.6]}
        - {type: box, size: [0.05, 1.4, 0.8], offset: [0.72, 0, 0.6]}
        - {type: box, size: [0.05, 1.4, 0.8], offset: [-0.72, 0, 0.6]}
        - {type: box, size: [0.1, 0.1, 0.3], offset: [0, 0, 0]}
    pose: {x: 30, y: 150}
    color: dimgray
    appearance: "metal hay feeder rack full of hay"
  - name: field_shelter_1
    category: "field shelter"
    shape:
      type: composite
      parts:
        - {type: box, size: [6, 0.15, 2.5], offset: [0, 1.5, 0]}
        - {type: box, size: [0.15, 3, 2.5], offset: [-3, 0, 0]}
        - {type: box, size: [0.15, 3, 2.5], offset: [3, 0, 0]}
        - {type: box, size: [6.4, 3.4, 0.1], offset: [0, 0, 2.5]}
    pose: {x: 8, y: 159}
    color: saddlebrown
    appearance: "open-fronted wooden field shelter"
  - name: compost_bays_1
    category: "compost bay"
    shape:
      type: composite
      parts:
        - {type: box, size: [13.5, 0.3, 1.5], offset: [0, 1.85, 0]}
        - {type: box, size: [0.3, 3.7, 1.5], offset: [-6.6, 0, 0]}
        - {type: box, size: [0.3, 3.7, 1.5], offset: [-2.2, 0, 0]}
        - {type: box, size: [0.3, 3.7, 1.5], offset: [2.2, 0, 0]}
        - {type: box, size: [0.3, 3.7, 1.5], offset: [6.6, 0, 0]}
    pose: {x: 12, y: 197.3}
    color: darkgray
    appearance: "three concrete compost bays"
  - name: compost_heap_1
    category: "compost heap"
    shape: {type: box, size: [3.6, 3, 1]}
    pose: {x: 7.6, y: 197}
    color: "#3b2a1a"
    appearance: "heap of dark compost"
  - name: skip_1
    category: "skip"
    shape: {type: box, size: [3.6, 1.8, 1.3]}
    pose: {x: 40, y: 190}
    color: gold
    appearance: "yellow steel skip"
    details: "stencilled text reads: DALE WASTE SKIP HIRE 01632 960455"
  - name: woodchip_pile_1
    category: "woodchip pile"
    shape: {type: cylinder, radius: 3, height: 1.5}
    pose: {x: 30, y: 178}
    color: tan
    appearance: "pile of wood chips"
  - name: log_pile_1
    category: "log pile"
    shape: {type: box, size: [4, 1.2, 1.2]}
    pose: {x: 50, y: 171}
    color: sienna
    appearance: "stack of split firewood logs"
  - name: wood_chipper_1
    category: "wood chipper"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.6, 1.2, 1], offset: [0, 0, 0.4]}
        - {type: box, size: [0.8, 0.8, 0.6], offset: [0.9, 0, 0.9]}
        - {type: box, size: [0.3, 0.3, 1], offset: [-0.9, 0, 1.1]}
        - {type: box, size: [0.6, 0.2, 0.6], offset: [0, 0.6, 0], color: black}
        - {type: box, size: [0.6, 0.2, 0.6], offset: [0, -0.6, 0], color: black}
    pose: {x: 18, y: 178}
    color: darkorange
    appearance: "orange wood chipper machine"
  - name: signpost_1
    category: "signpost"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.12, 0.12, 2.4], color: saddlebrown}
        - {type: box, size: [1, 0.05, 0.2], offset: [0.5, 0, 2]}
        - {type: box, size: [0.05, 1, 0.2], offset: [0, 0.5, 1.7]}
    pose: {x: 67.4, y: 102}
    color: burlywood
    appearance: "wooden finger signpost"
    details: "the arms read: ORCHARD · BOATHOUSE · TRIAL PLOTS · GREENHOUSE"
  - name: sign_3
    category: "sign"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.08, 0.08, 1.9], offset: [0, 0, 0], color: gray}
        - {type: box, size: [0.7, 0.04, 0.7], offset: [0, 0.06, 1.2]}
    pose: {x: 60.6, y: 36}
    color: white
    appearance: "red and white traffic sign on a post"
    details: "the sign reads: FARM TRAFFIC — 10 MPH — PEDESTRIANS KEEP LEFT"
  - name: tractor_1
    category: "tractor"
    shape:
      type: composite
      parts:
        - {type: box, size: [2.2, 1, 1], offset: [1, 0, 0.75]}
        - {type: box, size: [1.6, 1.4, 1.7], offset: [-0.6, 0, 1]}
        - {type: box, size: [1.6, 0.55, 1.65], offset: [-0.7, 1.05, 0], color: black}
        - {type: box, size: [1.6, 0.55, 1.65], offset: [-0.7, -1.05, 0], color: black}
        - {type: box, size: [0.95, 0.38, 0.95], offset: [1.5, 0.85, 0], color: black}
        - {type: box, size: [0.95, 0.38, 0.95], offset: [1.5, -0.85, 0], color: black}
        - {type: box, size: [2, 0.12, 0.15], offset: [1.6, 0.75, 1.5]}
        - {type: box, size: [2, 0.12, 0.15], offset: [1.6, -0.75, 1.5]}
        - {type: box, size: [0.9, 2.2, 0.8], offset: [3, 0, 0.15], color: dimgray}
    pose: {x: 76, y: 11, yaw_deg: 90}
    color: green
    appearance: "green tractor with a front loader"
    details: "the bonnet badge reads: 6155M; the number plate reads: FR65 TRC"
  - name: tractor_2
    category: "tractor"
    shape:
      type: composite
      parts:
        - {type: box, size: [2.2, 1, 1], offset: [1, 0, 0.75]}
        - {type: box, size: [1.6, 1.4, 1.7], offset: [-0.6, 0, 1]}
        - {type: box, size: [1.6, 0.55, 1.65], offset: [-0.7, 1.05, 0], color: black}
        - {type: box, size: [1.6, 0.55, 1.65], offset: [-0.7, -1.05, 0], color: black}
        - {type: box, size: [0.95, 0.38, 0.95], offset: [1.5, 0.85, 0], color: black}
        - {type: box, size: [0.95, 0.38, 0.95], offset: [1.5, -0.85, 0], color: black}
    pose: {x: 92, y: 11, yaw_deg: 90}
    color: firebrick
    appearance: "red tractor"
    details: "the bonnet badge reads: MAXXUM 145; the number plate reads: FR12 KLN"
  - name: quad_bike_1
    category: "quad bike"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.9, 1.1, 0.5], offset: [0, 0, 0.4]}
        - {type: box, size: [0.5, 0.4, 0.3], offset: [-0.3, 0, 0.9]}
        - {type: box, size: [0.5, 0.25, 0.5], offset: [-0.65, -0.45, 0], color: black}
        - {type: box, size: [0.5, 0.25, 0.5], offset: [-0.65, 0.45, 0], color: black}
        - {type: box, size: [0.5, 0.25, 0.5], offset: [0.65, -0.45, 0], color: black}
        - {type: box, size: [0.5, 0.25, 0.5], offset: [0.65, 0.45, 0], color: black}
    pose: {x: 84, y: 5}
    color: red
    appearance: "red quad bike"
    details: "the number plate reads: FQ70 BTX"
  - name: ride_on_mower_1
    category: "lawn mower"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.8, 1, 0.6], offset: [0, 0, 0.2]}
        - {type: box, size: [0.4, 0.4, 0.5], offset: [-0.4, 0, 0.8]}
        - {type: box, size: [0.9, 1.2, 0.15]}
    pose: {x: 84, y: 19}
    color: green
    appearance: "green ride-on lawn mower"
  - name: seed_drill_1
    category: "seed drill"
    shape:
      type: composite
      parts:
        - {type: box, size: [3, 2, 1], offset: [0, 0, 0.5]}
        - {type: box, size: [3, 0.3, 0.5], offset: [0, -1, 0], color: black}
        - {type: box, size: [0.15, 1.5, 0.15], offset: [0, 1.8, 0.5]}
    pose: {x: 98.5, y: 15}
    color: royalblue
    appearance: "blue seed drill"
  - name: fuel_cabinet_1
    category: "cabinet"
    shape: {type: box, size: [0.6, 1.2, 1.8]}
    pose: {x: 103.45, y: 3}
    color: gold
    appearance: "yellow metal safety cabinet"
    details: "a warning label reads: FLAMMABLE — NO SMOKING — KEEP CLOSED"
  - name: jerrycan_1
    category: "jerrycan"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.35, 0.17, 0.42]}
        - {type: box, size: [0.12, 0.04, 0.06], offset: [0.08, 0, 0.42], color: black}
    pose: {x: 103.45, y: 5}
    color: red
    appearance: "red plastic jerrycan"
    details: "a label on the side reads: UNLEADED PETROL — 20 L"
    graspable: true
    movable: true
  - name: jerrycan_2
    category: "jerrycan"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.35, 0.17, 0.42]}
        - {type: box, size: [0.12, 0.04, 0.06], offset: [0.08, 0, 0.42], color: black}
    pose: {x: 103.45, y: 5.6}
    color: red
    appearance: "red plastic jerrycan"
    details: "a label on the side reads: 2-STROKE MIX 50:1 — CHAINSAW AND STRIMMER ONLY"
    graspable: true
    movable: true
  - name: jerrycan_3
    category: "jerrycan"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.35, 0.17, 0.42]}
        - {type: box, size: [0.12, 0.04, 0.06], offset: [0.08, 0, 0.42], color: black}
    pose: {x: 103.45, y: 6.2}
    color: red
    appearance: "red plastic jerrycan"
    details: "a label on the side reads: DIESEL — TRACTORS ONLY"
    graspable: true
    movable: true
  - name: workbench_1
    category: "workbench"
    shape:
      type: composite
      parts:
        - {type: box, size: [3, 0.8, 0.06], offset: [0, 0, 0.9]}
        - {type: box, size: [2.9, 0.7, 0.05], offset: [0, 0, 0.2]}
        - {type: box, size: [0.06, 0.06, 0.9], offset: [-1.45, -0.35, 0]}
        - {type: box, size: [0.06, 0.06, 0.9], offset: [-1.45, 0.35, 0]}
        - {type: box, size: [0.06, 0.06, 0.9], offset: [1.45, -0.35, 0]}
        - {type: box, size: [0.06, 0.06, 0.9], offset: [1.45, 0.35, 0]}
    pose: {x: 114, y: 0.8}
    color: "#9b7b4f"
    appearance: "heavy wooden workbench"
    supports: true
  - name: vice_1
    category: "vice"
    shape: {type: box, size: [0.2, 0.2, 0.18]}
    pose: {x: 112.8, y: 0.9}
    color: "#3b5b8c"
    appearance: "blue metal vice"
    on: workbench_1
  - name: chainsaw_1
    category: "chainsaw"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.4, 0.22, 0.25]}
        - {type: box, size: [0.45, 0.05, 0.08], offset: [0.42, 0, 0.08], color: silver}
    pose: {x: 113.7, y: 0.9}
    color: darkorange
    appearance: "orange chainsaw"
    details: "the chain guard label reads: MS 261 — REFUEL WITH 50:1 MIX"
    graspable: true
    movable: true
    on: workbench_1
  - name: toolbox_1
    category: "toolbox"
    shape: {type: box, size: [0.5, 0.25, 0.25]}
    pose: {x: 115, y: 0.9}
    color: red
    appearance: "red metal toolbox"
    details: "a sticker reads: METRIC SPANNERS"
    graspable: true
    movable: true
    on: workbench_1
  - name: grease_gun_1
    category: "grease gun"
    shape: {type: box, size: [0.4, 0.08, 0.08]}
    pose: {x: 115.8, y: 0.9}
    color: black
    appearance: "black grease gun"
    graspable: true
    movable: true
    on: workbench_1
  - name: welder_1
    category: "welding machine"
    shape: {type: box, size: [0.5, 0.8, 0.8]}
    pose: {x: 106, y: 3}
    color: red
    appearance: "red welding machine"
  - name: pillar_drill_1
    category: "pillar drill"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.5, 0.5, 0.1]}
        - {type: cylinder, radius: 0.05, height: 1.6, offset: [0, -0.15, 0.1]}
        - {type: box, size: [0.3, 0.5, 0.35], offset: [0, 0, 1.4]}
    pose: {x: 121.5, y: 1.5}
    color: gray
    appearance: "grey pillar drill"
  - name: compressor_1
    category: "air compressor"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.25, height: 0.6, offset: [0, 0, 0.1]}
        - {type: box, size: [0.3, 0.3, 0.25], offset: [0, 0, 0.7]}
    pose: {x: 106, y: 22}
    color: "#c03030"
    appearance: "red air compressor with a pressure gauge"
  - name: tyre_1
    category: "tyre"
    shape: {type: cylinder, radius: 0.8, height: 0.45}
    pose: {x: 120, y: 21.5}
    color: black
    appearance: "black tractor tyre"
    supports: true
  - name: oil_drum_2
    category: "drum"
    shape: {type: cylinder, radius: 0.29, height: 0.88}
    pose: {x: 122.8, y: 21.5}
    color: black
    appearance: "black steel oil drum"
    details: "stencilled text reads: HYDRAULIC OIL — 205 L"
  - name: spade_1
    category: "spade"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.03, 0.2, 0.3], color: silver}
        - {type: box, size: [0.04, 0.04, 1], offset: [0, 0, 0.3], color: burlywood}
    pose: {x: 139.55, y: 2}
    color: burlywood
    appearance: "steel spade with a wooden handle"
    details: "a flat square steel blade with a tread on top for digging soil"
    graspable: true
    movable: true
  - name: hay_fork_1
    category: "pitchfork"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.03, 0.22, 0.35], color: silver}
        - {type: box, size: [0.04, 0.04, 1], offset: [0, 0, 0.35], color: burlywood}
    pose: {x: 139.55, y: 3}
    color: burlywood
    appearance: "pitchfork with long thin tines"
    details: "three long thin curved tines for lifting hay and straw"
    graspable: true
    movable: true
  - name: rake_1
    category: "rake"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.08, 0.4, 0.06], color: silver}
        - {type: box, size: [0.04, 0.04, 1], offset: [0, 0, 0.06], color: burlywood}
    pose: {x: 139.55, y: 4}
    color: burlywood
    appearance: "steel garden rake"
    details: "a row of short steel teeth for levelling soil"
    graspable: true
    movable: true
  - name: leaf_rake_1
    category: "rake"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.03, 0.5, 0.4], color: green}
        - {type: box, size: [0.04, 0.04, 1], offset: [0, 0, 0.4], color: burlywood}
    pose: {x: 139.55, y: 5}
    color: burlywood
    appearance: "green plastic leaf rake"
    details: "a fan of flexible plastic tines for gathering leaves"
    graspable: true
    movable: true
  - name: hoe_1
    category: "hoe"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.08, 0.15, 0.04], color: silver}
        - {type: box, size: [0.04, 0.04, 1], offset: [0, 0, 0.04], color: burlywood}
    pose: {x: 139.55, y: 6}
    color: burlywood
    appearance: "garden hoe"
    details: "a thin flat blade set at right angles to the handle, for scraping weeds"
    graspable: true
    movable: true
  - name: broom_1
    category: "broom"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.1, 0.45, 0.1], color: black}
        - {type: box, size: [0.04, 0.04, 1], offset: [0, 0, 0.1], color: burlywood}
    pose: {x: 139.55, y: 7}
    color: burlywood
    appearance: "stiff yard broom"
    details: "a wide head of stiff black bristles"
    graspable: true
    movable: true
  - name: sledgehammer_1
    category: "sledgehammer"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.1, 0.22, 0.1], color: dimgray}
        - {type: box, size: [0.04, 0.04, 0.8], offset: [0, 0, 0.1], color: burlywood}
    pose: {x: 139.55, y: 8}
    color: burlywood
    appearance: "sledgehammer"
    details: "a heavy steel head for knocking in fence posts"
    graspable: true
    movable: true
  - name: shelving_3
    category: "shelving unit"
    shape:
      type: composite
      parts:
        - {type: box, size: [3, 0.5, 0.03], offset: [0, 0, 0.4]}
        - {type: box, size: [3, 0.5, 0.03], offset: [0, 0, 1]}
        - {type: box, size: [3, 0.5, 0.03], offset: [0, 0, 1.6]}
        - {type: box, size: [0.04, 0.5, 1.9], offset: [-1.5, 0, 0]}
        - {type: box, size: [0.04, 0.5, 1.9], offset: [1.5, 0, 0]}
    pose: {x: 131, y: 11.45}
    color: gray
    appearance: "grey steel shelving unit"
    supports: true
  - name: staple_box_1
    category: "box"
    shape: {type: box, size: [0.3, 0.25, 0.2]}
    pose: {x: 130.2, y: 11.45, z: 1.03}
    color: tan
    appearance: "small cardboard box"
    details: "printed text: FENCING STAPLES 40 MM — 5 KG"
    graspable: true
    movable: true
    on: shelving_3
  - name: wire_coil_1
    category: "wire coil"
    shape: {type: cylinder, radius: 0.25, height: 0.15}
    pose: {x: 131.8, y: 11.45, z: 0.43}
    color: silver
    appearance: "coil of galvanised fencing wire"
    graspable: true
    movable: true
    on: shelving_3
  - name: drum_1
    category: "drum"
    shape: {type: cylinder, radius: 0.29, height: 0.88}
    pose: {x: 126, y: 12.7}
    color: royalblue
    appearance: "blue plastic drum"
    details: "the label reads: SEAWEED LIQUID FEED — 200 L"
  - name: drum_2
    category: "drum"
    shape: {type: cylinder, radius: 0.29, height: 0.88}
    pose: {x: 127.3, y: 12.7}
    color: royalblue
    appearance: "blue plastic drum"
    details: "the label reads: GLYPHOSATE HERBICIDE — HARMFUL — KEEP AWAY FROM WATER"
  - name: drum_3
    category: "drum"
    shape: {type: cylinder, radius: 0.29, height: 0.88}
    pose: {x: 128.6, y: 12.7}
    color: royalblue
    appearance: "blue plastic drum"
    details: "the label reads: COPPER OXYCHLORIDE FUNGICIDE — FOR APPLE AND PEAR TREES"
  - name: tarp_1
    category: "tarp"
    shape: {type: box, size: [0.75, 0.75, 1]}
    pose: {x: 128.6, y: 12.7}
    color: olive
    appearance: "green canvas tarp draped over something"
    graspable: true
    movable: true
    covers: drum_3
  - name: fertiliser_pallet_1
    category: "fertiliser sack"
    shape: {type: box, size: [1.2, 1, 1]}
    pose: {x: 134.5, y: 14.5}
    color: whitesmoke
    appearance: "pallet of white fertiliser sacks"
    details: "printed text: AMMONIUM NITRATE 34.5 % N — 600 KG"
  - name: knapsack_sprayer_1
    category: "sprayer"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.4, 0.25, 0.55]}
        - {type: box, size: [0.04, 0.04, 0.8], offset: [0.25, 0, 0], color: black}
    pose: {x: 137.5, y: 22.8}
    color: green
    appearance: "green knapsack sprayer"
    details: "a tag reads: HERBICIDE ONLY — RINSE AFTER USE"
    graspable: true
    movable: true
  - name: ppe_cabinet_1
    category: "cabinet"
    shape: {type: box, size: [0.6, 1, 1.8]}
    pose: {x: 139.4, y: 18}
    color: gray
    appearance: "grey metal cabinet"
    details: "the door reads: PPE — GLOVES, GOGGLES, RESPIRATORS"
  - name: spill_kit_1
    category: "spill kit"
    shape: {type: box, size: [0.6, 0.6, 0.8]}
    pose: {x: 125, y: 23.2}
    color: yellow
    appearance: "yellow spill kit bin"
    details: "the lid reads: CHEMICAL SPILL KIT — BREAK SEAL IN EMERGENCY"
  - name: hedge_1
    category: "hedge"
    shape: {type: box, size: [1, 18.5, 2.3]}
    pose: {x: 69, y: 33.75}
    color: darkgreen
    appearance: "dark green laurel hedge"
  - name: pickup_1
    category: "pickup truck"
    shape:
      type: composite
      parts:
        - {type: box, size: [5.3, 1.9, 0.7], offset: [0, 0, 0.35]}
        - {type: box, size: [2.3, 1.85, 0.8], offset: [0.9, 0, 1.05]}
        - {type: box, size: [2.4, 0.08, 0.45], offset: [-1.45, 0.91, 1.05]}
        - {type: box, size: [2.4, 0.08, 0.45], offset: [-1.45, -0.91, 1.05]}
        - {type: box, size: [0.08, 1.9, 0.45], offset: [-2.61, 0, 1.05]}
        - {type: box, size: [0.75, 0.25, 0.75], offset: [1.7, 0.85, 0], color: black}
        - {type: box, size: [0.75, 0.25, 0.75], offset: [1.7, -0.85, 0], color: black}
        - {type: box, size: [0.75, 0.25, 0.75], offset: [-1.6, 0.85, 0], color: black}
        - {type: box, size: [0.75, 0.25, 0.75], offset: [-1.6, -0.85, 0], color: black}
    pose: {x: 80, y: 31}
    color: silver
    appearance: "silver pickup truck"
    details: "the number plate reads: FP18 RWS; its load bed holds a roll of fencing wire"
  - name: pickup_2
    category: "pickup truck"
    shape:
      type: composite
      parts:
        - {type: box, size: [5.3, 1.9, 0.7], offset: [0, 0, 0.35]}
        - {type: box, size: [2.3, 1.85, 0.8], offset: [0.9, 0, 1.05]}
        - {type: box, size: [2.4, 0.08, 0.45], offset: [-1.45, 0.91, 1.05]}
        - {type: box, size: [2.4, 0.08, 0.45], offset: [-1.45, -0.91, 1.05]}
        - {type: box, size: [0.08, 1.9, 0.45], offset: [-2.61, 0, 1.05]}
        - {type: box, size: [0.75, 0.25, 0.75], offset: [1.7, 0.85, 0], color: black}
        - {type: box, size: [0.75, 0.25, 0.75], offset: [1.7, -0.85, 0], color: black}
        - {type: box, size: [0.75, 0.25, 0.75], offset: [-1.6, 0.85, 0], color: black}
        - {type: box, size: [0.75, 0.25, 0.75], offset: [-1.6, -0.85, 0], color: black}
    pose: {x: 80, y: 35}
    color: silver
    appearance: "silver pickup truck"
    details: "the number plate reads: FP20 NHK; its load bed is empty"
  - name: trailer_1
    category: "trailer"
    shape:
      type: composite
      parts:
        - {type: box, size: [7, 2.4, 0.1], offset: [0, 0, 0.85]}
        - {type: box, size: [7, 0.05, 0.25], offset: [0, 1.175, 0.95]}
        - {type: box, size: [7, 0.05, 0.25], offset: [0, -1.175, 0.95]}
        - {type: box, size: [1.8, 0.15, 0.15], offset: [4.4, 0, 0.6]}
        - {type: box, size: [0.8, 0.3, 0.8], offset: [-0.5, -0.95, 0], color: black}
        - {type: box, size: [0.8, 0.3, 0.8], offset: [-0.5, 0.95, 0], color: black}
        - {type: box, size: [0.8, 0.3, 0.8], offset: [0.5, -0.95, 0], color: black}
        - {type: box, size: [0.8, 0.3, 0.8], offset: [0.5, 0.95, 0], color: black}
    pose: {x: 118, y: 40}
    color: saddlebrown
    appearance: "flat wooden-deck farm trailer"
    details: "a flat timber deck 7 m long with low sides and a tractor drawbar; empty and ready to load"
  - name: trailer_2
    category: "trailer"
    shape:
      type: composite
      parts:
        - {type: box, size: [5, 2.3, 0.1], offset: [0, 0, 0.9]}
        - {type: box, size: [5, 0.08, 1], offset: [0, 1.11, 1]}
        - {type: box, size: [5, 0.08, 1], offset: [0, -1.11, 1]}
        - {type: box, size: [0.08, 2.3, 1], offset: [2.46, 0, 1]}
        - {type: box, size: [0.08, 2.3, 1], offset: [-2.46, 0, 1]}
        - {type: box, size: [4.8, 2.1, 0.9], offset: [0, 0, 1], color: dimgray}
        - {type: box, size: [1.6, 0.15, 0.15], offset: [3.3, 0, 0.6]}
        - {type: box, size: [0.9, 0.35, 0.9], offset: [0, -1, 0], color: black}
        - {type: box, size: [0.9, 0.35, 0.9], offset: [0, 1, 0], color: black}
    pose: {x: 102, y: 44}
    color: firebrick
    appearance: "red steel tipping trailer"
    details: "its high-sided steel body is heaped full of wet gravel for the tracks"
  - name: trailer_3
    category: "trailer"
    shape:
      type: composite
      parts:
        - {type: box, size: [3.6, 1.6, 1.4], offset: [0, 0, 0.6]}
        - {type: box, size: [1.4, 0.12, 0.12], offset: [2.5, 0, 0.5]}
        - {type: box, size: [0.8, 0.25, 0.8], offset: [0, -0.9, 0], color: black}
        - {type: box, size: [0.8, 0.25, 0.8], offset: [0, 0.9, 0], color: black}
    pose: {x: 88, y: 44}
    color: royalblue
    appearance: "blue water bowser trailer"
    details: "a 2000-litre water tank on a single axle; a stencil reads: DRINKING WATER FOR LIVESTOCK"
  - name: diesel_tank_1
    category: "fuel tank"
    shape: {type: box, size: [3, 1.6, 1.8]}
    pose: {x: 132, y: 30}
    color: darkgreen
    appearance: "green bunded diesel tank"
    details: "a plate reads: RED DIESEL — AGRICULTURAL USE ONLY — 2500 L"
  - name: round_bale_1
    category: "hay bale"
    shape: {type: cylinder, radius: 0.75, height: 1.2}
    pose: {x: 143, y: 2.2}
    color: goldenrod
    appearance: "round bale of hay"
  - name: round_bale_2
    category: "hay bale"
    shape: {type: cylinder, radius: 0.75, height: 1.2}
    pose: {x: 145, y: 2.2}
    color: goldenrod
    appearance: "round bale of hay"
  - name: round_bale_3
    category: "hay bale"
    shape: {type: cylinder, radius: 0.75, height: 1.2}
    pose: {x: 147, y: 2.2}
    color: goldenrod
    appearance: "round bale of hay"
  - name: round_bale_4
    category: "hay bale"
    shape: {type: cylinder, radius: 0.75, height: 1.2}
    pose: {x: 143, y: 4.1}
    color: goldenrod
    appearance: "round bale of hay"
  - name: round_bale_5
    category: "hay bale"
    shape: {type: cylinder, radius: 0.75, height: 1.2}
    pose: {x: 145, y: 4.1}
    color: goldenrod
    appearance: "round bale of hay"
  - name: round_bale_6
    category: "hay bale"
    shape: {type: cylinder, radius: 0.75, height: 1.2}
    pose: {x: 147, y: 4.1}
    color: goldenrod
    appearance: "round bale of hay"
  - name: bale_stack_1
    category: "hay bale"
    shape: {type: box, size: [2.4, 1.2, 1.8]}
    pose: {x: 168, y: 1.2}
    color: khaki
    appearance: "stack of small square hay bales"
  - name: bale_stack_2
    category: "hay bale"
    shape: {type: box, size: [2.4, 1.2, 1.8]}
    pose: {x: 171, y: 1.2}
    color: khaki
    appearance: "stack of small square hay bales"
  - name: feed_sacks_1
    category: "feed sack"
    shape: {type: box, size: [1.2, 1, 0.8]}
    pose: {x: 188, y: 4}
    color: tan
    appearance: "pallet of brown paper feed sacks"
    details: "printed text: EWE NUTS 18 % PROTEIN — 25 KG"
  - name: tarp_2
    category: "tarp"
    shape: {type: box, size: [1.3, 1.1, 0.9]}
    pose: {x: 188, y: 4}
    color: royalblue
    appearance: "blue plastic tarp draped over something"
    graspable: true
    movable: true
    covers: feed_sacks_1
  - name: telehandler_1
    category: "telehandler"
    shape:
      type: composite
      parts:
        - {type: box, size: [5, 2.2, 1.2], offset: [0, 0, 0.5]}
        - {type: box, size: [1.2, 1, 1.4], offset: [-0.5, 0.6, 1.7]}
        - {type: box, size: [4.5, 0.4, 0.4], offset: [0.8, -0.4, 1.8]}
        - {type: box, size: [0.3, 1.2, 0.1], offset: [3.2, -0.4, 1.9], color: black}
        - {type: box, size: [1.1, 0.45, 1.1], offset: [-1.6, -1, 0], color: black}
        - {type: box, size: [1.1, 0.45, 1.1], offset: [-1.6, 1, 0], color: black}
        - {type: box, size: [1.1, 0.45, 1.1], offset: [1.6, -1, 0], color: black}
        - {type: box, size: [1.1, 0.45, 1.1], offset: [1.6, 1, 0], color: black}
    pose: {x: 180, y: 14}
    color: gold
    appearance: "yellow telehandler"
    details: "a plate reads: MAX LIFT 3.5 T"
  - name: silo_1
    category: "silo"
    shape: {type: cylinder, radius: 3, height: 10}
    pose: {x: 188, y: 44}
    color: silver
    appearance: "grey steel grain silo"
    details: "a plate reads: FEED WHEAT — 60 T"
  - name: muck_spreader_1
    category: "muck spreader"
    shape:
      type: composite
      parts:
        - {type: box, size: [4.5, 2, 1.2], offset: [0, 0, 0.7]}
        - {type: box, size: [1.5, 0.15, 0.15], offset: [3, 0, 0.6]}
        - {type: box, size: [1, 0.35, 1], offset: [0, -1.1, 0], color: black}
        - {type: box, size: [1, 0.35, 1], offset: [0, 1.1, 0], color: black}
    pose: {x: 160, y: 40}
    color: firebrick
    appearance: "red muck spreader"
  - name: feed_bin_1
    category: "feed bin"
    shape: {type: cylinder, radius: 1.2, height: 4}
    pose: {x: 176, y: 44}
    color: darkgreen
    appearance: "green steel feed bin"
  - name: pallet_stack_2
    category: "pallet"
    shape: {type: box, size: [1.2, 1, 1.2]}
    pose: {x: 150, y: 30}
    color: tan
    appearance: "stack of wooden pallets"
  - name: pond_1
    category: "pond"
    shape: {type: box, size: [40, 30, 0.3]}
    pose: {x: 94, y: 73}
    color: darkolivegreen
    appearance: "dark green pond water"
    supports: true
  - name: duck_house_1
    category: "duck house"
    shape: {type: box, size: [1.2, 1.2, 0.9]}
    pose: {x: 75.2, y: 66}
    color: saddlebrown
    appearance: "small wooden floating duck house"
    on: pond_1
  - name: reeds_1
    category: "reeds"
    shape: {type: box, size: [1.4, 1.4, 1.6]}
    pose: {x: 74.8, y: 60}
    color: olive
    appearance: "clump of tall green reeds"
    on: pond_1
  - name: reeds_2
    category: "reeds"
    shape: {type: box, size: [1.4, 1.4, 1.6]}
    pose: {x: 113, y: 84}
    color: olive
    appearance: "clump of tall green reeds"
    on: pond_1
  - name: water_pump_1
    category: "water pump"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.6, 0.5, 0.45]}
        - {type: box, size: [0.5, 0.04, 0.04], offset: [0, 0.45, 0.2], color: black}
    pose: {x: 90, y: 56.6}
    color: red
    appearance: "red portable water pump"
    details: "a plate reads: IRRIGATION PUMP 3\" — PETROL"
    movable: true
  - name: life_ring_1
    category: "life ring"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.08, 0.08, 1.6], color: saddlebrown}
        - {type: box, size: [0.7, 0.1, 0.7], offset: [0, 0.09, 0.8]}
    pose: {x: 110, y: 89.5}
    color: orangered
    appearance: "orange life ring on a post"
    details: "the ring reads: FERNHOLM — THROW, DON'T GO"
  - name: sign_4
    category: "sign"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.08, 0.08, 1.6], offset: [0, 0, 0], color: gray}
        - {type: box, size: [0.8, 0.04, 0.6], offset: [0, 0.06, 1]}
    pose: {x: 78, y: 90}
    color: gold
    appearance: "yellow warning sign"
    details: "the sign reads: DANGER — DEEP WATER — NO SWIMMING"
  - name: bench_4
    category: "bench"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.8, 0.45, 0.05], offset: [0, 0, 0.42]}
        - {type: box, size: [0.06, 0.4, 0.42], offset: [-0.8, 0, 0], color: black}
        - {type: box, size: [0.06, 0.4, 0.42], offset: [0.8, 0, 0], color: black}
        - {type: box, size: [1.8, 0.05, 0.4], offset: [0, 0.2, 0.5]}
    pose: {x: 100, y: 91, yaw_deg: 180}
    color: saddlebrown
    appearance: "wooden park bench"
  - name: tree_6
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.35, height: 2.5, color: saddlebrown}
        - {type: cylinder, radius: 3.5, height: 4, offset: [0, 0, 2.5], color: olivedrab}
    pose: {x: 71.5, y: 91.5}
    color: olivedrab
    appearance: "weeping willow tree"
  - name: weather_station_1
    category: "weather station"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.05, height: 3}
        - {type: box, size: [1, 0.05, 0.05], offset: [0, 0, 2.6]}
        - {type: box, size: [0.3, 0.3, 0.12], offset: [0.45, 0, 2.65]}
        - {type: box, size: [0.5, 0.05, 0.4], offset: [0, 0.08, 1.6], color: midnightblue}
        - {type: box, size: [0.3, 0.2, 0.4], offset: [0, -0.15, 0.9], color: white}
        - {type: box, size: [0.2, 0.2, 0.3], offset: [-0.45, 0, 2.65], color: white}
    pose: {x: 157, y: 72}
    color: silver
    appearance: "weather station with an anemometer and a solar panel"
    details: "a plate on the logger box reads: FERNHOLM MET STATION 2 — DO NOT DISTURB"
  - name: plot_marker_1
    category: "plot marker"
    shape: {type: cylinder, radius: 0.04, height: 1}
    pose: {x: 124, y: 54}
    color: white
    appearance: "white plot marker post"
    details: "the tag reads: PLOT V1 — CARROT — ORGANIC N TRIAL"
  - name: plot_marker_2
    category: "plot marker"
    shape: {type: cylinder, radius: 0.04, height: 1}
    pose: {x: 150, y: 54}
    color: white
    appearance: "white plot marker post"
    details: "the tag reads: PLOT V2 — ONION — IRRIGATION TRIAL"
  - name: plot_marker_3
    category: "plot marker"
    shape: {type: cylinder, radius: 0.04, height: 1}
    pose: {x: 176, y: 54}
    color: white
    appearance: "white plot marker post"
    details: "the tag reads: PLOT V3 — POTATO — BLIGHT SCREENING"
  - name: plot_marker_4
    category: "plot marker"
    shape: {type: cylinder, radius: 0.04, height: 1}
    pose: {x: 124, y: 82}
    color: white
    appearance: "white plot marker post"
    details: "the tag reads: PLOT V4 — LEEK — CONTROL"
  - name: netting_tunnel_1
    category: "netting tunnel"
    shape: {type: box, size: [12, 1.2, 0.8]}
    pose: {x: 140, y: 62}
    color: whitesmoke
    appearance: "low tunnel of white insect netting"
  - name: sprinkler_1
    category: "sprinkler"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.03, height: 0.6}
        - {type: cylinder, radius: 0.08, height: 0.1, offset: [0, 0, 0.6]}
    pose: {x: 166, y: 62}
    color: dimgray
    appearance: "irrigation sprinkler on a stand"
  - name: scarecrow_1
    category: "scarecrow"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.08, 0.08, 1.9], color: saddlebrown}
        - {type: box, size: [1.4, 0.08, 0.08], offset: [0, 0, 1.4]}
        - {type: box, size: [0.5, 0.3, 0.7], offset: [0, 0, 0.9], color: steelblue}
        - {type: box, size: [0.3, 0.3, 0.3], offset: [0, 0, 1.75], color: wheat}
    pose: {x: 182, y: 88}
    color: steelblue
    appearance: "scarecrow in a blue shirt and straw hat"
  - name: field_sign_1
    category: "sign"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.08, 0.08, 1.6], offset: [-0.7, 0, 0]}
        - {type: box, size: [0.08, 0.08, 1.6], offset: [0.7, 0, 0]}
        - {type: box, size: [1.6, 0.04, 0.7], offset: [0, 0.06, 0.9]}
    pose: {x: 72, y: 103}
    color: white
    appearance: "white field sign"
    details: "the board reads: BARLEY VARIETY TRIAL B1-B24 — NO ENTRY WITHOUT PERMIT"
  - name: field_sign_2
    category: "sign"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.08, 0.08, 1.6], offset: [-0.7, 0, 0]}
        - {type: box, size: [0.08, 0.08, 1.6], offset: [0.7, 0, 0]}
        - {type: box, size: [1.6, 0.04, 0.7], offset: [0, 0.06, 0.9]}
    pose: {x: 72, y: 152}
    color: white
    appearance: "white field sign"
    details: "the board reads: WINTER WHEAT TRIAL W1-W30 — FUNGICIDE PROGRAMME"
  - name: rain_gauge_1
    category: "rain gauge"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.08, 0.08, 1], color: saddlebrown}
        - {type: cylinder, radius: 0.07, height: 0.3, offset: [0, 0, 1], color: white}
    pose: {x: 99, y: 125}
    color: white
    appearance: "rain gauge on a post"
  - name: bird_scarer_1
    category: "bird scarer"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.6, 0.4, 0.5]}
        - {type: cylinder, radius: 0.08, height: 0.9, offset: [0.2, 0, 0.5], color: gray}
    pose: {x: 115, y: 138}
    color: darkgreen
    appearance: "green gas-powered bird scarer cannon"
  - name: combine_1
    category: "combine harvester"
    shape:
      type: composite
      parts:
        - {type: box, size: [3.2, 7, 2.6], offset: [0, 0, 0.8]}
        - {type: box, size: [2, 2, 1.4], offset: [0, 2, 3.4]}
        - {type: box, size: [6, 1.6, 1], offset: [0, 4.3, 0.3]}
        - {type: box, size: [0.6, 1.6, 1.6], offset: [-1.5, 1.8, 0], color: black}
        - {type: box, size: [0.6, 1.6, 1.6], offset: [1.5, 1.8, 0], color: black}
        - {type: box, size: [0.4, 1, 1], offset: [-1.3, -2.5, 0], color: black}
        - {type: box, size: [0.4, 1, 1], offset: [1.3, -2.5, 0], color: black}
    pose: {x: 110, y: 190}
    color: firebrick
    appearance: "red combine harvester"
    details: "the side reads: AXIAL-FLOW 7250"
  - name: apple_tree_1
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.15, height: 1.3, color: saddlebrown}
        - {type: cylinder, radius: 1.8, height: 2.2, offset: [0, 0, 1.3], color: green}
    pose: {x: 138, y: 107}
    color: green
    appearance: "apple tree with red apples"
  - name: apple_tree_2
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.15, height: 1.3, color: saddlebrown}
        - {type: cylinder, radius: 1.8, height: 2.2, offset: [0, 0, 1.3], color: green}
    pose: {x: 154, y: 107}
    color: green
    appearance: "apple tree with red apples"
  - name: apple_tree_3
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.15, height: 1.3, color: saddlebrown}
        - {type: cylinder, radius: 1.8, height: 2.2, offset: [0, 0, 1.3], color: green}
    pose: {x: 170, y: 107}
    color: green
    appearance: "apple tree with red apples"
  - name: apple_tree_4
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.15, height: 1.3, color: saddlebrown}
        - {type: cylinder, radius: 1.8, height: 2.2, offset: [0, 0, 1.3], color: green}
    pose: {x: 186, y: 107}
    color: green
    appearance: "apple tree with red apples"
  - name: apple_tree_5
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.15, height: 1.3, color: saddlebrown}
        - {type: cylinder, radius: 1.8, height: 2.2, offset: [0, 0, 1.3], color: green}
    pose: {x: 138, y: 121}
    color: green
    appearance: "apple tree with red apples"
  - name: apple_tree_6
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.15, height: 1.3, color: saddlebrown}
        - {type: cylinder, radius: 1.8, height: 2.2, offset: [0, 0, 1.3], color: green}
    pose: {x: 154, y: 121}
    color: green
    appearance: "apple tree with red apples"
  - name: apple_tree_7
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.15, height: 1.3, color: saddlebrown}
        - {type: cylinder, radius: 1.8, height: 2.2, offset: [0, 0, 1.3], color: green}
    pose: {x: 170, y: 121}
    color: green
    appearance: "apple tree with red apples"
  - name: apple_tree_8
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.15, height: 1.3, color: saddlebrown}
        - {type: cylinder, radius: 1.8, height: 2.2, offset: [0, 0, 1.3], color: green}
    pose: {x: 186, y: 121}
    color: green
    appearance: "apple tree with red apples"
  - name: apple_tree_9
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.15, height: 1.3, color: saddlebrown}
        - {type: cylinder, radius: 1.8, height: 2.2, offset: [0, 0, 1.3], color: green}
    pose: {x: 138, y: 135}
    color: green
    appearance: "apple tree with red apples"
  - name: apple_tree_10
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.15, height: 1.3, color: saddlebrown}
        - {type: cylinder, radius: 1.8, height: 2.2, offset: [0, 0, 1.3], color: green}
    pose: {x: 154, y: 135}
    color: green
    appearance: "apple tree with red apples"
  - name: apple_tree_11
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.15, height: 1.3, color: saddlebrown}
        - {type: cylinder, radius: 1.8, height: 2.2, offset: [0, 0, 1.3], color: green}
    pose: {x: 170, y: 135}
    color: green
    appearance: "apple tree with red apples"
  - name: apple_tree_12
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.15, height: 1.3, color: saddlebrown}
        - {type: cylinder, radius: 1.8, height: 2.2, offset: [0, 0, 1.3], color: green}
    pose: {x: 186, y: 135}
    color: green
    appearance: "apple tree with red apples"
  - name: apple_tree_13
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.15, height: 1.3, color: saddlebrown}
        - {type: cylinder, radius: 1.8, height: 2.2, offset: [0, 0, 1.3], color: green}
    pose: {x: 138, y: 149}
    color: green
    appearance: "apple tree with red apples"
  - name: apple_tree_14
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.15, height: 1.3, color: saddlebrown}
        - {type: cylinder, radius: 1.8, height: 2.2, offset: [0, 0, 1.3], color: green}
    pose: {x: 154, y: 149}
    color: green
    appearance: "apple tree with red apples"
  - name: apple_tree_15
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.15, height: 1.3, color: saddlebrown}
        - {type: cylinder, radius: 1.8, height: 2.2, offset: [0, 0, 1.3], color: green}
    pose: {x: 170, y: 149}
    color: green
    appearance: "apple tree with red apples"
  - name: apple_tree_16
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.15, height: 1.3, color: saddlebrown}
        - {type: cylinder, radius: 1.8, height: 2.2, offset: [0, 0, 1.3], color: green}
    pose: {x: 186, y: 149}
    color: green
    appearance: "apple tree with red apples"
  - name: beehive_1
    category: "beehive"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.5, 0.5, 0.35], color: dimgray}
        - {type: box, size: [0.5, 0.5, 0.6], offset: [0, 0, 0.35]}
    pose: {x: 192, y: 104}
    color: white
    appearance: "white wooden beehive"
    details: "a number painted on the roof: HIVE 1"
  - name: beehive_2
    category: "beehive"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.5, 0.5, 0.35], color: dimgray}
        - {type: box, size: [0.5, 0.5, 0.6], offset: [0, 0, 0.35]}
    pose: {x: 192, y: 106}
    color: white
    appearance: "white wooden beehive"
    details: "a number painted on the roof: HIVE 2"
  - name: beehive_3
    category: "beehive"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.5, 0.5, 0.35], color: dimgray}
        - {type: box, size: [0.5, 0.5, 0.6], offset: [0, 0, 0.35]}
    pose: {x: 192, y: 108}
    color: white
    appearance: "white wooden beehive"
    details: "a number painted on the roof: HIVE 3"
  - name: beehive_4
    category: "beehive"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.5, 0.5, 0.35], color: dimgray}
        - {type: box, size: [0.5, 0.5, 0.6], offset: [0, 0, 0.35]}
    pose: {x: 192, y: 110}
    color: white
    appearance: "white wooden beehive"
    details: "a number painted on the roof: HIVE 4"
  - name: apple_crate_1
    category: "crate"
    shape: {type: box, size: [1.2, 1, 0.75]}
    pose: {x: 155, y: 124}
    color: burlywood
    appearance: "large wooden apple crate"
  - name: apple_crate_2
    category: "crate"
    shape: {type: box, size: [1.2, 1, 0.75]}
    pose: {x: 156.5, y: 124}
    color: burlywood
    appearance: "large wooden apple crate"
  - name: orchard_ladder_1
    category: "ladder"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.6, 0.08, 2.4], offset: [0, -0.4, 0]}
        - {type: box, size: [0.08, 0.08, 2.4], offset: [0, 0.4, 0]}
    pose: {x: 168, y: 134}
    color: silver
    appearance: "aluminium orchard tripod ladder"
  - name: picnic_table_3
    category: "picnic table"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.8, 0.8, 0.05], offset: [0, 0, 0.72]}
        - {type: box, size: [1.8, 0.3, 0.05], offset: [0, 0.65, 0.42]}
        - {type: box, size: [1.8, 0.3, 0.05], offset: [0, -0.65, 0.42]}
        - {type: box, size: [0.08, 1.6, 0.42], offset: [-0.7, 0, 0]}
        - {type: box, size: [0.08, 1.6, 0.42], offset: [0.7, 0, 0]}
        - {type: box, size: [0.08, 0.08, 0.3], offset: [-0.7, 0, 0.42]}
        - {type: box, size: [0.08, 0.08, 0.3], offset: [0.7, 0, 0.42]}
    pose: {x: 140, y: 175}
    color: peru
    appearance: "wooden picnic table with benches"
    supports: true
  - name: picnic_table_4
    category: "picnic table"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.8, 0.8, 0.05], offset: [0, 0, 0.72]}
        - {type: box, size: [1.8, 0.3, 0.05], offset: [0, 0.65, 0.42]}
        - {type: box, size: [1.8, 0.3, 0.05], offset: [0, -0.65, 0.42]}
        - {type: box, size: [0.08, 1.6, 0.42], offset: [-0.7, 0, 0]}
        - {type: box, size: [0.08, 1.6, 0.42], offset: [0.7, 0, 0]}
        - {type: box, size: [0.08, 0.08, 0.3], offset: [-0.7, 0, 0.42]}
        - {type: box, size: [0.08, 0.08, 0.3], offset: [0.7, 0, 0.42]}
    pose: {x: 150, y: 186}
    color: peru
    appearance: "wooden picnic table with benches"
    supports: true
  - name: tree_8
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.3, height: 3, color: saddlebrown}
        - {type: cylinder, radius: 3, height: 4, offset: [0, 0, 3], color: forestgreen}
    pose: {x: 160, y: 194}
    color: forestgreen
    appearance: "large oak tree"
  - name: tree_9
    category: "tree"
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.3, height: 3, color: saddlebrown}
        - {type: cylinder, radius: 3, height: 4, offset: [0, 0, 3], color: forestgreen}
    pose: {x: 134, y: 166}
    color: forestgreen
    appearance: "large oak tree"
  - name: bench_5
    category: "bench"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.8, 0.45, 0.05], offset: [0, 0, 0.42]}
        - {type: box, size: [0.06, 0.4, 0.42], offset: [-0.8, 0, 0], color: black}
        - {type: box, size: [0.06, 0.4, 0.42], offset: [0.8, 0, 0], color: black}
        - {type: box, size: [1.8, 0.05, 0.4], offset: [0, 0.2, 0.5]}
    pose: {x: 150, y: 163}
    color: saddlebrown
    appearance: "wooden park bench"
  - name: bin_3
    category: "bin"
    shape: {type: cylinder, radius: 0.3, height: 0.9}
    pose: {x: 155, y: 163}
    color: black
    appearance: "black metal litter bin"
  - name: trailer_4
    category: "trailer"
    shape:
      type: composite
      parts:
        - {type: box, size: [5.5, 0.12, 0.12], offset: [0, 0.5, 0.55]}
        - {type: box, size: [5.5, 0.12, 0.12], offset: [0, -0.5, 0.55]}
        - {type: box, size: [0.12, 1.6, 0.12], offset: [-1, 0, 0.45]}
        - {type: box, size: [0.12, 1.6, 0.12], offset: [1, 0, 0.45]}
        - {type: box, size: [1.8, 0.12, 0.12], offset: [3.6, 0, 0.45]}
        - {type: box, size: [0.6, 0.2, 0.6], offset: [0, -0.8, 0], color: black}
        - {type: box, size: [0.6, 0.2, 0.6], offset: [0, 0.8, 0], color: black}
    pose: {x: 175, y: 184, yaw_deg: 90}
    color: silver
    appearance: "galvanised boat trailer"
    details: "padded rails shaped to cradle a hull; there is no flat deck"
    supports: true
  - name: motorboat_1
    category: "boat"
    shape:
      type: composite
      parts:
        - {type: box, size: [5, 1.9, 0.8]}
        - {type: box, size: [0.6, 0.8, 0.8], offset: [0.4, 0, 0.8], color: whitesmoke}
        - {type: box, size: [0.4, 0.4, 0.8], offset: [-2.6, 0, 0.3], color: black}
    pose: {x: 175, y: 184, yaw_deg: 90}
    color: white
    appearance: "white fibreglass motorboat with an outboard motor"
    details: "the hull reads: FERNHOLM SURVEY 1 — NOT FOR HIRE"
    on: trailer_4
  - name: kayak_rack_1
    category: "kayak rack"
    shape:
      type: composite
      parts:
        - {type: box, size: [3.2, 0.7, 0.04], offset: [0, 0, 0.4]}
        - {type: box, size: [3.2, 0.7, 0.04], offset: [0, 0, 0.9]}
        - {type: box, size: [3.2, 0.7, 0.04], offset: [0, 0, 1.4]}
        - {type: box, size: [0.06, 0.7, 1.6], offset: [-1.6, 0, 0]}
        - {type: box, size: [0.06, 0.7, 1.6], offset: [1.6, 0, 0]}
    pose: {x: 176, y: 198.5}
    color: saddlebrown
    appearance: "wooden kayak rack"
    supports: true
  - name: kayak_1
    category: "kayak"
    shape: {type: box, size: [3, 0.6, 0.3]}
    pose: {x: 176, y: 198.5, z: 0.44}
    color: red
    appearance: "red plastic kayak"
    on: kayak_rack_1
  - name: kayak_2
    category: "kayak"
    shape: {type: box, size: [3, 0.6, 0.3]}
    pose: {x: 176, y: 198.5, z: 0.94}
    color: gold
    appearance: "yellow plastic kayak"
    on: kayak_rack_1
  - name: outboard_tank_1
    category: "fuel tank"
    shape: {type: box, size: [0.5, 0.3, 0.3]}
    pose: {x: 170, y: 163}
    color: red
    appearance: "red plastic outboard fuel tank"
    details: "a label reads: PETROL/OIL 100:1 — OUTBOARD ONLY"
    graspable: true
    movable: true
  - name: river_1
    category: "river"
    shape:
      type: composite
      parts:
        - {type: box, size: [18, 50, 0.3], offset: [0, -75, 0]}
        - {type: box, size: [18, 50, 0.3], offset: [0, -25, 0]}
        - {type: box, size: [18, 50, 0.3], offset: [0, 25, 0]}
        - {type: box, size: [18, 50, 0.3], offset: [0, 75, 0]}
    pose: {x: 211, y: 100}
    color: darkslategray
    appearance: "dark green river water"
    supports: true
  - name: jetty_1
    category: "jetty"
    shape:
      type: composite
      parts:
        - {type: box, size: [10, 2, 0.2]}
        - {type: cylinder, radius: 0.12, height: 0.9, offset: [4.8, -0.9, 0], color: saddlebrown}
        - {type: cylinder, radius: 0.12, height: 0.9, offset: [4.8, 0.9, 0], color: saddlebrown}
    pose: {x: 207, y: 164, z: 0.3}
    color: burlywood
    appearance: "wooden jetty"
    on: river_1
  - name: rowing_boat_1
    category: "boat"
    shape:
      type: composite
      parts:
        - {type: box, size: [3.6, 1.3, 0.12]}
        - {type: box, size: [3.6, 0.06, 0.45], offset: [0, 0.62, 0.12]}
        - {type: box, size: [3.6, 0.06, 0.45], offset: [0, -0.62, 0.12]}
        - {type: box, size: [0.06, 1.18, 0.45], offset: [1.77, 0, 0.12]}
        - {type: box, size: [0.06, 1.18, 0.45], offset: [-1.77, 0, 0.12]}
        - {type: box, size: [0.25, 1.18, 0.04], offset: [0.3, 0, 0.35]}
        - {type: box, size: [0.25, 1.18, 0.04], offset: [-1.1, 0, 0.35]}
    pose: {x: 203, y: 149.5, z: 0.3, yaw_deg: 90}
    color: silver
    appearance: "grey aluminium rowing boat"
    details: "a tag on the bow reads: OUT OF SERVICE — HULL LEAKS"
    on: river_1
  - name: rowing_boat_2
    category: "boat"
    shape:
      type: composite
      parts:
        - {type: box, size: [3.6, 1.3, 0.12]}
        - {type: box, size: [3.6, 0.06, 0.45], offset: [0, 0.62, 0.12]}
        - {type: box, size: [3.6, 0.06, 0.45], offset: [0, -0.62, 0.12]}
        - {type: box, size: [0.06, 1.18, 0.45], offset: [1.77, 0, 0.12]}
        - {type: box, size: [0.06, 1.18, 0.45], offset: [-1.77, 0, 0.12]}
        - {type: box, size: [0.25, 1.18, 0.04], offset: [0.3, 0, 0.35]}
        - {type: box, size: [0.25, 1.18, 0.04], offset: [-1.1, 0, 0.35]}
    pose: {x: 203, y: 155, z: 0.3, yaw_deg: 90}
    color: silver
    appearance: "grey aluminium rowing boat"
    details: "a tag on the bow reads: RESERVED — WATER SAMPLING TEAM"
    on: river_1
  - name: rowing_boat_3
    category: "boat"
    shape:
      type: composite
      parts:
        - {type: box, size: [3.6, 1.3, 0.12]}
        - {type: box, size: [3.6, 0.06, 0.45], offset: [0, 0.62, 0.12]}
        - {type: box, size: [3.6, 0.06, 0.45], offset: [0, -0.62, 0.12]}
        - {type: box, size: [0.06, 1.18, 0.45], offset: [1.77, 0, 0.12]}
        - {type: box, size: [0.06, 1.18, 0.45], offset: [-1.77, 0, 0.12]}
        - {type: box, size: [0.25, 1.18, 0.04], offset: [0.3, 0, 0.35]}
        - {type: box, size: [0.25, 1.18, 0.04], offset: [-1.1, 0, 0.35]}
    pose: {x: 203, y: 167.8, z: 0.3, yaw_deg: 90}
    color: silver
    appearance: "grey aluminium rowing boat"
    details: "a tag on the bow reads: VISITOR HIRE — ASK AT RECEPTION"
    on: river_1
  - name: bollard_1
    category: "bollard"
    shape: {type: cylinder, radius: 0.15, height: 0.5}
    pose: {x: 201.6, y: 152.3}
    color: black
    appearance: "black iron mooring bollard"
  - name: bollard_2
    category: "bollard"
    shape: {type: cylinder, radius: 0.15, height: 0.5}
    pose: {x: 201.6, y: 166.5}
    color: black
    appearance: "black iron mooring bollard"
  - name: life_ring_2
    category: "life ring"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.08, 0.08, 1.6], color: saddlebrown}
        - {type: box, size: [0.7, 0.1, 0.7], offset: [0, 0.09, 0.8]}
    pose: {x: 187, y: 161}
    color: orangered
    appearance: "orange life ring on a post"
    details: "the ring reads: FERNHOLM — THROW, DON'T GO"
  - name: canoe_stand_1
    category: "trestle"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.1, 1, 0.7], offset: [-1.2, 0, 0]}
        - {type: box, size: [0.1, 1, 0.7], offset: [1.2, 0, 0]}
    pose: {x: 197, y: 178, yaw_deg: 90}
    color: saddlebrown
    appearance: "pair of wooden trestles"
    supports: true
  - name: canoe_1
    category: "canoe"
    shape: {type: box, size: [4.8, 0.85, 0.4]}
    pose: {x: 197, y: 178, z: 0.7, yaw_deg: 90}
    color: seagreen
    appearance: "green open canoe"
    on: canoe_stand_1
  - name: bench_6
    category: "bench"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.5, 2.6, 0.05], offset: [0, 0, 0.4]}
        - {type: box, size: [0.45, 0.06, 0.4], offset: [0, -1.2, 0]}
        - {type: box, size: [0.45, 0.06, 0.4], offset: [0, 1.2, 0]}
    pose: {x: 184.5, y: 186}
    color: burlywood
    appearance: "long wooden bench"
    supports: true
  - name: life_jacket_1
    category: "life jacket"
    shape: {type: box, size: [0.45, 0.35, 0.08]}
    pose: {x: 184.5, y: 185}
    color: orangered
    appearance: "orange life jacket"
    details: "a size label reads: ADULT 70+ KG"
    graspable: true
    movable: true
    on: bench_6
  - name: life_jacket_2
    category: "life jacket"
    shape: {type: box, size: [0.45, 0.35, 0.08]}
    pose: {x: 184.5, y: 185.65}
    color: orangered
    appearance: "orange life jacket"
    details: "a size label reads: ADULT 50-70 KG"
    graspable: true
    movable: true
    on: bench_6
  - name: life_jacket_3
    category: "life jacket"
    shape: {type: box, size: [0.45, 0.35, 0.08]}
    pose: {x: 184.5, y: 186.3}
    color: orangered
    appearance: "orange life jacket"
    details: "a size label reads: ADULT 70+ KG"
    graspable: true
    movable: true
    on: bench_6
  - name: life_jacket_4
    category: "life jacket"
    shape: {type: box, size: [0.32, 0.26, 0.07]}
    pose: {x: 184.5, y: 186.95}
    color: orangered
    appearance: "orange life jacket"
    details: "a size label reads: CHILD 15-30 KG"
    graspable: true
    movable: true
    on: bench_6
  - name: tarp_3
    category: "tarp"
    shape: {type: box, size: [0.42, 0.36, 0.13]}
    pose: {x: 184.5, y: 186.95}
    color: royalblue
    appearance: "folded blue canvas tarp"
    graspable: true
    movable: true
    covers: life_jacket_4
    on: bench_6
  - name: oar_1
    category: "oar"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.04, 0.15, 0.5]}
        - {type: box, size: [0.04, 0.04, 1.7], offset: [0, 0, 0.5]}
    pose: {x: 201.4, y: 174}
    color: burlywood
    appearance: "wooden oar"
    graspable: true
    movable: true
  - name: oar_2
    category: "oar"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.04, 0.15, 0.5]}
        - {type: box, size: [0.04, 0.04, 1.7], offset: [0, 0, 0.5]}
    pose: {x: 201.4, y: 174.5}
    color: burlywood
    appearance: "wooden oar"
    graspable: true
    movable: true
  - name: workbench_2
    category: "workbench"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.8, 2, 0.06], offset: [0, 0, 0.9]}
        - {type: box, size: [0.06, 0.06, 0.9], offset: [-0.35, -0.95, 0]}
        - {type: box, size: [0.06, 0.06, 0.9], offset: [-0.35, 0.95, 0]}
        - {type: box, size: [0.06, 0.06, 0.9], offset: [0.35, -0.95, 0]}
        - {type: box, size: [0.06, 0.06, 0.9], offset: [0.35, 0.95, 0]}
    pose: {x: 201.2, y: 186}
    color: burlywood
    appearance: "wooden workbench"
    supports: true
  - name: rope_1
    category: "rope"
    shape: {type: cylinder, radius: 0.2, height: 0.12}
    pose: {x: 201.2, y: 185.5}
    color: royalblue
    appearance: "coil of blue rope"
    graspable: true
    movable: true
    on: workbench_2
  - name: varnish_1
    category: "paint can"
    shape: {type: cylinder, radius: 0.09, height: 0.2}
    pose: {x: 201.2, y: 186.6}
    color: silver
    appearance: "metal paint can"
    details: "the label reads: YACHT VARNISH — CLEAR GLOSS"
    graspable: true
    movable: true
    on: workbench_2
  - name: shelving_4
    category: "shelving unit"
    shape:
      type: composite
      parts:
        - {type: box, size: [3, 0.6, 0.03], offset: [0, 0, 0.4]}
        - {type: box, size: [3, 0.6, 0.03], offset: [0, 0, 1]}
        - {type: box, size: [3, 0.6, 0.03], offset: [0, 0, 1.6]}
        - {type: box, size: [0.04, 0.6, 1.9], offset: [-1.5, 0, 0]}
        - {type: box, size: [0.04, 0.6, 1.9], offset: [1.5, 0, 0]}
    pose: {x: 190, y: 199.3}
    color: gray
    appearance: "grey steel shelving unit"
    supports: true
  - name: first_aid_kit_1
    category: "first aid kit"
    shape: {type: box, size: [0.4, 0.15, 0.3]}
    pose: {x: 189, y: 199.3, z: 1.03}
    color: green
    appearance: "green first aid box"
    details: "a white cross and the words: FIRST AID — BOATHOUSE"
    graspable: true
    movable: true
    on: shelving_4
  - name: paddle_1
    category: "paddle"
    shape: {type: box, size: [2.1, 0.18, 0.04]}
    pose: {x: 190, y: 199.3, z: 0.43}
    color: black
    appearance: "black kayak paddle"
    graspable: true
    movable: true
    on: shelving_4
  - name: outboard_motor_1
    category: "outboard motor"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.6, 0.6, 0.9], color: dimgray}
        - {type: box, size: [0.5, 0.4, 0.5], offset: [0, 0, 0.9]}
        - {type: box, size: [0.15, 0.15, 0.8], offset: [0, 0, 1.4], color: black}
    pose: {x: 196, y: 198}
    color: black
    appearance: "black outboard motor on a stand"
  - name: bench_7
    category: "bench"
    shape:
      type: composite
      parts:
        - {type: box, size: [1.8, 0.45, 0.05], offset: [0, 0, 0.42]}
        - {type: box, size: [0.06, 0.4, 0.42], offset: [-0.8, 0, 0], color: black}
        - {type: box, size: [0.06, 0.4, 0.42], offset: [0.8, 0, 0], color: black}
        - {type: box, size: [1.8, 0.05, 0.4], offset: [0, 0.2, 0.5]}
    pose: {x: 196, y: 60, yaw_deg: -90}
    color: saddlebrown
    appearance: "wooden park bench"
  - name: life_ring_4
    category: "life ring"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.08, 0.08, 1.6], color: saddlebrown}
        - {type: box, size: [0.7, 0.1, 0.7], offset: [0, 0.09, 0.8]}
    pose: {x: 200.8, y: 100, yaw_deg: 90}
    color: orangered
    appearance: "orange life ring on a post"
    details: "the ring reads: FERNHOLM — THROW, DON'T GO"
  - name: sign_6
    category: "sign"
    shape:
      type: composite
      parts:
        - {type: box, size: [0.08, 0.08, 1.6], offset: [0, 0, 0], color: saddlebrown}
        - {type: box, size: [0.8, 0.04, 0.6], offset: [0, 0.06, 1]}
    pose: {x: 195, y: 30}
    color: white
    appearance: "white notice sign on a post"
    details: "the sign reads: NO FISHING FROM THE BANK — PERMITS AT RECEPTION"
