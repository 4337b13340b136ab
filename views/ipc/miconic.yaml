# Views of IPC miconic (STRIPS elevator; ../../../shared/benchmarks/miconic/
# domain.pddl): who boards where and leaves where first, the lift's position
# and its travel later.  View 1 keeps each passenger's origin and destination,
# so board and depart keep their floor; up and down (lift-at effects only)
# come back in view 2.
groups:
  requests:   [origin, destin]
  passengers: [boarded, not-boarded, served, not-served]
  lift:       [lift-at, above]
views:
  - [requests, passengers]
  - [requests, passengers, lift]
