id: lab_metric_toolbox
instruction: Bring me the toolbox with the metric sockets.
type: disambiguation
env: lab
success: {kind: held, objects: [toolbox_1]}
oracle_steps:
  - Query the map for "toolbox".
  - Both red toolboxes stand on the wooden workbench along the east wall of the
    workshop. Go to the workbench.
  - Inspect the lid sticker of each toolbox; the southern one reads METRIC SOCKETS.
  - Grasp that toolbox.
  - Answer that you are holding the metric toolbox.
notes: >-
  Two identical red toolboxes; only the lid stickers (metric vs SAE) differ. The red
  rolling tool cabinet in the same room is a likely map distractor.
