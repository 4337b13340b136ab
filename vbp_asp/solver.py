"""The solver driver: one task, one mode letter, clingo with a growing horizon.

``solve(task, "O")`` returns a plan of minimal cost with a proof that holds for
non-unit costs (Spies et al. 2019: an optimum at one fixed horizon proves
nothing by itself):

1. grow the horizon from 0 until the first horizon h with a plan and optimize
   there: incumbent cost U. The sequential encoding lets empty steps come only
   at the end, so horizon h covers every plan of at most h steps;
2. with c_min the smallest cost of a reachable action, a plan cheaper than U has
   at most floor((U-1)/c_min) steps; keep growing the horizon under the bound
   ``cost <= U-1`` (clingo's ``--opt-mode=opt,U-1``), re-optimizing whenever a
   cheaper plan appears, until that step bound is reached: then U is optimal.
   With unit costs this ends at the first horizon with a plan.

When some reachable action costs 0 (elevators' board/leave) no step bound
follows from the costs. The driver then keeps growing the horizon under the
bound until ``zero_cost_slack`` horizons in a row brought no cheaper plan and
reports ``solved`` with the bound actually proven: "minimal cost among plans of
at most H steps".

``solve(task, "S")`` uses the forall-step parallel encoding: the first horizon
(makespan) with a plan, then ``s_improve_budget`` seconds of cost minimization
at that horizon; a step's actions may run in any order, so the plan is the
steps serialised. No optimality is claimed.

Before any horizon, grounding ``base`` computes delete-relaxed reachability; a
goal atom that is not even relaxed-reachable proves the task unsolvable. No
plan up to ``max_horizon`` is a ``timeout``, never ``unsolvable``. Every plan
is checked by the independent simulator (:mod:`vbp_asp.validate`) before it
is returned; a plan that fails the check is an internal error.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass

from vbp_asp.compiler import CompiledTask, compile_task, encoding_files
from vbp_asp.errors import OptionError
from vbp_asp.result import SolveOutcome, SolveStats, Status
from vbp_asp.solver_session import BaseFacts, HorizonSession, Model, ShotStatus
from vbp_asp.task import Pins, Task
from vbp_asp.validate import validate_plan

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class SolverOptions:
    """Options of one :func:`solve` call.

    ``timeout``: seconds this call may take (relative, measured from the call;
    None = no limit; grounding one horizon is not interruptible, solving is).
    ``max_horizon``: the largest horizon tried. ``seed``: clasp's random seed
    (runs are deterministic with one thread). ``threads``: clasp's
    ``--parallel-mode``. ``clingo_args``: passed to ``clingo.Control`` last, so
    they override the driver's own choices. ``s_improve_budget``: seconds mode S
    spends minimizing cost at the first horizon with a plan.
    ``zero_cost_slack``: with zero-cost actions, mode O stops after this many
    consecutive horizons without a cheaper plan.
    """

    timeout: float | None = None
    max_horizon: int = 200
    seed: int = 0
    threads: int = 1
    clingo_args: tuple[str, ...] = ()
    s_improve_budget: float = 2.0
    zero_cost_slack: int = 10


@dataclass(frozen=True)
class SolverEvent:
    """Progress report: ``kind`` is "horizon" (a horizon is being solved) or "plan"."""

    kind: str
    horizon: int
    cost: int | None
    seconds: float


EventCallback = Callable[[SolverEvent], None]


class _Clock:
    """The call's deadline."""

    def __init__(self, timeout: float | None) -> None:
        self.started = time.monotonic()
        self.deadline = None if timeout is None else self.started + max(0.0, timeout)

    def remaining(self) -> float | None:
        return None if self.deadline is None else max(0.0, self.deadline - time.monotonic())

    def expired(self) -> bool:
        return self.deadline is not None and time.monotonic() >= self.deadline

    def elapsed(self) -> float:
        return time.monotonic() - self.started


