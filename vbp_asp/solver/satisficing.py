"""Mode S: a good plan fast, no optimality claim (:func:`solve_s`).

Which engine runs first: on a task whose state space is small (a view 1, a
pinned last view: a few hundred reachable states) the state-space search
(:func:`vbp_asp.search.astar.astar`, :func:`settled_small`) runs first and
settles it, with the cheapest plan or a proof that none exists, in a few
hundredths of a second. When it runs out of its state budget, clingo takes
over (:func:`solve_satisficing`):

The encoding is relaxed exists-step (``exists_step.lp``): the actions of a step
run in a fixed order and may use each other's effects, so plans need few steps.
The driver grows the horizon until the first one with a plan (without
optimization); when refuting a horizon takes more than a slice of conflicts,
larger horizons are tried alongside, and rounds alternate between clasp's
own decisions and goal-directed ones (:func:`_first_plan`). It then shortens that plan
by greedy action elimination (:mod:`vbp_asp.task.elimination`) and minimizes cost
at that horizon under the bound ``cost < current``, then at the next horizons,
for at most ``improve_conflicts`` conflicts, scaled down to the conflicts the
first plan took and its length (:data:`IMPROVE_PER_STEP`), or until two
horizons in a row bring nothing. Last, the search engine comes back: weighted A* looks for a
cheaper plan over the actions on the objects of the plan and the goal within a
budget of evaluated states (:mod:`vbp_asp.search.improve`), which clingo's
horizons reach too late (kitchen 0+3, view 2: 18 -> 16).

Where the first-plan search over the whole goal stalls (AGENDA_AFTER
conflicts without a plan), the goal agenda (:mod:`vbp_asp.solver.agenda`)
reaches the goal a literal at a time, each chunk a short plan of clingo's, and
its plan is improved as any first plan is (generated blocksworld of 25-40 blocks:
4 of 6 solved through it within 30 s, in 8-29 s).

Every budget that decides which plan comes out is counted in work (clasp's
conflicts, evaluated states), so a slow or loaded machine gets the same plan;
only the caller's time limit is in seconds.

Exists-step rather than forall-step (any order of a step's actions valid,
interference forbidden per fluent): on the kitchen views exists-step needs
2-4x fewer steps (e.g. 2 instead of 6 for goal 2+5, view 2) and finds the
first plan 3-10x faster; on the IPC regression set it is as fast or faster.
"""

from __future__ import annotations

from collections.abc import Callable

from vbp_asp.asp.session import HorizonSession
from vbp_asp.asp.shots import Model, ShotStatus
from vbp_asp.search.astar import astar
from vbp_asp.search.improve import improve, restricted_actions
from vbp_asp.search.problem import (
    SearchProblem,
    SearchStatus,
    unsolvable_reason,
)
from vbp_asp.solver.agenda import agenda_plan
from vbp_asp.solver.outcome import SolveOutcome, Status, Stop, Verdict, capped, timed_out
from vbp_asp.solver.prepare import Prepared, small_task_budget
from vbp_asp.solver.progress import Clock, Emit
from vbp_asp.task.elimination import eliminate_actions
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.model import Nogoods, Task, escapes

#: A plan along the goal agenda, or None (:func:`vbp_asp.solver.agenda.agenda_plan`).
Agenda = Callable[[], "Model | None"]

#: Conflicts per horizon in the first round (about 0.25 s of clasp on the
#: kitchen's views); growth per round; share of the i-th open horizon
#: (GAMMA**i); most horizons open at once (5: IPC miconic-101 needs horizon 32,
#: the fifth, where 3 leave it unsolved in 30 s).
FIRST_SLICE = 2_500
SLICE_GROWTH = 1.5
GAMMA = 0.6
MAX_OPEN = 5
#: Conflicts of the first-plan search after which the goal agenda is tried (once);
#: the kitchen's views settle in fewer, and on a program of 400 000 rules (generated
#: blocksworld-25) these are already 5-8 s of clasp.
AGENDA_AFTER = 2_000
#: Cost improvement stops after this many exhausted horizons without a cheaper plan.
STALE_HORIZONS = 2
#: Improvement conflicts: the most of IMPROVE_FACTOR x the conflicts to the first
#: plan, IMPROVE_PER_STEP per step of that plan and IMPROVE_MIN, at most the
#: caller's budget. Long plans have room to improve: IPC elevators-8 gets 76
#: (lama-first 82) from 100 conflicts per step, 121 from a flat 500.
IMPROVE_FACTOR = 1.0
IMPROVE_MIN = 500
IMPROVE_PER_STEP = 100


def solve_s(prepared: Prepared) -> Verdict:
    """Mode S on a prepared task: the state-space search on a small task, else
    clingo (the module docstring). ``state_limit`` 0 turns the search off."""
    options = prepared.options
    small = None if options.state_limit <= 0 else settled_small(
        prepared.session, prepared.ground, prepared.problem, prepared.clock,
        options.max_horizon, prepared.emit)
    if small is not None:
        return Verdict(small, minimal=True)
    prepared.session.add_mutexes()
    outcome = solve_satisficing(prepared.task, prepared.session, prepared.clock,
                                options.max_horizon, options.s_improve_conflicts, prepared.emit,
                                (prepared.ground, prepared.problem), prepared.compiled.nogoods,
                                lambda: agenda_plan(prepared), options.s_first_conflicts)
    return Verdict(outcome, minimal=False)


