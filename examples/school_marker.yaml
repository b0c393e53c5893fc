id: school_dry_wipe_marker
instruction: Could you bring me a pen I can write the homework up on the board with? One that'll wipe off, please.
type: disambiguation
env: school.yaml
success: {kind: held, objects: [marker_2]}
oracle_steps:
  - Query the map for "black marker pen".
  - Go to the wooden teacher's desk at the front of the classroom, north of the corridor, and inspect the black marker pens lying on it. The cork notice board in the corridor is not a pen.
  - The pen whose label reads DRY WIPE — WHITEBOARD MARKER is the one; the other reads PERMANENT MARKER — NOT FOR WHITEBOARDS, so rule it out.
  - Grasp the dry-wipe marker, bring it back to the person where you started and answer with it.
notes: Two identical black markers; only the barrel labels tell the whiteboard one from the permanent one.
