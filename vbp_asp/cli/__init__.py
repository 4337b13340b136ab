"""The ``vbp-asp`` command line (SPEC §6): the console script ``vbp_asp.cli:main``.

Takes: the command line (``plan``, ``catalog``, ``compile``, ``validate``,
``encodings``, ``bench``) with its files: PDDL, views, catalog, pins, plan.
Gives: plans (IPC format or ``--json``) and tables on stdout, written files
(plan, programs, pins, exported problems; atomically), progress and one
``path:line:col: error: ...`` line per input error on stderr, and the exit
codes of :mod:`vbp_asp.cli.exitcodes`. ``bench`` hands over to :mod:`vbp_asp.bench`.

- ``main``: the parser, the dispatch, errors and signals to exit codes (``main``).
- ``commands``: the work behind each sub-command.
- ``report``: progress lines, tables and the JSON of a result.
- ``deadline``: hard stops: ``--timeout`` and signals hold even while clingo grounds.
- ``exitcodes``: the exit codes, a documented API.
"""

from vbp_asp.cli.main import main

__all__ = ["main"]
