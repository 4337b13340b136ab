# Views of IPC 2008 elevators (sequential optimal, action costs;
# ../../../shared/benchmarks/elevators/domain.pddl): which passenger rides
# which lift first, then the lifts' floors and travel, last their capacity.
# View 1 has no lift positions: board and leave keep passenger and lift,
# the moves (lift-at effects, travel costs) come back in view 2.
groups:
  passengers: [passenger-at, boarded]
  lifts:      [lift-at, reachable-floor, above]
  capacity:   [passengers, can-hold, "next"]
views:
  - [passengers]
  - [passengers, lifts]
  - [passengers, lifts, capacity]
