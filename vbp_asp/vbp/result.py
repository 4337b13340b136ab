"""Outcomes of planning as values: statuses, per-view records, the final result.

Statuses follow SPEC §5. ``failed`` is the paper's known incompleteness (a later
view found no plan under MODIFY's restriction) and is never a proof;
``unsolvable`` is only reported with a reason (``PlanResult.reason``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from vbp_asp.solver.outcome import SolveOutcome, Status
from vbp_asp.task.model import GroundAction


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
