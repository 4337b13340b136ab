"""View-based planning: the chain over the views, one-shot or recovering.

For each view n (a growing set of predicates P^n) the task is restricted to
what MODIFY offered and FILTERed to P^n (:func:`vbp_asp.vbp.program.view_program`),
the solver plans it in the view's mode with MODIFY's partial groundings as
pins, and MODIFY turns the plan into the offer for view n+1. The last view
keeps every predicate, so its plan is a plan of the task; it is validated on
the full task before it is returned. View 1 is a relaxation of the task, so a
proof of unsolvability there holds for the task.

``strict`` is Algorithm 1: each view commits to one plan, MODIFY pins it, and a
later view without a plan ends the run as ``failed``.

``recover`` (the default) goes back instead. When view k finds no plan under
MODIFY's restriction, view k-1 is solved again with a *nogood*: the set of its
ground actions that the failed plan had pinned (its steps, and the union of
its other plans where MODIFY pins unions). Every plan of view k-1 must now use
an action outside that set (``encodings/nogoods.lp``; the state-space searches
get it as an extra goal fluent, :meth:`vbp_asp.search.problem.SearchProblem.with_nogoods`).
A plan inside the set would give view k the same pins or fewer, and a view
whose task only lost actions has no plan either; so where view k's failure was
a proof (``unsolvable`` under the pins), the nogood loses no plan, and it is
widened to every action that keeps view k refuted (:mod:`vbp_asp.vbp.learning`). (View 1
without a plan left is no proof even then: its plans are searched among the
relevant actions only, and a plan of the task may pass through actions view 1
finds irrelevant, as visitall's moves to cells off the goal.) When view k-1
runs out of plans it gets a nogood in view k-2, and so on. After
``backtracks`` backtracks (a count of work, not seconds), or when view 1 has
no plan left, the full task is solved without MODIFY's restriction in the last
view's mode; a run is ``failed`` only when that finds no plan either.

A view's cost is blind to what later views add, so where two devices,
containers or routes tie, its plan is a coin toss. What MODIFY pins
(``PlanOptions.pins``):

- ``union`` (the recovering chain's default): the plan's steps and the actions
  of the view's other plans within the plan's cost (clingo's union of plans,
  :func:`vbp_asp.solver.finish._alternatives`), so the next view chooses, and
  the last one, which sees every detail, decides (the grill_toasts variant:
  8 of 8 goals at lama-first's cost or below, against 1 of 8 with ``plan``).
- ``plan``: the plan's steps only (Algorithm 1; the strict chain's default).
- ``both``: the ``plan`` chain first; then, if some view's union offered more
  than its plan, the chain again from that view with the unions pinned, and
  the cheaper complete plan kept: never dearer than ``plan``, about twice its
  time where views tie (the kitchen's median 0.92 s against 0.42 s).

After the first complete plan the chain may also refine ``alternatives``
more plans of view 1 (each with a nogood on the ones before), each tying with
the first and cheaper than the best complete plan; the cheapest is kept (off
by default: on the kitchen catalog it finds nothing cheaper than the unions).
A later view in mode S is solved over its object focus first, and over the
whole view where that finds no plan (:mod:`vbp_asp.vbp.focus`).

With every view in mode O (and the recovering chain) the optimum is the
task's: the chain runs in mode S for a first plan, which
:mod:`vbp_asp.vbp.optimum` then proves optimal or improves on, through the
views again (``solved-optimally`` only where that proof completes). The
strict chain in mode O is Algorithm 1 with each view optimal, as in the paper.

Every view solved is recorded (``PlanResult.attempts``): its alternative, its
nogoods, whether pinned unions made its offer (``widened``), the proof's bound.
"""

from __future__ import annotations

import time
from dataclasses import replace

from vbp_asp.solver.outcome import SolveOutcome, Status, Stop
from vbp_asp.solver.progress import EventCallback
from vbp_asp.task.model import GroundAction, Task
from vbp_asp.task.proofs import analyse_goal
from vbp_asp.vbp.learning import Culprit, culprit_view, learned_nogood
from vbp_asp.vbp.modify import ActionOffer, initial_offer, modify
from vbp_asp.vbp.optimum import prove_optimum
from vbp_asp.vbp.options import PlanOptions, expand_modes
from vbp_asp.vbp.program import ViewProgram
from vbp_asp.vbp.result import PlanResult, ViewResult
from vbp_asp.vbp.run import (ChainRun, PlanCallback, ProgramCallback, ViewCallback,
                             final_result)
from vbp_asp.vbp.views import View, ViewSpec, single_view

#: The proof of the task's optimum ends at this share of the time limit: the
#: incumbent is reported in time even where a grounding overruns the deadline.
PROOF_SHARE = 0.9


