id: fernholm_bale_trailer
instruction: I need something to hitch to the tractor so we can move a load of hay bales.
type: functional
env: fernholm.yaml
success: {kind: answer, objects: [trailer_1]}
oracle_steps:
  - Query the map for "trailer".
  - Head east across the gravel track into the concrete machinery yard behind the laurel
    hedge; a red steel tipping trailer, a blue water bowser trailer and a flat wooden-deck
    farm trailer stand there.
  - Go to the dark green laurel hedge at the yard's entrance and look over the trailers;
    the red steel tipping trailer is heaped full of wet gravel, the blue water bowser
    trailer is a water tank, and the galvanised boat trailer in the boat yard has padded
    rails for a hull and a boat on it, so rule them out.
  - The flat wooden-deck farm trailer, empty, with a flat timber deck, low sides and a
    tractor drawbar, is the one; answer with it.
notes: >-
  Four trailers: three in the machinery yard (the target about 88 m from the start,
  hidden from it by the laurel hedge) and a boat trailer in the boat yard. Only the
  flat-deck trailer is free to carry bales; the tipper's load is in its details and its
  shape (a grey heap inside high sides). The pickups could carry a few bales but are not
  hitched to a tractor.
