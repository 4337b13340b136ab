# Goal catalog of the kitchen variant grill_toasts (README.md): toaster and
# contact grill both toast; the grill has a lid.  Single goals first, then the
# combined ones; the last goal is unsolvable.
domain: domain.pddl            # paths relative to the catalog file
scene: scene.pddl
views: ../../../../views/kitchen.yaml
goals:
  - id: toast
    description: white_bread, hot, hard, brown, inside plate, inside tray
    goal: (and (hot white_bread) (hard white_bread) (brown white_bread) (inside white_bread plate) (inside plate tray))
    expect: solvable
  - id: salty_toast
    description: white_bread, hot, hard, brown, salty, inside plate, inside tray
    goal: (and (hot white_bread) (hard white_bread) (brown white_bread) (salty white_bread) (inside white_bread plate) (inside plate tray))
    expect: solvable
  - id: two_toasts
    description: white_bread and rye_bread, both hot and hard, both inside plate, inside tray
    goal: (and (hot white_bread) (hard white_bread) (hot rye_bread) (hard rye_bread) (inside white_bread plate) (inside rye_bread plate) (inside plate tray))
    expect: solvable
  - id: breadcrumbs
    description: white_bread, brown, hard, granular, inside plate
    goal: (and (brown white_bread) (hard white_bread) (granular white_bread) (inside white_bread plate))
    expect: solvable
  - id: hot_milk
    description: milk, hot, inside mug, inside tray
    goal: (and (hot milk) (inside milk mug) (inside mug tray))
    expect: solvable
  - id: toast+hot_milk
    combine: [toast, hot_milk]
    expect: solvable
  - id: two_toasts+hot_milk
    combine: [two_toasts, hot_milk]
    expect: solvable
  - id: salty_toast+hot_milk
    combine: [salty_toast, hot_milk]
    expect: solvable
  - id: soft_toast
    description: white_bread, hot, brown, soft (both toasting devices harden it; nothing softens)
    goal: (and (hot white_bread) (brown white_bread) (soft white_bread))
    expect: unsolvable
