# Goal catalog of the paper's Table II over the kitchen scene, in the paper's
# table order (ascending lama-first cost there), then the combined goals.
domain: domain.pddl            # paths relative to the catalog file
scene: scene.pddl
views: ../../views/kitchen.yaml
goals:
  - id: "4"
    description: white_bread, hot, hard, brown, inside plate, inside tray
    goal: (and (hot white_bread) (hard white_bread) (brown white_bread) (inside white_bread plate) (inside plate tray))
    expect: solvable
  - id: "1"
    description: cola, cold, inside glass, inside tray
    goal: (and (cold cola) (inside cola glass) (inside glass tray))
    expect: solvable
  - id: "2"
    description: milk, hot, inside mug, inside tray
    goal: (and (hot milk) (inside milk mug) (inside mug tray))
    expect: solvable
  - id: "0"
    description: cola, hot, inside glass, inside tray
    goal: (and (hot cola) (inside cola glass) (inside glass tray))
    expect: solvable
  - id: "5"
    description: white_bread, hot, hard, brown, salty, inside plate, inside tray
    goal: (and (hot white_bread) (hard white_bread) (brown white_bread) (salty white_bread) (inside white_bread plate) (inside plate tray))
    expect: solvable
  - id: "3"
    description: water, mint, cold, inside glass, inside tray
    goal: (and (mint water) (cold water) (inside water glass) (inside glass tray))
    expect: solvable
  - id: "1+5"
    combine: ["1", "5"]
    expect: solvable
  - id: "0+2"
    combine: ["0", "2"]
    expect: solvable
  - id: "1+2"
    combine: ["1", "2"]
    expect: solvable
  - id: "2+5"
    combine: ["2", "5"]
    expect: solvable
  - id: "0+5"
    combine: ["0", "5"]
    expect: solvable
  - id: "1+3"
    combine: ["1", "3"]
    expect: solvable
  - id: "2+3"
    combine: ["2", "3"]
    expect: solvable
  - id: "0+3"
    combine: ["0", "3"]
    expect: solvable
  - id: "3+5"
    combine: ["3", "5"]
    expect: solvable
  - id: "0+1"
    combine: ["0", "1"]
    expect: unsolvable
