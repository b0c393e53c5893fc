id: theatre_haul_platforms
instruction: We've got a stack of heavy stage platforms to get out to the truck. Find me something I can roll them out on.
type: functional
env: theatre.yaml
success: {kind: answer, objects: [flatbed_cart_1]}
oracle_steps:
  - Query the map for "flat wooden platform cart with casters".
  - Go to the loading dock, south-east of the wings past the workshop, and find the flat wooden platform cart with casters and a push handle near the south wall.
  - Inspect it; its stencil reads "SCENE SHOP - RATED 500 LB" and it has a flat deck for heavy loads.
  - Answer with that cart.
notes: Rolling clothing racks and the rolling tool chest also have wheels but cannot carry platforms; the flatbed cart is the tool for the job.
