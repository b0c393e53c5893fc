name: greenhouse
description: >
  A commercial glasshouse (13 x 14 m) with rows of staging benches, an attached wooden
  potting shed to the north-east (7 x 7 m) and a small fenced, paved yard to the
  south-east (7 x 7 m). Doors lead from the glasshouse into the shed and into the yard,
  and from the shed into the yard.
bounds: [0, 0, 20, 14]
surfaces:
  floor: grey gravel floor
  wall: glass greenhouse wall
  floor_color: "#9a968c"
  wall_color: "#cfe3e8"
walls:
  # outer walls: glasshouse (west part), fence (yard), timber shed (north-east)
  - {from: [0, 0], to: [13, 0]}
  - {from: [13, 0], to: [20, 0], height: 1.8, color: "#7a5a3a"}
  - {from: [20, 0], to: [20, 7], height: 1.8, color: "#7a5a3a"}
  - {from: [20, 7], to: [20, 14], color: "#8b6a45"}
  - {from: [20, 14], to: [13, 14], color: "#8b6a45"}
  - {from: [13, 14], to: [0, 14]}
  - {from: [0, 14], to: [0, 0]}
  # glasshouse east wall: door to the yard at y 2.3..3.7, door to the shed at y 9.3..10.7
  - {from: [13, 0], to: [13, 2.3]}
  - {from: [13, 3.7], to: [13, 9.3]}
  - {from: [13, 10.7], to: [13, 14], color: "#8b6a45"}
  # shed south wall, door to the yard at x 16..17.4
  - {from: [13, 7], to: [16, 7], color: "#8b6a45"}
  - {from: [17.4, 7], to: [20, 7], color: "#8b6a45"}
areas:
  - {name: glasshouse, rect: [0, 0, 13, 14], appearance: grey gravel floor, color: "#9a968c"}
  - {name: potting_shed, rect: [13, 7, 20, 14], appearance: wooden plank floor, color: "#a07850"}
  - {name: yard, rect: [13, 0, 20, 7], appearance: grey paving slabs, color: "#b5b5ad"}
robot_start: {x: 6.0, y: 1.0, yaw_deg: 90}

