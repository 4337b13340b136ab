# Goal catalog of the kitchen variant broken_microwave (README.md): the
# microwave's door is jammed shut; an electric kettle stands on the table.
# Single goals first, then the combined ones; the last goal is unsolvable.
domain: domain.pddl            # paths relative to the catalog file
scene: scene.pddl
views: views.yaml              # views/kitchen.yaml plus the static openable
goals:
  - id: hot_water
    description: water, hot, inside glass, inside tray
    goal: (and (hot water) (inside water glass) (inside glass tray))
    expect: solvable
  - id: mint_tea
    description: water, hot, mint, inside glass, inside tray
    goal: (and (hot water) (mint water) (inside water glass) (inside glass tray))
    expect: solvable
  - id: hot_milk
    description: milk, hot, inside mug, inside tray
    goal: (and (hot milk) (inside milk mug) (inside mug tray))
    expect: solvable
  - id: hot_cola
    description: cola, hot, inside glass, inside tray
    goal: (and (hot cola) (inside cola glass) (inside glass tray))
    expect: solvable
  - id: iced_mint_tea
    description: water, mint, cold, inside glass, inside tray
    goal: (and (mint water) (cold water) (inside water glass) (inside glass tray))
    expect: solvable
  - id: toast
    description: white_bread, hot, hard, brown, inside plate, inside tray
    goal: (and (hot white_bread) (hard white_bread) (brown white_bread) (inside white_bread plate) (inside plate tray))
    expect: solvable
  - id: hot_water+hot_milk
    combine: [hot_water, hot_milk]
    expect: solvable
  - id: hot_cola+hot_milk
    combine: [hot_cola, hot_milk]
    expect: solvable
  - id: mint_tea+hot_milk
    combine: [mint_tea, hot_milk]
    expect: solvable
  - id: milk_in_microwave
    description: milk, hot, inside mug, inside microwave (the door cannot be opened)
    goal: (and (hot milk) (inside milk mug) (inside mug microwave))
    expect: unsolvable
