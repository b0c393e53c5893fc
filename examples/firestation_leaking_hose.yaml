id: firestation_leaking_hose
instruction: One of our hoses failed its pressure test. Find it so I can send it off for repair.
type: disambiguation
env: firestation.yaml
success: {kind: answer, objects: [hose_4]}
oracle_steps:
  - Query the map for "fire hose".
  - Go to the galvanised steel hose drying rack with slatted shelves north-west of the
    fire engines; rolled red fire hoses lie on its shelves.
  - Inspect the tags of the rolled red fire hoses; those reading PRESSURE TESTED OK are
    ruled out.
  - The long flat red fire hoses on the west wall carry tags reading WASHED, DRYING. TEST
    DUE; they have not failed a test, so rule them out.
  - The rolled hose whose tag reads FAILED PRESSURE TEST, LEAKS AT COUPLING is the one;
    answer with it.
notes: >-
  Four rolled hoses on the drying rack and two hanging on the wall rail, all red, in the
  hose drying area behind the bay. The failed one is on the rack's lower shelf. Fire
  extinguishers, helmets and the hose washer also score for "fire hose".
