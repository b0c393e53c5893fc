name: firestation
description: >-
  A single-storey two-engine fire station (32 x 18 m, 576 m²). The apparatus bay takes
  the west half: two red fire engines nose to the roller doors, a rescue-equipment shelf
  and a fuel spill pallet. Off the back of the bay open the hose drying area, the gear
  room (turnout racks, air cylinders) and a small workshop. A corridor runs along the
  bay; east of it lie the office, the watch room and a fitness room off a hallway, the
  kitchen opening into the mess room, and the dormitory with its shower room.
bounds: [0, 0, 32, 18]
surfaces:
  floor: grey sealed concrete floor
  wall: cream painted block wall
  floor_color: "#b8b8b8"
  wall_color: "#efe8d8"

walls:
  # ------------------------------------------------------------ exterior (tall bay shell)
  - {from: [0, 0], to: [32, 0], height: 4.5}
  - {from: [32, 0], to: [32, 18], height: 4.5}
  - {from: [32, 18], to: [0, 18], height: 4.5}
  - {from: [0, 18], to: [0, 0], height: 4.5}
  # ------------------------------------------------------------ back of the bay (y = 12)
  # doors: hose drying area x 1.5..3.5 (wide, for hose carts), gear room x 6.8..8.2,
  # workshop x 11..12.4
  - {from: [0, 12], to: [1.5, 12], height: 4.5}
  - {from: [3.5, 12], to: [6.8, 12], height: 4.5}
  - {from: [8.2, 12], to: [11, 12], height: 4.5}
  - {from: [12.4, 12], to: [14, 12], height: 4.5}
  - {from: [5, 12], to: [5, 18]}          # hose drying | gear room
  - {from: [10, 12], to: [10, 18]}        # gear room | workshop
  # ------------------------------------------------------------ bay / workshop | corridor (x = 14)
  # doors: bay y 3..4.4 and y 8..9.4, workshop y 15..16.4
  - {from: [14, 0], to: [14, 3], height: 4.5}
  - {from: [14, 4.4], to: [14, 8], height: 4.5}
  - {from: [14, 9.4], to: [14, 15]}
  - {from: [14, 16.4], to: [14, 18]}
  # ------------------------------------------------------------ corridor | east wing (x = 16)
  # doors: office y 2..3.4, hallway opening y 6..8, kitchen y 10..11.4, dormitory y 15..16.4
  - {from: [16, 0], to: [16, 2]}
  - {from: [16, 3.4], to: [16, 6]}
  - {from: [16, 8], to: [16, 10]}
  - {from: [16, 11.4], to: [16, 15]}
  - {from: [16, 16.4], to: [16, 18]}
  # ------------------------------------------------------------ south rooms | hallway (y = 6)
  # doors: watch room x 23..24.4, fitness room x 28..29.4
  - {from: [16, 6], to: [23, 6]}
  - {from: [24.4, 6], to: [28, 6]}
  - {from: [29.4, 6], to: [32, 6]}
  - {from: [21, 0], to: [21, 6]}          # office | watch room
  - {from: [26, 0], to: [26, 6]}          # watch room | fitness room
  # ------------------------------------------------------------ hallway | kitchen, mess (y = 8)
  # door: mess room x 26..27.4
  - {from: [16, 8], to: [26, 8]}
  - {from: [27.4, 8], to: [32, 8]}
  # kitchen | mess room, a wide opening y 9.5..11.5
  - {from: [22, 8], to: [22, 9.5]}
  - {from: [22, 11.5], to: [22, 13]}
  # ------------------------------------------------------------ kitchen, mess | dorm, showers (y = 13)
  - {from: [16, 13], to: [32, 13]}
  # dormitory | shower room, door y 15..16.4
  - {from: [26, 13], to: [26, 15]}
  - {from: [26, 16.4], to: [26, 18]}

areas:
  - {name: apparatus_bay, rect: [0, 0, 14, 12], appearance: grey epoxy floor, color: "#c4c8cc"}
  - {name: hose_drying_area, rect: [0, 12, 5, 18], appearance: wet grey concrete floor, color: "#a9b6c0"}
  - {name: gear_room, rect: [5, 12, 10, 18], appearance: grey rubber floor, color: "#c9c0a8"}
  - {name: workshop, rect: [10, 12, 14, 18], appearance: oil-stained concrete floor, color: "#b0a89a"}
  - {name: corridor, rect: [14, 0, 16, 18], appearance: beige vinyl floor, color: "#e6dcc4"}
  - {name: office, rect: [16, 0, 21, 6], appearance: blue carpet floor, color: "#b8c8e0"}
  - {name: watch_room, rect: [21, 0, 26, 6], appearance: blue carpet floor, color: "#a8bcd8"}
  - {name: fitness_room, rect: [26, 0, 32, 6], appearance: black rubber gym floor, color: "#9a9a9a"}
  - {name: hallway, rect: [16, 6, 32, 8], appearance: beige vinyl floor, color: "#e6dcc4"}
  - {name: kitchen, rect: [16, 8, 22, 13], appearance: white tiled floor, color: "#f0f0ea"}
  - {name: mess_room, rect: [22, 8, 32, 13], appearance: wooden floor, color: "#dcc8a4"}
  - {name: dormitory, rect: [16, 13, 26, 18], appearance: beige carpet floor, color: "#d8d0bc"}
  - {name: shower_room, rect: [26, 13, 32, 18], appearance: white tiled floor, color: "#e0eef0"}

robot_start: {x: 6.5, y: 3.0, yaw_deg: 90}

