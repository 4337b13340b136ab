"""What a planning run returns: the per-view records and the final result.

:class:`ViewResult` is one view's record (its solver outcome,
:class:`vbp_asp.solver.outcome.SolveOutcome`, with what FILTER and MODIFY
did); :class:`PlanResult` is the run's status, validated plan and cost.
Statuses follow SPEC §5 (:class:`vbp_asp.solver.outcome.Status`). ``failed`` is
the paper's known incompleteness (a later view found no plan under MODIFY's
restriction) and is never a proof; ``unsolvable`` is only reported with a
reason (``PlanResult.reason``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from vbp_asp.solver.outcome import SolveOutcome, Status, Stop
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
    #: The view's try under the current offer (1 + its nogoods) and its nogoods.
    alternative: int = 1
    nogoods: int = 0
    #: The recovering chain's last resort: the full task without MODIFY.
    unrestricted: bool = False
    #: Offered what MODIFY derived from the unions of the earlier views' plans.
    widened: bool = False
    #: The objects of the focus its plan was found over (None: the whole view;
    #: :mod:`vbp_asp.vbp.focus`).
    focus: int | None = None
    #: A view of the proof of the task's optimum (:mod:`vbp_asp.vbp.optimum`):
    #: the cost bound its plans were looked at under (None: not such a view).
    bound: int | None = None
    #: Seconds after the run began at which this view began (set by the planner).
    started: float = 0.0

    @property
    def plan(self) -> tuple[GroundAction, ...]:
        return self.outcome.plan

    @property
    def cost(self) -> int | None:
        return self.outcome.cost


@dataclass
class PlanResult:
    """The result of :func:`vbp_asp.plan`: status, validated plan, cost, views.

    ``stopped``: for a ``timeout``, the limit that ended the run (the time limit,
    or the horizon cap of the view without a plan); None otherwise. ``views``
    holds the records of the chain that gave the plan (or ended the run).
    """

    status: Status
    plan: tuple[GroundAction, ...] = ()
    cost: int | None = None
    unit_cost: bool = True
    reason: str = ""
    views: list[ViewResult] = field(default_factory=list)
    seconds: float = 0.0
    stopped: Stop | None = None
    #: Every view solved, in order (the recovering chain solves views again).
    attempts: list[ViewResult] = field(default_factory=list)
    backtracks: int = 0
