"""solver: one task in one mode (``S`` or ``O``): which engine runs when.

Takes: a :class:`~vbp_asp.task.model.Task` (a view's filtered task), MODIFY's
pins, a mode letter and :class:`~vbp_asp.solver.options.SolverOptions`.
Gives: a :class:`~vbp_asp.solver.outcome.SolveOutcome`: a validated plan and
its cost, with a proof of optimality (mode O) or the bound proven, a proof of
unsolvability, or the limit that stopped it; progress events on the way.
Engines: clingo over the ASP encodings (:mod:`vbp_asp.asp`) and the
state-space searches (:mod:`vbp_asp.search`).

Modules:

- ``solve``: the entry, ``solve(task, mode)``: preparation, strategy, post-steps;
- ``prepare``: compile, ground ``base``, the delete-relaxed analysis: a ``Prepared`` task;
- ``satisficing``: mode S: state-space search on small tasks, else clingo exists-step;
- ``agenda``: mode S where the whole goal stalls: the goal a literal at a time, in chunks;
- ``optimal``: mode O: the state-space prover beside clingo's horizon proof;
- ``incumbent``: mode O's best plan, its bounds and the proof texts;
- ``portfolio``: mode O's two clingo Controls taking turns, the ordering switch;
- ``fallback``: mode O under a time limit, with mode S for the rest of the time;
- ``finish``: the post-steps: fewest objects, alternatives, validation;
- ``options``: ``SolverOptions`` and ``DEFAULTS``, each default written once;
- ``outcome``: ``Status``, ``Stop``, ``SolveOutcome``;
- ``progress``: progress events and the clock.
"""