objects:
  # ====================================================================== apparatus bay
  - name: fire_engine_1
    category: fire engine
    shape: &engine
      type: composite
      parts:
        - {type: box, size: [0.3, 1.0, 1.0], offset: [-1.1, -2.7, 0], color: black}   # wheels
        - {type: box, size: [0.3, 1.0, 1.0], offset: [1.1, -2.7, 0], color: black}
        - {type: box, size: [0.3, 1.0, 1.0], offset: [-1.1, 2.6, 0], color: black}
        - {type: box, size: [0.3, 1.0, 1.0], offset: [1.1, 2.6, 0], color: black}
        - {type: box, size: [2.3, 8.3, 0.5], offset: [0, 0, 0.35], color: dimgrey}    # chassis
        - {type: box, size: [2.5, 2.4, 2.1], offset: [0, -3.05, 0.8]}                 # cab
        - {type: box, size: [2.2, 0.05, 0.8], offset: [0, -4.22, 1.8], color: black}  # windscreen
        - {type: box, size: [2.5, 5.9, 2.3], offset: [0, 1.2, 0.8]}                   # pump body
        - {type: box, size: [0.6, 5.4, 0.2], offset: [0, 1.2, 3.1], color: silver}    # roof ladder
    pose: {x: 3.5, y: 6.0}
    color: "#c8102e"
    appearance: red fire engine
    details: >-
      the cab door lettering reads: ENGINE 1; a green tag hanging on the steering wheel
      reads: IN SERVICE — CHECKED 06:30
  - name: fire_engine_2
    category: fire engine
    shape: *engine
    pose: {x: 10.0, y: 6.0}
    color: "#c8102e"
    appearance: red fire engine
    details: >-
      the cab door lettering reads: ENGINE 2; a red tag hanging on the steering wheel
      reads: OUT OF SERVICE — PUMP FAULT, DO NOT RESPOND
  - name: roller_door_1
    category: roller door
    shape: {type: box, size: [3.4, 0.1, 3.8]}
    pose: {x: 3.5, y: 0.13}
    color: "#a01010"
    appearance: red steel roller shutter door
    details: "stencilled across it: FIRE STATION — KEEP CLEAR"
  - name: roller_door_2
    category: roller door
    shape: {type: box, size: [3.4, 0.1, 3.8]}
    pose: {x: 10.0, y: 0.13}
    color: "#a01010"
    appearance: red steel roller shutter door
    details: "stencilled across it: FIRE STATION — KEEP CLEAR"
  - name: sign_1
    category: sign
    shape: {type: box, size: [0.6, 0.03, 0.35]}
    pose: {x: 6.5, y: 0.1, z: 2.6}
    color: white
    appearance: white sign with black lettering
    details: "sign reads: APPARATUS BAY — DOORS MUST BE KEPT CLEAR AT ALL TIMES"
  - name: clock_1
    category: clock
    shape: {type: box, size: [0.36, 0.04, 0.36]}
    pose: {x: 9.6, y: 11.88, z: 2.6}
    color: white
    appearance: round white wall clock
    details: the hands show twenty to three
  # ---- fuel spill pallet against the west wall
  - name: spill_pallet_1
    category: spill pallet
    shape: {type: box, size: [0.8, 1.3, 0.15]}
    pose: {x: 0.55, y: 3.0}
    color: yellow
    appearance: yellow plastic spill pallet
    details: "moulded text reads: FUEL STORAGE ONLY — NO SMOKING"
    supports: true
  - name: jerry_can_1
    category: jerry can
    shape: &jerry {type: box, size: [0.35, 0.17, 0.45]}
    pose: {x: 0.55, y: 2.55}
    on: spill_pallet_1
    color: "#c41e1e"
    appearance: red metal jerry can
    details: "stencilled label reads: UNLEADED PETROL — 20 L — PORTABLE PUMP"
    graspable: true
    movable: true
  - name: jerry_can_2
    category: jerry can
    shape: *jerry
    pose: {x: 0.55, y: 3.0}
    on: spill_pallet_1
    color: "#c41e1e"
    appearance: red metal jerry can
    details: "stencilled label reads: 2-STROKE MIX 50:1 — SAWS AND BLOWERS ONLY"
    graspable: true
    movable: true
  - name: jerry_can_3
    category: jerry can
    shape: *jerry
    pose: {x: 0.55, y: 3.45}
    on: spill_pallet_1
    color: "#c41e1e"
    appearance: red metal jerry can
    details: "stencilled label reads: DIESEL — 20 L — GENERATOR"
    graspable: true
    movable: true
  - name: spinal_board_1
    category: spinal board
    shape: {type: box, size: [0.06, 0.45, 1.8]}
    pose: {x: 0.2, y: 6.0}
    color: orange
    appearance: orange plastic spinal board stretcher
    details: "printed on it: RESCUE 1 — CLEAN AFTER USE"
  - name: traffic_cone_1
    category: traffic cone
    shape: {type: cylinder, radius: 0.18, height: 0.75}
    pose: {x: 0.5, y: 9.0}
    color: orange
    appearance: stack of orange traffic cones
    graspable: true
    movable: true
  - name: extinguisher_1
    category: fire extinguisher
    shape: &extinguisher {type: cylinder, radius: 0.09, height: 0.6}
    pose: {x: 13.75, y: 2.5}
    color: red
    appearance: red fire extinguisher
    details: "label reads: WATER — CLASS A ONLY. DO NOT USE ON ELECTRICAL FIRES"
    graspable: true
    movable: true
  # ---- rescue equipment shelf on the east wall of the bay
  - name: rescue_shelf_1
    category: shelving unit
    shape:
      type: composite
      parts:
        - {type: box, size: [0.5, 2.0, 0.03], offset: [0, 0, 0.4]}
        - {type: box, size: [0.5, 2.0, 0.03], offset: [0, 0, 1.0]}
        - {type: box, size: [0.5, 2.0, 0.03], offset: [0, 0, 1.6]}
        - {type: box, size: [0.5, 0.04, 1.9], offset: [0, -1.0, 0]}
        - {type: box, size: [0.5, 0.04, 1.9], offset: [0, 1.0, 0]}
    pose: {x: 13.6, y: 6.5}
    color: grey
    appearance: grey steel shelving unit
    supports: true
  - name: spreader_1
    category: rescue spreader
    shape: {type: box, size: [0.3, 0.8, 0.25]}
    pose: {x: 13.6, y: 6.0, z: 0.43}
    on: rescue_shelf_1
    color: yellow
    appearance: yellow hydraulic rescue spreader
    details: "label reads: SPREADER — SERVICED 02/2025"
    graspable: true
    movable: true
  - name: cutter_1
    category: rescue cutter
    shape: {type: box, size: [0.3, 0.7, 0.25]}
    pose: {x: 13.6, y: 7.05, z: 0.43}
    on: rescue_shelf_1
    color: yellow
    appearance: yellow hydraulic rescue cutter
    details: "label reads: CUTTER — BLADES CHECKED 02/2025"
    graspable: true
    movable: true
  - name: trauma_bag_1
    category: first aid bag
    shape: {type: box, size: [0.3, 0.5, 0.3]}
    pose: {x: 13.6, y: 6.1, z: 1.03}
    on: rescue_shelf_1
    color: red
    appearance: red first aid trauma bag
    details: "a white cross and the text: TRAUMA KIT — SEAL INTACT"
    graspable: true
    movable: true
  - name: thermal_camera_1
    category: thermal imaging camera
    shape: {type: box, size: [0.15, 0.3, 0.2]}
    pose: {x: 13.6, y: 7.0, z: 1.03}
    on: rescue_shelf_1
    color: yellow
    appearance: yellow handheld thermal imaging camera
    details: "label reads: TIC 2 — SPARE, BATTERY ON CHARGE"
    graspable: true
    movable: true
  # ---- covered things at the back of the bay
  - name: pressure_washer_1
    category: pressure washer
    shape: {type: box, size: [0.6, 0.45, 0.8]}
    pose: {x: 5.6, y: 11.45}
    color: yellow
    appearance: yellow pressure washer on wheels
    details: "label reads: 150 BAR — FOR APPLIANCE WASHDOWN ONLY"
  - name: tarp_1
    category: tarp
    shape: {type: box, size: [0.8, 0.65, 0.95]}
    pose: {x: 5.6, y: 11.45}
    color: olive
    appearance: green canvas tarp draped over something
    graspable: true
    movable: true
    covers: pressure_washer_1
  - name: wheel_chocks_1
    category: wheel chock
    shape: {type: box, size: [0.45, 0.28, 0.18]}
    pose: {x: 13.4, y: 11.5}
    color: yellow
    appearance: pair of yellow rubber wheel chocks
    graspable: true
    movable: true
  - name: crate_1
    category: crate
    shape: {type: box, size: [0.6, 0.4, 0.32]}
    pose: {x: 13.4, y: 11.5}
    color: "#3060a0"
    appearance: upturned blue plastic crate
    graspable: true
    movable: true
    covers: wheel_chocks_1

  # ====================================================================== hose drying area
  - name: sign_2
    category: sign
    shape: {type: box, size: [0.5, 0.03, 0.3]}
    pose: {x: 0.8, y: 11.88, z: 1.8}
    color: white
    appearance: white sign with black lettering
    details: "sign reads: HOSE DRYING AREA — WET FLOOR"
  - name: hose_rack_1
    category: hose rack
    shape:
      type: composite
      parts:
        - {type: box, size: [3.0, 0.6, 0.03], offset: [0, 0, 0.4]}
        - {type: box, size: [3.0, 0.6, 0.03], offset: [0, 0, 1.0]}
        - {type: box, size: [3.0, 0.6, 0.03], offset: [0, 0, 1.6]}
        - {type: box, size: [0.04, 0.6, 2.0], offset: [-1.5, 0, 0]}
        - {type: box, size: [0.04, 0.6, 2.0], offset: [1.5, 0, 0]}
    pose: {x: 2.5, y: 17.55}
    color: "#8c9aa6"
    appearance: galvanised steel hose drying rack with slatted shelves
    supports: true
  - name: hose_1
    category: fire hose
    shape: &rolled_hose {type: cylinder, radius: 0.27, height: 0.09}
    pose: {x: 1.7, y: 17.55, z: 1.03}
    on: hose_rack_1
    color: "#d02020"
    appearance: rolled red fire hose
    details: "a tag on the coupling reads: 45 MM LENGTH 07 — PRESSURE TESTED OK 03/2025"
    graspable: true
    movable: true
  - name: hose_2
    category: fire hose
    shape: *rolled_hose
    pose: {x: 3.3, y: 17.55, z: 1.03}
    on: hose_rack_1
    color: "#d02020"
    appearance: rolled red fire hose
    details: "a tag on the coupling reads: 70 MM LENGTH 02 — PRESSURE TESTED OK 03/2025"
    graspable: true
    movable: true
  - name: hose_3
    category: fire hose
    shape: *rolled_hose
    pose: {x: 1.7, y: 17.55, z: 0.43}
    on: hose_rack_1
    color: "#d02020"
    appearance: rolled red fire hose
    details: "a tag on the coupling reads: 45 MM LENGTH 11 — PRESSURE TESTED OK 03/2025"
    graspable: true
    movable: true
  - name: hose_4
    category: fire hose
    shape: *rolled_hose
    pose: {x: 3.3, y: 17.55, z: 0.43}
    on: hose_rack_1
    color: "#d02020"
    appearance: rolled red fire hose
    details: >-
      a red tag on the coupling reads: 45 MM LENGTH 04 — FAILED PRESSURE TEST, LEAKS AT
      COUPLING. DO NOT USE — SEND FOR REPAIR
    graspable: true
    movable: true
  - name: hose_rail_1
    category: hose rail
    shape: {type: box, size: [0.12, 1.8, 0.08]}
    pose: {x: 0.2, y: 14.2, z: 2.6}
    color: "#8c9aa6"
    appearance: galvanised steel hose hanging rail
  - name: hose_5
    category: fire hose
    shape: &hanging_hose {type: box, size: [0.06, 0.14, 2.4]}
    pose: {x: 0.2, y: 13.7, z: 0.15}
    color: "#d02020"
    appearance: long flat red fire hose
    details: "a tag on the coupling reads: 45 MM LENGTH 09 — WASHED, DRYING. TEST DUE"
  - name: hose_6
    category: fire hose
    shape: *hanging_hose
    pose: {x: 0.2, y: 14.6, z: 0.15}
    color: "#d02020"
    appearance: long flat red fire hose
    details: "a tag on the coupling reads: 70 MM LENGTH 05 — WASHED, DRYING. TEST DUE"
  - name: hose_washer_1
    category: hose washing machine
    shape: {type: box, size: [0.6, 1.2, 0.9]}
    pose: {x: 4.55, y: 14.5}
    color: "#5a7fa8"
    appearance: blue steel hose washing machine
    details: "plate reads: HOSE WASHER — ONE LENGTH AT A TIME"
  - name: wet_floor_sign_1
    category: wet floor sign
    shape: {type: box, size: [0.3, 0.25, 0.6]}
    pose: {x: 1.15, y: 12.7}
    color: yellow
    appearance: yellow wet floor sign
    details: "printed text: CAUTION — WET FLOOR"
    graspable: true
    movable: true

  # ====================================================================== gear room
  - name: sign_3
    category: sign
    shape: {type: box, size: [0.5, 0.03, 0.3]}
    pose: {x: 6.1, y: 11.88, z: 1.8}
    color: white
    appearance: white sign with black lettering
    details: "sign reads: GEAR ROOM — TURNOUT GEAR STAYS HERE"
  - name: gear_rack_1
    category: gear rack
    shape: &gear_rack
      type: composite
      parts:
        - {type: box, size: [0.6, 2.5, 0.03], offset: [0, 0, 0.3]}
        - {type: box, size: [0.6, 2.5, 0.03], offset: [0, 0, 1.35]}
        - {type: box, size: [0.6, 2.5, 0.03], offset: [0, 0, 1.97]}
        - {type: box, size: [0.6, 0.04, 2.0], offset: [0, -1.23, 0]}
        - {type: box, size: [0.6, 0.04, 2.0], offset: [0, -0.42, 0]}
        - {type: box, size: [0.6, 0.04, 2.0], offset: [0, 0.42, 0]}
        - {type: box, size: [0.6, 0.04, 2.0], offset: [0, 1.23, 0]}
    pose: {x: 5.45, y: 15.5}
    color: "#4a4a4a"
    appearance: open black metal turnout gear rack
    supports: true
  - name: gear_rack_2
    category: gear rack
    shape: *gear_rack
    pose: {x: 9.55, y: 15.5}
    color: "#4a4a4a"
    appearance: open black metal turnout gear rack
    supports: true
  - name: helmet_1
    category: helmet
    shape: &helmet {type: box, size: [0.28, 0.32, 0.2]}
    pose: {x: 5.45, y: 14.67, z: 1.38}
    on: gear_rack_1
    color: "#f2c400"
    appearance: yellow firefighter helmet
    details: "the leather front shield reads: FIREFIGHTER — ENGINE 1; name on the back: K. OSEI"
    graspable: true
    movable: true
  - name: helmet_2
    category: helmet
    shape: *helmet
    pose: {x: 5.45, y: 15.5, z: 1.38}
    on: gear_rack_1
    color: "#f2c400"
    appearance: yellow firefighter helmet
    details: "the leather front shield reads: FIREFIGHTER — ENGINE 1; name on the back: M. DIAZ"
    graspable: true
    movable: true
  - name: helmet_3
    category: helmet
    shape: *helmet
    pose: {x: 5.45, y: 16.33, z: 1.38}
    on: gear_rack_1
    color: "#f2c400"
    appearance: yellow firefighter helmet
    details: "the leather front shield reads: CAPTAIN — ENGINE 1; name on the back: R. REYES"
    graspable: true
    movable: true
  - name: helmet_4
    category: helmet
    shape: *helmet
    pose: {x: 9.55, y: 14.67, z: 1.38}
    on: gear_rack_2
    color: "#f2c400"
    appearance: yellow firefighter helmet
    details: "the leather front shield reads: PROBATIONARY FIREFIGHTER — ENGINE 2; name on the back: T. NOWAK"
    graspable: true
    movable: true
  - name: helmet_5
    category: helmet
    shape: *helmet
    pose: {x: 9.55, y: 15.5, z: 1.38}
    on: gear_rack_2
    color: "#f2c400"
    appearance: yellow firefighter helmet
    details: "the leather front shield reads: FIREFIGHTER — ENGINE 2; name on the back: J. PARK"
    graspable: true
    movable: true
  - name: helmet_6
    category: helmet
    shape: *helmet
    pose: {x: 9.55, y: 16.33, z: 1.38}
    on: gear_rack_2
    color: "#f2c400"
    appearance: yellow firefighter helmet
    details: "the leather front shield reads: LIEUTENANT — ENGINE 2; name on the back: S. OKAFOR"
    graspable: true
    movable: true
  - name: turnout_coat_1
    category: turnout coat
    shape: &coat {type: box, size: [0.35, 0.5, 0.9]}
    pose: {x: 5.45, y: 14.67, z: 0.35}
    on: gear_rack_1
    color: "#b89a5a"
    appearance: tan firefighter turnout coat with reflective stripes
    details: "name tape on the back reads: OSEI"
  - name: turnout_coat_2
    category: turnout coat
    shape: *coat
    pose: {x: 5.45, y: 16.33, z: 0.35}
    on: gear_rack_1
    color: "#b89a5a"
    appearance: tan firefighter turnout coat with reflective stripes
    details: "name tape on the back reads: REYES"
  - name: turnout_coat_3
    category: turnout coat
    shape: *coat
    pose: {x: 9.55, y: 15.5, z: 0.35}
    on: gear_rack_2
    color: "#b89a5a"
    appearance: tan firefighter turnout coat with reflective stripes
    details: "name tape on the back reads: PARK"
  - name: turnout_coat_4
    category: turnout coat
    shape: *coat
    pose: {x: 9.55, y: 16.33, z: 0.35}
    on: gear_rack_2
    color: "#b89a5a"
    appearance: tan firefighter turnout coat with reflective stripes
    details: "name tape on the back reads: OKAFOR"
  - name: cylinder_rack_1
    category: cylinder rack
    shape:
      type: composite
      parts:
        - {type: box, size: [2.0, 0.5, 0.03], offset: [0, 0, 0.3]}
        - {type: box, size: [2.0, 0.5, 0.03], offset: [0, 0, 1.1]}
        - {type: box, size: [0.04, 0.5, 1.2], offset: [-1.0, 0, 0]}
        - {type: box, size: [0.04, 0.5, 1.2], offset: [1.0, 0, 0]}
    pose: {x: 7.5, y: 17.6}
    color: grey
    appearance: grey steel storage rack
    supports: true
  - name: air_cylinder_1
    category: air cylinder
    shape: &cylinder {type: cylinder, radius: 0.09, height: 0.65}
    pose: {x: 6.8, y: 17.6, z: 0.33}
    on: cylinder_rack_1
    color: "#202020"
    appearance: black carbon-fibre breathing air cylinder
    details: "gauge reads 300 BAR; a green tag reads: FULL"
    graspable: true
    movable: true
  - name: air_cylinder_2
    category: air cylinder
    shape: *cylinder
    pose: {x: 7.2, y: 17.6, z: 0.33}
    on: cylinder_rack_1
    color: "#202020"
    appearance: black carbon-fibre breathing air cylinder
    details: "gauge reads 40 BAR; a red tag reads: EMPTY — TO BE REFILLED"
    graspable: true
    movable: true
  - name: air_cylinder_3
    category: air cylinder
    shape: *cylinder
    pose: {x: 7.6, y: 17.6, z: 0.33}
    on: cylinder_rack_1
    color: "#202020"
    appearance: black carbon-fibre breathing air cylinder
    details: "gauge reads 300 BAR; a green tag reads: FULL"
    graspable: true
    movable: true
  - name: air_cylinder_4
    category: air cylinder
    shape: *cylinder
    pose: {x: 8.0, y: 17.6, z: 0.33}
    on: cylinder_rack_1
    color: "#202020"
    appearance: black carbon-fibre breathing air cylinder
    details: "gauge reads 0 BAR; a red tag reads: OUT OF TEST DATE — DO NOT FILL"
    graspable: true
    movable: true
  - name: breathing_apparatus_1
    category: breathing apparatus
    shape: &ba {type: box, size: [0.35, 0.25, 0.6]}
    pose: {x: 7.0, y: 17.6, z: 1.13}
    on: cylinder_rack_1
    color: "#303030"
    appearance: black breathing apparatus harness with a face mask
    details: "label reads: BA SET 3 — ENGINE 1"
    graspable: true
    movable: true
  - name: breathing_apparatus_2
    category: breathing apparatus
    shape: *ba
    pose: {x: 8.0, y: 17.6, z: 1.13}
    on: cylinder_rack_1
    color: "#303030"
    appearance: black breathing apparatus harness with a face mask
    details: "label reads: BA SET 6 — ENGINE 2"
    graspable: true
    movable: true
  - name: bench_1
    category: bench
    shape: {type: box, size: [0.4, 1.8, 0.45]}
    pose: {x: 7.55, y: 15.0}
    color: "#9b7b4f"
    appearance: wooden bench
    supports: true
  - name: washing_machine_1
    category: washing machine
    shape: {type: box, size: [0.8, 0.8, 1.1]}
    pose: {x: 9.45, y: 12.9}
    color: whitesmoke
    appearance: white industrial washing machine
    details: "label reads: TURNOUT GEAR ONLY — NO DOMESTIC LAUNDRY"

  # ====================================================================== workshop
  - name: sign_4
    category: sign
    shape: {type: box, size: [0.5, 0.03, 0.3]}
    pose: {x: 13.1, y: 11.88, z: 1.8}
    color: white
    appearance: white sign with black lettering
    details: "sign reads: WORKSHOP — EYE PROTECTION REQUIRED"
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
    pose: {x: 11.6, y: 17.5}
    color: "#9b7b4f"
    appearance: heavy wooden workbench
    supports: true
  - name: chainsaw_1
    category: chainsaw
    shape: {type: box, size: [0.7, 0.25, 0.3]}
    pose: {x: 11.0, y: 17.45}
    on: workbench_1
    color: orange
    appearance: orange chainsaw
    details: "a sticker reads: 2-STROKE ENGINE — USE 50:1 FUEL MIX; a tag reads: TANK EMPTY"
    graspable: true
    movable: true
  - name: toolbox_1
    category: toolbox
    shape: {type: box, size: [0.5, 0.25, 0.25]}
    pose: {x: 11.9, y: 17.5}
    on: workbench_1
    color: red
    appearance: red metal toolbox
    details: "a sticker reads: SAW MAINTENANCE KIT"
    graspable: true
    movable: true
  - name: vice_1
    category: vice
    shape: {type: box, size: [0.2, 0.2, 0.18]}
    pose: {x: 12.5, y: 17.6}
    on: workbench_1
    color: "#3b5b8c"
    appearance: blue metal vice
  - name: tool_chest_1
    category: tool chest
    shape: {type: box, size: [0.5, 0.9, 1.0]}
    pose: {x: 10.35, y: 15.0}
    color: red
    appearance: red rolling tool chest with drawers
    details: "engraved plate reads: STATION 14 WORKSHOP"
  - name: generator_1
    category: generator
    shape: {type: box, size: [0.7, 0.5, 0.55]}
    pose: {x: 13.45, y: 12.85}
    color: "#e0a000"
    appearance: yellow portable generator with a steel frame
    details: "label reads: 3 KVA — DIESEL — SCENE LIGHTING"
  - name: tarp_2
    category: tarp
    shape: {type: box, size: [0.85, 0.65, 0.7]}
    pose: {x: 13.45, y: 12.85}
    color: "#2a4f8a"
    appearance: blue plastic tarp draped over something
    graspable: true
    movable: true
    covers: generator_1
  - name: extinguisher_2
    category: fire extinguisher
    shape: *extinguisher
    pose: {x: 13.75, y: 14.4}
    color: red
    appearance: red fire extinguisher
    details: >-
      a black band on the label reads: CARBON DIOXIDE (CO2) — SUITABLE FOR FIRES IN
      ELECTRICAL EQUIPMENT
    graspable: true
    movable: true

  # ====================================================================== corridor
  - name: sign_5
    category: sign
    shape: {type: box, size: [0.03, 0.5, 0.3]}
    pose: {x: 14.1, y: 2.5, z: 1.8}
    color: white
    appearance: white sign with black lettering
    details: "sign reads: APPARATUS BAY — AUTHORISED PERSONNEL ONLY"
  - name: sign_6
    category: sign
    shape: {type: box, size: [0.03, 0.5, 0.3]}
    pose: {x: 15.9, y: 1.5, z: 1.8}
    color: white
    appearance: white sign with black lettering
    details: "sign reads: STATION OFFICE"
  - name: sign_7
    category: sign
    shape: {type: box, size: [0.03, 0.5, 0.3]}
    pose: {x: 15.9, y: 8.6, z: 1.8}
    color: white
    appearance: white sign with black lettering
    details: "sign reads: NO TURNOUT GEAR BEYOND THIS POINT"
  - name: sign_8
    category: sign
    shape: {type: box, size: [0.03, 0.5, 0.3]}
    pose: {x: 15.9, y: 9.5, z: 1.8}
    color: white
    appearance: white sign with black lettering
    details: "sign reads: KITCHEN & MESS"
  - name: sign_9
    category: sign
    shape: {type: box, size: [0.03, 0.5, 0.3]}
    pose: {x: 15.9, y: 14.4, z: 1.8}
    color: white
    appearance: white sign with black lettering
    details: "sign reads: DORMITORY — QUIET PLEASE, CREW RESTING"
  - name: extinguisher_3
    category: fire extinguisher
    shape: *extinguisher
    pose: {x: 15.8, y: 12.3}
    color: red
    appearance: red fire extinguisher
    details: >-
      a cream band on the label reads: AFFF FOAM — CLASS A AND B. DO NOT USE ON LIVE
      ELECTRICAL EQUIPMENT
    graspable: true
    movable: true
  - name: notice_board_1
    category: notice board
    shape: {type: box, size: [0.03, 1.0, 0.7]}
    pose: {x: 14.1, y: 13.5, z: 1.2}
    color: "#b08a5a"
    appearance: cork notice board with pinned papers
    details: "the top sheet reads: WATCH ROTA — RED WATCH ON DUTY"

  # ====================================================================== office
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
    pose: {x: 18.5, y: 5.5}
    color: "#c8b490"
    appearance: light wooden office desk
    supports: true
  - name: desk_2
    category: desk
    shape: *desk
    pose: {x: 20.45, y: 2.5, yaw_deg: 90}
    color: "#c8b490"
    appearance: light wooden office desk
    supports: true
  - name: office_chair_1
    category: office chair
    shape: &office_chair {type: box, size: [0.55, 0.55, 1.0]}
    pose: {x: 18.5, y: 4.6}
    color: black
    appearance: black swivel office chair
  - name: office_chair_2
    category: office chair
    shape: *office_chair
    pose: {x: 19.5, y: 2.5}
    color: black
    appearance: black swivel office chair
  - name: monitor_1
    category: computer monitor
    shape: &monitor {type: box, size: [0.55, 0.18, 0.4]}
    pose: {x: 18.5, y: 5.7}
    on: desk_1
    color: black
    appearance: black computer monitor
  - name: phone_1
    category: telephone
    shape: {type: box, size: [0.2, 0.2, 0.08]}
    pose: {x: 17.95, y: 5.4}
    on: desk_1
    color: darkgrey
    appearance: grey desk telephone
    graspable: true
    movable: true
  - name: logbook_1
    category: logbook
    shape: {type: box, size: [0.3, 0.22, 0.04]}
    pose: {x: 19.0, y: 5.35}
    on: desk_1
    color: darkgreen
    appearance: green hardback logbook
    details: "cover reads: STATION OCCURRENCE LOG 2025"
    graspable: true
    movable: true
  - name: mug_1
    category: mug
    shape: {type: cylinder, radius: 0.045, height: 0.1}
    pose: {x: 20.45, y: 2.9}
    on: desk_2
    color: white
    appearance: white ceramic mug
    details: "printed text: WORLD'S OKAYEST FIREFIGHTER"
    graspable: true
    movable: true
  - name: filing_cabinet_1
    category: filing cabinet
    shape: {type: box, size: [0.5, 0.6, 1.3]}
    pose: {x: 16.4, y: 0.5}
    color: grey
    appearance: grey metal filing cabinet
    details: "drawer labels read: INCIDENT REPORTS / TRAINING / HYDRANT SURVEYS"
  - name: whiteboard_1
    category: whiteboard
    shape: {type: box, size: [0.03, 1.2, 0.9]}
    pose: {x: 20.9, y: 4.6, z: 1.0}
    color: white
    appearance: white dry-erase whiteboard
    details: "written on it: HYDRANT CHECKS THIS WEEK — ZONE C; ENGINE 2 PUMP — AWAITING PART"

  # ====================================================================== watch room
  - name: sign_10
    category: sign
    shape: {type: box, size: [0.5, 0.03, 0.3]}
    pose: {x: 22.4, y: 6.1, z: 1.8}
    color: white
    appearance: white sign with black lettering
    details: "sign reads: WATCH ROOM"
  - name: console_desk_1
    category: desk
    shape:
      type: composite
      parts:
        - {type: box, size: [2.4, 0.8, 0.04], offset: [0, 0, 0.72]}
        - {type: box, size: [0.05, 0.8, 0.72], offset: [-1.175, 0, 0]}
        - {type: box, size: [0.05, 0.8, 0.72], offset: [1.175, 0, 0]}
    pose: {x: 23.5, y: 0.55}
    color: "#6a6a6a"
    appearance: long grey control desk
    supports: true
  - name: office_chair_3
    category: office chair
    shape: *office_chair
    pose: {x: 23.5, y: 1.5}
    color: black
    appearance: black swivel office chair
  - name: monitor_2
    category: computer monitor
    shape: *monitor
    pose: {x: 22.8, y: 0.4}
    on: console_desk_1
    color: black
    appearance: black computer monitor
    details: "on screen: MOBILISING SYSTEM — NO ACTIVE CALLS"
  - name: monitor_3
    category: computer monitor
    shape: *monitor
    pose: {x: 23.6, y: 0.4}
    on: console_desk_1
    color: black
    appearance: black computer monitor
    details: "on screen: a street map with hydrant symbols"
  - name: base_radio_1
    category: base station radio
    shape: {type: box, size: [0.3, 0.25, 0.12]}
    pose: {x: 24.4, y: 0.45}
    on: console_desk_1
    color: "#303030"
    appearance: black base station radio with a desk microphone
    details: "label reads: CH 1 — FIRE CONTROL"
  - name: side_table_1
    category: table
    shape:
      type: composite
      parts:
        - {type: box, size: [0.7, 1.6, 0.04], offset: [0, 0, 0.72]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [-0.3, -0.75, 0]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [0.3, -0.75, 0]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [-0.3, 0.75, 0]}
        - {type: box, size: [0.05, 0.05, 0.72], offset: [0.3, 0.75, 0]}
    pose: {x: 21.45, y: 3.0}
    color: "#c8b490"
    appearance: light wooden side table
    supports: true
  - name: radio_charger_1
    category: radio charger
    shape: {type: box, size: [0.15, 1.1, 0.06]}
    pose: {x: 21.45, y: 3.0}
    on: side_table_1
    color: "#202020"
    appearance: black multi-bay radio charger with green lights
    details: "four bays; bay 4 is empty and its label reads: E2 OFFICER"
    supports: true
  - name: radio_1
    category: radio
    shape: &radio_standing {type: box, size: [0.06, 0.07, 0.22]}
    pose: {x: 21.45, y: 2.6}
    on: radio_charger_1
    color: "#1a1a1a"
    appearance: black handheld two-way radio
    details: "a label on the back reads: ENGINE 1 — OFFICER"
    graspable: true
    movable: true
  - name: radio_2
    category: radio
    shape: *radio_standing
    pose: {x: 21.45, y: 2.9}
    on: radio_charger_1
    color: "#1a1a1a"
    appearance: black handheld two-way radio
    details: "a label on the back reads: ENGINE 1 — DRIVER"
    graspable: true
    movable: true
  - name: radio_3
    category: radio
    shape: *radio_standing
    pose: {x: 21.45, y: 3.2}
    on: radio_charger_1
    color: "#1a1a1a"
    appearance: black handheld two-way radio
    details: "a label on the back reads: ENGINE 2 — DRIVER"
    graspable: true
    movable: true
  - name: wall_map_1
    category: map
    shape: {type: box, size: [0.03, 1.5, 1.0]}
    pose: {x: 25.9, y: 3.0, z: 1.0}
    color: "#e8e0c0"
    appearance: large framed street map
    details: "title reads: STATION 14 TURNOUT AREA — HYDRANTS IN BLUE"

  # ====================================================================== fitness room
  - name: sign_11
    category: sign
    shape: {type: box, size: [0.5, 0.03, 0.3]}
    pose: {x: 27.4, y: 6.1, z: 1.8}
    color: white
    appearance: white sign with black lettering
    details: "sign reads: FITNESS ROOM — WIPE DOWN EQUIPMENT AFTER USE"
  - name: treadmill_1
    category: treadmill
    shape: {type: box, size: [0.8, 1.9, 1.3]}
    pose: {x: 26.7, y: 2.0}
    color: "#2a2a2a"
    appearance: black treadmill
  - name: rowing_machine_1
    category: rowing machine
    shape: {type: box, size: [0.6, 2.2, 0.5]}
    pose: {x: 31.5, y: 1.6}
    color: "#404040"
    appearance: black rowing machine
  - name: weight_bench_1
    category: weight bench
    shape: {type: box, size: [0.5, 1.3, 0.45]}
    pose: {x: 29.0, y: 2.6}
    color: black
    appearance: black padded weight bench
  - name: dumbbell_rack_1
    category: dumbbell rack
    shape: {type: box, size: [1.5, 0.5, 0.8]}
    pose: {x: 29.0, y: 0.4}
    color: "#505050"
    appearance: rack of black dumbbells
  - name: kettlebell_1
    category: kettlebell
    shape: {type: cylinder, radius: 0.12, height: 0.25}
    pose: {x: 30.2, y: 4.5}
    color: black
    appearance: black cast-iron kettlebell
    details: "moulded number: 16 KG"
    graspable: true
    movable: true

  # ====================================================================== hallway
  - name: defibrillator_1
    category: defibrillator
    shape: {type: box, size: [0.4, 0.15, 0.45]}
    pose: {x: 20.0, y: 7.84, z: 1.1}
    color: "#10a050"
    appearance: green defibrillator cabinet
    details: "label reads: AED — DEFIBRILLATOR. CHECKED 01/06"
  - name: sign_12
    category: sign
    shape: {type: box, size: [0.5, 0.03, 0.3]}
    pose: {x: 25.4, y: 7.9, z: 1.8}
    color: white
    appearance: white sign with black lettering
    details: "sign reads: MESS ROOM"

  # ====================================================================== kitchen
  - name: counter_1
    category: kitchen counter
    shape: {type: box, size: [5.0, 0.65, 0.9]}
    pose: {x: 19.0, y: 12.575}
    color: "#e8e4dc"
    appearance: white kitchen counter with a wooden worktop
    supports: true
  - name: stove_1
    category: stove
    shape: {type: box, size: [0.8, 0.65, 0.9]}
    pose: {x: 16.9, y: 8.45}
    color: silver
    appearance: stainless steel stove with four burners
  - name: sink_1
    category: sink
    shape: {type: box, size: [1.8, 0.65, 0.9]}
    pose: {x: 18.2, y: 8.45}
    color: "#e8e4dc"
    appearance: white kitchen cabinet with a steel sink
  - name: fridge_1
    category: fridge
    shape: {type: box, size: [0.75, 0.7, 1.8]}
    pose: {x: 21.5, y: 8.45}
    color: silver
    appearance: tall stainless steel fridge
    details: "a magnet note reads: RED WATCH SHELF — TOP"
  - name: island_1
    category: kitchen island
    shape: {type: box, size: [1.6, 0.8, 0.9]}
    pose: {x: 19.0, y: 10.5}
    color: "#e8e4dc"
    appearance: white kitchen island with a wooden worktop
    supports: true
  - name: kettle_1
    category: kettle
    shape: {type: cylinder, radius: 0.09, height: 0.25}
    pose: {x: 16.9, y: 12.6}
    on: counter_1
    color: silver
    appearance: stainless steel electric kettle
    graspable: true
    movable: true
  - name: coffee_machine_1
    category: coffee machine
    shape: {type: box, size: [0.3, 0.35, 0.4]}
    pose: {x: 17.5, y: 12.65}
    on: counter_1
    color: black
    appearance: black coffee machine
  - name: bread_1
    category: bread
    shape: {type: box, size: [0.3, 0.14, 0.12]}
    pose: {x: 18.4, y: 12.55}
    on: counter_1
    color: "#c08840"
    appearance: loaf of brown bread
    graspable: true
    movable: true
  - name: tea_towel_1
    category: tea towel
    shape: {type: box, size: [0.4, 0.26, 0.16]}
    pose: {x: 18.4, y: 12.55}
    on: counter_1
    color: "#e8e8f0"
    appearance: white and blue checked tea towel draped over something
    graspable: true
    movable: true
    covers: bread_1
  - name: toaster_1
    category: toaster
    shape: {type: box, size: [0.3, 0.18, 0.2]}
    pose: {x: 19.2, y: 12.6}
    on: counter_1
    color: silver
    appearance: chrome toaster
  - name: knife_block_1
    category: knife block
    shape: {type: box, size: [0.12, 0.18, 0.25]}
    pose: {x: 20.3, y: 12.65}
    on: counter_1
    color: "#6b4a2a"
    appearance: wooden knife block with knives
  - name: cake_1
    category: cake
    shape: &cake {type: cylinder, radius: 0.13, height: 0.1}
    pose: {x: 20.8, y: 12.55}
    on: counter_1
    color: "#5a3318"
    appearance: round chocolate cake
    details: "white icing on top reads: HAPPY BIRTHDAY CHIEF! 30 YEARS"
    graspable: true
    movable: true
  - name: tea_towel_2
    category: tea towel
    shape: {type: box, size: [0.36, 0.36, 0.16]}
    pose: {x: 20.8, y: 12.55}
    on: counter_1
    color: "#e8e8f0"
    appearance: white and blue checked tea towel draped over something
    graspable: true
    movable: true
    covers: cake_1
  - name: cake_2
    category: cake
    shape: *cake
    pose: {x: 19.35, y: 10.5}
    on: island_1
    color: "#5a3318"
    appearance: round chocolate cake
    details: "a note stuck beside it reads: FOR SATURDAY'S CHARITY BAKE SALE — HANDS OFF!"
    graspable: true
    movable: true
  - name: cutting_board_1
    category: cutting board
    shape: {type: box, size: [0.4, 0.25, 0.03]}
    pose: {x: 18.6, y: 10.5}
    on: island_1
    color: "#c8a060"
    appearance: wooden cutting board
    graspable: true
    movable: true
  - name: extinguisher_4
    category: fire extinguisher
    shape: *extinguisher
    pose: {x: 16.25, y: 9.3}
    color: red
    appearance: red fire extinguisher
    details: >-
      a yellow band on the label reads: WET CHEMICAL — CLASS F, COOKING OIL AND FAT
      FIRES. NOT FOR ELECTRICAL FIRES
    graspable: true
    movable: true

  # ====================================================================== mess room
  - name: mess_table_1
    category: table
    shape:
      type: composite
      parts:
        - {type: box, size: [3.6, 1.0, 0.05], offset: [0, 0, 0.72]}
        - {type: box, size: [0.07, 0.07, 0.72], offset: [-1.7, -0.43, 0]}
        - {type: box, size: [0.07, 0.07, 0.72], offset: [1.7, -0.43, 0]}
        - {type: box, size: [0.07, 0.07, 0.72], offset: [-1.7, 0.43, 0]}
        - {type: box, size: [0.07, 0.07, 0.72], offset: [1.7, 0.43, 0]}
    pose: {x: 25.3, y: 10.6}
    color: "#9b7b4f"
    appearance: long wooden dining table
    supports: true
  - name: chair_1
    category: chair
    shape: &chair
      type: composite
      parts:
        - {type: box, size: [0.45, 0.45, 0.04], offset: [0, 0, 0.45]}
        - {type: box, size: [0.45, 0.45, 0.45], offset: [0, 0, 0]}
        - {type: box, size: [0.45, 0.05, 0.45], offset: [0, 0.2, 0.49]}
    pose: {x: 24.2, y: 11.45}
    color: "#8a6a40"
    appearance: wooden dining chair
  - name: chair_2
    category: chair
    shape: *chair
    pose: {x: 25.3, y: 11.45}
    color: "#8a6a40"
    appearance: wooden dining chair
  - name: chair_3
    category: chair
    shape: *chair
    pose: {x: 26.4, y: 11.45}
    color: "#8a6a40"
    appearance: wooden dining chair
  - name: chair_4
    category: chair
    shape: *chair
    pose: {x: 24.2, y: 9.75, yaw_deg: 180}
    color: "#8a6a40"
    appearance: wooden dining chair
  - name: chair_5
    category: chair
    shape: *chair
    pose: {x: 25.3, y: 9.75, yaw_deg: 180}
    color: "#8a6a40"
    appearance: wooden dining chair
  - name: sofa_1
    category: sofa
    shape:
      type: composite
      parts:
        - {type: box, size: [2.2, 0.9, 0.45], offset: [0, 0, 0]}
        - {type: box, size: [2.2, 0.2, 0.4], offset: [0, 0.35, 0.45]}
    pose: {x: 30.0, y: 12.45}
    color: "#3a5a7a"
    appearance: blue fabric sofa
    supports: true
  - name: blanket_4
    category: blanket
    shape: {type: box, size: [0.5, 0.4, 0.1]}
    pose: {x: 29.4, y: 12.3, z: 0.45}
    on: sofa_1
    color: "#c04040"
    appearance: folded red fleece blanket
    graspable: true
    movable: true
  - name: coffee_table_1
    category: coffee table
    shape: {type: box, size: [1.0, 0.5, 0.45]}
    pose: {x: 30.0, y: 11.0}
    color: "#6b4a2a"
    appearance: low dark wooden coffee table
    supports: true
  - name: remote_1
    category: remote control
    shape: {type: box, size: [0.05, 0.18, 0.02]}
    pose: {x: 30.2, y: 11.0}
    on: coffee_table_1
    color: black
    appearance: black tv remote control
    graspable: true
    movable: true
  - name: tv_stand_1
    category: tv stand
    shape: {type: box, size: [1.4, 0.45, 0.5]}
    pose: {x: 30.0, y: 8.35}
    color: "#404040"
    appearance: low black tv stand
    supports: true
  - name: tv_1
    category: television
    shape: {type: box, size: [1.2, 0.08, 0.7]}
    pose: {x: 30.0, y: 8.35}
    on: tv_stand_1
    color: black
    appearance: black flat-screen television

  # ====================================================================== dormitory
  - name: bed_1
    category: bed
    shape: &bed
      type: composite
      parts:
        - {type: box, size: [1.0, 2.0, 0.35], offset: [0, 0, 0], color: "#5a4a3a"}
        - {type: box, size: [0.95, 1.95, 0.15], offset: [0, 0, 0.35], color: "#e8e8e8"}
        - {type: box, size: [0.6, 0.35, 0.1], offset: [0, 0.75, 0.5], color: white}
    pose: {x: 17.5, y: 16.9}
    appearance: single bed with a white mattress
    supports: true
  - name: bed_2
    category: bed
    shape: *bed
    pose: {x: 19.5, y: 16.9}
    appearance: single bed with a white mattress
    supports: true
  - name: bed_3
    category: bed
    shape: *bed
    pose: {x: 21.5, y: 16.9}
    appearance: single bed with a white mattress
    supports: true
  - name: bed_4
    category: bed
    shape: *bed
    pose: {x: 23.5, y: 16.9}
    appearance: single bed with a white mattress
    supports: true
  - name: blanket_1
    category: blanket
    shape: &folded_blanket {type: box, size: [0.5, 0.4, 0.1]}
    pose: {x: 17.5, y: 16.25, z: 0.5}
    on: bed_1
    color: "#7a7a80"
    appearance: folded grey wool blanket
    graspable: true
    movable: true
  - name: blanket_2
    category: blanket
    shape: *folded_blanket
    pose: {x: 19.5, y: 16.25, z: 0.5}
    on: bed_2
    color: "#7a7a80"
    appearance: folded grey wool blanket
    graspable: true
    movable: true
  - name: blanket_3
    category: blanket
    shape: *folded_blanket
    pose: {x: 23.5, y: 16.25, z: 0.5}
    on: bed_4
    color: "#7a7a80"
    appearance: folded grey wool blanket
    graspable: true
    movable: true
  - name: radio_4
    category: radio
    shape: {type: box, size: [0.07, 0.22, 0.04]}
    pose: {x: 21.5, y: 16.45, z: 0.5}
    on: bed_3
    color: "#1a1a1a"
    appearance: black handheld two-way radio
    details: "a label on the back reads: ENGINE 2 — OFFICER"
    graspable: true
    movable: true
  - name: blanket_5
    category: blanket
    shape: {type: box, size: [0.7, 0.6, 0.14]}
    pose: {x: 21.5, y: 16.45, z: 0.5}
    on: bed_3
    color: "#7a7a80"
    appearance: crumpled grey wool blanket
    graspable: true
    movable: true
    covers: radio_4
  - name: nightstand_1
    category: nightstand
    shape: &nightstand {type: box, size: [0.4, 0.4, 0.5]}
    pose: {x: 18.5, y: 17.6}
    color: "#8a6a40"
    appearance: small wooden nightstand
    supports: true
  - name: nightstand_2
    category: nightstand
    shape: *nightstand
    pose: {x: 22.5, y: 17.6}
    color: "#8a6a40"
    appearance: small wooden nightstand
    supports: true
  - name: alarm_clock_1
    category: alarm clock
    shape: {type: box, size: [0.14, 0.07, 0.1]}
    pose: {x: 22.5, y: 17.6}
    on: nightstand_2
    color: white
    appearance: small white alarm clock
    graspable: true
    movable: true
  - name: locker_1
    category: locker
    shape: &locker {type: box, size: [0.5, 0.5, 1.8]}
    pose: {x: 18.5, y: 13.35}
    color: "#7a8a9a"
    appearance: tall grey metal locker
    details: "name card reads: OKAFOR / PARK"
  - name: locker_2
    category: locker
    shape: *locker
    pose: {x: 22.5, y: 13.35}
    color: "#7a8a9a"
    appearance: tall grey metal locker
    details: "name card reads: REYES / DIAZ"
  - name: sign_13
    category: sign
    shape: {type: box, size: [0.03, 0.5, 0.3]}
    pose: {x: 25.9, y: 14.5, z: 1.8}
    color: white
    appearance: white sign with black lettering
    details: "sign reads: SHOWERS & WASHROOM"

  # ====================================================================== shower room
  - name: shower_1
    category: shower
    shape: &shower {type: box, size: [1.0, 1.0, 2.1]}
    pose: {x: 31.4, y: 17.4}
    color: "#d0e8f0"
    appearance: glass shower cubicle
  - name: shower_2
    category: shower
    shape: *shower
    pose: {x: 31.4, y: 15.85}
    color: "#d0e8f0"
    appearance: glass shower cubicle
  - name: vanity_1
    category: sink
    shape: {type: box, size: [1.6, 0.5, 0.85]}
    pose: {x: 28.5, y: 13.35}
    color: white
    appearance: white double sink
  - name: toilet_1
    category: toilet
    shape: {type: box, size: [0.4, 0.65, 0.8]}
    pose: {x: 30.6, y: 13.5}
    color: white
    appearance: white toilet
  - name: laundry_basket_1
    category: laundry basket
    shape: {type: cylinder, radius: 0.22, height: 0.55}
    pose: {x: 27.0, y: 17.5}
    color: "#c8c8c8"
    appearance: grey plastic laundry basket
    graspable: true
    movable: true
