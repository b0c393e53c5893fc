name: bikecoop
description: >
  A community bicycle repair co-op with a small cafe. The repair floor has two workbenches, two
  repair stands, pumps and a parts washer; a parts store next door keeps inner tubes, tyres and
  bins of small parts on steel shelving; a short hallway leads to the office and opens into the
  cafe (counter, tables, chalkboard menu). A door from the cafe leads to a fenced back courtyard
  with bike racks, a picnic table and tarps over stored things.
bounds: [0, 0, 16, 17]
surfaces: {floor: grey concrete floor, wall: white painted brick wall}
walls:
  # building shell
  - {from: [0, 0], to: [16, 0]}
  - {from: [16, 0], to: [16, 11]}
  - {from: [0, 0], to: [0, 11]}
  - {from: [0, 11], to: [3, 11]}
  - {from: [4.4, 11], to: [16, 11]}
  # repair floor / cafe (door 6.0-7.4)
  - {from: [0, 7], to: [6, 7]}
  - {from: [7.4, 7], to: [9, 7]}
  # repair floor / parts store (door 2.0-3.4) and repair floor / hallway
  - {from: [9, 0], to: [9, 2]}
  - {from: [9, 3.4], to: [9, 7]}
  # parts store / hallway (door 10.0-11.4) and office bottom
  - {from: [9, 5], to: [10, 5]}
  - {from: [11.4, 5], to: [16, 5]}
  # office west wall (door 5.8-7.2)
  - {from: [12, 5], to: [12, 5.8]}
  - {from: [12, 7.2], to: [12, 11]}
  # courtyard fence
  - {from: [0, 11], to: [0, 17], height: 1.8, color: tan}
  - {from: [0, 17], to: [16, 17], height: 1.8, color: tan}
  - {from: [16, 17], to: [16, 11], height: 1.8, color: tan}
areas:
  - {name: repair_floor, rect: [0, 0, 9, 7], appearance: grey concrete floor with oil stains, color: lightgrey}
  - {name: parts_store, rect: [9, 0, 16, 5], appearance: grey concrete floor, color: gainsboro}
  - {name: hallway, rect: [9, 5, 12, 7], appearance: wooden floorboards, color: burlywood}
  - {name: office, rect: [12, 5, 16, 11], appearance: blue carpet, color: lightsteelblue}
  - {name: cafe, rect: [0, 7, 12, 11], appearance: wooden floorboards, color: burlywood}
  - {name: back_courtyard, rect: [0, 11, 16, 17], appearance: paving stones, color: darkgrey}
robot_start: {x: 4.5, y: 3.5, yaw_deg: 90}

