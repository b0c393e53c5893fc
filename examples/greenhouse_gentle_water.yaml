id: greenhouse_gentle_water
instruction: The basil seedlings are drying out. Bring me something to water them gently without washing them out of the tray.
type: functional
env: greenhouse.yaml
success: {kind: held, objects: [watering_can_1], radius: 1.0}
oracle_steps:
  - Query the map for "watering can".
  - Go to the green watering can beside the blue water tank in the north-east corner of the
    glasshouse and inspect its spout; a fine rose is fitted on it, which gives a gentle shower.
  - The other green watering can, just inside the potting shed, has lost its rose and pours
    one heavy stream; rule it out. The hose has only a jet nozzle; rule it out too.
  - Pick up the watering can with the rose and bring it back to me.
notes: >
  Functional: gentle watering needs a rose. Two identical-looking watering cans, only one
  has a rose (a close look, and a small extra part on its spout); the hose reel's jet
  and the coiled hose in the yard would wash the seedlings out.
