id: home_tv_remote
instruction: I want to watch the news. Where did the remote go?
type: occlusion
env: home.yaml
success: {kind: answer, objects: [remote_2]}
oracle_steps:
  - Query the map for "remote control".
  - Go to the white remote on the coffee table in the living room and inspect it; it is the air conditioner's remote, so rule it out.
  - Go to the sofa, grasp the grey blanket heaped on its seat and place it on the floor.
  - Inspect the black remote that was under the blanket; its sticker reads LIVING ROOM TV.
  - Answer with that remote.
notes: The TV remote is under a blanket on the sofa; a visible look-alike (the air conditioner's remote) lies on the coffee table.
