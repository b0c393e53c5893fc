# The defaults of every configuration key (`clue config show` prints them; `clue config
# keys` lists their types). Copy this file, keep the keys you change, and pass it with
# --config FILE; `--set KEY=VALUE` and the commands' options override it.
# null for map.max_depth / map.grid_resolution: the camera's range and the scene's grid;
# null for grounding.query: the map encoder's own query settings.
# robot.kind sim: the simulator in-process; rosbridge: the robot at robot.url (docs/robot.md).
seed: 0
map:
  voxel_size: 0.1
  stride: 1
  max_depth: null
  grid_resolution: null
  occupancy_stride: 4
  floor_max: 0.1
  robot_height: 1.2
  robot_radius: 0.35
  compress_after: null
  code_bytes: 32
grounding:
  query: null
  min_confidence: 0.75
  view_distance: 1.2
  max_view_distance: 2.4
  clearance: 0.1
  max_weak: 3
  weak_min: 0.6
  camera_height: 1.0
  max_pitch_deg: 45.0
  max_up_deg: 28.0
  block_hits: 3.0
  alike_cosine: 0.8
  relative_margin: 0.12
episode:
  budget: 20
  inspect_s: 3.0
  grasp_range: 2.4
  place_range: 2.0
  max_frontiers: 4
  min_frontier_cells: 10
  look_around_first: true
  far_looks: 4
llm:
  spec: rule
  timeout_s: 120.0
  max_tries: 4
  temperature: null
  tour_hint: true
vlm:
  spec: sim
  timeout_s: 120.0
  max_tries: 4
encoder:
  name: sim
  path: null
  device: cpu
  dtype: float32
  batch: 1
  cell: 1
bench:
  seeds: 1
  workers: null
  engine: pool
  address: null
  cpus_per_episode: 1.0
robot:
  kind: sim
  url: null
  color_topic: /camera/color/image_raw
  depth_topic: /camera/aligned_depth_to_color/image_raw
  info_topic: /camera/color/camera_info
  instance_topic: /clue/instance
  fixed_frame: map
  base_frame: base_link
  camera_frame: null
  navigate_action: /navigate_to_pose
  plan_action: /compute_path_to_pose
  spin_action: /spin
  grasp: /clue/grasp
  grasp_type: clue_msgs/action/Grasp
  place: /clue/place
  place_type: clue_msgs/action/Place
  operator: false
  throttle_ms: 0
  max_dt: 0.02
  connect_timeout_s: 10.0
  topic_timeout_s: 5.0
  goal_timeout_s: 300.0
  cancel_timeout_s: 10.0
