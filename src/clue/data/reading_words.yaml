# The word list of `clue bench reading`: everyday instructions and the kinds of object a
# person would accept as what to look for first. Written from everyday knowledge for this
# measurement, not from any scene or task of the benchmark. A proposed kind counts when it
# is an accepted one, ends in one ("garden spade" for "spade"), or is a WordNet kind of
# one ("stepladder" for "ladder").
#   type: named (the instruction names the thing), functional (what would serve a
#   purpose), place (where such things are kept).
#   split: dev (looked at while the reader was changed) or held_out (only its figure).
entries:
- {type: named, split: dev, instruction: "Could you fetch the watering can from the garden?",
   accept: [watering can, can, watering pot]}
- {type: named, split: held_out, instruction: "Where did I put my reading glasses?",
   accept: [glasses, spectacles, reading glasses, eyeglasses]}
- {type: named, split: dev, instruction: "I've lost my car keys somewhere in the house.",
   accept: [key, car key]}
- {type: named, split: held_out, instruction: "Find the toddler's sippy cup.",
   accept: [sippy cup, cup, beaker]}
- {type: named, split: dev, instruction: "Bring me Tom's laptop charger.",
   accept: [charger, laptop charger, battery charger]}
- {type: named, split: held_out, instruction: "Grab the paint can with the blue lid.",
   accept: [paint can, can, tin]}
- {type: named, split: dev, instruction: "Find the first aid kit in the office.",
   accept: [first aid kit, kit, first-aid kit]}
- {type: named, split: held_out, instruction: "I need the extension cord that is long enough to reach the patio.",
   accept: [extension cord, cord, extension, extension cable, cable]}
- {type: named, split: dev, instruction: "Pass me the tin opener.",
   accept: [tin opener, can opener, opener]}
- {type: named, split: held_out, instruction: "We're out of milk. Can you check the fridge for another carton?",
   accept: [carton, milk carton, milk]}
- {type: named, split: dev, instruction: "Bring the gardener's wheelbarrow round to the front.",
   accept: [wheelbarrow, barrow]}
- {type: named, split: held_out, instruction: "Find the nurse's stethoscope.",
   accept: [stethoscope]}
- {type: named, split: dev, instruction: "Can you get me the TV remote?",
   accept: [remote, remote control, tv remote, clicker]}
- {type: named, split: held_out, instruction: "I'm looking for the stapler that still has staples in it.",
   accept: [stapler, stapling machine]}
- {type: named, split: dev, instruction: "Fetch the baby's pram from the hallway.",
   accept: [pram, baby carriage, perambulator, stroller, pushchair]}
- {type: named, split: held_out, instruction: "Bring me the corkscrew, we're opening the wine.",
   accept: [corkscrew, bottle opener, bottle screw]}
- {type: named, split: dev, instruction: "Find the plumber's wrench.",
   accept: [wrench, spanner, pipe wrench]}
- {type: named, split: held_out, instruction: "The kids' football went over the fence. Can you find it?",
   accept: [football, ball, soccer ball]}
- {type: named, split: dev, instruction: "Where's the dog's lead?",
   accept: [lead, leash, dog lead]}
- {type: named, split: held_out, instruction: "Bring me the mop bucket.",
   accept: [mop bucket, bucket, pail]}
- {type: named, split: dev, instruction: "Get the ice scraper out of the car.",
   accept: [ice scraper, scraper]}
- {type: named, split: held_out, instruction: "Find the parcel the postman left this morning.",
   accept: [parcel, package, packet]}
- {type: named, split: dev, instruction: "I dropped an earring somewhere in the bathroom.",
   accept: [earring]}
- {type: named, split: held_out, instruction: "Find the kettle that has just been descaled.",
   accept: [kettle, teakettle, electric kettle]}
- {type: named, split: dev, instruction: "Bring me my reading lamp.",
   accept: [lamp, reading lamp, reading light]}
- {type: named, split: held_out, instruction: "I need the step ladder from the shed.",
   accept: [step ladder, stepladder, ladder]}
