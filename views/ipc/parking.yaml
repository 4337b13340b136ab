# Views of IPC 2008 parking (action costs; ../../../shared/benchmarks/extended/
# parking/domain.pddl): which car stands at which curb or behind which car
# first, whether a car or a curb is clear (free to move to) later.
groups:
  positions: [at-curb, at-curb-num, behind-car]
  clearance: [car-clear, curb-clear]
views:
  - [positions]
  - [positions, clearance]
