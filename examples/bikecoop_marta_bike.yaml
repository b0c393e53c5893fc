id: bikecoop_marta_bike
instruction: Marta's come to pick up her bike. Which one is hers?
type: disambiguation
env: bikecoop.yaml
success: {kind: answer, objects: [bicycle_1]}
oracle_steps:
  - Query the map for "blue city bicycle with a wicker front basket".
  - Go north through the cafe and out the back door to the row of steel bike racks along the courtyard
    fence; three blue city bicycles with wicker front baskets are parked there beside a red road bike.
  - "Inspect the paper tags on their handlebars; the tags that read REPAIR TICKET #209 - JONAS - WAITING
    FOR PARTS and REPAIR TICKET #217 - PRIYA - NEEDS NEW CHAIN are someone else's, so rule those bikes out."
  - "The bike whose tag reads REPAIR TICKET #214 - MARTA - READY FOR PICKUP is hers."
  - Answer with that bicycle.
notes: Three identical bicycles told apart only by their repair tickets; they are in the courtyard, far from the start.
