"""The benchmark tool: vbp-asp and Fast Downward side by side on the same machine (SPEC §8).

Takes: ``vbp-asp bench`` options (or ``python -m vbp_asp.bench``): the suites
(the kitchen goal catalog, the IPC instances of ``shared/benchmarks/reference.csv``,
the kitchen scene grown k times), the configurations, the time limit, repetitions.
Gives: ``runs.csv`` (one row per run, each a fresh timed process, each plan
validated again on the full task), ``meta.json`` (machine, versions, command),
``report.md`` (the paper's Table II layout, ratios, targets, correctness flags),
``plots/*.png`` and the exported ``problems/``; exit 1 when a flag was raised.
Imports the planner's stages; of the package only ``cli/`` (``vbp-asp bench``) imports it.

- ``run``: the entry (``main``, ``command``), the run order, running and reporting.
- ``meta``: the options, and the machine and versions of a run.
- ``model``: instances, configurations, run records and their CSV.
- ``suites``: the kitchen, IPC and scaling suites as instances.
- ``scale``: a scene grown k times (copies of its movable objects).
- ``runners``: one configuration on one instance (vbp-asp or Fast Downward), validated.
- ``proc``: timed subprocesses, killed as a group at the limit.
- ``stats``: medians over repetitions, ratios, cell texts.
- ``checks``: correctness flags and the SPEC §9 targets.
- ``report``: the Markdown report.
- ``plot``: the PNG plots (when matplotlib is installed).
"""
