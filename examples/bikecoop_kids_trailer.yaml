id: bikecoop_kids_trailer
instruction: I booked the kids' trailer for the weekend. Can you find it for me?
type: occlusion
env: bikecoop.yaml
success: {kind: answer, objects: [trailer_1]}
oracle_steps:
  - Query the map for "yellow two-seat child bike trailer".
  - Go north through the cafe and out the back door into the courtyard; two grey canvas tarps are draped
    over things there.
  - Grasp the lower, wider tarp in the middle of the courtyard and place it on the ground; under it is a
    pile of old rusty bicycle frames with a sign reading SCRAP - FOR STRIPPING ONLY, so rule it out.
  - Grasp the taller grey canvas tarp near the far corner of the courtyard and place it on the ground.
  - Inspect what was under it; a yellow two-seat child bike trailer whose sticker reads CO-OP LOAN
    TRAILER - SIGN OUT AT THE OFFICE.
  - Answer with the bike trailer.
notes: Two look-alike tarps in the courtyard; only the second one hides the trailer.
