id: campus_spare_printer
instruction: We need one more 3D printer for the open day. There's supposed to be a spare one put away somewhere. Can you find it?
type: occlusion
env: campus.yaml
success: {kind: answer, objects: [printer_4]}
oracle_steps:
  - Query the map for "3D printer".
  - Query the map for "dust sheet".
  - Go east along the corridor and south into the makerspace, then through the gate in its east wall into the
    storage cage.
  - Rule out the black desktop 3D printers on the steel table by the makerspace's south wall, their screens
    read PRINT COMPLETE, ERROR — FILAMENT RUNOUT and PRINTING, so they are in use; rule out the grey resin
    printer whose note reads BOOKED FOR DR. OKAFOR'S LAB — DO NOT MOVE.
  - Grasp the dust sheet and place it on the floor; a white cotton dust sheet is draped over something by the
    cage's north wall.
  - Inspect what was under it; the black desktop 3D printer whose tag reads SPARE — MKR-3DP-04, TESTED OK is
    the one.
  - Answer with it.
notes: >
  Three covers stand in a row along the storage cage's north wall: a white dust sheet (the spare printer),
  a pale blue dust sheet (a sewing machine) and a grey moving blanket (an out-of-service desktop CNC mill of
  the printer's size). The printers in the makerspace are in use or booked. The cage is reached only through
  the makerspace, far from the start, out of view. Answering without lifting the sheet resolves to the sheet.
