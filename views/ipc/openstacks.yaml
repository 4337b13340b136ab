# Views of IPC 2008 openstacks (STRIPS with action costs, one domain file per
# instance, all with the same predicates; ../../../shared/benchmarks/extended/
# openstacks/domain-N.pddl): the orders and products first, the number of open
# stacks later.
groups:
  orders: [includes, waiting, started, shipped, made, not-made]
  stacks: [stacks-avail, next-count]
views:
  - [orders]
  - [orders, stacks]
