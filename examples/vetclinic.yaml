name: vetclinic
description: >
  A small-town veterinary clinic, about 14 x 10 m indoors plus a fenced back yard:
  a reception and waiting area, two exam rooms off a hallway, a kennel room with
  wire crates and a back door to the yard, a pharmacy store with medicine shelves,
  a vaccine fridge and a drugs safe, and a garden shed in the yard.
bounds: [0, 0, 14, 16]
surfaces: {floor: grey vinyl floor, wall: pale green painted wall, floor_color: lightgrey, wall_color: honeydew}
walls:
  # building outline
  - {from: [0, 0], to: [14, 0]}
  - {from: [14, 0], to: [14, 10]}
  - {from: [0, 0], to: [0, 10]}
  - {from: [0, 10], to: [2, 10]}          # back door 2.0..3.4 from the kennel room
  - {from: [3.4, 10], to: [14, 10]}
  # front rooms
  - {from: [6, 0], to: [6, 5]}
  - {from: [10, 0], to: [10, 5]}
  - {from: [0, 5], to: [3, 5]}            # reception door 3.0..4.4
  - {from: [4.4, 5], to: [7.3, 5]}        # exam 1 door 7.3..8.7
  - {from: [8.7, 5], to: [11.3, 5]}       # exam 2 door 11.3..12.7
  - {from: [12.7, 5], to: [14, 5]}
  # back rooms
  - {from: [0, 6.5], to: [4.5, 6.5]}      # kennel door 4.5..5.9
  - {from: [5.9, 6.5], to: [8, 6.5]}      # pharmacy door 8.0..9.4
  - {from: [9.4, 6.5], to: [14, 6.5]}
  - {from: [7, 6.5], to: [7, 10]}
  # yard fence
  - {from: [0, 10], to: [0, 16], height: 1.8, color: tan}
  - {from: [0, 16], to: [14, 16], height: 1.8, color: tan}
  - {from: [14, 16], to: [14, 10], height: 1.8, color: tan}
  # shed, door 11.0..12.4 on its yard side
  - {from: [10, 12.5], to: [11, 12.5], height: 2.2, color: sienna}
  - {from: [12.4, 12.5], to: [13.5, 12.5], height: 2.2, color: sienna}
  - {from: [10, 12.5], to: [10, 15.5], height: 2.2, color: sienna}
  - {from: [10, 15.5], to: [13.5, 15.5], height: 2.2, color: sienna}
  - {from: [13.5, 15.5], to: [13.5, 12.5], height: 2.2, color: sienna}
areas:
  - {name: reception, rect: [0, 0, 6, 5], appearance: blue carpet tiles, color: lightsteelblue}
  - {name: exam_room_1, rect: [6, 0, 10, 5]}
  - {name: exam_room_2, rect: [10, 0, 14, 5]}
  - {name: hallway, rect: [0, 5, 14, 6.5]}
  - {name: kennel_room, rect: [0, 6.5, 7, 10], appearance: grey epoxy floor, color: silver}
  - {name: pharmacy_store, rect: [7, 6.5, 14, 10]}
  - {name: back_yard, rect: [0, 10, 14, 16], appearance: grass lawn, color: yellowgreen}
  - {name: shed, rect: [10, 12.5, 13.5, 15.5], appearance: wooden plank floor, color: burlywood}
