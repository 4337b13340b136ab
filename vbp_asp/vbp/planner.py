"""View-based planning: the paper's Algorithm 1 on top of the ASP solver.

For each view n (a growing set of predicates P^n):

1. ``restrict_task`` keeps the schemas MODIFY offered, ``filter_task`` drops the
   literals of predicates outside P^n (FILTER),
2. the solver plans for the filtered task in the view's mode (``S`` or ``O``),
   with MODIFY's partial groundings compiled into the ASP program as pins,
3. ``modify`` turns the view's plan into the offer for view n+1.

The last view keeps every predicate, so its plan is a plan of the original task;
it is validated by the independent simulator before it is returned. View 1 is a
relaxation of the task (FILTER only removes conditions), so a proof of
unsolvability there holds for the task; a later view without a plan is
``failed`` (MODIFY's restriction is the paper's known incompleteness).
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass, replace

from vbp_asp.asp.program_text import program_text
from vbp_asp.errors import OptionError
from vbp_asp.solver.options import DEFAULTS, SolverOptions
from vbp_asp.solver.outcome import SolveOutcome, Status, Stop
from vbp_asp.solver.solve import solve
from vbp_asp.task.model import Pins, Task
from vbp_asp.task.proofs import analyse_goal
from vbp_asp.task.validate import validate_plan
from vbp_asp.vbp.filter import FilterResult, filter_task
from vbp_asp.vbp.modify import (
    ActionOffer,
    count_pinned,
    initial_offer,
    modify,
    pins_for_view,
    restrict_task,
)
from vbp_asp.vbp.result import PlanResult, ViewResult
from vbp_asp.vbp.views import View, ViewSpec, single_view

log = logging.getLogger(__name__)

MODE_LETTERS = frozenset("SO")

#: Called with each view's record as soon as the view is solved.
ViewCallback = Callable[[ViewResult], None]


@dataclass(frozen=True)
class ViewProgram:
    """What one view hands to the solver: the filtered task, its pins, the offer."""

    index: int
    mode: str
    offer: ActionOffer
    filtered: FilterResult
    pins: Pins

    def text(self, horizon: int, mode: str | None = None) -> str:
        """The view's self-contained ASP program at ``horizon`` (the clingo pipeline)."""
        return program_text(self.filtered.task, self.pins, mode or self.mode, horizon)


def view_program(task: Task, view: View, offer: ActionOffer | None = None,
                 mode: str = "O") -> ViewProgram:
    """FILTER and MODIFY for one view: the program the solver gets for it."""
    offer = offer if offer is not None else initial_offer(task)
    filtered = filter_task(restrict_task(task, offer), view.predicates)
    return ViewProgram(view.index, mode, offer, filtered, pins_for_view(offer, filtered))


@dataclass(frozen=True)
class PlanOptions:
    """Options of a whole planning run (all views).

    ``modes``: one letter per view, or one for all (:func:`expand_modes`);
    ``timeout``: seconds for the whole run (None: no limit); ``solver``: the
    options of every view's solver call, of which the planner sets per view
    ``timeout`` (the time left), ``goal_analysis`` (view 1), ``refined_later``
    and ``pin_alternatives`` (where a next view reads them) and ``s_fallback``.
    """

    modes: str = "S"
    timeout: float | None = None
    solver: SolverOptions = DEFAULTS


def expand_modes(modes: str, view_count: int) -> str:
    """One mode letter per view: ``"O"`` -> ``"OOO"``; raises OptionError if malformed."""
    letters = modes.strip().upper()
    if not letters or any(c not in MODE_LETTERS for c in letters):
        raise OptionError(f"modes must be letters S or O, one per view (got '{modes}')")
    if len(letters) == 1:
        return letters * view_count
    if len(letters) != view_count:
        raise OptionError(
            f"modes '{modes}' has {len(letters)} letters but there are {view_count} views"
        )
    return letters