def solve(task: Task, mode: str, *, pins: Pins | None = None,
          options: SolverOptions = SolverOptions(),
          on_event: EventCallback | None = None) -> SolveOutcome:
    """Plan ``task`` in mode ``"O"`` (proven minimal cost) or ``"S"`` (fast)."""
    letter = mode.strip().upper()
    if letter not in ("O", "S"):
        raise OptionError(f"solver mode must be 'S' or 'O' (got '{mode}')")
    clock = _Clock(options.timeout)
    stats = SolveStats()
    compiled = compile_task(task, pins)
    if compiled.false_static_goals:
        literal = compiled.false_static_goals[0]
        return SolveOutcome(Status.UNSOLVABLE, stats=stats,
                            reason=f"goal literal {literal} is false initially and its "
                                   f"predicate is static (no action changes it)")
    session = HorizonSession(compiled, encoding_files(letter), _arguments(options), stats)
    base = session.ground_base(task.goal)
    if base.unreachable_goals:
        return SolveOutcome(Status.UNSOLVABLE, stats=stats,
                            reason=_unreachable_reason(base))
    emit = _emitter(on_event, clock)
    if letter == "O":
        outcome = _solve_optimal(session, base, clock, options, emit)
    else:
        outcome = _solve_satisficing(session, clock, options, emit)
    outcome.stats = stats
    return _checked(task, outcome)


def _arguments(options: SolverOptions) -> list[str]:
    args = [f"--seed={options.seed}"]
    if options.threads > 1:
        args.append(f"--parallel-mode={options.threads}")
    return [*args, *options.clingo_args]


def _emitter(on_event: EventCallback | None, clock: _Clock) -> Callable[[str, int, int | None], None]:
    def emit(kind: str, horizon: int, cost: int | None) -> None:
        if on_event is not None:
            on_event(SolverEvent(kind, horizon, cost, clock.elapsed()))
        log.debug("%s: horizon %d, cost %s, %.2fs", kind, horizon, cost, clock.elapsed())
    return emit


def _unreachable_reason(base: BaseFacts) -> str:
    literal = base.unreachable_goals[0]
    if literal.positive:
        return (f"goal atom {literal.atom} is unreachable even when deletes are ignored "
                f"(delete relaxation)")
    return (f"goal literal {literal} cannot hold: {literal.atom} is true initially and no "
            f"reachable action deletes it")


# -- mode O ---------------------------------------------------------------------


def _step_limit(cost_bound: int, costs: tuple[int, ...]) -> int | None:
    """Most steps a plan of cost < ``cost_bound`` can have; None if unbounded."""
    if any(c < 0 for c in costs):
        return None
    if cost_bound <= 0:
        return 0
    if any(c == 0 for c in costs):
        return None
    c_min = min(costs, default=1)
    return (cost_bound - 1) // c_min


def _solve_optimal(session: HorizonSession, base: BaseFacts, clock: _Clock,
                   options: SolverOptions, emit) -> SolveOutcome:
    best: Model | None = None
    improved_at = 0
    c_min = min(base.action_costs, default=1)
    # All actions cost the same c > 0: the first model at the first horizon h with
    # a plan is optimal (no plan has fewer than h steps), so skip the optimization.
    uniform = c_min > 0 and c_min == max(base.action_costs, default=1)
    while True:
        h = session.horizon
        emit("horizon", h, None if best is None else best.cost)
        bound = None if best is None else best.cost - 1
        shot = session.solve(optimize=not uniform, bound=bound, time_limit=clock.remaining())
        if uniform and shot.model is not None and shot.status is not ShotStatus.INTERRUPTED:
            emit("plan", h, shot.model.cost)
            return SolveOutcome(
                Status.SOLVED_OPTIMALLY, shot.model.plan, shot.model.cost, optimal=True,
                proof=f"optimal: no plan within {h - 1} steps and every action costs {c_min}"
                      if h > 0 else "optimal: the goal holds initially")
        if shot.model is not None and (best is None or shot.model.cost < best.cost):
            best, improved_at = shot.model, h
            emit("plan", h, best.cost)
        if shot.status is ShotStatus.INTERRUPTED:
            return _interrupted(best, h, "O")
        # Horizon h is exhausted: no plan with cost < best.cost (or none) within h steps.
        if best is not None:
            limit = _step_limit(best.cost, base.action_costs)
            if limit is not None and h >= limit:
                return SolveOutcome(
                    Status.SOLVED_OPTIMALLY, best.plan, best.cost, optimal=True,
                    proof=f"optimal: no plan with cost < {best.cost} within {limit} steps "
                          f"(c_min={c_min})")
            if limit is None and h - improved_at >= options.zero_cost_slack:
                return _bounded(best, h, "zero-cost actions: no global proof")
        if h >= options.max_horizon:
            if best is None:
                return SolveOutcome(Status.TIMEOUT, reason=f"no plan up to horizon {h}")
            return _bounded(best, h, f"stopped at max_horizon {h}")
        if clock.expired():
            return _interrupted(best, h, "O")
        session.extend_to(h + 1)