- {type: named, split: dev, instruction: "Has anyone seen the hand truck we use for deliveries?",
   accept: [hand truck, truck, dolly, handcart]}
- {type: named, split: held_out, instruction: "Bring me the bolt cutters from the van.",
   accept: [bolt cutter, bolt cutters, cutter]}
- {type: functional, split: dev, instruction: "I need something to cut this rope.",
   accept: [knife, scissors, cutter, blade, shears, pocketknife, penknife, box cutter]}
- {type: functional, split: held_out, instruction: "Find me something to open this bottle of beer with.",
   accept: [bottle opener, opener, corkscrew, church key]}
- {type: functional, split: dev, instruction: "I need something to drive these nails into the wall.",
   accept: [hammer, mallet, nail gun, claw hammer]}
- {type: functional, split: held_out, instruction: "Get me something to tighten this bolt.",
   accept: [wrench, spanner, socket wrench, adjustable spanner, screwdriver]}
- {type: functional, split: dev, instruction: "Find something I can use to sweep up the broken glass.",
   accept: [broom, brush, dustpan, besom, push broom]}
- {type: functional, split: held_out, instruction: "I need something to carry all these groceries home.",
   accept: [bag, basket, shopping bag, box, tote bag, cart, trolley, shopping cart, carrier bag, backpack]}
- {type: functional, split: dev, instruction: "I need something to boil water for tea.",
   accept: [kettle, teakettle, pot, saucepan, electric kettle, stove]}
- {type: functional, split: held_out, instruction: "Find me something to keep the rain off when I go out.",
   accept: [umbrella, raincoat, poncho, rain gear, mackintosh, waterproof]}
- {type: functional, split: dev, instruction: "I spilled coffee on the table. Get me something to wipe it up.",
   accept: [cloth, towel, paper towel, rag, sponge, napkin, tissue, dishcloth, dishrag, mop]}
- {type: functional, split: held_out, instruction: "Find something I can write a note with.",
   accept: [pen, pencil, marker, ballpoint, ballpoint pen, felt-tip pen, crayon]}
- {type: functional, split: dev, instruction: "Find me something to sit on while I wait.",
   accept: [chair, bench, stool, seat, sofa, couch, armchair, settee]}
- {type: functional, split: held_out, instruction: "I need something to light the candles.",
   accept: [lighter, match, matchstick, matchbox, cigarette lighter, taper, lucifer]}
- {type: functional, split: dev, instruction: "Find me something so I can see in the dark.",
   accept: [flashlight, torch, lamp, lantern, headlamp, light]}
- {type: functional, split: held_out, instruction: "I need something to water the plants.",
   accept: [watering can, hose, hosepipe, sprinkler, watering pot, garden hose]}
- {type: functional, split: dev, instruction: "I need something to dig a hole for the fence post.",
   accept: [spade, shovel, post-hole digger, mattock, pickaxe, trowel]}
- {type: functional, split: held_out, instruction: "Find something to put out a small kitchen fire.",
   accept: [fire extinguisher, extinguisher, fire blanket]}
- {type: functional, split: dev, instruction: "Get me something to measure how long this table is.",
   accept: [tape measure, ruler, measuring tape, rule, yardstick, meter stick, measuring stick]}
- {type: functional, split: held_out, instruction: "I need something to trim the hedge.",
   accept: [hedge trimmer, shears, clippers, pruning shears, secateurs, pruner, hedge clipper]}
- {type: functional, split: dev, instruction: "I need something to stick these two pieces of paper together.",
   accept: [glue, tape, adhesive, stapler, paper clip, sellotape, scotch tape, adhesive tape, paste, gum]}
- {type: functional, split: held_out, instruction: "Find something I can use to reach the top shelf.",
   accept: [ladder, stepladder, step stool, stool, chair, step]}
- {type: functional, split: dev, instruction: "I need something to move this heavy fridge.",
   accept: [hand truck, dolly, trolley, cart, handcart]}
