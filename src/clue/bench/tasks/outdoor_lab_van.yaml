id: outdoor_lab_van
instruction: Find the van that belongs to the robotics lab; I want to load the robot into it.
type: disambiguation
env: outdoor
success: {kind: answer, objects: [van_2]}
oracle_steps:
  - Query the map for "van".
  - There is a white van in each row of the parking lot. Go to the van in the north row
    and inspect the lettering on its side; it belongs to a plumbing company. Rule it
    out.
  - Go to the van in the south row and inspect the lettering on its side; it reads
    ROBOTICS INSTITUTE, FIELD ROBOTICS LAB.
  - Answer with that van.
notes: >-
  Two identical white vans; only the side lettering differs. The white sedan in the
  north row is a further look-alike.
