id: office_move_boxes
instruction: >-
  I have to move these three heavy boxes of printer paper to the mail room. Find me
  something to move them with.
type: functional
env: office
robot_start: {x: 19.0, y: 7.2, yaw_deg: 0}
success: {kind: answer, objects: [hand_truck_1, trolley_1]}
oracle_steps:
  - Query the map for "hand truck".
  - A red hand truck stands in the mail room, south of the corridor at its east end.
    Go to it.
  - Inspect it to confirm it is a hand truck rated for heavy loads.
  - Answer with the hand truck.
notes: >-
  The robot starts in the copy room beside the boxes. The hand truck and the blue
  platform trolley in the storage room both count; the office chairs also have wheels
  but do not.
