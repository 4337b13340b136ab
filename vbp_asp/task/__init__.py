"""task: the planning-task model and what can be decided on it without a solver.

Takes: a :class:`~vbp_asp.task.model.Task` built by :mod:`vbp_asp.pddl` (or by
hand), and plans as sequences of :class:`~vbp_asp.task.model.GroundAction`.
Gives: the model's semantics (applicability, effects, goal, plan cost), plan
validation and action elimination, delete-relaxed reachability, verified mutex
invariants and proofs that a goal is unsolvable; no clingo, no parser.

Modules:

- ``atoms``: atoms, literals, equalities, typed names (re-exported by ``model``);
- ``model``: the frozen task model and its STRIPS semantics (``Action.bind`` -> ``Operator``);
- ``formula``: ADL formulas (``or``, ``forall``, ...): evaluation, negation normal form, FILTER's relaxation;
- ``semantics``: the reference semantics of ADL and derived predicates (the validator's);
- ``normal_form``: formulas as literals and axioms, what the ASP compiler reads;
- ``validate``: the independent plan validator and simulator;
- ``elimination``: greedy action elimination on valid plans;
- ``reachability``: delete-relaxed reachable atoms and ground actions (STRIPS);
- ``invariants``: synthesis and verification of mutex invariants (STRIPS);
- ``proofs``: sound proofs that no plan reaches the goal;
- ``ground``: the ground task as numbered fluents and candidate actions, what the searches read.
"""
