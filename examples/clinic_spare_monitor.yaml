id: clinic_spare_monitor
instruction: Bed 2 needs a vital signs monitor. Find me one nobody is using.
type: occlusion
env: clinic.yaml
success: {kind: answer, objects: [monitor_2]}
oracle_steps:
  - Query the map for "vital signs monitor".
  - Go to the grey monitor on a wheeled stand at the head of the first bed, in the south-west corner of the patient room, and inspect it; its screen shows a patient's readings and its tag reads BED 1, so it is in use; rule it out.
  - Query the map for "sheet".
  - Go to the supply room, north of the corridor at its west end; on its east side, just south of the shelving, a white sheet is draped over something tall.
  - Grasp the sheet and place it on the floor.
  - Inspect the monitor that was under it; its tag reads SPARE — CLEANED, READY FOR USE.
  - Answer with that monitor.
notes: >
  The only visible monitor is in use; the spare one is hidden under a sheet in the
  supply room. Answering with the sheet without lifting it resolves to the sheet.
