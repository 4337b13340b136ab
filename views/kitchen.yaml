# Views of the paper's kitchen domain (Sec. IV): elementary attributes first,
# then spatial relations, then device states.  Every predicate of
# domains/kitchen/domain.pddl is in exactly one group (Table I).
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
  device:     [closed, open, "off", "on"]   # quoted: YAML 1.1 reads bare on/off as booleans
views:
  - [required, elementary]
  - [required, elementary, spatial]
  - [required, elementary, spatial, device]