- {type: functional, split: held_out, instruction: "Get me something to keep my drink cold.",
   accept: [refrigerator, fridge, cooler, ice chest, ice bucket, ice, thermos, flask, icebox, ice cube]}
- {type: functional, split: dev, instruction: "Find something to hold these loose papers together.",
   accept: [paper clip, clip, binder, folder, stapler, staple, rubber band, bulldog clip, clamp, paperclip]}
- {type: functional, split: held_out, instruction: "Find something I can brush my teeth with.",
   accept: [toothbrush]}
- {type: functional, split: dev, instruction: "I need something to dry my hands.",
   accept: [towel, hand towel, hand dryer, paper towel, dryer]}
- {type: functional, split: held_out, instruction: "I need something to tie up this parcel.",
   accept: [string, twine, rope, cord, tape, ribbon, packing tape]}
- {type: functional, split: dev, instruction: "Find something to cover the car so the snow stays off it.",
   accept: [tarpaulin, tarp, cover, car cover, sheet, dust cover, canvas]}
- {type: functional, split: held_out, instruction: "Find me something to wake me up on time tomorrow.",
   accept: [alarm clock, alarm, clock]}
- {type: functional, split: dev, instruction: "I need something to protect my eyes while I grind metal.",
   accept: [goggles, safety glasses, visor, face shield]}
- {type: functional, split: held_out, instruction: "Find something to clean the windows with.",
   accept: [sponge, squeegee, cloth, rag, window cleaner, chamois, brush]}
- {type: functional, split: dev, instruction: "I need something I can fry an egg in.",
   accept: [frying pan, pan, saucepan, skillet, frypan, wok]}
- {type: functional, split: held_out, instruction: "Find me something to tell the time.",
   accept: [clock, watch, wristwatch, timepiece]}
- {type: functional, split: dev, instruction: "Get me something I can call my mother with.",
   accept: [telephone, phone, mobile phone, cellphone, cellular telephone, smartphone, cell phone]}
- {type: functional, split: held_out, instruction: "I need something to stir the soup.",
   accept: [spoon, ladle, wooden spoon, whisk, spatula]}
- {type: functional, split: dev, instruction: "I need something to slice the bread.",
   accept: [bread knife, knife, slicer]}
- {type: functional, split: held_out, instruction: "I need something to hang my coat on.",
   accept: [coat hanger, hanger, hook, coat rack, peg, coat hook, hat rack, clothes tree, hatstand, rack]}
- {type: functional, split: dev, instruction: "Find something to carry water to the horses.",
   accept: [bucket, pail, water bucket, watering can, can, jerrycan]}
- {type: functional, split: held_out, instruction: "Find me something to pump up the bike tyres.",
   accept: [pump, bicycle pump, air pump, compressor, air compressor]}
- {type: functional, split: dev, instruction: "I need something to screw in these screws.",
   accept: [screwdriver, drill, power drill, electric drill]}
- {type: functional, split: held_out, instruction: "Find something I can weigh the flour with.",
   accept: [scale, scales, balance, kitchen scale, weighing machine]}
- {type: functional, split: dev, instruction: "Get me something to keep the door open.",
   accept: [doorstop, wedge, door stop, doorstopper, chair, brick]}
- {type: functional, split: held_out, instruction: "Find something we can tow the broken car with.",
   accept: [tow truck, tow rope, rope, truck, wrecker, towline, chain, tow bar, towbar, tractor]}
- {type: functional, split: dev, instruction: "I need somewhere to sleep tonight.",
   accept: [bed, sofa, couch, hotel, tent, bunk, cot, mattress, bedroom, camp bed, sofa bed]}
- {type: functional, split: held_out, instruction: "Is there a place where I can wash my hands?",
   accept: [sink, washbasin, basin, bathroom, washroom, lavatory, tap, washstand, toilet]}
- {type: functional, split: dev, instruction: "Where can I park my bike?",
   accept: [bike rack, bicycle rack, rack, shed, garage, bicycle stand, car park, parking lot]}
