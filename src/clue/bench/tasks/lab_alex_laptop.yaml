id: lab_alex_laptop
instruction: Bring me Alex's laptop.
type: disambiguation
env: lab
success: {kind: held, objects: [laptop_2]}
oracle_steps:
  - Query the map for "laptop".
  - There are silver laptops on the two white desks along the east wall and on the grey
    bench in the middle of the south wall.
  - Go to the northern white desk and inspect the sticker on its laptop's lid; it reads
    PROPERTY OF ALEX CHEN.
  - Grasp that laptop.
  - Answer that you are holding Alex's laptop.
notes: >-
  Three identical silver laptops; the owner's name is only on a lid sticker. The laptop
  on the southern desk belongs to someone else and the one on the bench is a shared
  machine.
