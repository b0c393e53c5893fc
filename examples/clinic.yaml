name: clinic
description: >
  A small hospital ward supply area (14 x 9 m). An east-west corridor (y 3.5..5.5)
  runs across the middle. North of it: the supply room (west) with wire shelving,
  a dressings cabinet and a supply cart, and the nurses' station (east) with a desk,
  chairs, a filing cabinet and the crash cart. South of it: a two-bed patient room
  (west) and an open wheelchair bay (east).
bounds: [0, 0, 14, 9]
surfaces:
  floor: pale grey vinyl floor
  wall: light green painted wall
  floor_color: "#d8dcd8"
  wall_color: "#cfe3d4"
walls:
  # outer shell
  - {from: [0, 0], to: [14, 0]}
  - {from: [14, 0], to: [14, 9]}
  - {from: [14, 9], to: [0, 9]}
  - {from: [0, 9], to: [0, 0]}
  # corridor north wall: supply room door x 2.5..4.0, nurses' station opening x 8.0..10.5
  - {from: [0, 5.5], to: [2.5, 5.5]}
  - {from: [4.0, 5.5], to: [8.0, 5.5]}
  - {from: [10.5, 5.5], to: [14, 5.5]}
  # between supply room and nurses' station
  - {from: [6, 5.5], to: [6, 9]}
  # corridor south wall: patient room door x 6.5..8.0; east of x 9 the bay is open
  - {from: [0, 3.5], to: [6.5, 3.5]}
  - {from: [8.0, 3.5], to: [9.0, 3.5]}
  # between patient room and wheelchair bay
  - {from: [9, 0], to: [9, 3.5]}
areas:
  - {name: supply_room, rect: [0, 5.5, 6, 9], color: "#e4e0d0"}
  - {name: nurses_station, rect: [6, 5.5, 14, 9], color: "#dfe6ee"}
  - {name: corridor, rect: [0, 3.5, 14, 5.5]}
  - {name: patient_room, rect: [0, 0, 9, 3.5], color: "#eee6dc"}
  - {name: wheelchair_bay, rect: [9, 0, 14, 3.5], color: "#e2e2e2"}
