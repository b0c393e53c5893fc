id: fernholm_sampling_boat
instruction: Find the boat that's been booked for the water sampling.
type: disambiguation
env: fernholm.yaml
success: {kind: answer, objects: [rowing_boat_2]}
oracle_steps:
  - Query the map for "rowing boat".
  - Head north-east, along the cross track and past the orchard, to the river bank;
    three grey aluminium rowing boats are moored there, two along the riverside path and
    one beside the wooden jetty at the slipway.
  - Go to the wooden jetty, then inspect the tags on the bows of the grey aluminium rowing
    boats; the boats whose tags read OUT OF SERVICE — HULL LEAKS and VISITOR HIRE — ASK AT
    RECEPTION are ruled out.
  - The grey aluminium rowing boat whose tag reads RESERVED — WATER SAMPLING TEAM is the
    one; answer with it.
notes: >-
  Three identical rowing boats on the river, about 211 m from the start, on the far side
  of the site. The white motorboat on its trailer in the boat yard reads FERNHOLM SURVEY 1
  — NOT FOR HIRE, a plausible but wrong answer; the canoe and kayaks are other boats. The
  notice board in reception says boat bookings are on tags on the boats.