def plan_task(task: Task, views: ViewSpec | None = None,
              options: PlanOptions = PlanOptions(), on_view: ViewCallback | None = None,
              on_program: ProgramCallback | None = None,
              on_plan: PlanCallback | None = None,
              on_event: EventCallback | None = None) -> PlanResult:
    """Plan ``task`` view by view (module docstring); statuses are values, never
    exceptions. ``on_view`` gets each view's record as soon as it is solved (the
    abstract plan is ready first), ``on_program`` each view's program with it,
    ``on_plan`` each complete plan cheaper than the ones before, ``on_event``
    the solver's progress within a view (:class:`~vbp_asp.solver.progress.SolverEvent`)."""
    started = time.monotonic()
    spec = views if views is not None else single_view(task)
    modes = expand_modes(options.modes, len(spec.views))
    deadline = None if options.timeout is None else started + options.timeout
    # Every view O, recovering: the task's optimum, from an incumbent of mode S.
    proves = len(spec.views) > 1 and set(modes) == {"O"} and options.chain == "recover"
    run = ChainRun(task, spec, "S" * len(modes) if proves else modes, options, deadline,
                   on_view, on_program, on_plan, started, [], on_event)
    result = _chain(run)
    if proves and result.status is Status.SOLVED and not run.out_of_time():
        result = _proved(run, result)
    return result


def _chain(run: ChainRun) -> PlanResult:
    """The chain over the views (module docstring), up to its best complete plan."""
    task, options, views = run.task, run.options, run.spec.views
    offers: list[ActionOffer] = [initial_offer(task)] * len(views)
    nogoods: list[list[frozenset[GroundAction]]] = [[] for _ in views]
    chain: list[ViewResult] = []  # the records of the views solved in the current chain
    programs: list[ViewProgram] = []  # their programs
    handed: list[tuple[GroundAction, ...]] = []  # what each of them handed to MODIFY
    best: PlanResult | None = None
    chain0_cost = 0
    extra = options.alternatives if len(views) > 1 and options.chain == "recover" else 0
    run.wide = options.pinned == "union"
    k = 0
    while True:
        program, record = run.solve_view(views[k], offers[k], tuple(nogoods[k]), chain[:k])
        outcome = record.outcome
        chain[k:], programs[k:], handed[k:] = [record], [program], [_handed(run, outcome)]
        if k == 0 and best is None and outcome.cost is not None:
            chain0_cost = outcome.cost  # view 1's cost in the first complete chain
        if outcome.status.has_plan and k + 1 < len(views):
            if k == 0 and best is not None and not _worth_refining(outcome, best, chain0_cost):
                return run.kept(best)
            offers[k + 1] = modify(task, offers[k], program.filtered, handed[k])
            nogoods[k + 1] = []
            k += 1
            continue
        if outcome.status.has_plan:
            found = final_result(run, outcome, chain)
            if found.status is not Status.ERROR:
                run.announce(found)
            best = found if found.status is Status.ERROR else _better(best, found)
            if found.status is Status.ERROR or run.out_of_time():
                return run.kept(best)
            widen = _widen_from(run, chain)
            if widen is not None:
                run.wide = True
                handed[widen] = _handed(run, chain[widen].outcome)
                offers[widen + 1] = modify(task, offers[widen], programs[widen].filtered,
                                           handed[widen])
                nogoods[widen + 1] = []
                k = widen + 1
                continue
            if extra <= 0:
                return run.kept(best)
            extra -= 1
            nogoods[0].append(frozenset(handed[0]))
            k = 0
            continue
        # View k has no plan.
        if best is not None:
            if k == 0 or run.wide or run.backtracks >= options.backtracks or run.out_of_time():
                return run.kept(best)
        elif options.chain == "strict" or (k == 0 and not nogoods[0]) \
                or outcome.status is Status.ERROR or _time_up(run, outcome):
            return _no_plan(run, views[k], outcome, chain)
        elif k == 0 or run.backtracks >= options.backtracks:
            return _unrestricted(run, views[k], outcome, chain)
        culprit = culprit_view(task, views[k], run.modes[k], offers[:k]) \
            if outcome.status is Status.UNSOLVABLE else Culprit(k - 1)
        j = culprit.index
        if j < 0 and best is not None:
            return run.kept(best)  # cannot be: a plan exists; the quick proof is not trusted
        if j < 0:
            return run.result(Status.UNSOLVABLE, chain, reason=(
                f"view {k + 1} without MODIFY's restriction (a relaxation of the task): "
                f"{culprit.reason}"))
        run.backtracks += 1
        widest, later = culprit.program, culprit.ground
        nogoods[j].append(learned_nogood(task, offers[j], programs[j], handed[j], widest, later)
                          if widest is not None and later is not None else frozenset(handed[j]))
        k = j


