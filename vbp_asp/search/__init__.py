"""search: state-space searches on the ground task (layer 3; no clingo).

Takes a :class:`vbp_asp.task.ground.GroundTask` (atoms and ground actions),
as bit masks a :class:`vbp_asp.search.problem.SearchProblem`, and a cost or
state budget. Gives minimal costs and minimal-cost plans as action indices,
proofs of unsolvability (an exhausted state space), the actions of every
minimal-cost plan (alternatives), cheaper plans over a restricted set of
actions, the plan with the fewest objects, and the LM-cut bound with its
landmarks.

Modules:

- ``problem``: the bit-mask task, the goal-count bound, search results;
- ``best_first``: the one best-first search loop the searches below share;
- ``astar``: A* with the goal-count and LM-A* landmark bounds (mode O's prover);
- ``pruning``: the successor index and strong stubborn sets;
- ``prover``: A* in process, then in a forked child next to clingo;
- ``alternatives``: every action of some minimal-cost plan;
- ``improve``: weighted A* on h_FF over the plan's and the goal's objects;
- ``fewest_objects``: the minimal-cost plan that mentions the fewest objects;
- ``lmcut``: the LM-cut bound, its landmarks and relaxed levels.
"""