- {type: functional, split: held_out, instruction: "Where can I throw away this empty can?",
   accept: [bin, trash can, rubbish bin, wastebasket, dustbin, recycling bin, garbage can, ashcan, litter bin, wastepaper basket]}
- {type: functional, split: dev, instruction: "Is there somewhere to store my bags while I wait?",
   accept: [locker, closet, cupboard, cloakroom, shelf, rack, luggage rack, storeroom]}
- {type: functional, split: held_out, instruction: "Where could I cook some dinner?",
   accept: [kitchen, stove, cooker, oven, range, barbecue, grill, hob, kitchen stove]}
- {type: functional, split: dev, instruction: "Is there somewhere I can take a shower?",
   accept: [shower, bathroom, shower stall, shower room, washroom]}
- {type: functional, split: held_out, instruction: "Where can I hang my wet clothes to dry?",
   accept: [clothesline, clothes horse, drying rack, airer, line, radiator, washing line, clothes dryer, dryer]}
- {type: place, split: dev, instruction: "Where are the spare batteries likely to be?",
   accept: [drawer, cupboard, cabinet, box, shelf, toolbox, desk, chest of drawers]}
- {type: place, split: held_out, instruction: "Where would the cleaning supplies be kept?",
   accept: [cupboard, closet, cabinet, utility room, shelf, storeroom, janitor's closet, broom closet]}
- {type: place, split: dev, instruction: "Where are the clean plates likely to be?",
   accept: [cupboard, cabinet, dish rack, kitchen, shelf, dishwasher, sideboard, dresser, kitchen cabinet, plate rack]}
- {type: place, split: held_out, instruction: "Where might the tools be kept?",
   accept: [toolbox, shed, garage, workbench, tool chest, cabinet, toolshed, tool shed, workshop, tool kit]}
- {type: place, split: dev, instruction: "Where are the towels likely to be kept?",
   accept: [cupboard, linen closet, bathroom, shelf, towel rail, towel rack, closet, airing cupboard]}
- {type: place, split: held_out, instruction: "Where would I find a spare blanket?",
   accept: [closet, cupboard, wardrobe, chest, bed, linen closet, drawer, blanket chest, bedroom]}
- {type: place, split: dev, instruction: "Where would the medicines be kept?",
   accept: [medicine cabinet, medicine chest, cabinet, cupboard, drawer, first aid kit, bathroom, pharmacy]}
- {type: place, split: held_out, instruction: "Where are the garden tools likely to be?",
   accept: [shed, garage, toolshed, tool shed, garden shed, outbuilding]}
- {type: place, split: dev, instruction: "Where would the spare light bulbs be?",
   accept: [drawer, cupboard, box, cabinet, shelf, storeroom, closet]}
- {type: place, split: held_out, instruction: "Where are the coats likely to be?",
   accept: [coat rack, wardrobe, closet, hook, hallway, cloakroom, coat hanger, hatstand, clothes tree, coatroom, peg]}
- {type: place, split: dev, instruction: "Where would the children keep their toys?",
   accept: [toy box, box, chest, toy chest, shelf, bedroom, basket, nursery, playroom, cupboard]}
- {type: place, split: held_out, instruction: "Where might the firewood be stacked?",
   accept: [shed, woodshed, fireplace, log store, porch, hearth, woodpile, log basket, basket]}
- {type: place, split: dev, instruction: "Where is the milk likely to be?",
   accept: [refrigerator, fridge, icebox, kitchen, cooler]}
- {type: place, split: held_out, instruction: "Where would the paper for the printer be?",
   accept: [cupboard, drawer, shelf, cabinet, printer, box, tray, paper tray, storeroom, supply closet]}
- {type: place, split: dev, instruction: "Where are the shoes usually kept?",
   accept: [shoe rack, closet, wardrobe, cupboard, hallway, rack, shoe cabinet]}
- {type: place, split: held_out, instruction: "Where would the spare toilet rolls be kept?",
   accept: [cupboard, bathroom, cabinet, shelf, closet, storeroom, basket]}
