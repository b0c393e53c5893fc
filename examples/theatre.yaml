name: theatre
description: >
  Backstage of a small community theatre, 20 x 12 m. Along the north side are the stage
  wings (where the robot starts), the prop room and the costume room; along the south
  side are the green room, the scene workshop and the loading dock. Doors connect
  neighbouring rooms.
bounds: [0, 0, 20, 12]
surfaces: {floor: black painted wooden floor, wall: black painted wall, floor_color: dimgrey, wall_color: darkslategrey}
walls:
  # outer walls
  - {from: [0, 0], to: [20, 0]}
  - {from: [20, 0], to: [20, 12]}
  - {from: [20, 12], to: [0, 12]}
  - {from: [0, 12], to: [0, 0]}
  # wall between the north rooms and the south rooms (doors: wings/green room, prop room/workshop, costume room/dock)
  - {from: [0, 6], to: [3, 6]}
  - {from: [4.4, 6], to: [10, 6]}
  - {from: [11.4, 6], to: [17, 6]}
  - {from: [18.4, 6], to: [20, 6]}
  # wings | prop room, green room | workshop
  - {from: [8, 0], to: [8, 2.3]}
  - {from: [8, 3.7], to: [8, 8.3]}
  - {from: [8, 9.7], to: [8, 12]}
  # prop room | costume room
  - {from: [13, 6], to: [13, 8.3]}
  - {from: [13, 9.7], to: [13, 12]}
  # workshop | loading dock
  - {from: [15, 0], to: [15, 2.3]}
  - {from: [15, 3.7], to: [15, 6]}
areas:
  - {name: stage_wings, rect: [0, 6, 8, 12], appearance: black painted wooden floor, color: dimgrey}
  - {name: prop_room, rect: [8, 6, 13, 12], appearance: grey concrete floor, color: darkgrey}
  - {name: costume_room, rect: [13, 6, 20, 12], appearance: beige carpet, color: tan}
  - {name: green_room, rect: [0, 0, 8, 6], appearance: green linoleum floor, color: darkseagreen}
  - {name: workshop, rect: [8, 0, 15, 6], appearance: sawdusty concrete floor, color: silver}
  - {name: loading_dock, rect: [15, 0, 20, 6], appearance: grey concrete floor with yellow safety stripes, color: lightgrey}
