# Goals over the tray scene (domain.pddl: conditional effects, a derived predicate).
domain: domain.pddl
scene: scene.pddl
views: views.yaml
goals:
  - id: served-cup
    description: cup1 clean, filled and at the table (the derived "served")
    goal: (and (served cup1))
    expect: solvable
  - id: hot-cup
    description: cup1 filled and hot, served
    goal: (and (hot cup1) (served cup1))
    expect: solvable
  - id: set-table
    description: both plates served
    goal: (and (served plate1) (served plate2))
    expect: solvable
  - id: tea-for-two
    description: both cups hot and served, the tap and the kettle off again
    goal: (and (hot cup1) (hot cup2) (served cup1) (served cup2) (not (tap-on)) (not (kettle-on)))
    expect: solvable
  - id: breakfast
    description: cup1 hot and served, plate1 served, the tray back on the shelf
    goal: (and (hot cup1) (served cup1) (served plate1) (tray-at shelf))
    expect: solvable
