id: campus_solder_wire
instruction: A wire just snapped off the pins of my sensor board. Find me something I can use to join it back on so it conducts again.
type: functional
env: campus.yaml
robot_start: {x: 19.2, y: 12.0, yaw_deg: 90}
success: {kind: answer, objects: [soldering_station_1]}
oracle_steps:
  - Query the map for "soldering station".
  - Go south across the corridor into the makerspace, to the electronics workbench with the grey antistatic
    mat by its north wall, and inspect the tools on it.
  - Rule out the blue hot glue gun whose label reads HOT MELT GLUE GUN 60 W — FOR CRAFT USE, NOT CONDUCTIVE,
    and the orange heat gun whose label reads HEAT GUN 2000 W — FOR HEAT-SHRINK AND PAINT STRIPPING.
  - The soldering station whose label reads TEMP 350 °C — LEAD-FREE SOLDER ONLY joins a wire so that it
    conducts; answer with it.
notes: >
  The robot starts in the group study room (the person is working there) and must infer that a conductive
  joint needs soldering. On the same bench a hot glue gun (sticks, does not conduct) and a heat gun (for
  heat-shrink) look like plausible tools. The makerspace lies across the corridor, out of view.