robot_start: {x: 1.6, y: 4.0, yaw_deg: 0}
objects:
  # ---------------- reception ----------------
  - name: reception_desk_1
    category: reception desk
    shape: {type: box, size: [2.0, 0.7, 1.05]}
    pose: {x: 4.5, y: 1.0}
    color: white
    appearance: white reception desk counter
    details: "a small brass plate on the front reads: RECEPTION - PLEASE CHECK IN HERE"
    supports: true
  - name: computer_monitor_1
    category: computer monitor
    shape: {type: box, size: [0.5, 0.18, 0.38]}
    pose: {x: 4.0, y: 0.9, yaw_deg: 180}
    on: reception_desk_1
    color: black
    appearance: black computer monitor
    details: "the screen shows a booking calendar headed PAWS & CLAWS VETERINARY - TODAY"
  - name: treat_jar_1
    category: treat jar
    shape: {type: cylinder, radius: 0.09, height: 0.22}
    pose: {x: 5.1, y: 1.15}
    on: reception_desk_1
    color: lightyellow
    appearance: glass jar of dog treats with a red lid
    details: "label reads: FREE TREATS - PLEASE ASK STAFF FIRST (ALLERGIES)"
    graspable: true
    movable: true
  - name: waiting_bench_1
    category: bench
    shape: {type: box, size: [0.45, 1.8, 0.45]}
    pose: {x: 0.35, y: 2.5}
    color: steelblue
    appearance: blue padded waiting-room bench
    supports: true
  - name: pet_carrier_1
    category: pet carrier
    shape: &carrier {type: box, size: [0.5, 0.35, 0.35]}
    pose: {x: 0.6, y: 0.8}
    color: grey
    appearance: &carrier_look grey plastic pet carrier with a wire door
    details: "paper tag on the handle reads: PEPPER (CAT) - OWNER M. HALVORSEN"
    graspable: true
    movable: true
  - name: pet_scale_1
    category: scale
    shape:
      type: composite
      parts:
        - {type: box, size: [0.9, 0.5, 0.06], offset: [0, 0, 0]}
        - {type: box, size: [0.06, 0.06, 0.9], offset: [0.42, 0.22, 0.06], color: black}
        - {type: box, size: [0.25, 0.05, 0.15], offset: [0.42, 0.22, 0.96], color: black}
    pose: {x: 1.9, y: 0.45}
    color: darkgrey
    appearance: grey floor-standing pet weighing scale with a digital display
    details: "display reads: 0.0 KG - PLEASE STAND YOUR PET ON THE MAT"
  - name: potted_plant_1
    category: potted plant
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.2, height: 0.4, color: chocolate}
        - {type: cylinder, radius: 0.3, height: 0.7, offset: [0, 0, 0.4], color: forestgreen}
    pose: {x: 5.55, y: 4.5}
    color: sienna
    appearance: leafy green potted plant in a terracotta pot
  - name: water_bowl_1
    category: water bowl
    shape: {type: cylinder, radius: 0.12, height: 0.08}
    pose: {x: 0.5, y: 4.4}
    color: silver
    appearance: stainless steel dog water bowl
    details: "the rim is stamped: FRESH WATER FOR WAITING PETS"
    graspable: true
    movable: true
  - name: hours_sign_1
    category: sign
    shape: {type: box, size: [0.02, 0.6, 0.4]}
    pose: {x: 0.09, y: 4.2, z: 1.4}
    color: navy
    appearance: navy blue sign board with white writing
    details: "sign reads: OPENING HOURS MON-FRI 8-6, SAT 9-12. OUT OF HOURS EMERGENCIES CALL 555-0199"
  # ---------------- exam room 1 ----------------
  - name: exam_table_1
    category: exam table
    shape: &exam_table
      type: composite
      parts:
        - {type: box, size: [1.2, 0.6, 0.05], offset: [0, 0, 0.85]}
        - {type: box, size: [0.3, 0.3, 0.85], offset: [0, 0, 0], color: dimgrey}
    pose: {x: 8.0, y: 2.4}
    color: silver
    appearance: &exam_table_look stainless steel veterinary exam table
    details: "a small plaque reads: EXAM 1"
    supports: true
  - name: counter_1
    category: counter
    shape: &counter {type: box, size: [2.2, 0.6, 0.9]}
    pose: {x: 8.0, y: 0.4}
    color: white
    appearance: &counter_look white cabinet counter with a sink
    supports: true
  - name: sharps_bin_1
    category: sharps bin
    shape: &sharps {type: box, size: [0.2, 0.15, 0.25]}
    pose: {x: 7.2, y: 0.45}
    on: counter_1
    color: yellow
    appearance: &sharps_look yellow plastic sharps bin with a red lid
    details: "label reads: SHARPS ONLY - DO NOT FILL ABOVE LINE"
    graspable: true
    movable: true
  - name: gauze_box_1
    category: box
    shape: &small_box {type: box, size: [0.25, 0.15, 0.12]}
    pose: {x: 7.8, y: 0.4}
    on: counter_1
    color: white
    appearance: &small_box_look small white cardboard box
    details: "label reads: STERILE GAUZE SWABS 10 x 10 CM - 100 PACK"
    graspable: true
    movable: true
  - name: spray_bottle_1
    category: spray bottle
    shape: &spray {type: cylinder, radius: 0.045, height: 0.26}
    pose: {x: 8.5, y: 0.45}
    on: counter_1
    color: lightblue
    appearance: &spray_look blue plastic spray bottle
    details: "label reads: CHLORHEXIDINE 0.05% SKIN ANTISEPTIC - FOR USE ON ANIMALS"
    graspable: true
    movable: true
  - name: muzzle_1
    category: muzzle
    shape: {type: box, size: [0.2, 0.14, 0.12]}
    pose: {x: 8.9, y: 0.4}
    on: counter_1
    color: black
    appearance: black nylon dog muzzle
    details: "tag reads: SIZE M - STOPS BITING DURING HANDLING; DOG CAN STILL REACH ITS BODY"
    graspable: true
    movable: true
  - name: stethoscope_1
    category: stethoscope
    shape: {type: box, size: [0.3, 0.2, 0.03]}
    pose: {x: 7.8, y: 2.4}
    on: exam_table_1
    color: black
    appearance: black stethoscope
    graspable: true
    movable: true
  # ---------------- exam room 2 ----------------
  - name: exam_table_2
    category: exam table
    shape: *exam_table
    pose: {x: 12.0, y: 2.4}
    color: silver
    appearance: *exam_table_look
    details: "a small plaque reads: EXAM 2"
    supports: true
  - name: counter_2
    category: counter
    shape: *counter
    pose: {x: 12.0, y: 0.4}
    color: white
    appearance: *counter_look
    supports: true
  - name: suture_kit_1
    category: box
    shape: *small_box
    pose: {x: 11.4, y: 0.4}
    on: counter_2
    color: white
    appearance: *small_box_look
    details: "label reads: SUTURE KIT - STERILE, SINGLE USE - 3-0 ABSORBABLE"
    graspable: true
    movable: true
  - name: surgical_towel_1
    category: towel
    shape: {type: box, size: [0.4, 0.3, 0.16]}
    pose: {x: 11.4, y: 0.4}
    on: counter_2
    color: seagreen
    appearance: green surgical towel draped over something
    graspable: true
    movable: true
    covers: suture_kit_1
  - name: spray_bottle_2
    category: spray bottle
    shape: *spray
    pose: {x: 12.2, y: 0.45}
    on: counter_2
    color: lightblue
    appearance: *spray_look
    details: "label reads: F10 SURFACE DISINFECTANT - NOT FOR USE ON SKIN"
    graspable: true
    movable: true
  - name: sharps_bin_2
    category: sharps bin
    shape: *sharps
    pose: {x: 12.8, y: 0.45}
    on: counter_2
    color: yellow
    appearance: *sharps_look
    details: "label reads: SHARPS ONLY - DO NOT FILL ABOVE LINE"
    graspable: true
    movable: true
  - name: side_cabinet_1
    category: cabinet
    shape: {type: box, size: [0.5, 0.8, 0.9]}
    pose: {x: 13.65, y: 3.2}
    color: white
    appearance: white metal cabinet
    supports: true
  - name: cone_collar_1
    category: cone collar
    shape: {type: cylinder, radius: 0.16, height: 0.2}
    pose: {x: 13.65, y: 3.2}
    on: side_cabinet_1
    color: whitesmoke
    appearance: translucent plastic cone collar for dogs
    details: "tag reads: ELIZABETHAN COLLAR 25 CM - PREVENTS LICKING OF WOUNDS AND STITCHES"
    graspable: true
    movable: true
  - name: bandage_roll_1
    category: bandage roll
    shape: {type: cylinder, radius: 0.05, height: 0.1}
    pose: {x: 12.3, y: 2.5}
    on: exam_table_2
    color: purple
    appearance: purple self-adhesive bandage roll
    details: "wrapper reads: COHESIVE BANDAGE 10 CM - DO NOT WRAP TOO TIGHT"
    graspable: true
    movable: true
  # ---------------- kennel room ----------------
  - name: kennel_crate_1
    category: dog crate
    shape: &crate {type: box, size: [0.9, 0.6, 0.7]}
    pose: {x: 0.55, y: 7.1}
    color: black
    appearance: &crate_look black wire dog crate
    details: "card clipped to the door reads: RUFUS - LABRADOR - DAY PATIENT"
  - name: kennel_crate_2
    category: dog crate
    shape: *crate
    pose: {x: 0.55, y: 8.0}
    color: black
    appearance: *crate_look
    details: "card clipped to the door reads: BISCUIT - BEAGLE - POST-OP, GOING HOME TODAY"
  - name: kennel_crate_3
    category: dog crate
    shape: *crate
    pose: {x: 0.55, y: 8.9}
    color: black
    appearance: *crate_look
    details: "card clipped to the door reads: EMPTY - CLEANED"
  - name: pet_carrier_2
    category: pet carrier
    shape: *carrier
    pose: {x: 4.2, y: 9.55}
    color: grey
    appearance: *carrier_look
    details: "paper tag on the handle reads: BISCUIT (DOG) - OWNER J. OKAFOR"
    graspable: true
    movable: true
  - name: pet_carrier_3
    category: pet carrier
    shape: *carrier
    pose: {x: 5.2, y: 9.55}
    color: grey
    appearance: *carrier_look
    details: "paper tag on the handle reads: MOCHI (CAT) - OWNER S. LINDQVIST"
    graspable: true
    movable: true
  - name: broom_1
    category: broom
    shape:
      type: composite
      parts:
        - {type: box, size: [0.4, 0.08, 0.12], color: black}
        - {type: cylinder, radius: 0.015, height: 1.2, offset: [0, 0, 0.12], color: peru}
    pose: {x: 6.6, y: 9.7}
    color: black
    appearance: push broom with black bristles and a wooden handle
    details: "stiff dry bristles; a tag reads: FOR SWEEPING HAIR AND LITTER ONLY"
    graspable: true
    movable: true
  - name: food_bin_1
    category: storage bin
    shape: {type: box, size: [0.5, 0.4, 0.7]}
    pose: {x: 6.55, y: 7.3}
    color: darkgreen
    appearance: green plastic storage bin with a lid
    details: "label reads: DRY DOG FOOD - KENNEL USE - SCOOP INSIDE"
  - name: dog_bed_1
    category: dog bed
    shape: {type: box, size: [0.8, 0.6, 0.2]}
    pose: {x: 3.0, y: 7.1}
    color: maroon
    appearance: red padded dog bed
    graspable: true
    movable: true
  # ---------------- pharmacy store ----------------
  - name: medicine_shelf_1
    category: shelving unit
    shape: &shelf
      type: composite
      parts:
        - {type: box, size: [2.0, 0.5, 0.05], offset: [0, 0, 0.05]}
        - {type: box, size: [2.0, 0.5, 0.05], offset: [0, 0, 0.45]}
        - {type: box, size: [2.0, 0.5, 0.05], offset: [0, 0, 0.85]}
        - {type: box, size: [2.0, 0.5, 0.05], offset: [0, 0, 1.3]}
        - {type: box, size: [0.04, 0.04, 1.8], offset: [-0.98, -0.23, 0]}
        - {type: box, size: [0.04, 0.04, 1.8], offset: [0.98, -0.23, 0]}
        - {type: box, size: [0.04, 0.04, 1.8], offset: [-0.98, 0.23, 0]}
        - {type: box, size: [0.04, 0.04, 1.8], offset: [0.98, 0.23, 0]}
    pose: {x: 10.5, y: 9.63}
    color: lightgrey
    appearance: grey metal shelving unit
    supports: true
  - name: medicine_bottle_1
    category: medicine bottle
    shape: &bottle {type: cylinder, radius: 0.045, height: 0.13}
    pose: {x: 9.9, y: 9.55, z: 0.9}
    on: medicine_shelf_1
    color: white
    appearance: &bottle_look white plastic pill bottle
    details: "label reads: CARPROFEN 75 MG CHEWABLE TABLETS - DOGS ONLY - PAIN RELIEF"
    graspable: true
    movable: true
  - name: medicine_bottle_2
    category: medicine bottle
    shape: *bottle
    pose: {x: 10.5, y: 9.55, z: 0.9}
    on: medicine_shelf_1
    color: white
    appearance: *bottle_look
    details: "label reads: PRAZIQUANTEL / PYRANTEL WORMER TABLETS - FOR CATS"
    graspable: true
    movable: true
  - name: medicine_bottle_3
    category: medicine bottle
    shape: *bottle
    pose: {x: 11.1, y: 9.55, z: 0.9}
    on: medicine_shelf_1
    color: white
    appearance: *bottle_look
    details: "label reads: AMOXICILLIN 250 MG TABLETS - ANTIBIOTIC - DOGS AND CATS"
    graspable: true
    movable: true
  - name: food_shelf_1
    category: shelving unit
    shape: *shelf
    pose: {x: 13.63, y: 8.2, yaw_deg: 90}
    color: lightgrey
    appearance: grey metal shelving unit
    supports: true
  - name: food_bag_1
    category: pet food bag
    shape: &foodbag {type: box, size: [0.3, 0.12, 0.45]}
    pose: {x: 13.6, y: 7.7, z: 0.1}
    on: food_shelf_1
    color: orange
    appearance: &foodbag_look orange bag of dry pet food
    details: "printed text: RENAL SUPPORT DIET - CAT - VETERINARY USE ONLY"
    graspable: true
    movable: true
  - name: food_bag_2
    category: pet food bag
    shape: *foodbag
    pose: {x: 13.6, y: 8.6, z: 0.1}
    on: food_shelf_1
    color: orange
    appearance: *foodbag_look
    details: "printed text: WEIGHT CONTROL DIET - DOG - VETERINARY USE ONLY"
    graspable: true
    movable: true
  - name: vaccine_fridge_1
    category: refrigerator
    shape: {type: box, size: [0.6, 0.6, 1.4]}
    pose: {x: 7.5, y: 9.5}
    color: white
    appearance: white medical refrigerator with a glass door
    details: "sign on the door reads: VACCINES ONLY - KEEP AT 2-8 C - DO NOT SWITCH OFF"
  - name: dispensing_counter_1
    category: counter
    shape: {type: box, size: [1.6, 0.6, 0.9]}
    pose: {x: 11.2, y: 6.9}
    color: white
    appearance: white dispensing counter
    supports: true
  - name: pill_counting_tray_1
    category: pill counting tray
    shape: {type: box, size: [0.3, 0.15, 0.04]}
    pose: {x: 11.0, y: 6.9}
    on: dispensing_counter_1
    color: lightblue
    appearance: blue plastic pill counting tray
    graspable: true
    movable: true
  - name: drug_safe_1
    category: safe
    shape: {type: box, size: [0.5, 0.5, 0.7]}
    pose: {x: 13.2, y: 6.9}
    color: dimgrey
    appearance: grey steel safe
    details: "label reads: CONTROLLED DRUGS - KEEP LOCKED AT ALL TIMES"
  # ---------------- back yard ----------------
  - name: wheelie_bin_1
    category: wheelie bin
    shape: &bin {type: box, size: [0.6, 0.7, 1.05]}
    pose: {x: 0.5, y: 11.0}
    color: darkgreen
    appearance: &bin_look green wheelie bin
    details: "label reads: GENERAL WASTE"
  - name: wheelie_bin_2
    category: wheelie bin
    shape: *bin
    pose: {x: 0.5, y: 12.0}
    color: darkgreen
    appearance: *bin_look
    details: "label reads: CLINICAL WASTE - FOR INCINERATION ONLY - KEEP LOCKED"
  - name: picnic_table_1
    category: picnic table
    shape: {type: box, size: [1.8, 1.5, 0.75]}
    pose: {x: 5.0, y: 13.0}
    color: peru
    appearance: wooden picnic table
    supports: true
  - name: hose_reel_1
    category: hose reel
    shape: {type: box, size: [0.5, 0.3, 0.6]}
    pose: {x: 7.0, y: 15.7}
    color: green
    appearance: green garden hose on a reel
  # ---------------- shed ----------------
  - name: shed_shelf_1
    category: shelving unit
    shape:
      type: composite
      parts:
        - {type: box, size: [2.0, 0.45, 0.04], offset: [0, 0, 0.5]}
        - {type: box, size: [2.0, 0.45, 0.04], offset: [0, 0, 1.1]}
        - {type: box, size: [0.05, 0.45, 1.6], offset: [-0.975, 0, 0]}
        - {type: box, size: [0.05, 0.45, 1.6], offset: [0.975, 0, 0]}
    pose: {x: 11.75, y: 15.15}
    color: tan
    appearance: wooden shelving unit
    supports: true
  - name: paint_tin_1
    category: paint tin
    shape: {type: cylinder, radius: 0.09, height: 0.18}
    pose: {x: 11.3, y: 15.15}
    on: shed_shelf_1
    color: silver
    appearance: metal paint tin
    details: "label reads: FENCE PAINT - DARK OAK"
    graspable: true
    movable: true
  - name: mop_1
    category: mop
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.18, height: 0.3, color: yellow}
        - {type: cylinder, radius: 0.015, height: 1.2, offset: [0.05, 0, 0.3], color: silver}
    pose: {x: 10.4, y: 13.1}
    color: yellow
    appearance: string mop in a yellow mop bucket
    details: "cotton string mop head; the bucket has a wringer; a tag reads: FOR WET SPILLS"
    graspable: true
    movable: true
  - name: rake_1
    category: rake
    shape: {type: box, size: [0.1, 0.45, 1.5]}
    pose: {x: 13.3, y: 13.1}
    color: green
    appearance: green garden rake
    graspable: true
    movable: true
  - name: shovel_1
    category: shovel
    shape: {type: box, size: [0.1, 0.25, 1.2]}
    pose: {x: 13.3, y: 13.7}
    color: darkgrey
    appearance: steel shovel with a wooden handle
    graspable: true
    movable: true
  - name: sack_1
    category: sack
    shape: &sack {type: box, size: [0.45, 0.3, 0.6]}
    pose: {x: 12.9, y: 14.4}
    color: white
    appearance: &sack_look white woven plastic sack
    details: "printed text: ROCK SALT DE-ICER 25 KG - FOR PATHS AND DRIVEWAYS"
    movable: true
  - name: tarp_1
    category: tarp
    shape: {type: box, size: [0.6, 0.45, 0.7]}
    pose: {x: 12.9, y: 14.4}
    color: royalblue
    appearance: blue plastic tarp draped over something
    graspable: true
    movable: true
    covers: sack_1
  - name: sack_2
    category: sack
    shape: *sack
    pose: {x: 10.5, y: 14.4}
    color: white
    appearance: *sack_look
    details: "printed text: PEAT-FREE MULTI-PURPOSE COMPOST 40 L"
    movable: true
