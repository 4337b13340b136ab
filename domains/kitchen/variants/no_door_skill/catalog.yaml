# Goal catalog of the kitchen variant no_door_skill (README.md): the kettle_ice
# kitchen, and the robot cannot open doors or lids (no open action).  Single
# goals first, then the combined ones; the last goal is unsolvable.
domain: domain.pddl            # paths relative to the catalog file
scene: scene.pddl
views: ../../../../views/kitchen.yaml
goals:
  - id: hot_water
    description: water, hot, inside mug, inside tray
    goal: (and (hot water) (inside water mug) (inside mug tray))
    expect: solvable
  - id: hot_milk
    description: milk, hot, inside mug, inside tray
    goal: (and (hot milk) (inside milk mug) (inside mug tray))
    expect: solvable
  - id: cold_cola
    description: cola, cold, inside glass, inside tray
    goal: (and (cold cola) (inside cola glass) (inside glass tray))
    expect: solvable
  - id: cold_milk
    description: milk, cold, inside glass, inside tray
    goal: (and (cold milk) (inside milk glass) (inside glass tray))
    expect: solvable
  - id: iced_mint_tea
    description: water, mint, cold, inside glass, inside tray
    goal: (and (mint water) (cold water) (inside water glass) (inside glass tray))
    expect: solvable
  - id: toast
    description: white_bread, hot, hard, brown, inside plate, inside tray
    goal: (and (hot white_bread) (hard white_bread) (brown white_bread) (inside white_bread plate) (inside plate tray))
    expect: solvable
  - id: hot_milk+cold_cola
    combine: [hot_milk, cold_cola]
    expect: solvable
  - id: iced_mint_tea+toast
    combine: [iced_mint_tea, toast]
    expect: solvable
  - id: grilled_bread
    description: white_bread, hot, brown, soft (only the contact grill keeps it soft, and it cannot be opened)
    goal: (and (hot white_bread) (brown white_bread) (soft white_bread))
    expect: unsolvable
