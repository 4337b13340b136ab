"""One run of the view-based chain (:mod:`vbp_asp.vbp.planner`): what it has done
so far, a view solved and recorded, and complete plans announced as they come.

The last view keeps every predicate, so each plan it finds is a plan of the
task: :meth:`ChainRun.announcing` validates it on the full task and gives it to
``on_plan`` at once, not when the view ends, where mode O's proof may go on for
the rest of the time (the 24 IPC instances whose one view O ends unproven at 30 s:
the first plan at a median of 3.3 s, the view's end at 22.5 s). A caller may stop
waiting there and keep it; the command line's time limit answers with it.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, replace

from vbp_asp.solver.outcome import SolveOutcome, Status, Stop
from vbp_asp.solver.progress import EventCallback, SolverEvent, view_begins
from vbp_asp.solver.solve import solve
from vbp_asp.task.model import GroundAction, Nogoods, Task
from vbp_asp.task.validate import validate_plan
from vbp_asp.vbp.focus import solve_view_task
from vbp_asp.vbp.modify import ActionOffer, count_pinned
from vbp_asp.vbp.options import PlanOptions, expand_modes
from vbp_asp.vbp.program import ViewProgram, view_program
from vbp_asp.vbp.result import PlanResult, ViewResult
from vbp_asp.vbp.views import View, ViewSpec

#: Called with each view's record as soon as the view is solved.
ViewCallback = Callable[[ViewResult], None]
#: Called with each view's program and record (``--keep-programs``).
ProgramCallback = Callable[[ViewProgram, ViewResult], None]
#: Called with each complete, validated plan cheaper than the last (anytime).
PlanCallback = Callable[["PlanResult"], None]


@dataclass
class ChainRun:
    """What one chain run has done so far."""

    task: Task
    spec: ViewSpec
    modes: str
    options: PlanOptions
    deadline: float | None
    on_view: ViewCallback | None
    on_program: ProgramCallback | None
    on_plan: PlanCallback | None
    started: float
    attempts: list[ViewResult]
    on_event: EventCallback | None = None
    backtracks: int = 0
    #: MODIFY pins the unions of the views' plans (pins "union", or "both" once widened).
    wide: bool = False
    announced: int | None = None  # the cost of the last plan given to on_plan

    @property
    def unions(self) -> bool:
        """Whether the views refined later compute the union of their plans."""
        return self.options.pinned != "plan"

    def remaining(self) -> float | None:
        return None if self.deadline is None else max(0.0, self.deadline - time.monotonic())

    def out_of_time(self) -> bool:
        return self.deadline is not None and time.monotonic() >= self.deadline

    def solve_view(self, view: View, offer: ActionOffer, nogoods: Nogoods,
                   chain: list[ViewResult]) -> tuple[ViewProgram, ViewResult]:
        """FILTER, MODIFY's pins and the nogoods for ``view``; solve it; record it.
        ``chain``: the records of the views before it (for the last view's plans)."""
        began = view_begins(self.on_event, view.index, self.started)
        mode = self.modes[view.index - 1]
        program = view_program(self.task, view, offer, mode, nogoods)
        later = view.index < len(self.spec.views)
        options = replace(self.options.solver, goal_analysis=view.index == 1, s_fallback=True,
                          refined_later=later, pin_alternatives=self.unions and later)
        outcome, focus = solve_view_task(program.filtered.task, mode, program.pins, nogoods,
                                         options, self.remaining,
                                         self.on_event if later else self.announcing(chain),
                                         focus=mode == "S" and view.index > 1)
        if outcome.goal_proof is not None:
            outcome = replace(outcome, reason=f"view {view.index}: {outcome.reason}")
        record = ViewResult(
            index=view.index, mode=mode, predicates=tuple(sorted(view.predicates)),
            actions_offered=len(program.filtered.task.actions),
            actions_removed=program.filtered.removed_actions,
            actions_pinned=count_pinned(program.pins), outcome=outcome,
            seconds=time.monotonic() - began, alternative=len(nogoods) + 1,
            nogoods=len(nogoods), widened=self.wide and view.index > 1, focus=focus)
        self._report(record, program)
        return program, record

    def solve_unrestricted(self) -> ViewResult:
        """The last resort: the full task in the last view's mode, no MODIFY."""
        # The last view's number, as its record has.
        began = view_begins(self.on_event, len(self.spec.views), self.started)
        mode = expand_modes(self.options.modes, len(self.spec.views))[-1]  # as asked
        outcome = solve(self.task, mode, options=replace(
            self.options.solver, timeout=self.remaining(), goal_analysis=True,
            s_fallback=True, refined_later=False, pin_alternatives=False),
            on_event=self.announcing([]))
        record = ViewResult(
            index=len(self.spec.views), mode=mode, predicates=tuple(sorted(self.task.predicates)),
            actions_offered=len(self.task.actions), actions_removed=(), actions_pinned=0,
            outcome=outcome, seconds=time.monotonic() - began, unrestricted=True)
        self._report(record, None)
        return record

    def announce(self, found: PlanResult) -> None:
        """Give ``found`` to ``on_plan`` if it is cheaper than the plans given before."""
        if self.on_plan is None or found.cost is None \
                or (self.announced is not None and found.cost >= self.announced):
            return
        self.announced = found.cost
        self.on_plan(self.kept(found))

    def announcing(self, chain: list[ViewResult]) -> EventCallback | None:
        """The last view's ``on_event``: each plan it finds is a plan of the task
        (the last view keeps every predicate), so it is validated and announced
        as it comes, not when the view ends (an O view's proof may take the rest
        of the time); ``chain``: the records of the views before it."""
        if self.on_plan is None:
            return self.on_event

        def on_event(event: SolverEvent) -> None:
            if self.on_event is not None:
                self.on_event(event)
            if event.kind == "plan" and event.plan:
                found = final_result(self, SolveOutcome(Status.SOLVED, plan=event.plan,
                                                  cost=event.cost), list(chain))
                if found.status is Status.SOLVED:  # not an internal error
                    self.announce(found)
        return on_event

    def kept(self, best: PlanResult) -> PlanResult:
        """The best result so far, with every attempt made up to now."""
        return replace(best, attempts=list(self.attempts), backtracks=self.backtracks,
                       seconds=time.monotonic() - self.started)

    def _report(self, record: ViewResult, program: ViewProgram | None) -> None:
        # Reported as the view ends: it began its own seconds before now.
        record.started = max(0.0, time.monotonic() - self.started - record.seconds)
        self.attempts.append(record)
        if self.on_view is not None:
            self.on_view(record)
        if self.on_program is not None and program is not None:
            self.on_program(program, record)

    def result(self, status: Status, records: list[ViewResult], *,
               plan: tuple[GroundAction, ...] = (), cost: int | None = None, reason: str = "",
               stopped: Stop | None = None) -> PlanResult:
        """The run's result with ``records`` as its views and every attempt so far."""
        return PlanResult(status, plan=plan, cost=cost, unit_cost=self.task.unit_cost,
                          reason=reason, views=list(records),
                          seconds=time.monotonic() - self.started,
                          stopped=stopped, attempts=list(self.attempts),
                          backtracks=self.backtracks)


def final_result(run: ChainRun, outcome: SolveOutcome, chain: list[ViewResult]) -> PlanResult:
    """Validate the last view's plan on the full task and build the result."""
    report = validate_plan(run.task, outcome.plan)
    if not report.valid:
        return run.result(Status.ERROR, chain, reason=f"internal error: the plan found is "
                                                       f"invalid: {report.message}")
    single = len(chain) == 1 and (len(run.spec.views) == 1 or chain[0].unrestricted)
    optimal = single and outcome.optimal
    status = Status.SOLVED_OPTIMALLY if optimal else Status.SOLVED
    reason = outcome.proof if single else ""
    if run.backtracks and not single:
        reason = f"after {run.backtracks} backtracks over the views"
    return run.result(status, chain, plan=outcome.plan, cost=report.cost, reason=reason)
