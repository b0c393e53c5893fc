id: garage_imperial_sockets
instruction: I need the toolbox with the imperial sockets.
type: disambiguation
env: garage.yaml
success: {kind: answer, objects: [toolbox_2]}
oracle_steps:
  - Query the map for "toolbox".
  - Go to the red toolboxes on the workbench and inspect them; two stand side by side.
  - The one whose sticker reads IMPERIAL SOCKETS is the one; answer with it.
