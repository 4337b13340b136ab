# Views of IPC 2004 airport (STRIPS, one domain file per instance, all with the
# same predicates; ../../../shared/benchmarks/extended/airport/domain-N.pddl):
# the airplanes' routes over the segments first (position, heading, pushback,
# parking, take-off), the separation rules later (which segments are occupied
# or blocked by an airplane's engines).
groups:
  movement:   [has-type, is-start-runway, at-segment, facing, airborne,
               is-parked, is-moving, is-pushing]
  separation: [occupied, not_occupied, blocked, not_blocked]
views:
  - [movement]
  - [movement, separation]
