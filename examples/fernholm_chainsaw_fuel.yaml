id: fernholm_chainsaw_fuel
instruction: Bring me the fuel can with the mix for the chainsaw.
type: disambiguation
env: fernholm.yaml
success: {kind: held, objects: [jerrycan_2]}
oracle_steps:
  - Query the map for "jerrycan".
  - Head east and a little south, across the gravel track and through the machinery yard,
    into the machinery shed where the green tractor with a front loader and the red
    tractor stand.
  - Go to the yellow metal safety cabinet against the shed's east wall; three red plastic
    jerrycans stand on the floor beside it.
  - Inspect the labels of the red plastic jerrycans; the ones whose labels read UNLEADED
    PETROL — 20 L and DIESEL — TRACTORS ONLY are ruled out.
  - The red plastic jerrycan whose label reads 2-STROKE MIX 50:1 — CHAINSAW AND STRIMMER
    ONLY is the one; grasp it and bring it back.
notes: >-
  Three identical red jerrycans in the machinery shed, about 79 m from the start, hidden
  from it by the laurel hedge and the shed walls. The red outboard fuel tank in the boat
  yard (PETROL/OIL 100:1 — OUTBOARD ONLY) is a near miss of another category; the
  chainsaw on the workshop bench says REFUEL WITH 50:1 MIX, a hint for a policy that
  looks at it.
