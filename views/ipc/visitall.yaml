# Views of IPC 2011 visitall (../../../shared/benchmarks/visitall/domain.pddl):
# which cells get visited first, the robot's walk over the grid later.  View 1
# keeps only visited: a move visits its target cell from anywhere.
groups:
  coverage: [visited]
  robot:    [at-robot, connected]
views:
  - [coverage]
  - [coverage, robot]