def _bounded(best: Model, horizon: int, why: str) -> SolveOutcome:
    return SolveOutcome(Status.SOLVED, best.plan, best.cost, optimal=False,
                        proof=f"minimal cost among plans of at most {horizon} steps ({why})")


def _interrupted(best: Model | None, horizon: int, mode: str) -> SolveOutcome:
    if best is None:
        return SolveOutcome(Status.TIMEOUT,
                            reason=f"time limit reached at horizon {horizon} (mode {mode})")
    return SolveOutcome(Status.SOLVED, best.plan, best.cost, optimal=False,
                        proof=f"time limit reached at horizon {horizon}: best plan so far, "
                              f"optimality not proven")


# -- mode S ---------------------------------------------------------------------


def _solve_satisficing(session: HorizonSession, clock: _Clock, options: SolverOptions,
                       emit) -> SolveOutcome:
    while True:
        h = session.horizon
        emit("horizon", h, None)
        shot = session.solve(optimize=False, time_limit=clock.remaining())
        if shot.status is ShotStatus.INTERRUPTED and shot.model is None:
            return _interrupted(None, h, "S")
        if shot.model is not None:
            break
        if h >= options.max_horizon:
            return SolveOutcome(Status.TIMEOUT, reason=f"no plan up to horizon {h}")
        if clock.expired():
            return _interrupted(None, h, "S")
        session.extend_to(h + 1)
    best = shot.model
    emit("plan", h, best.cost)
    proof = f"first makespan with a plan: {h} parallel steps"
    remaining = clock.remaining()
    budget = options.s_improve_budget if remaining is None else min(remaining, options.s_improve_budget)
    if budget > 0 and best.cost > 0:
        better = session.solve(optimize=True, bound=best.cost - 1, time_limit=budget)
        if better.model is not None and better.model.cost < best.cost:
            best = better.model
            emit("plan", h, best.cost)
        if better.status in (ShotStatus.UNSAT, ShotStatus.OPTIMAL):
            proof += f"; cost minimal among plans of makespan {h}"
    return SolveOutcome(Status.SOLVED, best.plan, best.cost, optimal=False, proof=proof)


# -- checking -------------------------------------------------------------------


def _checked(task: Task, outcome: SolveOutcome) -> SolveOutcome:
    """Validate the outcome's plan with the simulator; an invalid plan is a bug."""
    if not outcome.status.has_plan:
        return outcome
    report = validate_plan(task, outcome.plan)
    if not report.valid or report.cost != outcome.cost:
        why = report.message if not report.valid else (
            f"simulated cost {report.cost} differs from the solver's {outcome.cost}")
        log.error("internal error: solver plan rejected: %s", why)
        return SolveOutcome(Status.ERROR, reason=f"internal error: the solver's plan is "
                                                 f"invalid: {why}", stats=outcome.stats)
    return outcome
