"""Preparation: one task made ready for one mode, or proven unsolvable on the way.

:func:`prepare` compiles the task (:mod:`vbp_asp.asp.compiler`), loads the
mode's encodings into one multi-shot clingo Control
(:mod:`vbp_asp.asp.session`), grounds ``base`` once and reads the ground task
back; it gives a :class:`Prepared` with everything a strategy needs.

The delete-relaxed analysis of the task runs here, once per call, cheapest
first:

1. with ``SolverOptions.goal_analysis`` the goal's proofs that need no
   grounding (:func:`vbp_asp.task.proofs.analyse_goal` without the relaxation:
   contradictory or static goal literals, goal atoms a verified invariant
   excludes together; before anything is compiled);
2. a goal literal on a static predicate that the initial state falsifies;
3. a goal literal outside the delete relaxation (read off the grounded
   ``base``, which is clingo's fixpoint of the relaxation: ``reach/1``, and the
   deletes of reachable actions), or kept goal atoms on the ground candidates
   (:func:`vbp_asp.task.kept.refutes_ground`);
4. mode O: LM-cut of the ground task (its bound and landmarks) is infinite;
5. a nogood holds every candidate action (no plan of candidates escapes it).

2 is part of 1 and is skipped after it on a task without pins. Any of them
makes the outcome ``unsolvable``; 1 and 3 with the goal literals they rest on
(``goal_proof``, which the explanation of an unsolvable goal shrinks to).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

from vbp_asp.asp.compiler import CompiledTask, compile_task
from vbp_asp.asp.encodings import encoding_files
from vbp_asp.asp.session import HorizonSession
from vbp_asp.asp.shots import SolveStats
from vbp_asp.search.lmcut import LmCut, lmcut_of
from vbp_asp.search.astar import astar
from vbp_asp.search.problem import SearchProblem, SearchStatus, budget
from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.outcome import SolveOutcome, Status
from vbp_asp.solver.progress import Clock, EventCallback, Emit, emitter
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.model import Literal, Nogoods, Pins, Task
from vbp_asp.task.kept import refutes_ground
from vbp_asp.task.proofs import UnsolvabilityProof, analyse_goal


class Prepared(NamedTuple):
    """A task ready for one mode's strategy.

    ``session`` holds the mode's encodings with ``base`` grounded, ``ground`` is
    its ground task and ``problem`` the state-space search's form of it
    (the session's ``mutexes`` are computed on first use); ``bound`` is mode O's LM-cut (finite;
    None in mode S); ``stats`` collects what every session of the call measures.
    """

    task: Task
    mode: str
    compiled: CompiledTask
    options: SolverOptions
    clock: Clock
    emit: Emit
    stats: SolveStats
    session: HorizonSession
    ground: GroundTask
    problem: SearchProblem
    bound: LmCut | None = None

    def side_session(self, kind: str,
                     extra: tuple[str, ...] = ()) -> tuple[HorizonSession, GroundTask]:
        """Another Control on the same task with the encodings of ``kind`` (mode O's
        probe ``"S"``, zero-cost relaxation ``"Z"``, second portfolio member
        ``"O"``), base grounded, mutexes added; it counts into ``stats`` (time
        and shots). ``extra`` clingo arguments come before the caller's own."""
        session = HorizonSession(self.compiled, encoding_files(kind, self.compiled.strips),
                                 [*extra, *arguments(self.options)], self.stats,
                                 size_stats=False, mutexes=self.session.mutexes)
        ground = session.ground_base()
        session.add_mutexes()
        return session, ground


def prepare(task: Task, mode: str, pins: Pins | None, nogoods: Nogoods, options: SolverOptions,
            clock: Clock, on_event: EventCallback | None) -> Prepared | SolveOutcome:
    """``task`` (restricted by ``pins``) ready for ``mode`` ("O" or "S"), or the
    ``unsolvable`` outcome of the delete-relaxed analysis (module docstring)."""
    analysed = options.goal_analysis and not pins
    if options.goal_analysis:
        proof = analyse_goal(task, relaxation=False)
        if proof is not None:
            return SolveOutcome(Status.UNSOLVABLE, reason=proof.reason, goal_proof=proof)
    compiled = compile_task(task, pins, nogoods)
    stats = SolveStats()
    if compiled.false_static_goals and not analysed:
        literal = compiled.false_static_goals[0]
        return SolveOutcome(Status.UNSOLVABLE, stats=stats,
                            reason=f"goal literal {literal} is false initially and its "
                                   f"predicate is static (no action changes it)")
    return _ready(task, mode, compiled, options, clock, on_event, stats, check=True)


def prepare_again(task: Task, compiled: CompiledTask, mode: str, options: SolverOptions,
                  clock: Clock, on_event: EventCallback | None) -> Prepared:
    """A task prepared before (``compiled``, its analysis passed) ready for another
    mode: a new Control and new statistics, the analysis not repeated."""
    outcome = _ready(task, mode, compiled, options, clock, on_event, SolveStats(), check=False)
    assert isinstance(outcome, Prepared)  # the analysis was passed: nothing refutes
    return outcome


def _ready(task: Task, mode: str, compiled: CompiledTask, options: SolverOptions,
           clock: Clock, on_event: EventCallback | None, stats: SolveStats,
           check: bool) -> Prepared | SolveOutcome:
    session = HorizonSession(compiled, encoding_files(mode, compiled.strips),
                             arguments(options), stats)
    ground = session.ground_base()
    if check:
        unreachable = session.unreachable_goals(task.goal)
        if unreachable:
            reason = _unreachable_reason(unreachable[0])
            return SolveOutcome(Status.UNSOLVABLE, stats=stats, reason=reason,
                                goal_proof=UnsolvabilityProof(reason, (unreachable[0],)))
        kept = refutes_ground(ground)
        if kept is not None:
            reason, atoms = kept
            literals = tuple(Literal(atom) for atom in atoms)
            return SolveOutcome(Status.UNSOLVABLE, stats=stats, reason=reason,
                                goal_proof=UnsolvabilityProof(reason, literals))
    if any(nogood.issuperset(ground.actions) for nogood in compiled.nogoods):
        return SolveOutcome(Status.UNSOLVABLE, stats=stats,
                            reason="every candidate action is in a nogood: no plan escapes it")
    bound = None
    if mode == "O" and not ground.strips:  # LM-cut reads unconditional effects only
        bound = LmCut(0, ())
    elif mode == "O":
        bound = lmcut_of(ground)
        if bound.value is None:
            return SolveOutcome(Status.UNSOLVABLE, stats=stats,
                                reason="the goal is unreachable even when deletes are "
                                       "ignored (delete relaxation)")
    problem = SearchProblem.of(ground).with_nogoods(
        [{i for i, action in enumerate(ground.actions) if action in nogood}
         for nogood in compiled.nogoods], len(ground.fluents))
    return Prepared(task, mode, compiled, options, clock, emitter(on_event, clock), stats,
                    session, ground, problem, bound)


#: What is off for a task outside STRIPS, and why (the command line says it once).
ADL_NOTE = ("conditional effects or derived predicates: LM-cut, the invariants, "
            "landmarks, the zero-cost relaxation and the heuristic plan improvement read "
            "STRIPS actions only, so they are off; clingo and the state-space search "
            "(with the goal-count bound alone) plan")


#: A small task's state space is searched up to this many states, fewer with many
#: candidate actions or ground rules (at most SMALL_TASK_WORK / ``per_state``): a
#: few hundredths of a second. Mode S does so before any horizon
#: (:func:`vbp_asp.solver.satisficing.settled_small`), and :func:`unrefuted_ground`
#: to show that a task has no plan.
SMALL_TASK_STATES = 5_000
SMALL_TASK_WORK = 150_000


def small_task_budget(problem: SearchProblem) -> int:
    """The state budget of a search on a small task (SMALL_TASK_STATES)."""
    return budget(SMALL_TASK_STATES, SMALL_TASK_WORK, problem.per_state)


def unrefuted_ground(task: Task, pins: Pins | None) -> GroundTask | str:
    """``task``'s ground task under ``pins`` (as :func:`base_session` grounds it),
    or the reason it has no plan where that is cheap to show: a false static
    goal, a goal literal outside the delete relaxation (as the grounding of
    ``base`` computes it), kept goal atoms (:mod:`vbp_asp.task.kept`), or an
    exhausted small state space. Costs one grounding of ``base`` and a search
    bounded in states (so machine speed does not change the answer); the
    recovering planner uses it to find which view's plan a failure goes back
    to, and what else that failure rules out."""
    compiled = compile_task(task, pins)
    if compiled.false_static_goals:
        literal = compiled.false_static_goals[0]
        return f"goal literal {literal} is false initially and its predicate is static"
    session, ground = base_session(compiled)
    unreachable = session.unreachable_goals(task.goal)
    if unreachable:
        return _unreachable_reason(unreachable[0])
    kept = refutes_ground(ground)
    if kept is not None:
        return kept[0]
    problem = SearchProblem.of(ground)
    if problem.searchable:
        found = astar(problem, small_task_budget(problem))
        if found.status is SearchStatus.UNSOLVABLE:
            return f"no reachable state satisfies the goal (all {found.states} states searched)"
    return ground


def base_session(compiled: CompiledTask,
                 args: Sequence[str] = ()) -> tuple[HorizonSession, GroundTask]:
    """A mode-S session on ``compiled`` with ``base`` grounded, and its ground task:
    for questions about a task that are not a solver call (its own statistics)."""
    session = HorizonSession(compiled, encoding_files("S", compiled.strips), list(args),
                             SolveStats(), size_stats=False)
    return session, session.ground_base()


def arguments(options: SolverOptions) -> list[str]:
    """clingo's arguments: the driver's own, then the caller's ``clingo_args``."""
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
