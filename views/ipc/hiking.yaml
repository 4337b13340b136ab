# Views of IPC 2014 hiking (../../../shared/benchmarks/extended/hiking/
# domain.pddl): the couples' walk along the route and the cars first, the
# tents (where they are, up or down) later.
groups:
  people: [at_person, partners, walked, "next"]
  cars:   [at_car]
  tents:  [at_tent, up, down]
views:
  - [people, cars]
  - [people, cars, tents]
