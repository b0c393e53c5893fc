id: fernholm_spade_weather_station
instruction: Take something I can dig a soil pit with out to the weather station.
type: functional
env: fernholm.yaml
success: {kind: placed, objects: [spade_1], near: weather_station_1, radius: 1.5}
oracle_steps:
  - Query the map for "spade".
  - Head east and a little south, across the gravel track and the machinery yard, into
    the farm workshop through its roller door.
  - Go to the grey pillar drill in the workshop; the tool store opens off the workshop
    beside it, and long-handled tools stand in a row against the tool store's far wall.
  - Of those tools (a pitchfork, a steel garden rake, a green plastic leaf rake, a garden
    hoe, a stiff yard broom and a sledgehammer), only the steel spade with a wooden handle
    has a flat blade for digging soil; it has no label to read. Grasp the steel spade.
  - Place the spade next to the weather station with an anemometer and a solar panel, in
    the tilled vegetable trial plots north of the barn yard.
notes: >-
  The spade is in the tool store, about 114 m from the start, reached only through the
  workshop; the weather station is about 133 m from the start and 73 m from the tool
  store. The pitchfork, hoe and rakes are the distractors a policy must reason away.
