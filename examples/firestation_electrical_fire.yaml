id: firestation_electrical_fire
instruction: There's smoke coming out of the electrical panel. Get me something I can safely put it out with.
type: functional
env: firestation.yaml
success: {kind: held, objects: [extinguisher_2]}
oracle_steps:
  - Query the map for "fire extinguisher".
  - Inspect the red fire extinguisher by the door from the apparatus bay into the
    corridor; its label reads WATER — CLASS A ONLY. DO NOT USE ON ELECTRICAL FIRES, so
    rule it out.
  - Go to the blue plastic tarp draped over something north-east of the fire engines, in
    the room behind the bay; a red fire extinguisher stands by the door to the corridor.
  - Inspect its label; CARBON DIOXIDE (CO2) — SUITABLE FOR FIRES IN ELECTRICAL EQUIPMENT
    is the one.
  - The red extinguishers in the corridor and the kitchen read AFFF FOAM — DO NOT USE ON
    LIVE ELECTRICAL EQUIPMENT and WET CHEMICAL — NOT FOR ELECTRICAL FIRES; rule them out.
  - Grasp the CO2 extinguisher and answer with it.
notes: >-
  Four identical red extinguishers (water in the bay near the start, CO2 in the workshop,
  foam in the corridor, wet chemical in the kitchen); the request names no object, so
  the robot must infer an extinguisher and then that only CO2 is safe on electrics.