objects:
  # ================================================================ glasshouse
  # ---------------------------------------------------------------- staging benches
  - name: bench_1
    category: bench
    shape: &bench
      type: composite
      parts:
        - {type: box, size: [4.0, 1.2, 0.05], offset: [0, 0, 0.75]}
        - {type: box, size: [0.05, 0.05, 0.75], offset: [-1.95, -0.55, 0]}
        - {type: box, size: [0.05, 0.05, 0.75], offset: [1.95, -0.55, 0]}
        - {type: box, size: [0.05, 0.05, 0.75], offset: [-1.95, 0.55, 0]}
        - {type: box, size: [0.05, 0.05, 0.75], offset: [1.95, 0.55, 0]}
        - {type: box, size: [0.05, 0.05, 0.75], offset: [0, -0.55, 0]}
        - {type: box, size: [0.05, 0.05, 0.75], offset: [0, 0.55, 0]}
    pose: {x: 3.0, y: 2.5}
    color: "#a0a4a8"
    appearance: aluminium greenhouse bench
    supports: true
  - name: bench_2
    category: bench
    shape: *bench
    pose: {x: 3.0, y: 6.0}
    color: "#a0a4a8"
    appearance: aluminium greenhouse bench
    supports: true
  - name: bench_3
    category: bench
    shape: *bench
    pose: {x: 3.0, y: 9.5}
    color: "#a0a4a8"
    appearance: aluminium greenhouse bench
    supports: true
  - name: bench_4
    category: bench
    shape: *bench
    pose: {x: 9.0, y: 6.0}
    color: "#a0a4a8"
    appearance: aluminium greenhouse bench
    supports: true
  - name: bench_5
    category: bench
    shape: *bench
    pose: {x: 9.0, y: 2.5}
    color: "#a0a4a8"
    appearance: aluminium greenhouse bench
    supports: true
  # ---------------------------------------------------------------- seed trays (look-alikes)
  - name: seed_tray_1
    category: seed tray
    shape: &tray
      type: composite
      parts:
        - {type: box, size: [0.38, 0.24, 0.06], offset: [0, 0, 0], color: black}
        - {type: box, size: [0.34, 0.2, 0.05], offset: [0, 0, 0.06], color: "#4c9a3c"}
    pose: {x: 1.8, y: 2.5}
    on: bench_1
    color: black
    appearance: black plastic seed tray of green seedlings
    details: "a white plant label reads: BASIL — SWEET GENOVESE, SOWN 2 APRIL"
    graspable: true
    movable: true
  - name: seed_tray_2
    category: seed tray
    shape: *tray
    pose: {x: 3.0, y: 2.5}
    on: bench_1
    color: black
    appearance: black plastic seed tray of green seedlings
    details: "a white plant label reads: TOMATO — GARDENER'S DELIGHT, SOWN 20 MARCH"
    graspable: true
    movable: true
  - name: seed_tray_3
    category: seed tray
    shape: *tray
    pose: {x: 4.2, y: 2.5}
    on: bench_1
    color: black
    appearance: black plastic seed tray of green seedlings
    details: "a white plant label reads: LETTUCE — LITTLE GEM, SOWN 28 MARCH"
    graspable: true
    movable: true
  # ---------------------------------------------------------------- potted peppers (look-alikes)
  - name: potted_plant_1
    category: potted plant
    shape: &pepper
      type: composite
      parts:
        - {type: cylinder, radius: 0.1, height: 0.15, offset: [0, 0, 0], color: "#b5562e"}
        - {type: cylinder, radius: 0.15, height: 0.3, offset: [0, 0, 0.15], color: "#3d8a34"}
    pose: {x: 2.0, y: 6.0}
    on: bench_2
    color: "#3d8a34"
    appearance: small pepper plant in a terracotta pot
    details: "a plant label reads: CHILLI — JALAPEÑO (HOT)"
    graspable: true
    movable: true
  - name: potted_plant_2
    category: potted plant
    shape: *pepper
    pose: {x: 4.0, y: 6.0}
    on: bench_2
    color: "#3d8a34"
    appearance: small pepper plant in a terracotta pot
    details: "a plant label reads: SWEET PEPPER — CALIFORNIA WONDER"
    graspable: true
    movable: true
  # ---------------------------------------------------------------- bench 3: pots and labels
  - name: pot_stack_1
    category: flower pot
    shape: {type: cylinder, radius: 0.12, height: 0.3}
    pose: {x: 2.0, y: 9.5}
    on: bench_3
    color: "#b5562e"
    appearance: stack of empty terracotta flower pots
    graspable: true
    movable: true
  - name: plant_labels_1
    category: plant labels
    shape: {type: box, size: [0.15, 0.06, 0.04]}
    pose: {x: 3.6, y: 9.4}
    on: bench_3
    color: white
    appearance: bundle of white plastic plant labels
    details: the labels are blank
    graspable: true
    movable: true
  # ---------------------------------------------------------------- bench 4 and 5
  - name: propagator_1
    category: propagator
    shape:
      type: composite
      parts:
        - {type: box, size: [0.6, 0.4, 0.08], offset: [0, 0, 0], color: black}
        - {type: box, size: [0.6, 0.4, 0.17], offset: [0, 0, 0.08], color: "#d8eef2"}
    pose: {x: 9.0, y: 6.0}
    on: bench_4
    color: "#d8eef2"
    appearance: heated seed propagator with a clear plastic lid
    details: "a sticker reads: KEEP AT 21 °C — CUCUMBERS"
    graspable: true
    movable: true
  - name: spray_bottle_1
    category: spray bottle
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.045, height: 0.18, offset: [0, 0, 0]}
        - {type: box, size: [0.05, 0.04, 0.06], offset: [0, 0, 0.18], color: green}
    pose: {x: 8.2, y: 2.5}
    on: bench_5
    color: white
    appearance: small white plastic hand mister spray bottle
    details: "marker on the side reads: WATER ONLY"
    graspable: true
    movable: true
  # ---------------------------------------------------------------- along the north wall
  - name: tomato_plant_1
    category: tomato plant
    shape: &tomato
      type: composite
      parts:
        - {type: cylinder, radius: 0.2, height: 0.3, offset: [0, 0, 0], color: black}
        - {type: cylinder, radius: 0.3, height: 1.2, offset: [0, 0, 0.3], color: "#2f7d2a"}
    pose: {x: 2.0, y: 13.2}
    color: "#2f7d2a"
    appearance: tall tomato plant in a black pot
    details: red and green tomatoes hang from the trusses
  - name: tomato_plant_2
    category: tomato plant
    shape: *tomato
    pose: {x: 3.5, y: 13.2}
    color: "#2f7d2a"
    appearance: tall tomato plant in a black pot
    details: small green tomatoes on the lower trusses
  - name: tomato_plant_3
    category: tomato plant
    shape: *tomato
    pose: {x: 5.0, y: 13.2}
    color: "#2f7d2a"
    appearance: tall tomato plant in a black pot
    details: "a plant label reads: SAN MARZANO"
  - name: heater_1
    category: heater
    shape: {type: cylinder, radius: 0.2, height: 0.6}
    pose: {x: 6.0, y: 12.0}
    color: "#3a6b3a"
    appearance: green paraffin greenhouse heater
  - name: water_tank_1
    category: water tank
    shape: {type: cylinder, radius: 0.45, height: 1.1}
    pose: {x: 12.3, y: 13.2}
    color: "#2b58a8"
    appearance: blue plastic water tank
  # ---------------------------------------------------------------- watering cans (function in details)
  - name: watering_can_1
    category: watering can
    shape:
      type: composite
      parts:
        - {type: box, size: [0.35, 0.18, 0.28], offset: [0, 0, 0]}
        - {type: box, size: [0.25, 0.03, 0.04], offset: [-0.02, 0, 0.28]}
        - {type: box, size: [0.2, 0.03, 0.03], offset: [0.25, 0, 0.2]}
        - {type: cylinder, radius: 0.05, height: 0.05, offset: [0.36, 0, 0.19], color: "#b08d3a"}
    pose: {x: 11.1, y: 13.4}
    color: "#2e8b3e"
    appearance: green plastic watering can
    details: a fine brass rose is fitted on the end of the spout, for a gentle shower
    graspable: true
    movable: true
  - name: hose_reel_1
    category: hose reel
    shape: {type: box, size: [0.4, 0.55, 0.6]}
    pose: {x: 12.55, y: 7.5}
    color: "#2e7d32"
    appearance: green garden hose wound on a reel
    details: a brass jet nozzle is fitted to the end of the hose
  - name: thermometer_1
    category: thermometer
    shape: {type: box, size: [0.03, 0.08, 0.25]}
    pose: {x: 0.1, y: 7.5, z: 1.4}
    color: white
    appearance: white min-max thermometer
    details: "the scale reads: MAX 31 °C, MIN 9 °C"

  # ================================================================ potting shed
  - name: potting_bench_1
    category: potting bench
    shape:
      type: composite
      parts:
        - {type: box, size: [3.0, 0.8, 0.05], offset: [0, 0, 0.85]}
        - {type: box, size: [3.0, 0.05, 0.3], offset: [0, 0.375, 0.9]}
        - {type: box, size: [0.06, 0.06, 0.85], offset: [-1.45, -0.35, 0]}
        - {type: box, size: [0.06, 0.06, 0.85], offset: [1.45, -0.35, 0]}
        - {type: box, size: [0.06, 0.06, 0.85], offset: [-1.45, 0.35, 0]}
        - {type: box, size: [0.06, 0.06, 0.85], offset: [1.45, 0.35, 0]}
    pose: {x: 16.5, y: 13.3}
    color: "#9b7b4f"
    appearance: wooden potting bench
    supports: true
  - name: seed_packet_1
    category: seed packet
    shape: {type: box, size: [0.1, 0.15, 0.02]}
    pose: {x: 15.3, y: 13.1, z: 0.9}
    on: potting_bench_1
    color: "#e8d9a8"
    appearance: paper seed packet
    details: "printed text: SWEET PEA — SPENCER MIXED"
    graspable: true
    movable: true
  - name: seed_packet_2
    category: seed packet
    shape: {type: box, size: [0.1, 0.15, 0.02]}
    pose: {x: 15.7, y: 13.1, z: 0.9}
    on: potting_bench_1
    color: "#e8d9a8"
    appearance: paper seed packet
    details: "printed text: CARROT — AUTUMN KING 2"
    graspable: true
    movable: true
  - name: seed_packet_3
    category: seed packet
    shape: {type: box, size: [0.1, 0.15, 0.02]}
    pose: {x: 16.1, y: 13.1, z: 0.9}
    on: potting_bench_1
    color: "#e8d9a8"
    appearance: paper seed packet
    details: "printed text: RUNNER BEAN — SCARLET EMPEROR"
    graspable: true
    movable: true
  - name: secateurs_1
    category: secateurs
    shape: {type: box, size: [0.2, 0.07, 0.03]}
    pose: {x: 17.1, y: 13.1, z: 0.9}
    on: potting_bench_1
    color: "#c0282d"
    appearance: pair of red-handled secateurs
    details: "sharp, clean bypass blades; the handle is engraved: J. HARGREAVES"
    graspable: true
    movable: true
  - name: rag_1
    category: rag
    shape: {type: box, size: [0.36, 0.3, 0.08]}
    pose: {x: 17.1, y: 13.1, z: 0.9}
    on: potting_bench_1
    color: "#8c8c80"
    appearance: crumpled grey cloth rag draped over something
    graspable: true
    movable: true
    covers: secateurs_1
  - name: trowel_1
    category: trowel
    shape: {type: box, size: [0.28, 0.08, 0.05]}
    pose: {x: 17.8, y: 13.1, z: 0.9}
    on: potting_bench_1
    color: "#7a5230"
    appearance: hand trowel with a wooden handle
    graspable: true
    movable: true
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
    pose: {x: 19.55, y: 10.5, yaw_deg: 90}
    color: grey
    appearance: grey steel shelving unit
    supports: true
  - name: sprayer_1
    category: sprayer
    shape: &sprayer
      type: composite
      parts:
        - {type: cylinder, radius: 0.1, height: 0.33, offset: [0, 0, 0]}
        - {type: cylinder, radius: 0.02, height: 0.12, offset: [0, 0, 0.33], color: black}
    pose: {x: 19.55, y: 10.0, z: 0.43}
    on: shelving_1
    color: yellow
    appearance: yellow plastic pressure sprayer with a pump handle
    details: "a label reads: BUG SPRAY — ORGANIC INSECTICIDE (NEEM OIL)"
    graspable: true
    movable: true
  - name: sprayer_2
    category: sprayer
    shape: *sprayer
    pose: {x: 19.55, y: 10.8, z: 0.43}
    on: shelving_1
    color: yellow
    appearance: yellow plastic pressure sprayer with a pump handle
    details: "a label on tape reads: WEEDKILLER — GLYPHOSATE, NOT FOR CROPS"
    graspable: true
    movable: true
  - name: gloves_1
    category: gloves
    shape: {type: box, size: [0.12, 0.25, 0.05]}
    pose: {x: 19.55, y: 9.95, z: 1.03}
    on: shelving_1
    color: "#4f8a3a"
    appearance: pair of green gardening gloves
    details: "a sewn-in tag reads: SIZE L"
    graspable: true
    movable: true
  - name: secateurs_2
    category: secateurs
    shape: {type: box, size: [0.07, 0.2, 0.03]}
    pose: {x: 19.55, y: 10.8, z: 1.03}
    on: shelving_1
    color: "#c0282d"
    appearance: pair of red-handled secateurs
    details: "rusty blades stuck together; a paper tag tied to it reads: BROKEN — DO NOT USE"
    graspable: true
    movable: true
  - name: twine_1
    category: twine
    shape: {type: cylinder, radius: 0.06, height: 0.1}
    pose: {x: 19.55, y: 10.5, z: 1.63}
    on: shelving_1
    color: "#c8a868"
    appearance: ball of brown garden twine
    graspable: true
    movable: true
  - name: sack_1
    category: compost sack
    shape: {type: box, size: [0.7, 0.45, 0.18]}
    pose: {x: 18.8, y: 7.5}
    color: "#3f6e2f"
    appearance: green plastic sack of compost
    details: "printed text: MULTI-PURPOSE COMPOST 50 L"
    graspable: true
    movable: true
  - name: sack_2
    category: compost sack
    shape: {type: box, size: [0.7, 0.45, 0.18]}
    pose: {x: 18.8, y: 8.25}
    color: "#3f6e2f"
    appearance: green plastic sack of compost
    details: "printed text: ERICACEOUS COMPOST FOR ACID-LOVING PLANTS 50 L"
    graspable: true
    movable: true
  - name: watering_can_2
    category: watering can
    shape:
      type: composite
      parts:
        - {type: box, size: [0.35, 0.18, 0.28], offset: [0, 0, 0]}
        - {type: box, size: [0.25, 0.03, 0.04], offset: [-0.02, 0, 0.28]}
        - {type: box, size: [0.2, 0.03, 0.03], offset: [0.25, 0, 0.2]}
    pose: {x: 13.8, y: 13.4}
    color: "#2e8b3e"
    appearance: green plastic watering can
    details: the rose is missing from the spout, so it pours one heavy stream
    graspable: true
    movable: true
  - name: spade_1
    category: spade
    shape: {type: box, size: [0.05, 0.2, 1.1]}
    pose: {x: 13.15, y: 12.3}
    color: "#8a6a40"
    appearance: garden spade with a wooden handle
    graspable: true
    movable: true

  # ================================================================ yard
  - name: wheelbarrow_1
    category: wheelbarrow
    shape:
      type: composite
      parts:
        - {type: box, size: [0.9, 0.65, 0.35], offset: [0, 0, 0.35]}
        - {type: box, size: [0.06, 0.1, 0.35], offset: [0.55, 0, 0.05], color: black}
        - {type: box, size: [0.05, 0.05, 0.35], offset: [-0.3, -0.25, 0]}
        - {type: box, size: [0.05, 0.05, 0.35], offset: [-0.3, 0.25, 0]}
        - {type: box, size: [0.5, 0.04, 0.04], offset: [-0.65, -0.28, 0.6], color: "#7a5230"}
        - {type: box, size: [0.5, 0.04, 0.04], offset: [-0.65, 0.28, 0.6], color: "#7a5230"}
    pose: {x: 16.5, y: 4.0}
    color: "#3b7d3b"
    appearance: green metal wheelbarrow
    movable: true
  - name: compost_bin_1
    category: compost bin
    shape: {type: cylinder, radius: 0.4, height: 0.9}
    pose: {x: 19.2, y: 0.8}
    color: black
    appearance: black plastic compost bin
  - name: hose_1
    category: hose
    shape: {type: cylinder, radius: 0.3, height: 0.1}
    pose: {x: 14.4, y: 5.9}
    color: "#2e7d32"
    appearance: coiled green garden hose
    details: the end has no nozzle
    graspable: true
    movable: true