objects:
  # ---------------- repair floor ----------------
  - name: workbench_1
    category: workbench
    shape: &bench
      type: composite
      parts:
        - {type: box, size: [2.0, 0.7, 0.06], offset: [0, 0, 0.84]}
        - {type: box, size: [0.06, 0.06, 0.84], offset: [-0.95, -0.3, 0], color: dimgrey}
        - {type: box, size: [0.06, 0.06, 0.84], offset: [0.95, -0.3, 0], color: dimgrey}
        - {type: box, size: [0.06, 0.06, 0.84], offset: [-0.95, 0.3, 0], color: dimgrey}
        - {type: box, size: [0.06, 0.06, 0.84], offset: [0.95, 0.3, 0], color: dimgrey}
    pose: {x: 2.5, y: 0.45}
    color: peru
    appearance: wooden workbench with a steel frame
    details: "scratched into the top: BENCH 1 - CLEAN UP AFTER YOURSELF"
    supports: true
  - name: workbench_2
    category: workbench
    shape: *bench
    pose: {x: 6.5, y: 0.45}
    color: peru
    appearance: wooden workbench with a steel frame
    details: "scratched into the top: BENCH 2 - TOOLS BACK ON THE BOARD"
    supports: true
  - name: tire_lever_1
    category: tire lever
    shape: {type: box, size: [0.12, 0.06, 0.03]}
    pose: {x: 6.0, y: 0.5}
    on: workbench_2
    color: royalblue
    appearance: set of three blue plastic tire levers
    details: "printed on each lever: PARK TOOL TL-1.2"
    graspable: true
    movable: true
  - name: chain_tool_1
    category: chain tool
    shape: {type: box, size: [0.12, 0.05, 0.05]}
    pose: {x: 6.6, y: 0.5}
    on: workbench_2
    color: black
    appearance: black steel chain breaker tool
    details: "stamped: CT-3.3 CHAIN TOOL"
    graspable: true
    movable: true
  - name: cone_wrench_1
    category: cone wrench
    shape: {type: box, size: [0.22, 0.08, 0.02]}
    pose: {x: 2.0, y: 0.5}
    on: workbench_1
    color: silver
    appearance: pair of flat thin steel wrenches
    details: "stamped: 15MM / 16MM CONE WRENCH"
    graspable: true
    movable: true
  - name: truing_stand_1
    category: truing stand
    shape:
      type: composite
      parts:
        - {type: box, size: [0.4, 0.2, 0.04], offset: [0, 0, 0]}
        - {type: box, size: [0.04, 0.04, 0.4], offset: [-0.18, 0, 0.04]}
        - {type: box, size: [0.04, 0.04, 0.4], offset: [0.18, 0, 0.04]}
    pose: {x: 3.2, y: 0.45}
    on: workbench_1
    color: steelblue
    appearance: blue metal wheel truing stand with two upright arms
    details: "sticker reads: TS-2.2 - ASK A MECHANIC BEFORE USE"
  - name: pegboard_1
    category: pegboard
    shape: {type: box, size: [0.05, 1.6, 1.0]}
    pose: {x: 0.1, y: 3.5, z: 1.0}
    color: sandybrown
    appearance: brown pegboard with hanging hand tools
    details: "outlines drawn around each tool; sign at the top reads: IF YOU TAKE IT, BRING IT BACK"
  - name: sink_1
    category: sink
    shape: {type: box, size: [0.6, 0.5, 0.9]}
    pose: {x: 0.45, y: 6.3}
    color: lightgrey
    appearance: grey utility sink with a tap
    details: "pump bottle beside the tap reads: ORANGE HAND CLEANER - CUTS GREASE"
  - name: repair_stand_1
    category: bike repair stand
    shape: &stand
      type: composite
      parts:
        - {type: box, size: [0.6, 0.6, 0.05], offset: [0, 0, 0], color: black}
        - {type: cylinder, radius: 0.03, height: 1.2, offset: [0, 0, 0.05]}
        - {type: box, size: [0.35, 0.08, 0.08], offset: [0.15, 0, 1.25]}
        - {type: box, size: [0.12, 0.1, 0.12], offset: [0.35, 0, 1.2], color: black}
    pose: {x: 2.5, y: 3.5}
    color: steelblue
    appearance: blue steel bike repair stand with a clamp arm
    details: "sticker on the post: STAND A"
  - name: repair_stand_2
    category: bike repair stand
    shape: *stand
    pose: {x: 6.5, y: 3.5}
    color: steelblue
    appearance: blue steel bike repair stand with a clamp arm
    details: "sticker on the post: STAND B - CLAMP SLIPS, TIGHTEN HARD"
  - name: floor_pump_1
    category: floor pump
    shape: &pump
      type: composite
      parts:
        - {type: box, size: [0.25, 0.12, 0.03], offset: [0, 0, 0]}
        - {type: cylinder, radius: 0.04, height: 0.65, offset: [0, 0, 0.03]}
        - {type: box, size: [0.3, 0.04, 0.04], offset: [0, 0, 0.68]}
    pose: {x: 8.4, y: 0.9}
    color: black
    appearance: black floor pump with a pressure gauge
    details: "label on the hose head reads: PRESTA ONLY"
    graspable: true
    movable: true
  - name: floor_pump_2
    category: floor pump
    shape: *pump
    pose: {x: 8.4, y: 1.5}
    color: black
    appearance: black floor pump with a pressure gauge
    details: "label on the hose head reads: DUAL HEAD - PRESTA / SCHRADER"
    graspable: true
    movable: true
  - name: parts_washer_1
    category: parts washer
    shape: {type: box, size: [0.8, 0.6, 0.9]}
    pose: {x: 8.4, y: 6.3}
    color: slategrey
    appearance: grey metal parts washer tank with a lid
    details: "warning label reads: SOLVENT - NO NAKED FLAMES - WEAR GLOVES"
  - name: trash_bin_1
    category: trash bin
    shape: {type: cylinder, radius: 0.25, height: 0.7}
    pose: {x: 4.5, y: 6.4}
    color: dimgrey
    appearance: grey plastic trash bin
    details: "sticker reads: NO OILY RAGS - USE THE RED TIN"
    movable: true
  - name: stool_1
    category: stool
    shape: {type: cylinder, radius: 0.18, height: 0.65}
    pose: {x: 4.5, y: 1.3}
    color: black
    appearance: round black shop stool
    movable: true

  # ---------------- parts store ----------------
  - name: shelf_1
    category: shelving unit
    shape: &shelf
      type: composite
      parts:
        - {type: box, size: [0.04, 0.04, 1.8], offset: [-1.48, -0.23, 0]}
        - {type: box, size: [0.04, 0.04, 1.8], offset: [1.48, -0.23, 0]}
        - {type: box, size: [0.04, 0.04, 1.8], offset: [-1.48, 0.23, 0]}
        - {type: box, size: [0.04, 0.04, 1.8], offset: [1.48, 0.23, 0]}
        - {type: box, size: [3.0, 0.5, 0.03], offset: [0, 0, 0.07]}
        - {type: box, size: [3.0, 0.5, 0.03], offset: [0, 0, 0.87]}
        - {type: box, size: [3.0, 0.5, 0.03], offset: [0, 0, 1.67]}
    pose: {x: 12.5, y: 0.45}
    color: grey
    appearance: grey steel shelving unit
    supports: true
  - name: shelf_2
    category: shelving unit
    shape: *shelf
    pose: {x: 15.6, y: 2.5, yaw_deg: 90}
    color: grey
    appearance: grey steel shelving unit
    supports: true
  - name: inner_tube_1
    category: inner tube
    shape: &tube {type: box, size: [0.15, 0.1, 0.06]}
    pose: {x: 12.0, y: 0.45, z: 0.9}
    on: shelf_1
    color: white
    appearance: small black-and-white cardboard inner tube box
    details: "label reads: 700x25-32C PRESTA 48MM - ROAD"
    graspable: true
    movable: true
  - name: inner_tube_2
    category: inner tube
    shape: *tube
    pose: {x: 11.6, y: 0.45, z: 0.9}
    on: shelf_1
    color: white
    appearance: small black-and-white cardboard inner tube box
    details: "label reads: 26x1.95-2.125 SCHRADER 40MM - MTB"
    graspable: true
    movable: true
  - name: inner_tube_3
    category: inner tube
    shape: *tube
    pose: {x: 12.4, y: 0.45, z: 0.9}
    on: shelf_1
    color: white
    appearance: small black-and-white cardboard inner tube box
    details: "label reads: 20x1.75 SCHRADER - KIDS / BMX"
    graspable: true
    movable: true
  - name: inner_tube_4
    category: inner tube
    shape: *tube
    pose: {x: 12.8, y: 0.45, z: 0.9}
    on: shelf_1
    color: white
    appearance: small black-and-white cardboard inner tube box
    details: "label reads: 700x35-43C PRESTA 48MM - TOURING / GRAVEL"
    graspable: true
    movable: true
  - name: tire_1
    category: tire
    shape: {type: cylinder, radius: 0.2, height: 0.08}
    pose: {x: 15.6, y: 2.5, z: 0.9}
    on: shelf_2
    color: black
    appearance: folded black bicycle tire
    details: "sidewall reads: 700x28C - MAX 7 BAR"
    graspable: true
    movable: true
  - name: parts_bin_1
    category: parts bin
    shape: &bin {type: box, size: [0.3, 0.4, 0.2]}
    pose: {x: 15.6, y: 1.8, z: 0.9}
    on: shelf_2
    color: royalblue
    appearance: blue plastic parts bin
    details: "label reads: BRAKE PADS - RIM / DISC"
    graspable: true
    movable: true
  - name: parts_bin_2
    category: parts bin
    shape: *bin
    pose: {x: 15.6, y: 3.2, z: 0.9}
    on: shelf_2
    color: royalblue
    appearance: blue plastic parts bin
    details: "label reads: CABLES & HOUSING"
    graspable: true
    movable: true
  - name: donation_box_1
    category: cardboard box
    shape: {type: box, size: [0.6, 0.4, 0.4]}
    pose: {x: 13.0, y: 3.0}
    color: tan
    appearance: open brown cardboard box full of bike parts
    details: "marker on the side: DONATED PARTS - SORT ME"
    graspable: true
    movable: true

  # ---------------- hallway ----------------
  - name: notice_board_1
    category: notice board
    shape: {type: box, size: [0.05, 1.0, 0.7]}
    pose: {x: 9.1, y: 6.0, z: 1.1}
    color: burlywood
    appearance: cork notice board with pinned flyers
    details: "header reads: OPEN WORKSHOP TUE & THU 6-9PM - VOLUNTEERS WANTED"

  # ---------------- office ----------------
  - name: desk_1
    category: desk
    shape:
      type: composite
      parts:
        - {type: box, size: [1.4, 0.7, 0.04], offset: [0, 0, 0.68]}
        - {type: box, size: [0.05, 0.65, 0.68], offset: [-0.67, 0, 0]}
        - {type: box, size: [0.05, 0.65, 0.68], offset: [0.67, 0, 0]}
    pose: {x: 14.5, y: 10.4}
    color: sienna
    appearance: wooden office desk
    supports: true
  - name: office_chair_1
    category: office chair
    shape: {type: box, size: [0.5, 0.5, 0.9]}
    pose: {x: 14.5, y: 9.6}
    color: black
    appearance: black swivel office chair
    movable: true
  - name: scale_1
    category: digital scale
    shape: {type: box, size: [0.3, 0.3, 0.05]}
    pose: {x: 14.0, y: 10.4}
    on: desk_1
    color: silver
    appearance: flat silver digital scale with a weighing platform
    details: "display reads 0.000 KG; label reads: MAX 30 KG - PARCELS"
    graspable: true
    movable: true
  - name: laptop_1
    category: laptop
    shape: {type: box, size: [0.33, 0.23, 0.02]}
    pose: {x: 14.9, y: 10.4}
    on: desk_1
    color: darkgrey
    appearance: grey laptop
    details: "sticker on the lid: KEEP CALM AND TRUE YOUR WHEEL"
    graspable: true
    movable: true
  - name: filing_cabinet_1
    category: filing cabinet
    shape: {type: box, size: [0.5, 0.6, 1.3]}
    pose: {x: 15.6, y: 6.0}
    color: slategrey
    appearance: grey metal filing cabinet
    details: "drawer labels: MEMBERS / INVOICES / LOAN BIKES"

  # ---------------- cafe ----------------
  - name: cafe_counter_1
    category: counter
    shape: {type: box, size: [2.8, 0.7, 1.0]}
    pose: {x: 10.0, y: 10.3}
    color: saddlebrown
    appearance: wooden cafe counter
    supports: true
  - name: espresso_machine_1
    category: espresso machine
    shape: {type: box, size: [0.6, 0.5, 0.45]}
    pose: {x: 10.9, y: 10.4}
    on: cafe_counter_1
    color: silver
    appearance: chrome espresso machine
    details: "badge reads: LA SPAZIALE - 2 GROUP"
  - name: cake_1
    category: loaf cake
    shape: &cake {type: box, size: [0.25, 0.14, 0.08]}
    pose: {x: 9.4, y: 10.3}
    on: cafe_counter_1
    color: khaki
    appearance: sliced loaf cake on a white plate
    details: "handwritten tag reads: LEMON DRIZZLE - 2.50"
    graspable: true
    movable: true
  - name: cake_2
    category: loaf cake
    shape: *cake
    pose: {x: 8.85, y: 10.3}
    on: cafe_counter_1
    color: peru
    appearance: sliced loaf cake on a white plate
    details: "handwritten tag reads: BANANA BREAD - 2.50 - LAST ONE TODAY"
    graspable: true
    movable: true
  - name: tea_towel_1
    category: tea towel
    shape: {type: box, size: [0.34, 0.24, 0.12]}
    pose: {x: 8.85, y: 10.3}
    on: cafe_counter_1
    color: lightcoral
    appearance: red and white checkered tea towel draped over something
    graspable: true
    movable: true
    covers: cake_2
  - name: cake_3
    category: loaf cake
    shape: *cake
    pose: {x: 9.95, y: 10.3}
    on: cafe_counter_1
    color: chocolate
    appearance: sliced loaf cake on a white plate
    details: "handwritten tag reads: CARROT & WALNUT - 2.80"
    graspable: true
    movable: true
  - name: menu_board_1
    category: menu board
    shape: {type: box, size: [1.2, 0.05, 0.8]}
    pose: {x: 10.0, y: 10.9, z: 1.4}
    color: black
    appearance: black chalkboard menu
    details: "chalk reads: COFFEE 2.00 / TEA 1.50 / BANANA BREAD 2.50 / PAY WHAT YOU CAN TUESDAYS"
  - name: cafe_table_1
    category: table
    shape: &ctable
      type: composite
      parts:
        - {type: cylinder, radius: 0.25, height: 0.03, offset: [0, 0, 0], color: black}
        - {type: cylinder, radius: 0.04, height: 0.7, offset: [0, 0, 0.03], color: black}
        - {type: cylinder, radius: 0.4, height: 0.04, offset: [0, 0, 0.72]}
    pose: {x: 1.8, y: 8.6}
    color: burlywood
    appearance: small round wooden cafe table
    supports: true
  - name: cafe_table_2
    category: table
    shape: *ctable
    pose: {x: 4.8, y: 8.6}
    color: burlywood
    appearance: small round wooden cafe table
    supports: true
  - name: cafe_table_3
    category: table
    shape: *ctable
    pose: {x: 6.6, y: 10.2}
    color: burlywood
    appearance: small round wooden cafe table
    supports: true
  - name: cafe_chair_1
    category: chair
    shape: &chair
      type: composite
      parts:
        - {type: box, size: [0.42, 0.42, 0.45], offset: [0, 0, 0]}
        - {type: box, size: [0.05, 0.42, 0.4], offset: [-0.185, 0, 0.45]}
    pose: {x: 1.0, y: 8.6}
    color: darkolivegreen
    appearance: green metal cafe chair
    movable: true
  - name: cafe_chair_2
    category: chair
    shape: *chair
    pose: {x: 2.6, y: 8.6, yaw_deg: 180}
    color: darkolivegreen
    appearance: green metal cafe chair
    movable: true
  - name: cafe_chair_3
    category: chair
    shape: *chair
    pose: {x: 4.0, y: 8.6}
    color: darkolivegreen
    appearance: green metal cafe chair
    movable: true
  - name: cafe_chair_4
    category: chair
    shape: *chair
    pose: {x: 5.6, y: 8.6, yaw_deg: 180}
    color: darkolivegreen
    appearance: green metal cafe chair
    movable: true
  - name: coffee_cup_1
    category: coffee cup
    shape: {type: cylinder, radius: 0.045, height: 0.12}
    pose: {x: 4.9, y: 8.7}
    on: cafe_table_2
    color: white
    appearance: white paper coffee cup with a lid
    details: "marker on the side: OLI - OAT FLAT WHITE"
    graspable: true
    movable: true

  # ---------------- back courtyard ----------------
  - name: bike_rack_1
    category: bike rack
    shape: {type: box, size: [8.5, 0.1, 0.8]}
    pose: {x: 6.75, y: 16.6}
    color: silver
    appearance: row of steel bike racks
    details: "plate reads: MEMBERS' BIKES - LOCK TO THE RAIL"
  - name: bicycle_1
    category: bicycle
    shape: &bike
      type: composite
      parts:
        - {type: box, size: [1.7, 0.06, 0.7], offset: [0, 0, 0]}
        - {type: box, size: [0.1, 0.5, 0.06], offset: [0.65, 0, 0.95]}
        - {type: box, size: [0.06, 0.06, 0.3], offset: [0.65, 0, 0.7]}
        - {type: box, size: [0.3, 0.35, 0.22], offset: [0.8, 0, 0.7], color: tan}
        - {type: box, size: [0.25, 0.1, 0.05], offset: [-0.35, 0, 0.9], color: black}
        - {type: box, size: [0.04, 0.04, 0.2], offset: [-0.35, 0, 0.7]}
    pose: {x: 10.1, y: 16.25}
    color: cornflowerblue
    appearance: blue city bicycle with a wicker front basket
    details: "paper tag on the handlebar reads: REPAIR TICKET #214 - MARTA - READY FOR PICKUP"
    movable: true
  - name: bicycle_2
    category: bicycle
    shape: *bike
    pose: {x: 5.9, y: 16.25}
    color: cornflowerblue
    appearance: blue city bicycle with a wicker front basket
    details: "paper tag on the handlebar reads: REPAIR TICKET #209 - JONAS - WAITING FOR PARTS"
    movable: true
  - name: bicycle_3
    category: bicycle
    shape: *bike
    pose: {x: 8.0, y: 16.25}
    color: cornflowerblue
    appearance: blue city bicycle with a wicker front basket
    details: "paper tag on the handlebar reads: REPAIR TICKET #217 - PRIYA - NEEDS NEW CHAIN"
    movable: true
  - name: bicycle_4
    category: bicycle
    shape:
      type: composite
      parts:
        - {type: box, size: [1.7, 0.06, 0.7], offset: [0, 0, 0]}
        - {type: box, size: [0.1, 0.42, 0.06], offset: [0.65, 0, 0.85], color: black}
        - {type: box, size: [0.06, 0.06, 0.15], offset: [0.65, 0, 0.7]}
    pose: {x: 3.8, y: 16.25}
    color: red
    appearance: red road bicycle with drop handlebars
    details: "frame sticker reads: CO-OP LOAN BIKE 03"
    movable: true
  - name: picnic_table_1
    category: picnic table
    shape: {type: box, size: [1.8, 1.4, 0.75]}
    pose: {x: 1.6, y: 13.2}
    color: peru
    appearance: wooden picnic table with attached benches
    details: "carved in the top: VOLUNTEER LUNCH SPOT"
    supports: true
  - name: frame_pile_1
    category: bicycle frame
    shape: {type: box, size: [1.2, 0.6, 0.5]}
    pose: {x: 6.5, y: 12.8}
    color: rosybrown
    appearance: pile of old rusty bicycle frames
    details: "cardboard sign reads: SCRAP - FOR STRIPPING ONLY"
  - name: tarp_1
    category: tarp
    shape: {type: box, size: [1.4, 0.8, 0.62]}
    pose: {x: 6.5, y: 12.8}
    color: slategrey
    appearance: grey canvas tarp draped over something
    graspable: true
    movable: true
    covers: frame_pile_1
  - name: trailer_1
    category: bike trailer
    shape:
      type: composite
      parts:
        - {type: box, size: [0.8, 1.0, 0.85], offset: [0, 0, 0]}
        - {type: box, size: [0.06, 0.5, 0.06], offset: [0, -0.75, 0.3], color: black}
    pose: {x: 13.8, y: 13.0}
    color: gold
    appearance: yellow two-seat child bike trailer
    details: "sticker reads: CO-OP LOAN TRAILER - SIGN OUT AT THE OFFICE"
    movable: true
  - name: tarp_2
    category: tarp
    shape: {type: box, size: [1.0, 1.7, 1.0]}
    pose: {x: 13.8, y: 12.95}
    color: slategrey
    appearance: grey canvas tarp draped over something
    graspable: true
    movable: true
    covers: trailer_1
