"""Outcomes of planning as values: statuses, per-view records, the final result.

Statuses follow SPEC §5. ``failed`` is the paper's known incompleteness (a later
view found no plan under MODIFY's restriction) and is never a proof;
``unsolvable`` is only reported with a reason (``PlanResult.reason``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum

from vbp_asp.task import GroundAction


class Status(str, Enum):
    """The outcome of a planning run."""

    SOLVED_OPTIMALLY = "solved-optimally"
    SOLVED = "solved"
    UNSOLVABLE = "unsolvable"
    FAILED = "failed"
    TIMEOUT = "timeout"
    UNSUPPORTED = "unsupported"
    ERROR = "error"

    def __str__(self) -> str:
        return self.value

    @property
    def has_plan(self) -> bool:
        return self in (Status.SOLVED, Status.SOLVED_OPTIMALLY)


@dataclass
class SolveStats:
    """What one solver call measured (clingo statistics, summed over shots)."""

    horizon: int = 0
    ground_rules: int = 0
    ground_atoms: int = 0
    ground_seconds: float = 0.0
    solve_seconds: float = 0.0
    shots: int = 0
    searched_states: int = 0  # states of the state-space search that settled it (0: none did)


@dataclass
class SolveOutcome:
    """Result of solving one (possibly filtered) task with one mode letter.

    ``optimal`` is True only when minimal cost is *proven* over all plans;
    ``proof`` says how (or which bound alone was proven).
    """

    status: Status
    plan: tuple[GroundAction, ...] = ()
    cost: int | None = None
    optimal: bool = False
    proof: str = ""
    reason: str = ""
    stats: SolveStats = field(default_factory=SolveStats)
    #: Steps of other plans of the same, minimal cost (``pin_alternatives``):
    #: MODIFY pins them for the next view too, so that view chooses among them.
    alternatives: tuple[GroundAction, ...] = ()


@dataclass
class ViewResult:
    """The record of one view (SPEC §6 ``--json``)."""

    index: int
    mode: str
    predicates: tuple[str, ...]
    actions_offered: int
    actions_removed: tuple[str, ...]
    actions_pinned: int
    outcome: SolveOutcome
    seconds: float

    @property
    def plan(self) -> tuple[GroundAction, ...]:
        return self.outcome.plan

    @property
    def cost(self) -> int | None:
        return self.outcome.cost


@dataclass
class PlanResult:
    """The result of :func:`vbp_asp.plan`: status, validated plan, cost, views."""

    status: Status
    plan: tuple[GroundAction, ...] = ()
    cost: int | None = None
    unit_cost: bool = True
    reason: str = ""
    views: list[ViewResult] = field(default_factory=list)
    seconds: float = 0.0
