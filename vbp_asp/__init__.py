"""vbp-asp: view-based symbolic planning (Hasler, Tanneberg, Gienger) on clingo.

The pipeline, one subpackage per stage, imports pointing down only
(``tests/test_layers.py`` holds the rule):

- ``pddl/``: PDDL text and plan files -> the task model (``load_task``);
- ``task/``: the frozen model, the validator, reachability, invariants and the
  unsolvability proofs, the ground task;
- ``vbp/``: views, FILTER, MODIFY, the planner loop over the views (Algorithm 1),
  the goal catalog;
- ``solver/``: one task in one mode (``S``, ``O``): which engine runs when;
- ``asp/``: the task compiled to ASP, the clingo session, the program text for
  plain clingo; ``search/``: state-space searches on the ground task, LM-cut;
- ``api`` (below) and ``cli/`` on top; ``bench/`` and ``fuzz/`` are tools.

The public names below are imported lazily, so ``import vbp_asp.task.model`` (or
the CLI's start-up) does not pay for loading clingo.

Immutable records are ``typing.NamedTuple`` classes wherever equality by all
their fields is what they need: a frozen dataclass compiles six methods when its
module is imported (about 1.5 ms a class here, a NamedTuple's class 0.3 ms; the
``plan`` command's imports take 0.13 s). Dataclasses remain for the options, the
mutable records, and where a field is left out of equality, a default needs a
factory, a field is named like a tuple method (``index``), or two record types of
the same shape could meet in one set (the formula nodes, atoms, ground actions).
"""

from __future__ import annotations

import importlib
from typing import Any

__version__ = "0.1.0"

_PUBLIC = {
    "plan": "vbp_asp.api",
    "load_task": "vbp_asp.pddl.loader",
    "load_views": "vbp_asp.vbp.viewsfile",
    "derive_views": "vbp_asp.vbp.derive",
    "PlanResult": "vbp_asp.vbp.result",
    "Status": "vbp_asp.solver.outcome",
    "ViewResult": "vbp_asp.vbp.result",
    "GroundAction": "vbp_asp.task.model",
    "Task": "vbp_asp.task.model",
}

__all__ = sorted(_PUBLIC)


def __getattr__(name: str) -> Any:
    if name in _PUBLIC:
        return getattr(importlib.import_module(_PUBLIC[name]), name)
    raise AttributeError(f"module 'vbp_asp' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(_PUBLIC)
