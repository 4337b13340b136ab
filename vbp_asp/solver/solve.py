"""The solver driver: one task, one mode letter, clingo with a growing horizon.

``solve(task, "O")`` returns a plan of minimal cost with a proof that holds for
non-unit costs (:mod:`vbp_asp.solver.optimal`); ``solve(task, "S")`` a good
plan fast (:mod:`vbp_asp.solver.satisficing`). Both compile the task
(:mod:`vbp_asp.asp.compiler`), load the mode's encodings into one multi-shot
clingo Control (:mod:`vbp_asp.asp.session`) and ground ``base`` once.

Before any horizon, grounding ``base`` computes delete-relaxed reachability: a
goal atom that is not even relaxed-reachable (or a false goal on a static
predicate) proves the task ``unsolvable``. No plan up to ``max_horizon`` is a
``timeout`` with reason "no plan up to horizon H", never ``unsolvable``. Every
plan is checked by the independent simulator (:mod:`vbp_asp.task.validate`) before
it is returned; a plan that fails the check is an internal ``error``.

Example::

    outcome = solve(task, "O", options=SolverOptions(timeout=10))
    outcome.status, outcome.cost, outcome.proof
"""

from __future__ import annotations

from dataclasses import replace

from clingo import Symbol

from vbp_asp.asp.compiler import CompiledTask, compile_task
from vbp_asp.asp.encodings import encoding_files
from vbp_asp.asp.grounding import mutex_facts
from vbp_asp.asp.session import HorizonSession, SolveStats
from vbp_asp.errors import OptionError
from vbp_asp.search.alternatives import optimal_actions
from vbp_asp.search.fewest_objects import fewest_objects
from vbp_asp.search.lmcut import lmcut_of
from vbp_asp.search.problem import SearchProblem
from vbp_asp.search.prover import StateSpaceProver
from vbp_asp.solver.optimal import solve_optimal
from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.outcome import SolveOutcome, Status
from vbp_asp.solver.progress import Clock, EventCallback, SolverEvent, emitter, log
from vbp_asp.solver.satisficing import settled_small, solve_satisficing
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.model import GroundAction, Literal, Pins, Task
from vbp_asp.task.validate import validate_plan

__all__ = ["SolverEvent", "SolverOptions", "solve"]


def solve(task: Task, mode: str, *, pins: Pins | None = None,
          options: SolverOptions = SolverOptions(),
          on_event: EventCallback | None = None) -> SolveOutcome:
    """Plan ``task`` (restricted by ``pins``) in mode ``"O"`` or ``"S"``."""
    letter = mode.strip().upper()
    if letter not in ("O", "S"):
        raise OptionError(f"solver mode must be 'S' or 'O' (got '{mode}')")
    clock = Clock(options.timeout)
    stats = SolveStats()
    compiled = compile_task(task, pins)
    if compiled.false_static_goals:
        literal = compiled.false_static_goals[0]
        return SolveOutcome(Status.UNSOLVABLE, stats=stats,
                            reason=f"goal literal {literal} is false initially and its "
                                   f"predicate is static (no action changes it)")
    session = HorizonSession(compiled, encoding_files(letter), _arguments(options), stats)
    ground = session.ground_base()
    unreachable = session.unreachable_goals(task.goal)
    if unreachable:
        return SolveOutcome(Status.UNSOLVABLE, stats=stats,
                            reason=_unreachable_reason(unreachable[0]))
    emit = emitter(on_event, clock)
    # The verified mutexes are redundant constraints for clingo's search; a task
    # that the state-space search settles at once does not need them (their
    # synthesis is ~0.05 s per kitchen view), so they are computed on demand.
    known: list[list[Symbol]] = []

    def mutexes() -> list[Symbol]:
        if not known:
            known.append(mutex_facts(task, ground))
        return known[0]

    problem = SearchProblem.of(ground)  # the state-space search's view of the task
    settled = False  # mode S: the state-space search gave the plan (a minimal one)
    if letter == "O":
        bound = lmcut_of(ground)
        if bound.value is None:
            return SolveOutcome(Status.UNSOLVABLE, stats=stats,
                                reason="the goal is unreachable even when deletes are "
                                       "ignored (delete relaxation)")
        prover = StateSpaceProver(problem.with_landmarks(bound.cuts, bound.costs),
                                  options.o_state_limit, clock.deadline)
        if prover.poll() is None:
            session.add_facts(mutexes())

        def open_session(kind: str, extra: tuple[str, ...] = ()) -> tuple[HorizonSession, GroundTask]:
            return _side_session(compiled, mutexes(), kind, options, stats, extra)
        outcome = solve_optimal(task, session, ground, bound, clock, options, emit,
                                open_session, prover)
    else:
        small = None if options.o_state_limit <= 0 else settled_small(
            session, ground, problem, clock, options.max_horizon, emit)
        settled = small is not None
        if small is None:
            session.add_facts(mutexes())
            outcome = solve_satisficing(task, session, clock, options.max_horizon,
                                        options.s_improve_budget, emit, (ground, problem))
        else:
            outcome = small
    outcome.stats = stats
    if options.refined_later and outcome.status.has_plan and (outcome.optimal or settled):
        outcome = _fewest_objects(session, ground, problem, outcome)
    if options.pin_alternatives and outcome.status.has_plan and (outcome.optimal or settled):
        outcome.alternatives = _alternatives(ground, problem, outcome)
    return _checked(task, outcome)


