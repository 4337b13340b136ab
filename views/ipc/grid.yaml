# Views of IPC 1998 grid (untyped STRIPS; ../../../shared/benchmarks/extended/
# grid/domain.pddl): which keys are carried where first, then the robot's walk
# over the grid, last the locked cells and which key opens which lock.
groups:
  keys:  [at, holding, arm-empty, key, place, shape, key-shape]
  robot: [at-robot, conn]
  locks: [locked, open, lock-shape]
views:
  - [keys]
  - [keys, robot]
  - [keys, robot, locks]
