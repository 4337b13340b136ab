# Views of IPC logistics (typed STRIPS; ../../../shared/benchmarks/logistics/
# domain.pddl): where packages and vehicles are first, the road map later.
# View 1 drops in-city, so a truck may drive between any two places (also
# between cities); view 2 adds which places lie in which city.
groups:
  location: [at, in]
  map:      [in-city]
views:
  - [location]
  - [location, map]