def settled_small(session: HorizonSession, ground: GroundTask, problem: SearchProblem,
                  clock: Clock, max_horizon: int, emit: Emit) -> SolveOutcome | None:
    """The outcome of a small task settled by state-space search, or None.

    A view 1 of a few actions or a pinned last view often has only hundreds of
    reachable states; :func:`vbp_asp.search.astar.astar` then finds a
    minimal-cost plan (or proves that none exists) faster than the first
    exists-step horizon is solved (the plan is taken as it is,
    :meth:`HorizonSession.plan_model`). Mode S claims no
    optimality even so (``optimal`` stays False), but the plan it returns is
    the cheapest there is, which also spares later views the dearer
    refinements a merely good plan can lock them into.
    """
    if not problem.searchable:
        return None
    found = astar(problem, small_task_budget(problem),
                  clock.deadline)
    if found.status is SearchStatus.UNSOLVABLE:
        return SolveOutcome(Status.UNSOLVABLE, reason=unsolvable_reason(found))
    if found.status is not SearchStatus.OPTIMAL or found.cost is None \
            or len(found.plan) > max_horizon:
        return None
    model = session.plan_model(found.plan)
    emit("plan", len(found.plan), model.cost, model.plan)
    session.stats.searched_states = found.states
    return SolveOutcome(Status.SOLVED, model.plan, model.cost, optimal=False,
                        proof=f"cheapest plan of the state-space search ({found.states} "
                              f"states); mode S claims no optimality")


def solve_satisficing(task: Task, session: HorizonSession, clock: Clock, max_horizon: int,
                      improve_conflicts: int, emit: Emit,
                      searched: tuple[GroundTask, SearchProblem] | None = None,
                      nogoods: Nogoods = (), agenda: Agenda | None = None,
                      first_conflicts: int = 0) -> SolveOutcome:
    """Mode S on a session whose ``base`` is grounded (see the module docstring);
    with ``searched`` (the session's ground task and its search form) the plan
    is finally improved on the object-restricted task
    (:mod:`vbp_asp.search.improve`); every plan escapes the ``nogoods`` the
    session's program holds; ``agenda`` gives a plan along the goal agenda
    (:mod:`vbp_asp.solver.agenda`) once the first plan takes AGENDA_AFTER conflicts;
    with ``first_conflicts`` the search gives up after that many without a plan."""
    first = _first_plan(session, clock, max_horizon, emit, agenda, first_conflicts)
    if isinstance(first, SolveOutcome):
        return first
    if first[0] is None:  # the goal agenda's plan: no horizon holds it
        best = polished(task, first[1], nogoods)
        emit("plan", len(best.plan), best.cost, best.plan)
        origin = "first plan along the goal agenda (the whole goal stalled)"
        return _improved(task, searched, best, clock, nogoods, improve_conflicts, emit,
                         origin, origin)
    # Quick tasks get a quick improvement: the budget scales with the first plan's work.
    h, model, spent = first
    session.decide_goal_directed(False)  # improving: VSIDS (goal-directed: dearer plans)
    left = min(improve_conflicts, max(IMPROVE_MIN, int(IMPROVE_FACTOR * spent),
                                      IMPROVE_PER_STEP * len(model.plan)))
    session.select(h)
    best = polished(task, model, nogoods)
    emit("plan", h, best.cost, best.plan)
    proof = f"first plan at horizon {h}"
    # Improve: minimize cost under "cost < best" at h, then at h+1, ... (larger
    # horizons hold more plans) until the budget is spent or STALE_HORIZONS
    # horizons in a row were exhausted without a cheaper plan.
    stale = 0
    while best.cost > 0 and h < max_horizon and stale < STALE_HORIZONS and left > 0:
        better = session.solve(optimize=True, bound=best.cost - 1,
                               time_limit=clock.remaining(), conflicts=left)
        left -= better.conflicts
        stale += 1
        if better.model is not None:
            improved = polished(task, better.model, nogoods)
            if improved.cost < best.cost:
                best = improved
                stale = 0
                emit("plan", h, best.cost, best.plan)
        if better.status is ShotStatus.INTERRUPTED:
            break
        proof = f"first plan at horizon {first[0]}; no cheaper plan within {h} steps"
        if not session.extend_to(h + 1, clock.deadline):
            break
        h += 1
    return _improved(task, searched, best, clock, nogoods, improve_conflicts, emit,
                     f"first plan at horizon {first[0]}", proof)


