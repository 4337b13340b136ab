"""What one solve call of a :class:`~vbp_asp.asp.session.HorizonSession` returns
and what its calls measure: the shot's status, the plan read off a model, a
union of plans, clingo's statistics summed over shots."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import NamedTuple

from vbp_asp.task.model import GroundAction


class ShotStatus(Enum):
    """How one solve call ended."""

    UNSAT = "unsat"              # no model (under the bound) at this horizon
    OPTIMAL = "optimal"          # best model found and the search space exhausted
    INTERRUPTED = "interrupted"  # out of time or conflicts (a model may have been found)
    SAT = "sat"                  # a model, optimization not requested


class Model(NamedTuple):
    """A plan read off one answer set; steps in order, actions of a step in aid order
    (a group's member at its representative's place). ``union``: the actions
    ``plan_union.lp`` shows (those that could stand in the plan), else empty."""

    plan: tuple[GroundAction, ...]
    steps: tuple[tuple[GroundAction, ...], ...]
    cost: int
    union: frozenset[GroundAction] = frozenset()


class PlanUnion(NamedTuple):
    """The actions of a set of plans (:meth:`vbp_asp.asp.session.HorizonSession.plan_union`):
    ``complete`` when every plan asked for was covered, ``exists`` when there
    is at least one such plan (the empty plan counts)."""

    actions: frozenset[GroundAction]
    complete: bool
    exists: bool


class ShotResult(NamedTuple):
    """One solve call: how it ended, its last model, and clasp's conflicts in it."""

    status: ShotStatus
    model: Model | None
    conflicts: int = 0


@dataclass
class SolveStats:
    """What one solver call measured (clingo statistics, summed over shots)."""

    horizon: int = 0
    ground_rules: int = 0
    ground_atoms: int = 0
    ground_seconds: float = 0.0
    solve_seconds: float = 0.0
    shots: int = 0
    choices: int = 0  # clingo's choices and conflicts, over the shots
    conflicts: int = 0
    searched_states: int = 0  # states of the state-space search that settled it (0: none did)
