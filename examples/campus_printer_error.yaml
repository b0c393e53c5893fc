id: campus_printer_error
instruction: One of the 3D printers has stopped with an error. Which one is it?
type: disambiguation
env: campus.yaml
success: {kind: answer, objects: [printer_2]}
oracle_steps:
  - Query the map for "3D printer".
  - Go east along the corridor and south into the makerspace, to the three black desktop 3D printers on the
    sturdy grey steel table against the south wall, and read their screens.
  - Rule out the printer whose screen reads PRINT COMPLETE and the one whose screen reads PRINTING — 41 %;
    rule out the grey resin printer with the orange lid too, its screen reads IDLE.
  - The printer whose screen reads ERROR — FILAMENT RUNOUT is the one; answer with it.
notes: >
  Three identical black desktop printers stand side by side in the makerspace; only their screens differ.
  A resin printer on the next table and a spare printer under a dust sheet in the storage cage are further
  3D printers. The makerspace is far east of the start in the lobby and out of view.
