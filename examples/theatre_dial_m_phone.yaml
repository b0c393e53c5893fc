id: theatre_dial_m_phone
instruction: Where's the old phone for Dial M? I think somebody threw a sheet over some of the props.
type: occlusion
env: theatre.yaml
success: {kind: answer, objects: [telephone_1]}
oracle_steps:
  - Query the map for "telephone".
  - Go east of the wings into the prop room, to the worn wooden table near its south-west corner; a white cotton dust sheet is draped over something on it.
  - Grasp the white cotton dust sheet and place it on the floor.
  - Inspect what was under it, a black rotary telephone; its tag reads "DIAL M FOR MURDER - ACT II".
  - Answer with that telephone.
notes: The telephone is hidden under a dust sheet on the prop room table.
