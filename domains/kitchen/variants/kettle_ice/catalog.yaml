# Goal catalog of the kitchen variant kettle_ice (README.md): an electric kettle
# heats liquids beside the microwave, ice cubes chill drinks beside the fridge.
# Single goals first, then the combined ones; the last goal is unsolvable.
domain: domain.pddl            # paths relative to the catalog file
scene: scene.pddl
views: ../../../../views/kitchen.yaml
goals:
  - id: hot_water
    description: water, hot, inside mug, inside tray
    goal: (and (hot water) (inside water mug) (inside mug tray))
    expect: solvable
  - id: mint_tea
    description: water, hot, mint, inside mug, inside tray
    goal: (and (hot water) (mint water) (inside water mug) (inside mug tray))
    expect: solvable
  - id: hot_milk
    description: milk, hot, inside mug, inside tray
    goal: (and (hot milk) (inside milk mug) (inside mug tray))
    expect: solvable
  - id: cold_cola
    description: cola, cold, inside glass, inside tray
    goal: (and (cold cola) (inside cola glass) (inside glass tray))
    expect: solvable
  - id: iced_mint_tea
    description: water, mint, cold, inside glass, inside tray
    goal: (and (mint water) (cold water) (inside water glass) (inside glass tray))
    expect: solvable
  - id: hot_cola
    description: cola, hot, inside glass, inside tray
    goal: (and (hot cola) (inside cola glass) (inside glass tray))
    expect: solvable
  - id: mint_tea+cold_cola
    combine: [mint_tea, cold_cola]
    expect: solvable
  - id: iced_mint_tea+hot_milk
    combine: [iced_mint_tea, hot_milk]
    expect: solvable
  - id: hot_cola+cold_cola
    combine: [hot_cola, cold_cola]
    expect: unsolvable