robot_start: {x: 3.5, y: 9.0, yaw_deg: 0}
objects:
  # ---------------- stage wings ----------------
  - name: road_case_1
    category: road case
    shape: {type: box, size: [1.2, 0.6, 0.9]}
    pose: {x: 0.8, y: 11.4}
    color: black
    appearance: black road case with metal corners
    details: "white stencil reads: SOUND DEPT - HANDLE WITH CARE"
    supports: true
  - name: prop_table_1
    category: prop table
    shape:
      type: composite
      parts:
        - {type: box, size: [1.8, 0.8, 0.05], offset: [0, 0, 0.85]}
        - {type: box, size: [0.05, 0.05, 0.85], offset: [-0.85, -0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.85], offset: [0.85, -0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.85], offset: [-0.85, 0.35, 0]}
        - {type: box, size: [0.05, 0.05, 0.85], offset: [0.85, 0.35, 0]}
    pose: {x: 4.5, y: 11.4}
    color: black
    appearance: black prop table covered in taped outlines
    details: "white gaffer tape outlines on the top are labelled in marker: TORCH, LETTER, LANTERN"
    supports: true
  - name: flashlight_1
    category: flashlight
    shape: {type: box, size: [0.25, 0.05, 0.05]}
    pose: {x: 4.0, y: 11.4}
    on: prop_table_1
    color: black
    appearance: black metal flashlight
    details: "a strip of tape reads: DEAD - NEEDS BATTERIES; the switch clicks but the bulb stays dark"
    graspable: true
    movable: true
  - name: flashlight_2
    category: flashlight
    shape: {type: box, size: [0.25, 0.05, 0.05]}
    pose: {x: 4.8, y: 11.4}
    on: prop_table_1
    color: black
    appearance: black metal flashlight
    details: "a strip of tape reads: CREW - TESTED OK, FRESH BATTERIES"
    graspable: true
    movable: true
  - name: ghost_light_1
    category: ghost light
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.25, height: 0.05, offset: [0, 0, 0]}
        - {type: cylinder, radius: 0.02, height: 1.5, offset: [0, 0, 0.05]}
        - {type: cylinder, radius: 0.08, height: 0.2, offset: [0, 0, 1.55], color: lightyellow}
    pose: {x: 6.5, y: 7.0}
    color: black
    appearance: ghost light, a bare light bulb in a wire cage on a tall stand
    details: "a tag on the pole reads: NEVER TURN OFF - GHOST LIGHT"
    movable: true
  - name: sm_desk_1
    category: desk
    shape:
      type: composite
      parts:
        - {type: box, size: [1.0, 0.6, 1.0], offset: [0, 0, 0]}
        - {type: box, size: [1.0, 0.05, 0.3], offset: [0, 0.275, 1.0]}
    pose: {x: 1.0, y: 7.5}
    color: black
    appearance: tall black stage manager's desk with a small lamp
    details: "a label on the front reads: PROMPT DESK - SM ONLY; cue light panel with red and green buttons"
    supports: true
  - name: headset_1
    category: headset
    shape: {type: box, size: [0.2, 0.18, 0.08]}
    pose: {x: 1.0, y: 7.4}
    on: sm_desk_1
    color: black
    appearance: black single-ear intercom headset
    details: "label on the cord reads: SM - CHANNEL A"
    graspable: true
    movable: true
  - name: sandbag_1
    category: sandbag
    shape: {type: box, size: [0.4, 0.25, 0.15]}
    pose: {x: 2.3, y: 11.6}
    color: tan
    appearance: tan canvas sandbag with a handle
    details: "stencil reads: 25 LB"
    graspable: true
    movable: true
  - name: flat_1
    category: scenery flat
    shape: {type: box, size: [0.1, 1.2, 2.4]}
    pose: {x: 0.2, y: 9.5}
    color: firebrick
    appearance: painted scenery flat showing a red brick wall
    details: "stencilled on the wooden back: OUR TOWN - FLAT 3"
    movable: true
  # ---------------- prop room ----------------
  - name: prop_shelf_1
    category: shelving unit
    shape:
      type: composite
      parts:
        - {type: box, size: [0.04, 0.04, 1.8], offset: [-1.48, -0.23, 0]}
        - {type: box, size: [0.04, 0.04, 1.8], offset: [1.48, -0.23, 0]}
        - {type: box, size: [0.04, 0.04, 1.8], offset: [-1.48, 0.23, 0]}
        - {type: box, size: [0.04, 0.04, 1.8], offset: [1.48, 0.23, 0]}
        - {type: box, size: [3.0, 0.5, 0.03], offset: [0, 0, 0.1]}
        - {type: box, size: [3.0, 0.5, 0.03], offset: [0, 0, 0.7]}
        - {type: box, size: [3.0, 0.5, 0.03], offset: [0, 0, 1.3]}
        - {type: box, size: [3.0, 0.5, 0.03], offset: [0, 0, 1.77]}
    pose: {x: 10.5, y: 11.6}
    color: darkgrey
    appearance: grey steel shelving unit full of props
    details: "handwritten sign on the side reads: PROPS - RETURN AFTER EVERY SHOW"
    supports: true
  - &skull
    name: skull_1
    category: skull
    shape: {type: box, size: [0.15, 0.2, 0.18]}
    pose: {x: 9.8, y: 11.6, z: 0.73}
    on: prop_shelf_1
    color: ivory
    appearance: off-white plastic prop skull
    details: "masking tape label on the jaw reads: HAMLET - ACT V - YORICK"
    graspable: true
    movable: true
  - <<: *skull
    name: skull_2
    pose: {x: 10.6, y: 11.6, z: 0.73}
    details: "masking tape label on the jaw reads: MACBETH - WITCHES' CAULDRON"
  - <<: *skull
    name: skull_3
    pose: {x: 11.4, y: 11.6, z: 0.73}
    details: "masking tape label on the jaw reads: HALLOWEEN FUNDRAISER - NOT FOR SHOWS"
  - name: candelabra_1
    category: candelabra
    shape: {type: cylinder, radius: 0.1, height: 0.4}
    pose: {x: 10.2, y: 11.6, z: 1.33}
    on: prop_shelf_1
    color: goldenrod
    appearance: gold three-armed candelabra
    details: "the candles are plastic with battery-powered flicker flames"
    graspable: true
    movable: true
  - name: prop_table_2
    category: table
    shape:
      type: composite
      parts:
        - {type: box, size: [1.2, 0.7, 0.05], offset: [0, 0, 0.7]}
        - {type: box, size: [0.05, 0.05, 0.7], offset: [-0.55, -0.3, 0]}
        - {type: box, size: [0.05, 0.05, 0.7], offset: [0.55, -0.3, 0]}
        - {type: box, size: [0.05, 0.05, 0.7], offset: [-0.55, 0.3, 0]}
        - {type: box, size: [0.05, 0.05, 0.7], offset: [0.55, 0.3, 0]}
    pose: {x: 9.2, y: 7.6}
    color: saddlebrown
    appearance: worn wooden table
    supports: true
  - name: telephone_1
    category: telephone
    shape: {type: box, size: [0.22, 0.18, 0.12]}
    pose: {x: 9.2, y: 7.6}
    on: prop_table_2
    color: black
    appearance: black rotary telephone
    details: "paper tag tied to the cord reads: DIAL M FOR MURDER - ACT II"
    graspable: true
    movable: true
  - name: dust_sheet_1
    category: dust sheet
    shape: {type: box, size: [0.4, 0.34, 0.2]}
    pose: {x: 9.2, y: 7.6}
    on: prop_table_2
    color: white
    appearance: white cotton dust sheet draped over something
    graspable: true
    movable: true
    covers: telephone_1
  - name: trunk_1
    category: trunk
    shape: {type: box, size: [0.9, 0.5, 0.6]}
    pose: {x: 12.3, y: 7.0}
    color: sienna
    appearance: brown wooden trunk with brass latches
    details: "stencil on the lid reads: PROPS - PETER PAN"
    supports: true
  # ---------------- costume room ----------------
  - &rack
    name: costume_rack_1
    category: clothing rack
    shape:
      type: composite
      parts:
        - {type: box, size: [1.5, 0.5, 0.05], offset: [0, 0, 0.08]}
        - {type: cylinder, radius: 0.04, height: 0.08, offset: [-0.7, -0.2, 0], color: black}
        - {type: cylinder, radius: 0.04, height: 0.08, offset: [0.7, -0.2, 0], color: black}
        - {type: cylinder, radius: 0.04, height: 0.08, offset: [-0.7, 0.2, 0], color: black}
        - {type: cylinder, radius: 0.04, height: 0.08, offset: [0.7, 0.2, 0], color: black}
        - {type: box, size: [0.03, 0.03, 1.6], offset: [-0.73, 0, 0.13]}
        - {type: box, size: [0.03, 0.03, 1.6], offset: [0.73, 0, 0.13]}
        - {type: box, size: [1.5, 0.03, 0.03], offset: [0, 0, 1.7]}
    pose: {x: 15.0, y: 11.4}
    color: silver
    appearance: chrome rolling clothing rack
    supports: true
    movable: true
  - <<: *rack
    name: costume_rack_2
    pose: {x: 17.6, y: 11.4}
  - &bag
    name: garment_bag_1
    category: garment bag
    shape: {type: box, size: [0.6, 0.1, 1.1]}
    pose: {x: 14.55, y: 11.4, z: 0.55}
    on: costume_rack_1
    color: black
    appearance: black zippered garment bag
    details: "tag on the hanger reads: JULIET - BALL GOWN, ACT I"
    graspable: true
    movable: true
  - <<: *bag
    name: garment_bag_2
    pose: {x: 15.45, y: 11.4, z: 0.55}
    details: "tag on the hanger reads: NURSE - ACT II"
  - <<: *bag
    name: garment_bag_3
    pose: {x: 17.6, y: 11.4, z: 0.55}
    on: costume_rack_2
    details: "tag on the hanger reads: ROMEO - DOUBLET AND CAPE"
  - name: sewing_table_1
    category: table
    shape:
      type: composite
      parts:
        - {type: box, size: [1.4, 0.7, 0.05], offset: [0, 0, 0.7]}
        - {type: box, size: [0.05, 0.05, 0.7], offset: [-0.65, -0.3, 0]}
        - {type: box, size: [0.05, 0.05, 0.7], offset: [0.65, -0.3, 0]}
        - {type: box, size: [0.05, 0.05, 0.7], offset: [-0.65, 0.3, 0]}
        - {type: box, size: [0.05, 0.05, 0.7], offset: [0.65, 0.3, 0]}
    pose: {x: 19.3, y: 8.5, yaw_deg: 90}
    color: beige
    appearance: white sewing table
    supports: true
  - name: sewing_machine_1
    category: sewing machine
    shape: {type: box, size: [0.4, 0.2, 0.3]}
    pose: {x: 19.3, y: 8.2, yaw_deg: 90}
    on: sewing_table_1
    color: white
    appearance: white electric sewing machine
    details: "brand on the arm reads: SINGER"
    graspable: true
    movable: true
  - name: sewing_box_1
    category: sewing box
    shape: {type: box, size: [0.25, 0.15, 0.08]}
    pose: {x: 19.3, y: 8.95}
    on: sewing_table_1
    color: red
    appearance: red sewing box with pins and thread
    details: "lid reads: WARDROBE - SAFETY PINS, THREAD, NEEDLES"
    graspable: true
    movable: true
  - name: dress_form_1
    category: dress form
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.25, height: 0.05, offset: [0, 0, 0]}
        - {type: cylinder, radius: 0.02, height: 0.9, offset: [0, 0, 0.05]}
        - {type: cylinder, radius: 0.18, height: 0.6, offset: [0, 0, 0.95], color: wheat}
    pose: {x: 16.0, y: 7.3}
    color: black
    appearance: dress form mannequin torso on a stand
    details: "pinned note reads: LADY BRACKNELL - TAKE HEM UP 2 INCHES"
    movable: true
  # ---------------- workshop ----------------
  - name: workbench_1
    category: workbench
    shape:
      type: composite
      parts:
        - {type: box, size: [2.4, 0.8, 0.06], offset: [0, 0, 0.84]}
        - {type: box, size: [0.08, 0.08, 0.84], offset: [-1.15, -0.35, 0]}
        - {type: box, size: [0.08, 0.08, 0.84], offset: [1.15, -0.35, 0]}
        - {type: box, size: [0.08, 0.08, 0.84], offset: [-1.15, 0.35, 0]}
        - {type: box, size: [0.08, 0.08, 0.84], offset: [1.15, 0.35, 0]}
        - {type: box, size: [2.3, 0.7, 0.03], offset: [0, 0, 0.2]}
    pose: {x: 11.5, y: 0.6}
    color: burlywood
    appearance: sturdy wooden workbench
    details: "paint-spattered top; a clamp is screwed to one end"
    supports: true
  - &can
    name: paint_can_1
    category: paint can
    shape: {type: cylinder, radius: 0.09, height: 0.19}
    pose: {x: 10.8, y: 0.6}
    on: workbench_1
    color: silver
    appearance: gallon paint can with drips down the side
    details: "lid label reads: FLAT BLACK - STAGE FLOOR"
    graspable: true
    movable: true
  - <<: *can
    name: paint_can_2
    pose: {x: 11.4, y: 0.6}
    details: "lid label reads: SCENIC SKY BLUE - BACKDROP"
  - <<: *can
    name: paint_can_3
    pose: {x: 12.0, y: 0.6}
    details: "lid label reads: BARN RED - OUR TOWN FLATS"
  - name: drill_1
    category: drill
    shape: {type: box, size: [0.2, 0.08, 0.2]}
    pose: {x: 12.45, y: 0.6}
    on: workbench_1
    color: yellow
    appearance: yellow cordless drill
    details: "brand reads: DEWALT 20V"
    graspable: true
    movable: true
  - name: table_saw_1
    category: table saw
    shape:
      type: composite
      parts:
        - {type: box, size: [0.8, 0.6, 0.8], offset: [0, 0, 0]}
        - {type: box, size: [1.0, 0.8, 0.06], offset: [0, 0, 0.8]}
        - {type: box, size: [0.01, 0.2, 0.06], offset: [0, 0, 0.86], color: silver}
    pose: {x: 13.8, y: 4.5}
    color: slategrey
    appearance: grey table saw with a round blade
    details: "sticker reads: ALWAYS USE THE PUSH STICK - EYE PROTECTION REQUIRED"
  - &sawhorse
    name: sawhorse_1
    category: sawhorse
    shape:
      type: composite
      parts:
        - {type: box, size: [0.9, 0.1, 0.05], offset: [0, 0, 0.65]}
        - {type: box, size: [0.05, 0.3, 0.65], offset: [-0.4, 0, 0]}
        - {type: box, size: [0.05, 0.3, 0.65], offset: [0.4, 0, 0]}
    pose: {x: 11.0, y: 3.8}
    color: orange
    appearance: orange plastic sawhorse
    supports: true
    movable: true
  - <<: *sawhorse
    name: sawhorse_2
    pose: {x: 11.0, y: 2.8}
  - name: tool_chest_1
    category: tool chest
    shape: {type: box, size: [0.7, 0.5, 1.0]}
    pose: {x: 8.6, y: 5.2}
    color: red
    appearance: red rolling tool chest with drawers
    details: "drawer labels read: SCREWDRIVERS, WRENCHES, GAFFER TAPE"
    supports: true
  - name: mop_bucket_1
    category: mop bucket
    shape: {type: cylinder, radius: 0.2, height: 0.4}
    pose: {x: 14.4, y: 0.5}
    color: yellow
    appearance: yellow mop bucket with a wringer
    graspable: true
    movable: true
  # ---------------- loading dock ----------------
  - name: flatbed_cart_1
    category: cart
    shape:
      type: composite
      parts:
        - {type: cylinder, radius: 0.06, height: 0.12, offset: [-0.5, -0.22, 0], color: black}
        - {type: cylinder, radius: 0.06, height: 0.12, offset: [0.5, -0.22, 0], color: black}
        - {type: cylinder, radius: 0.06, height: 0.12, offset: [-0.5, 0.22, 0], color: black}
        - {type: cylinder, radius: 0.06, height: 0.12, offset: [0.5, 0.22, 0], color: black}
        - {type: box, size: [1.2, 0.6, 0.04], offset: [0, 0, 0.12]}
        - {type: box, size: [0.04, 0.6, 0.8], offset: [-0.58, 0, 0.16], color: black}
    pose: {x: 17.5, y: 1.2}
    color: burlywood
    appearance: flat wooden platform cart with casters and a push handle
    details: "a flat single-deck platform at knee height, no sides; stencil reads: SCENE SHOP - RATED 500 LB"
    supports: true
    movable: true
  - name: pallet_1
    category: pallet
    shape: {type: box, size: [1.0, 1.2, 0.15]}
    pose: {x: 19.2, y: 1.0}
    color: tan
    appearance: wooden shipping pallet
    supports: true
  - name: crate_1
    category: crate
    shape: {type: box, size: [0.8, 0.6, 0.5]}
    pose: {x: 19.2, y: 1.0}
    on: pallet_1
    color: peru
    appearance: wooden crate
    details: "stencil reads: LIGHTING GELS - FRAGILE"
    movable: true
  - name: crate_2
    category: crate
    shape: {type: box, size: [0.8, 0.6, 0.5]}
    pose: {x: 19.2, y: 3.0}
    color: peru
    appearance: wooden crate
    details: "stencil reads: SET PIECES - OUR TOWN"
    movable: true
  - name: fog_machine_1
    category: fog machine
    shape: {type: box, size: [0.5, 0.3, 0.25]}
    pose: {x: 16.2, y: 5.0}
    color: black
    appearance: black fog machine with a nozzle
    details: "label reads: FOG MACHINE 1000W - WATER-BASED FLUID ONLY"
    graspable: true
    movable: true
  - name: moving_blanket_1
    category: moving blanket
    shape: {type: box, size: [0.6, 0.4, 0.32]}
    pose: {x: 16.2, y: 5.0}
    color: royalblue
    appearance: quilted blue moving blanket draped over something
    graspable: true
    movable: true
    covers: fog_machine_1
  - name: speaker_1
    category: speaker
    shape: {type: box, size: [0.4, 0.35, 0.6]}
    pose: {x: 18.9, y: 5.0}
    color: black
    appearance: black PA speaker cabinet
    details: "logo reads: JBL; tape on the top reads: MONITOR 2"
    graspable: true
    movable: true
  - name: moving_blanket_2
    category: moving blanket
    shape: {type: box, size: [0.5, 0.45, 0.7]}
    pose: {x: 18.9, y: 5.0}
    color: royalblue
    appearance: quilted blue moving blanket draped over something
    graspable: true
    movable: true
    covers: speaker_1
  - name: stepladder_1
    category: stepladder
    shape: {type: box, size: [0.55, 0.8, 1.8]}
    pose: {x: 15.6, y: 0.8}
    color: silver
    appearance: aluminium stepladder
    details: "sticker reads: 6 FT - DO NOT STAND ON TOP STEP"
    movable: true
  # ---------------- green room ----------------
  - name: sofa_1
    category: sofa
    shape:
      type: composite
      parts:
        - {type: box, size: [2.0, 0.9, 0.45], offset: [0, 0, 0]}
        - {type: box, size: [2.0, 0.2, 0.4], offset: [0, -0.35, 0.45]}
    pose: {x: 2.0, y: 0.55}
    color: maroon
    appearance: worn maroon sofa
    supports: true
  - name: coffee_table_1
    category: coffee table
    shape:
      type: composite
      parts:
        - {type: box, size: [1.0, 0.5, 0.04], offset: [0, 0, 0.41]}
        - {type: box, size: [0.9, 0.4, 0.41], offset: [0, 0, 0]}
    pose: {x: 2.0, y: 2.0}
    color: saddlebrown
    appearance: low wooden coffee table
    supports: true
  - name: mug_1
    category: mug
    shape: {type: cylinder, radius: 0.045, height: 0.1}
    pose: {x: 1.7, y: 2.0}
    on: coffee_table_1
    color: white
    appearance: white ceramic mug
    details: "printed text: BREAK A LEG!"
    graspable: true
    movable: true
  - name: script_1
    category: script
    shape: {type: box, size: [0.24, 0.3, 0.05]}
    pose: {x: 2.3, y: 2.0}
    on: coffee_table_1
    color: blue
    appearance: script in a blue ring binder
    details: "cover reads: OUR TOWN - REHEARSAL SCRIPT - PROPERTY OF STAGE MANAGER"
    graspable: true
    movable: true
  - name: counter_1
    category: counter
    shape: {type: box, size: [1.8, 0.6, 0.9]}
    pose: {x: 6.3, y: 0.4}
    color: whitesmoke
    appearance: white kitchenette counter
    supports: true
  - name: kettle_1
    category: kettle
    shape: {type: cylinder, radius: 0.09, height: 0.25}
    pose: {x: 5.8, y: 0.4}
    on: counter_1
    color: silver
    appearance: stainless steel electric kettle
    graspable: true
    movable: true
  - name: fridge_1
    category: fridge
    shape: {type: box, size: [0.5, 0.5, 0.85]}
    pose: {x: 7.6, y: 0.4}
    color: white
    appearance: small white mini fridge
    details: "note taped on the door reads: LABEL YOUR FOOD - CAST & CREW"
  - name: makeup_table_1
    category: dressing table
    shape:
      type: composite
      parts:
        - {type: box, size: [1.6, 0.6, 0.05], offset: [0, 0, 0.7]}
        - {type: box, size: [0.05, 0.55, 0.7], offset: [-0.77, 0, 0]}
        - {type: box, size: [0.05, 0.55, 0.7], offset: [0.77, 0, 0]}
    pose: {x: 0.45, y: 4.0, yaw_deg: 90}
    color: white
    appearance: white dressing table
    supports: true
  - name: mirror_1
    category: mirror
    shape: {type: box, size: [0.05, 1.2, 0.8]}
    pose: {x: 0.1, y: 4.0, z: 1.0}
    color: lightyellow
    appearance: dressing room mirror ringed with light bulbs
  - &kit
    name: makeup_kit_1
    category: makeup case
    shape: {type: box, size: [0.2, 0.3, 0.15]}
    pose: {x: 0.45, y: 3.6}
    on: makeup_table_1
    color: black
    appearance: black makeup case with a handle
    details: "name tape reads: DANA - LEAD - DO NOT BORROW"
    graspable: true
    movable: true
  - <<: *kit
    name: makeup_kit_2
    pose: {x: 0.45, y: 4.4}
    details: "name tape reads: CHORUS - SHARED KIT, HELP YOURSELF"
  - name: call_board_1
    category: bulletin board
    shape: {type: box, size: [1.0, 0.05, 0.7]}
    pose: {x: 5.5, y: 5.9, z: 1.2}
    color: burlywood
    appearance: cork bulletin board with pinned papers
    details: "header reads: CALL BOARD - SIGN IN BEFORE HALF HOUR"
