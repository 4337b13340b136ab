# Views of IPC 2014 childsnack (../../../shared/benchmarks/childsnack/
# domain.pddl): which sandwiches are made and served to which child first,
# where the trays are later (move_tray has only at effects: it comes back in
# view 2, and put_on_tray gets its "tray in the kitchen" condition back).
groups:
  children:   [served, waiting, allergic_gluten, not_allergic_gluten]
  sandwiches: [at_kitchen_bread, at_kitchen_content, at_kitchen_sandwich,
               no_gluten_bread, no_gluten_content, no_gluten_sandwich,
               notexist, ontray]
  trays:      [at]
views:
  - [children, sandwiches]
  - [children, sandwiches, trays]
