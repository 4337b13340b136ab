# Views of the kitchen variant broken_microwave: views/kitchen.yaml with the
# variant's static predicate openable in the device group (which doors the
# robot can open is a device state, seen only in view 3).  Every predicate of
# this folder's domain.pddl is in exactly one group.
groups:
  required:   [present, absent]
  elementary: [hot, warm, cold,
               solid, liquid, gas,
               white, brown, gray, purple, no_color,
               chamomile, mint, no_aroma,
               salty, bitter, sweet, sour, no_taste,
               light, dark,
               dry, wet,
               soft, hard,
               clean, dirty,
               whole, granular]
  spatial:    [inside, outside, close, distant, permeable, impermeable]
  device:     [closed, open, "off", "on",   # quoted: YAML 1.1 reads bare on/off as booleans
               openable]                  # static: which doors the robot can open
views:
  - [required, elementary]
  - [required, elementary, spatial]
  - [required, elementary, spatial, device]
