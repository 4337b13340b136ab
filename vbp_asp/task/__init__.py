"""task: the planning-task model and what can be decided on it without a solver.

Takes: a :class:`~vbp_asp.task.model.Task` built by :mod:`vbp_asp.pddl` (or by
hand), and plans as sequences of :class:`~vbp_asp.task.model.GroundAction`.
Gives: the model's semantics (applicability, effects, goal, plan cost), plan
validation and action elimination, delete-relaxed reachability, verified mutex
invariants and proofs that a goal is unsolvable; no clingo, no parser.

Modules:

- ``model``: the frozen task model and its semantics (``Action.bind`` -> ``Operator``);
- ``validate``: the independent plan validator and simulator;
- ``elimination``: greedy action elimination on valid plans;
- ``reachability``: delete-relaxed reachable atoms and ground actions;
- ``invariants``: synthesis and verification of mutex invariants;
- ``proofs``: sound proofs that no plan reaches the goal;
- ``ground``: the ground task as numbered fluents and candidate actions, what the searches read.
"""
