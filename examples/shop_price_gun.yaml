id: shop_reprice
instruction: Some of the tins have lost their price stickers. Bring me something I can re-price them with.
type: functional
env: shop.yaml
success: {kind: held, objects: [price_gun_1]}
oracle_steps:
  - Query the map for "price gun".
  - Re-pricing needs a labelling gun loaded with sticky price labels; the black barcode scanner on the checkout counter only reads codes and cannot print, so rule it out.
  - Go to the grey desk in the office east of the sales floor and inspect the orange price labelling gun on it; it is loaded with price labels.
  - Pick it up and answer with it.
notes: The barcode scanner at the till is the pistol-grip look-alike; the price gun is in the office.