def _improved(task: Task, searched: tuple[GroundTask, SearchProblem] | None, best: Model,
              clock: Clock, nogoods: Nogoods, improve_conflicts: int, emit: Emit,
              origin: str, proof: str) -> SolveOutcome:
    """The outcome of ``best`` (``origin``: where it came from; ``proof``: what is
    known of it), improved on the object-restricted task where it can be."""
    if searched is not None and improve_conflicts > 0:
        restricted = _restricted_improvement(task, *searched, best, clock, nogoods)
        if restricted is not None:
            best = restricted
            emit("plan", len(best.plan), best.cost, best.plan)
            proof = (f"{origin}; improved by weighted A* on the "
                     f"actions over the plan's and the goal's objects")
    return SolveOutcome(Status.SOLVED, best.plan, best.cost, optimal=False, proof=proof)


#: Rounds of :func:`_restricted_improvement` (each on the objects of the last plan).
RESTRICTED_ROUNDS = 3


def _restricted_improvement(task: Task, ground: GroundTask, problem: SearchProblem,
                            best: Model, clock: Clock, nogoods: Nogoods) -> Model | None:
    """A cheaper plan found on the actions over the objects of ``best`` and the
    goal, repeated on the objects of each cheaper plan; None if none."""
    improved = None
    for _ in range(RESTRICTED_ROUNDS):
        allowed = restricted_actions(ground, best.plan)
        found = improve(problem, allowed, best.cost, clock.deadline)
        if found is None:
            break
        cost, indices = found
        best = polished(task, Model(tuple(ground.actions[i] for i in indices),
                                    (), cost), nogoods)
        improved = best
    return improved


def _first_plan(session: HorizonSession, clock: Clock, max_horizon: int, emit: Emit,
                agenda: Agenda | None = None,
                budget: int = 0) -> tuple[int | None, Model, int] | SolveOutcome:
    """The first model over a few open horizons, solved round-robin, with the
    conflicts it took. Where that takes AGENDA_AFTER conflicts, the ``agenda``
    is asked for a plan (once), and its plan is the first (horizon None).

    The whole-goal search does not go on for a cheaper plan than the agenda's:
    it had stalled, and on the 22 IPC and generated tasks where the agenda gives
    the first plan, as many conflicts again found a cheaper one once (generated
    miconic 20-10-1: 38 -> 32, which the object-restricted search also finds
    from 38) for up to 14 s (generated blocksworld 25-1: 22.5 -> 8.6 s).

    Horizons are refuted one by one while that is cheap. A horizon that does not
    finish within its slice of conflicts stays open and a larger one (+50%)
    joins; each round gives the i-th open horizon ``slice * GAMMA**i`` conflicts
    and then grows the slice, as in Rintanen's algorithm B. Refuting h refutes
    every smaller horizon (horizon h holds every plan of at most h steps).

    Each round that leaves a horizon open hands the decisions of the next
    round to the other of clasp's heuristic (VSIDS) and the goal-directed
    one (:mod:`vbp_asp.asp.goal_directed`), one Control with what both
    learned. Neither is best alone: goal-directed decisions settle IPC
    childsnack-12 in 1.6 s, where VSIDS finds no plan in 30 s, and lose
    visitall-14 and freecell-4, which VSIDS solves. On the 97 STRIPS IPC
    instances (30 s) VSIDS alone solves 90, taking turns 92. A task whose
    first rounds settle it runs as before.
    """
    spent = 0
    refuted = session.horizon - 1
    open_ = [session.horizon]
    slice_ = FIRST_SLICE
    goal_directed = False
    while True:
        for i, h in enumerate(open_):
            if h <= refuted:
                continue
            if not session.extend_to(h, clock.deadline):
                return timed_out(None, h, "S")
            emit("horizon", h, None)
            shot = session.solve(optimize=False, time_limit=clock.remaining(),
                                 conflicts=max(1, int(slice_ * GAMMA ** i)))
            spent += shot.conflicts
            if shot.model is not None:
                return h, shot.model, spent
            if budget and spent >= budget:
                return SolveOutcome(Status.TIMEOUT, stopped=Stop.WORK_BUDGET,
                                    reason=f"no plan within {spent} conflicts (mode S)")
            if agenda is not None and spent >= AGENDA_AFTER:
                planned, agenda = agenda(), None  # asked once
                if planned is not None:
                    emit("plan", len(planned.plan), planned.cost)
                    return None, planned, spent
            if clock.expired():
                return timed_out(None, h, "S")
            if shot.status is ShotStatus.UNSAT:
                refuted = max(refuted, h)
        if refuted >= max_horizon:
            return capped(refuted)
        still_open = [h for h in open_ if h > refuted]
        open_ = sorted({refuted + 1, *still_open})
        if still_open:
            top = open_[-1]
            if top < max_horizon and len(open_) < MAX_OPEN:
                open_.append(min(max_horizon, top + max(1, (top + 1) // 2)))
            slice_ *= SLICE_GROWTH
            goal_directed = not goal_directed
            session.decide_goal_directed(goal_directed)


def polished(task: Task, model: Model, nogoods: Nogoods = ()) -> Model:
    """The model's plan after greedy action elimination, unless that plan no
    longer escapes the nogoods (it would repeat a forbidden abstract plan)."""
    plan = eliminate_actions(task, model.plan)
    if len(plan) == len(model.plan) or not escapes(plan, nogoods):
        return model
    return Model(plan, (), task.plan_cost(plan))
