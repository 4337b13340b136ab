# Views of IPC 2011 tidybot (../../../shared/benchmarks/extended/tidybot/
# domain.pddl): which object goes where and the geometry of the room first,
# then the robot's base and gripper, last the cart.
groups:
  objects:  [object-goal, object-pos, object-done, holding, gripper-empty, on-cart, surface]
  geometry: [leftof, above, leftof-rel, above-rel, sum-x, sum-y, zerox-rel, zeroy-rel]
  robot:    [parked, base-pos, base-obstacle, gripper-rel, gripper-obstacle]
  cart:     [pushing, not-pushing, not-pushed, cart-pos]
views:
  - [objects, geometry]
  - [objects, geometry, robot]
  - [objects, geometry, robot, cart]