robot_start: {x: 12.5, y: 4.5, yaw_deg: 180}
objects:
  # ================================================================ supply room
  - name: shelving_1
    category: shelving unit
    shape: &shelving
      type: composite
      parts:
        - {type: box, size: [2.0, 0.5, 0.03], offset: [0, 0, 0.4]}
        - {type: box, size: [2.0, 0.5, 0.03], offset: [0, 0, 1.0]}
        - {type: box, size: [2.0, 0.5, 0.03], offset: [0, 0, 1.6]}
        - {type: box, size: [0.04, 0.5, 1.9], offset: [-1.0, 0, 0]}
        - {type: box, size: [0.04, 0.5, 1.9], offset: [1.0, 0, 0]}
    pose: {x: 1.5, y: 8.65}
    color: silver
    appearance: chrome wire shelving unit stacked with boxes of supplies
    supports: true
  - name: shelving_2
    category: shelving unit
    shape: *shelving
    pose: {x: 4.4, y: 8.65}
    color: silver
    appearance: chrome wire shelving unit stacked with boxes of supplies
    supports: true
  - name: glove_box_1
    category: glove box
    shape: &glovebox {type: box, size: [0.25, 0.13, 0.09]}
    pose: {x: 1.1, y: 8.55, z: 1.03}
    on: shelving_1
    color: "#4a78c8"
    appearance: blue cardboard box of disposable gloves
    details: "label reads: NITRILE EXAMINATION GLOVES, POWDER FREE — SIZE S (SMALL) — 100 PCS"
    graspable: true
    movable: true
  - name: glove_box_2
    category: glove box
    shape: *glovebox
    pose: {x: 1.45, y: 8.55, z: 1.03}
    on: shelving_1
    color: "#4a78c8"
    appearance: blue cardboard box of disposable gloves
    details: "label reads: NITRILE EXAMINATION GLOVES, POWDER FREE — SIZE M (MEDIUM) — 100 PCS"
    graspable: true
    movable: true
  - name: glove_box_3
    category: glove box
    shape: *glovebox
    pose: {x: 1.8, y: 8.55, z: 1.03}
    on: shelving_1
    color: "#4a78c8"
    appearance: blue cardboard box of disposable gloves
    details: "label reads: NITRILE EXAMINATION GLOVES, POWDER FREE — SIZE L (LARGE) — 100 PCS"
    graspable: true
    movable: true
  - name: bottle_1
    category: bottle
    shape: &bottle {type: cylinder, radius: 0.045, height: 0.22}
    pose: {x: 4.0, y: 8.55, z: 1.03}
    on: shelving_2
    color: "#e8eef0"
    appearance: clear plastic bottle with a blue screw cap
    details: "label reads: SODIUM CHLORIDE 0.9% FOR IRRIGATION — 500 ml — STERILE"
    graspable: true
    movable: true
  - name: bottle_2
    category: bottle
    shape: *bottle
    pose: {x: 4.3, y: 8.55, z: 1.03}
    on: shelving_2
    color: "#e8eef0"
    appearance: clear plastic bottle with a blue screw cap
    details: "label reads: STERILE WATER FOR IRRIGATION — 500 ml — NOT FOR INJECTION"
    graspable: true
    movable: true
  - name: cabinet_1
    category: cabinet
    shape: {type: box, size: [0.5, 1.0, 1.9]}
    pose: {x: 0.35, y: 6.8}
    color: white
    appearance: tall white metal cabinet with two doors
    details: "a sign on the doors reads: DRESSINGS & WOUND CARE — KEEP CLOSED"
  - name: supply_cart_1
    category: cart
    shape:
      type: composite
      parts:
        - {type: box, size: [0.9, 0.5, 0.03], offset: [0, 0, 0.85]}
        - {type: box, size: [0.9, 0.5, 0.03], offset: [0, 0, 0.3]}
        - {type: box, size: [0.03, 0.03, 0.85], offset: [-0.43, -0.23, 0.03]}
        - {type: box, size: [0.03, 0.03, 0.85], offset: [0.43, -0.23, 0.03]}
        - {type: box, size: [0.03, 0.03, 0.85], offset: [-0.43, 0.23, 0.03]}
        - {type: box, size: [0.03, 0.03, 0.85], offset: [0.43, 0.23, 0.03]}
        - {type: box, size: [0.03, 0.5, 0.03], offset: [0.45, 0, 0.95], color: black}
    pose: {x: 5.55, y: 6.4, yaw_deg: 90}
    color: silver
    appearance: two-shelf stainless steel cart on wheels
    supports: true
    movable: true
  - name: monitor_2
    category: vital signs monitor
    shape: &monitor
      type: composite
      parts:
        - {type: cylinder, radius: 0.28, height: 0.1, color: black}
        - {type: cylinder, radius: 0.025, height: 1.0, offset: [0, 0, 0.1]}
        - {type: box, size: [0.3, 0.25, 0.15], offset: [0, 0, 0.6]}
        - {type: box, size: [0.32, 0.14, 0.26], offset: [0, 0, 1.05]}
    pose: {x: 5.45, y: 7.75}
    color: "#b8bcc0"
    appearance: grey patient monitor with a small screen on a wheeled stand
    details: "the screen is dark; a tag on the stand reads: SPARE — CLEANED, READY FOR USE; the blood pressure cuff and finger probe are coiled in the basket"
    movable: true
  - name: sheet_1
    category: sheet
    shape: {type: box, size: [0.7, 0.7, 1.4]}
    pose: {x: 5.45, y: 7.75}
    color: white
    appearance: white cotton sheet draped over something tall
    graspable: true
    movable: true
    covers: monitor_2
  # ================================================================ corridor
  - name: linen_cart_1
    category: linen cart
    shape:
      type: composite
      parts:
        - {type: box, size: [1.0, 0.55, 0.95], offset: [0, 0, 0.12]}
        - {type: cylinder, radius: 0.05, height: 0.12, offset: [-0.42, -0.2, 0], color: black}
        - {type: cylinder, radius: 0.05, height: 0.12, offset: [0.42, -0.2, 0], color: black}
        - {type: cylinder, radius: 0.05, height: 0.12, offset: [-0.42, 0.2, 0], color: black}
        - {type: cylinder, radius: 0.05, height: 0.12, offset: [0.42, 0.2, 0], color: black}
    pose: {x: 3.0, y: 3.9}
    color: "#3a66a8"
    appearance: blue fabric-covered linen trolley
    details: "a tag on the cover reads: CLEAN LINEN ONLY"
    movable: true
  # ================================================================ nurses' station
  - name: desk_1
    category: desk
    shape:
      type: composite
      parts:
        - {type: box, size: [2.0, 0.8, 0.04], offset: [0, 0, 0.71]}
        - {type: box, size: [0.04, 0.76, 0.71], offset: [-0.98, 0, 0]}
        - {type: box, size: [0.04, 0.76, 0.71], offset: [0.98, 0, 0]}
        - {type: box, size: [1.92, 0.03, 0.5], offset: [0, 0.37, 0.2]}
    pose: {x: 9.0, y: 8.45}
    color: "#c9b48a"
    appearance: light wooden office desk
    supports: true
  - name: computer_1
    category: computer monitor
    shape: {type: box, size: [0.5, 0.18, 0.38]}
    pose: {x: 9.6, y: 8.65, z: 0.75}
    on: desk_1
    color: black
    appearance: black flat computer screen on a stand
    details: "the screen shows the ward's bed board: BED 1 — OCCUPIED, BED 2 — OCCUPIED"
  - name: phone_1
    category: phone
    shape: {type: box, size: [0.22, 0.2, 0.09]}
    pose: {x: 9.0, y: 8.35, z: 0.75}
    on: desk_1
    color: "#303030"
    appearance: black desk telephone with a coiled cord
    details: "a label under the keypad reads: WARD 7B NURSES' STATION — EXT 4410"
    graspable: true
    movable: true
  - name: stethoscope_1
    category: stethoscope
    shape: {type: box, size: [0.18, 0.14, 0.03]}
    pose: {x: 8.55, y: 8.25, z: 0.75}
    on: desk_1
    color: "#202020"
    appearance: black stethoscope lying coiled up
    details: "the chest piece is engraved: LITTMANN CLASSIC III"
    graspable: true
    movable: true
  - name: thermometer_1
    category: thermometer
    shape: {type: box, size: [0.05, 0.16, 0.04]}
    pose: {x: 8.2, y: 8.5, z: 0.75}
    on: desk_1
    color: white
    appearance: small white digital thermometer
    details: "the display reads 36.8 °C; a sticker reads: WIPE PROBE BETWEEN PATIENTS"
    graspable: true
    movable: true
  - name: chair_1
    category: chair
    shape: &officechair
      type: composite
      parts:
        - {type: cylinder, radius: 0.3, height: 0.08, color: black}
        - {type: cylinder, radius: 0.03, height: 0.36, offset: [0, 0, 0.08]}
        - {type: box, size: [0.48, 0.48, 0.08], offset: [0, 0, 0.44]}
        - {type: box, size: [0.46, 0.06, 0.5], offset: [0, -0.22, 0.52]}
    pose: {x: 8.25, y: 7.6}
    color: "#2c4a6e"
    appearance: dark blue swivel office chair
    supports: true
    movable: true
  - name: chair_2
    category: chair
    shape: *officechair
    pose: {x: 9.85, y: 7.6}
    color: "#2c4a6e"
    appearance: dark blue swivel office chair
    supports: true
    movable: true
  - name: filing_cabinet_1
    category: filing cabinet
    shape: {type: box, size: [0.47, 0.62, 1.32]}
    pose: {x: 6.5, y: 8.6}
    color: "#8a8f94"
    appearance: grey metal filing cabinet with four drawers
    details: "drawer labels read: ADMISSIONS, DISCHARGES, ROTAS, POLICIES"
  - name: crash_cart_1
    category: crash cart
    shape:
      type: composite
      parts:
        - {type: box, size: [0.8, 0.55, 0.88], offset: [0, 0, 0.12]}
        - {type: cylinder, radius: 0.05, height: 0.12, offset: [-0.33, -0.22, 0], color: black}
        - {type: cylinder, radius: 0.05, height: 0.12, offset: [0.33, -0.22, 0], color: black}
        - {type: cylinder, radius: 0.05, height: 0.12, offset: [-0.33, 0.22, 0], color: black}
        - {type: cylinder, radius: 0.05, height: 0.12, offset: [0.33, 0.22, 0], color: black}
    pose: {x: 13.4, y: 6.5, yaw_deg: 90}
    color: "#c0282d"
    appearance: red metal cart with five drawers
    details: "a sign on top reads: EMERGENCY — CRASH TROLLEY, CHECKED DAILY; a numbered plastic seal locks the drawers"
    supports: true
  - name: defibrillator_1
    category: defibrillator
    shape: {type: box, size: [0.32, 0.28, 0.25]}
    pose: {x: 13.4, y: 6.5, z: 1.0}
    on: crash_cart_1
    color: "#6a6e72"
    appearance: grey defibrillator with a screen and a carry handle
    details: "the front reads: ZOLL R SERIES; a sticker reads: PADS CHECKED — EXPIRE 2026"
    graspable: true
    movable: true
  # ================================================================ patient room
  - name: bed_1
    category: hospital bed
    shape: &bed
      type: composite
      parts:
        - {type: box, size: [2.0, 0.9, 0.35], offset: [0, 0, 0.15], color: "#9aa0a6"}
        - {type: box, size: [2.0, 0.9, 0.15], offset: [0, 0, 0.5], color: "#f2f2ee"}
        - {type: box, size: [0.05, 0.95, 1.0], offset: [-1.025, 0, 0]}
        - {type: box, size: [0.05, 0.95, 0.8], offset: [1.025, 0, 0]}
    pose: {x: 1.6, y: 1.2, yaw_deg: 90}
    color: "#7f9cb8"
    appearance: adjustable hospital bed with white sheets and side rails
    details: "a sign on the wall above the headboard reads: BED 1"
    supports: true
    movable: true
  - name: bed_2
    category: hospital bed
    shape: *bed
    pose: {x: 4.6, y: 1.2, yaw_deg: 90}
    color: "#7f9cb8"
    appearance: adjustable hospital bed with white sheets and side rails
    details: "a sign on the wall above the headboard reads: BED 2"
    supports: true
    movable: true
  - name: clipboard_1
    category: clipboard
    shape: {type: box, size: [0.32, 0.23, 0.015]}
    pose: {x: 4.6, y: 2.0, z: 0.65}
    on: bed_2
    color: "#8b5a2b"
    appearance: brown clipboard holding a paper chart
    details: "the top sheet reads: BED 2 — J. MORALES — OBSERVATION CHART; 4-hourly temperature and blood pressure"
    graspable: true
    movable: true
  - name: monitor_1
    category: vital signs monitor
    shape: *monitor
    pose: {x: 0.6, y: 0.6}
    color: "#b8bcc0"
    appearance: grey patient monitor with a small screen on a wheeled stand
    details: "the screen is lit, showing HR 72, SpO2 97 %, BP 128/82; a cable runs to the patient in the bed; a tag reads: BED 1"
    movable: true
  - name: iv_stand_1
    category: iv stand
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.3, height: 0.06, color: "#505050"}
        - {type: cylinder, radius: 0.015, height: 2.0, offset: [0, 0, 0.06]}
        - {type: box, size: [0.3, 0.03, 0.03], offset: [0, 0, 1.98]}
        - {type: box, size: [0.14, 0.04, 0.24], offset: [0.1, 0, 1.66], color: "#f4f8ff"}
    pose: {x: 2.45, y: 0.7}
    color: silver
    appearance: chrome IV pole on a wheeled base with a bag of fluid hanging from it
    details: "the bag's label reads: 0.9% SODIUM CHLORIDE 1000 ml — BED 1 — STARTED 08:00"
    movable: true
  - name: locker_1
    category: bedside cabinet
    shape: {type: box, size: [0.45, 0.45, 0.85]}
    pose: {x: 3.7, y: 0.4}
    color: "#e6dcc8"
    appearance: small cream bedside cabinet with a drawer
    details: "a name card on the drawer reads: J. MORALES"
    supports: true
  - name: dressing_trolley_1
    category: cart
    shape:
      type: composite
      parts:
        - {type: box, size: [0.6, 0.45, 0.03], offset: [0, 0, 0.87]}
        - {type: box, size: [0.6, 0.45, 0.03], offset: [0, 0, 0.3]}
        - {type: box, size: [0.03, 0.03, 0.87], offset: [-0.28, -0.21, 0]}
        - {type: box, size: [0.03, 0.03, 0.87], offset: [0.28, -0.21, 0]}
        - {type: box, size: [0.03, 0.03, 0.87], offset: [-0.28, 0.21, 0]}
        - {type: box, size: [0.03, 0.03, 0.87], offset: [0.28, 0.21, 0]}
    pose: {x: 7.9, y: 0.6}
    color: silver
    appearance: small stainless steel dressing trolley
    supports: true
    movable: true
  - name: sharps_1
    category: sharps container
    shape: {type: box, size: [0.25, 0.15, 0.2]}
    pose: {x: 7.9, y: 0.6, z: 0.9}
    on: dressing_trolley_1
    color: yellow
    appearance: yellow plastic sharps bin with a red lid
    details: "printed text: SHARPS ONLY — DANGER, CONTAMINATED NEEDLES; DO NOT FILL ABOVE THIS LINE"
    graspable: true
    movable: true
  - name: bin_1
    category: bin
    shape: &pedalbin {type: cylinder, radius: 0.2, height: 0.5}
    pose: {x: 8.65, y: 2.2}
    color: "#f2c81e"
    appearance: yellow plastic pedal bin
    details: "the lid reads: CLINICAL WASTE — INFECTIOUS; a yellow bag lines it"
  - name: bin_2
    category: bin
    shape: *pedalbin
    pose: {x: 8.65, y: 1.65}
    color: "#2a2a2a"
    appearance: black plastic pedal bin
    details: "the lid reads: GENERAL WASTE — NO CLINICAL ITEMS"
  # ================================================================ wheelchair bay
  - name: wheelchair_1
    category: wheelchair
    shape: &wheelchair
      type: composite
      parts:
        - {type: box, size: [0.45, 0.45, 0.05], offset: [0, 0, 0.48]}
        - {type: box, size: [0.45, 0.04, 0.45], offset: [0, -0.22, 0.53]}
        - {type: box, size: [0.03, 0.6, 0.6], offset: [-0.28, -0.05, 0], color: "#202020"}
        - {type: box, size: [0.03, 0.6, 0.6], offset: [0.28, -0.05, 0], color: "#202020"}
        - {type: box, size: [0.4, 0.15, 0.03], offset: [0, 0.4, 0.1]}
        - {type: cylinder, radius: 0.05, height: 0.12, offset: [-0.2, 0.3, 0], color: "#202020"}
        - {type: cylinder, radius: 0.05, height: 0.12, offset: [0.2, 0.3, 0], color: "#202020"}
    pose: {x: 10.3, y: 1.0}
    color: "#3c3c44"
    appearance: black folding wheelchair with large rear wheels
    details: "a red tag hangs on the armrest: FAULTY — LEFT BRAKE BROKEN, DO NOT USE"
    movable: true
  - name: wheelchair_2
    category: wheelchair
    shape: *wheelchair
    pose: {x: 11.3, y: 1.0}
    color: "#3c3c44"
    appearance: black folding wheelchair with large rear wheels
    details: "a sticker on the backrest reads: PROPERTY OF WARD 7B — PORTERS"
    movable: true
  - name: iv_stand_2
    category: iv stand
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.3, height: 0.06, color: "#505050"}
        - {type: cylinder, radius: 0.015, height: 2.0, offset: [0, 0, 0.06]}
        - {type: box, size: [0.3, 0.03, 0.03], offset: [0, 0, 1.98]}
    pose: {x: 12.8, y: 0.6}
    color: silver
    appearance: chrome IV pole on a wheeled base
    details: "a green tag reads: CLEANED — READY FOR USE"
    movable: true
