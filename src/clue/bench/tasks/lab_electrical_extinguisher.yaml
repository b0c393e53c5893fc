id: lab_electrical_extinguisher
instruction: >-
  Put a fire extinguisher that is safe to use on electrical fires next to the
  electronics bench.
type: disambiguation
env: lab
success: {kind: placed, objects: [extinguisher_2], near: bench_1, radius: 1.0}
oracle_steps:
  - Query the map for "fire extinguisher".
  - Inspect the extinguisher on the floor between the two grey benches along the south
    wall; its label says water, not for electrical fires, so rule it out.
  - Go to the extinguisher just inside the storage-room door and inspect its label; it
    is a CO2 extinguisher, suitable for electrical fires.
  - Grasp it.
  - Go to the grey bench on the west side of the south wall (the electronics bench
    with the soldering station and oscilloscope).
  - Place the extinguisher on the floor next to that bench.
  - Answer that the CO2 extinguisher is now next to the electronics bench.
notes: >-
  Three red extinguishers look alike; only their labels tell water, foam and CO2
  apart. The one already by the electronics bench is the wrong kind. Success: the CO2
  extinguisher rests within 1 m of the electronics bench and the robot has answered.
