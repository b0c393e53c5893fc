id: fernholm_child_life_jacket
instruction: My daughter is coming out on the boat with us. Bring me a life jacket that will fit her.
type: occlusion
env: fernholm.yaml
success: {kind: held, objects: [life_jacket_4]}
oracle_steps:
  - Query the map for "life jacket".
  - Head north-east, past the orchard and the boat yard, into the boathouse by the river.
  - Go to the long wooden bench against the boathouse's west wall; orange life jackets lie
    on it, and a folded blue canvas tarp lies at the end of the bench.
  - Inspect the size labels of the orange life jackets; the ones whose labels read ADULT
    70+ KG and ADULT 50-70 KG are ruled out.
  - Grasp the folded blue canvas tarp on the bench and place it on the floor.
  - Inspect the small orange life jacket that was under it; its size label reads CHILD
    15-30 KG. Grasp it and bring it back.
notes: >-
  The boathouse is about 218 m from the start, at the far corner of the site. Three adult
  life jackets lie in the open; the only child-size one is hidden under a folded tarp on
  the same bench.
