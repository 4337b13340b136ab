"""vbp: view-based planning, the paper's Algorithm 1, and the goal catalog.

Takes: a :class:`~vbp_asp.task.model.Task`, a views file (predicate groups and
a growing sequence of views) and :class:`~vbp_asp.vbp.planner.PlanOptions`
(one mode letter per view, the time limit, the solver's options).
Gives: a :class:`~vbp_asp.vbp.result.PlanResult`: the run's status, the plan
of the last view validated on the full task, its cost, and one record per
view; for a catalog, one result per goal against its expectation.

Modules:

- ``views``: ``View`` and ``ViewSpec``; ``single_view``;
- ``viewsfile``: the views file (YAML) read with positions (imported only to read one);
- ``filter``: FILTER: the task seen through a predicate set, with the map back;
- ``modify``: MODIFY: the actions offered to the next view, as pins;
- ``planner``: the loop over the views (``plan_task``), ``PlanOptions``;
- ``run``: one chain run's state: a view solved and recorded, plans announced;
- ``result``: ``ViewResult`` and ``PlanResult``;
- ``catalog``: goal catalogs: many goals over one scene, run or exported;
- ``pinfile``: MODIFY's offer as a JSON file, for the clingo command-line pipeline.
"""