def _fewest_objects(session: HorizonSession, ground: GroundTask, problem: SearchProblem,
                    outcome: SolveOutcome) -> SolveOutcome:
    """The outcome with the minimal-cost plan that mentions the fewest objects
    (:func:`vbp_asp.search.fewest_objects.fewest_objects`)."""
    assert outcome.cost is not None
    index = {action: i for i, action in enumerate(ground.actions)}
    plan = [index.get(step) for step in outcome.plan]
    if None in plan:
        return outcome  # not a sequence of this session's candidates: nothing to compare
    chosen = fewest_objects(ground, problem, outcome.cost, [i for i in plan if i is not None])
    if chosen is None:
        return outcome
    model = session.plan_model(chosen)
    return replace(outcome, plan=model.plan)


#: States :func:`_alternatives` may look at (it keeps every edge: ~100 bytes each).
ALTERNATIVE_STATES = 20_000


def _alternatives(ground: GroundTask, problem: SearchProblem,
                  outcome: SolveOutcome) -> tuple[GroundAction, ...]:
    """The steps of every other minimal-cost plan that the plan (of minimal
    cost) does not have."""
    assert outcome.cost is not None
    if not problem.searchable:
        return ()
    found = optimal_actions(problem, outcome.cost, ALTERNATIVE_STATES)
    if found is None:
        return ()
    steps = {ground.actions[index] for index in found} - set(outcome.plan)
    return tuple(sorted(steps, key=str))


def _side_session(compiled: CompiledTask, mutexes: list[Symbol], kind: str,
                  options: SolverOptions, stats: SolveStats,
                  extra: tuple[str, ...] = ()) -> tuple[HorizonSession, GroundTask]:
    """Another Control on the same task (mode O's probe, zero-cost prover and
    second portfolio member), its base grounded; it counts into ``stats`` (time
    and shots). ``extra`` clingo arguments come before the caller's own."""
    session = HorizonSession(compiled, encoding_files(kind), [*extra, *_arguments(options)],
                             stats, size_stats=False)
    ground = session.ground_base()
    session.add_facts(mutexes)
    return session, ground


def _arguments(options: SolverOptions) -> list[str]:
    args = [f"--seed={options.seed}"]
    if options.threads > 1:
        args.append(f"--parallel-mode={options.threads}")
    return [*args, *options.clingo_args]


def _unreachable_reason(literal: Literal) -> str:
    if literal.positive:
        return (f"goal atom {literal.atom} is unreachable even when deletes are ignored "
                f"(delete relaxation)")
    return (f"goal literal {literal} cannot hold: {literal.atom} is true initially and no "
            f"reachable action deletes it")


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
