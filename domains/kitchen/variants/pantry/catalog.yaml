# Goal catalog of the kitchen variant pantry (README.md): more containers and
# objects, some in a cupboard or a tea caddy.  Single goals first, then the
# combined ones; the last goal is unsolvable.
domain: domain.pddl            # paths relative to the catalog file
scene: scene.pddl
views: ../../../../views/kitchen.yaml
goals:
  - id: mint_tea
    description: water, hot, mint, inside mug, inside tray
    goal: (and (hot water) (mint water) (inside water mug) (inside mug tray))
    expect: solvable
  - id: tea_in_cup
    description: water, hot, mint, inside cup, inside saucer
    goal: (and (hot water) (mint water) (inside water cup) (inside cup saucer))
    expect: solvable
  - id: chamomile_milk
    description: milk, hot, chamomile, inside mug, inside tray
    goal: (and (hot milk) (chamomile milk) (inside milk mug) (inside mug tray))
    expect: solvable
  - id: salty_toast
    description: white_bread, hot, hard, brown, salty, inside plate, inside tray
    goal: (and (hot white_bread) (hard white_bread) (brown white_bread) (salty white_bread) (inside white_bread plate) (inside plate tray))
    expect: solvable
  - id: cold_cola
    description: cola, cold, inside glass_2, inside tray
    goal: (and (cold cola) (inside cola glass_2) (inside glass_2 tray))
    expect: solvable
  - id: crisps_in_bowl
    description: pringles, granular, inside bowl, inside tray
    goal: (and (granular pringles) (inside pringles bowl) (inside bowl tray))
    expect: solvable
  - id: mint_tea+salty_toast
    combine: [mint_tea, salty_toast]
    expect: solvable
  - id: tea_in_cup+chamomile_milk
    combine: [tea_in_cup, chamomile_milk]
    expect: solvable
  - id: cold_cola+crisps_in_bowl
    combine: [cold_cola, crisps_in_bowl]
    expect: solvable
  - id: milk_on_saucer
    description: milk, hot, inside saucer (a saucer is permeable; liquids stay only in impermeable containers)
    goal: (and (hot milk) (inside milk saucer))
    expect: unsolvable