def _proved(run: ChainRun, result: PlanResult) -> PlanResult:
    """The chain's result after the proof of the task's optimum: proven, cheaper,
    or as it was with the reason why the proof did not complete."""
    assert result.cost is not None
    before = len(run.attempts)
    timeout = run.options.timeout
    deadline = None if timeout is None else run.started + PROOF_SHARE * timeout
    proof = prove_optimum(run.task, run.spec, result.cost, run.options.solver, deadline,
                          lambda record: run._report(record, None), run.on_event)
    if proof.plan:
        result = final_result(run, SolveOutcome(Status.SOLVED, plan=proof.plan, cost=proof.cost),
                        run.attempts[before:])
        if result.status is Status.ERROR:
            return result
        run.announce(result)
    status = Status.SOLVED_OPTIMALLY if proof.proven else Status.SOLVED
    reason = "; ".join(part for part in (result.reason, proof.reason) if part)
    return replace(run.kept(result), status=status, reason=reason)


def _handed(run: ChainRun, outcome: SolveOutcome) -> tuple[GroundAction, ...]:
    """What a view hands to MODIFY (and what a nogood on it forbids): its plan's
    steps, and once the chain is wide the union of its other plans."""
    return (*outcome.plan, *outcome.alternatives) if run.wide else outcome.plan


def _widen_from(run: ChainRun, chain: list[ViewResult]) -> int | None:
    """With pins "both", after the first complete plan: the first view whose union
    of plans offered more than its plan, refined again with the unions pinned."""
    if run.wide or not run.unions:
        return None
    return next((i for i, record in enumerate(chain[:-1]) if record.outcome.alternatives),
                None)


def _worth_refining(outcome: SolveOutcome, best: PlanResult, first: int) -> bool:
    """Whether an alternative plan of view 1 is refined: it ties with view 1's plan
    of the first complete chain and costs less than the best complete plan."""
    assert outcome.cost is not None
    return outcome.cost <= first and (best.cost is None or outcome.cost < best.cost)


def _time_up(run: ChainRun, outcome: SolveOutcome) -> bool:
    return run.out_of_time() or (outcome.status is Status.TIMEOUT
                                 and outcome.stopped is Stop.TIME_LIMIT)


def _better(best: PlanResult | None, found: PlanResult) -> PlanResult:
    """The cheaper of two complete results (the earlier one on a tie)."""
    if best is None or (found.cost is not None and best.cost is not None
                        and found.cost < best.cost):
        return found
    return best


def _unrestricted(run: ChainRun, view: View, outcome: SolveOutcome,
                  chain: list[ViewResult]) -> PlanResult:
    """The chain is spent: the full task without MODIFY's restriction."""
    why = (f"view {view.index} found no plan under MODIFY's restriction ({outcome.reason}) "
           f"after {run.backtracks} backtracks")
    record = run.solve_unrestricted()
    full = record.outcome
    if full.status.has_plan:
        found = final_result(run, full, [record])
        if found.status is not Status.ERROR:
            run.announce(found)
        return replace(found, reason=f"{why}; plan of the full task without MODIFY's "
                                     f"restriction" + (f" ({full.proof})" if full.proof else ""))
    if full.status is Status.UNSOLVABLE:
        return run.result(Status.UNSOLVABLE, [*chain, record], reason=f"full task: {full.reason}")
    return run.result(Status.TIMEOUT if full.status is Status.TIMEOUT else Status.FAILED,
                      [*chain, record], stopped=full.stopped,
                      reason=f"{why}; the full task without MODIFY's restriction: "
                             f"{full.status} ({full.reason})")


def _no_plan(run: ChainRun, view: View, outcome: SolveOutcome,
             chain: list[ViewResult]) -> PlanResult:
    """Map a view without a plan to the run's status (SPEC §5).

    Only view 1 (a relaxation) or the full task can prove unsolvability; when a
    later view has no plan, the full task is analysed once more before the run
    is reported ``failed``.
    """
    status, reason = outcome.status, outcome.reason
    count = len(run.spec.views)
    if status is Status.UNSOLVABLE and view.index > 1:
        proof = analyse_goal(run.task)
        if proof is not None:
            reason = f"full task: {proof.reason}"
        else:
            status = Status.FAILED
            reason = (f"view {view.index} of {count} found no plan under MODIFY's "
                      f"restriction ({outcome.reason}); this is not a proof of unsolvability")
    elif status is Status.TIMEOUT and view.index > 1 and outcome.stopped is Stop.HORIZON_CAP:
        reason = f"view {view.index}: {outcome.reason}"
    stopped = outcome.stopped if status is Status.TIMEOUT else None
    return run.result(status, chain, reason=reason, stopped=stopped)