def plan_task(
    task: Task,
    views: ViewSpec | None = None,
    options: PlanOptions = PlanOptions(),
    on_view: ViewCallback | None = None,
    on_program: Callable[[ViewProgram, ViewResult], None] | None = None,
) -> PlanResult:
    """Plan ``task`` view by view; statuses are values, never exceptions for outcomes.

    ``on_view`` gets each view's record as soon as it is solved (the abstract
    plan is ready first); ``on_program`` gets each view's program with its
    record after it is solved (``--keep-programs``).
    """
    started = time.monotonic()
    spec = views if views is not None else single_view(task)
    modes = expand_modes(options.modes, len(spec.views))
    deadline = None if options.timeout is None else started + options.timeout

    offer = initial_offer(task)
    records: list[ViewResult] = []
    outcome: SolveOutcome | None = None
    for view, mode in zip(spec.views, modes):
        view_started = time.monotonic()
        program = view_program(task, view, offer, mode)
        filtered, pins = program.filtered, program.pins
        outcome = _solve_view(filtered.task, view, mode, pins, options, deadline,
                              refined_later=view.index < len(spec.views))
        record = ViewResult(
            index=view.index,
            mode=mode,
            predicates=tuple(sorted(view.predicates)),
            actions_offered=len(filtered.task.actions),
            actions_removed=filtered.removed_actions,
            actions_pinned=count_pinned(pins),
            outcome=outcome,
            seconds=time.monotonic() - view_started,
        )
        records.append(record)
        if on_view is not None:
            on_view(record)
        if on_program is not None:
            on_program(program, record)
        if not outcome.status.has_plan:
            return _no_plan(task, view, len(spec.views), outcome, records, started)
        offer = modify(task, offer, filtered, (*outcome.plan, *outcome.alternatives))

    assert outcome is not None
    return _final(task, outcome, records, started)


def _solve_view(task: Task, view: View, mode: str, pins: Pins, options: PlanOptions,
                deadline: float | None, refined_later: bool = False) -> SolveOutcome:
    """Solve one filtered view in the time left.

    View 1 is a relaxation of the task, so the solver first tries the goal's
    unsolvability proofs there (``goal_analysis``): a proof holds for the task.
    Under a time limit an ``O`` view that runs out of time falls back to mode
    ``S`` (:mod:`vbp_asp.solver.fallback`).
    """
    remaining = None if deadline is None else max(0.0, deadline - time.monotonic())
    outcome = solve(task, mode, pins=pins, options=replace(
        options.solver, timeout=remaining, goal_analysis=view.index == 1,
        refined_later=refined_later, s_fallback=True,
        pin_alternatives=options.solver.pin_alternatives and refined_later))
    if outcome.goal_proof is not None:
        return replace(outcome, reason=f"view {view.index}: {outcome.reason}")
    return outcome


def _no_plan(task: Task, view: View, view_count: int, outcome: SolveOutcome,
             records: list[ViewResult], started: float) -> PlanResult:
    """Map a view without a plan to the run's status (SPEC §5).

    Only view 1 (a relaxation) or the full task can prove unsolvability; when a
    later view has no plan, the full task is analysed once more before the run
    is reported ``failed``.
    """
    status = outcome.status
    reason = outcome.reason
    if status is Status.UNSOLVABLE and view.index > 1:
        proof = analyse_goal(task)
        if proof is not None:
            reason = f"full task: {proof.reason}"
        else:
            status = Status.FAILED
            reason = (f"view {view.index} of {view_count} found no plan under MODIFY's "
                      f"restriction ({outcome.reason}); this is not a proof of unsolvability")
    elif status is Status.TIMEOUT and view.index > 1 and outcome.stopped is Stop.HORIZON_CAP:
        reason = f"view {view.index}: {outcome.reason}"
    stopped = outcome.stopped if status is Status.TIMEOUT else None
    return PlanResult(status, unit_cost=task.unit_cost, reason=reason, views=records,
                      seconds=time.monotonic() - started, stopped=stopped)


def _final(task: Task, outcome: SolveOutcome, records: list[ViewResult],
           started: float) -> PlanResult:
    """Validate the last view's plan on the full task and build the result."""
    report = validate_plan(task, outcome.plan)
    if not report.valid:
        log.error("internal error: invalid plan: %s", report.message)
        return PlanResult(Status.ERROR, unit_cost=task.unit_cost,
                          reason=f"internal error: the plan found is invalid: {report.message}",
                          views=records, seconds=time.monotonic() - started)
    optimal = len(records) == 1 and outcome.optimal
    status = Status.SOLVED_OPTIMALLY if optimal else Status.SOLVED
    reason = outcome.proof if len(records) == 1 else ""
    return PlanResult(status, plan=outcome.plan, cost=report.cost, unit_cost=task.unit_cost,
                      reason=reason, views=records, seconds=time.monotonic() - started)

