"""The full task's optimum through the views (hierarchical A*'s argument, in ASP).

FILTER makes every view a relaxation: a plan π of the task, seen in view n,
keeps the steps whose schema view n has (the others change none of its
predicates), and those steps form a plan of view n; its relevant part
(``relevance.lp``) is a plan of no higher cost. So, with an incumbent of cost
U (the chain's plan), every plan cheaper than U has in view n a relevant plan
of cost at most

    b_n = U - 1 - (a lower bound on the cost of π's steps outside view n),

the lower bound being LM-cut of the task with view n's schemas free
(:func:`vbp_asp.solver.union.cost_outside`). The proof starts from the task's
relevant actions (a plan cheaper than U keeps its relevant part) and goes
view by view:

1. view n is solved in mode O under the pins so far: if its optimum exceeds
   b_n (or it has no plan), no plan of the task is cheaper than U; if that
   optimum is not proven in time, step 2 is skipped (its union is harder);
2. otherwise the union of *every* plan of view n within b_n, with the
   reachable actions relevance dropped, is pinned
   (:func:`vbp_asp.solver.union.union_within`): no plan cheaper than U is lost,
   and the next view sees only what such plans use. Where the union does not
   complete within ``UNION_CONFLICTS`` (a count of work), or a free action
   leaves the plans' length unbounded, the view adds no pins, which is sound
   too;
3. the last view (every predicate) is solved in mode O under the pins: its
   optimum, if below U, is the task's optimum; if it has no plan below U, U is.

Steps 1 and 2 each get ``CHECK_SHARE`` of the time left (limits: they decide
how soon the proof ends and how much the last view sees, not which cost it
proves). On the kitchen catalog it proves goals 4, 2, 0, 5 and
0+2 in view 2 and goal 1 in the last view. Where the time limit ends the last
view first, the incumbent (or a cheaper plan the last view found) stays
``solved`` and the reason says so.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from typing import NamedTuple

from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.outcome import SolveOutcome, Status
from vbp_asp.solver.progress import EventCallback, view_begins
from vbp_asp.solver.solve import solve
from vbp_asp.solver.union import Union, cost_outside, relevant_ground, union_within
from vbp_asp.task.model import GroundAction, Task
from vbp_asp.vbp.modify import ActionOffer, count_pinned, initial_offer, modify, pins_of
from vbp_asp.vbp.program import ViewProgram, view_program
from vbp_asp.vbp.result import ViewResult
from vbp_asp.vbp.views import View, ViewSpec

#: Conflicts for the union of every plan of one view within its bound: enough
#: for the kitchen's view 1; a union of view 2 at a long horizon seldom
#: completes in 20 s, and the view is then passed over.
UNION_CONFLICTS = 5_000
#: Share of the time left for one view's optimum (step 1), and for its union (step 2).
CHECK_SHARE = 0.5
#: The last view is solved only with this share of the proof's time left: mode O's
#: preparation (grounding, LM-cut) does not stop on time, and ran 10 s over a 1 s
#: limit on a pantry goal.
LAST_VIEW_SHARE = 0.2


class Proof(NamedTuple):
    """What the proof found: ``proven`` when ``cost`` (the incumbent's, or the
    cheaper ``plan``'s) is the task's optimum; ``plan`` is empty unless a cheaper
    plan was found; ``reason`` says how, or why the proof did not complete."""

    proven: bool
    cost: int
    plan: tuple[GroundAction, ...] = ()
    reason: str = ""


@dataclass
class _Prover:
    task: Task
    spec: ViewSpec
    incumbent: int
    solver: SolverOptions
    deadline: float | None
    on_view: Callable[[ViewResult], None]
    on_event: EventCallback | None = None
    #: Seconds the proof had when it began (0: no deadline), and when that was.
    budget: float = field(init=False, default=0.0)
    started: float = field(init=False, default=0.0)

    def __post_init__(self) -> None:
        self.started = time.monotonic()
        self.budget = 0.0 if self.deadline is None else max(0.0, self.deadline - self.started)

    def left(self, share: float = 1.0) -> float | None:
        return None if self.deadline is None else \
            share * max(0.0, self.deadline - time.monotonic())

    def optimum(self, program: ViewProgram, share: float = 1.0) -> SolveOutcome:
        """The view's plan of minimal cost under its pins, in mode O."""
        return solve(program.filtered.task, "O", pins=program.pins, on_event=self.on_event,
                     options=replace(self.solver, timeout=self.left(share), goal_analysis=False,
                                     s_fallback=False, refined_later=False,
                                     pin_alternatives=False))

    def record(self, view: View, program: ViewProgram, outcome: SolveOutcome,
               began: float, bound: int) -> None:
        self.on_view(ViewResult(
            index=view.index, mode="O", predicates=tuple(sorted(view.predicates)),
            actions_offered=len(program.filtered.task.actions),
            actions_removed=program.filtered.removed_actions,
            actions_pinned=count_pinned(program.pins), outcome=outcome,
            seconds=time.monotonic() - began, bound=bound))

    def out_of_time(self) -> bool:
        return self.deadline is not None and time.monotonic() >= self.deadline

    def unfinished(self, why: str) -> Proof:
        return Proof(False, self.incumbent, reason=f"optimum not proven: {why}")

    def proven(self, index: int, how: str, cost: int | None = None,
               plan: tuple[GroundAction, ...] = ()) -> Proof:
        cost = self.incumbent if cost is None else cost
        return Proof(True, cost, plan, f"cost {cost} is optimal for the task: view {index}: "
                                       f"{how}")


def prove_optimum(task: Task, spec: ViewSpec, incumbent: int, solver: SolverOptions,
                  deadline: float | None, on_view: Callable[[ViewResult], None],
                  on_event: EventCallback | None = None) -> Proof:
    """Prove ``incumbent`` optimal for ``task`` or find the optimum (module
    docstring); ``on_view`` gets one record per view solved, ``on_event`` the
    start of each view and the solver's progress in it."""
    prover = _Prover(task, spec, incumbent, solver, deadline, on_view, on_event)
    full = view_program(task, spec.views[-1], initial_offer(task), "O")
    ground = relevant_ground(full.filtered.task, full.pins)
    bindings = [full.filtered.bind(action) for action in ground.actions]
    offer = _offer_of(ground.actions, bindings)
    for view in spec.views[:-1]:
        if prover.out_of_time():
            return prover.unfinished(f"out of time before view {view.index}")
        began = view_begins(prover.on_event, view.index, prover.started)
        program = view_program(task, view, offer, "O")
        allows = _Allows(offer)
        allowed = [i for i, (action, binding) in enumerate(zip(ground.actions, bindings))
                   if allows(action.name, binding)]
        outside = cost_outside(ground, allowed,
                               {action.name for action in program.filtered.task.actions})
        if outside is None:
            return prover.proven(view.index, "the task has no plan under these pins")
        bound = incumbent - 1 - outside
        least = prover.optimum(program, CHECK_SHARE)
        why = f"{bound} = {incumbent} - 1 - {outside} (LM-cut of the steps outside the view)"
        if least.status is Status.UNSOLVABLE:
            prover.record(view, program, least, began, bound)
            return prover.proven(view.index, "no plan under the pins")
        if least.optimal and least.cost is not None and least.cost > bound:
            prover.record(view, program, least, began, bound)
            return prover.proven(view.index, f"its optimum {least.cost} exceeds {why}")
        if prover.out_of_time():
            return prover.unfinished(f"out of time in view {view.index}")
        if least.optimal:
            share = prover.left(CHECK_SHARE)
            union = union_within(program.filtered.task, program.pins, bound, solver,
                                 None if share is None else time.monotonic() + share,
                                 UNION_CONFLICTS)
        else:  # a view whose optimum is out of reach has a union out of reach too
            union = Union(frozenset(), exists=True, complete=False, why="not tried")
        pinned = (f"{len(union.actions)} actions in its plans of cost <= {bound} pinned"
                  if union.complete else f"the union of its plans of cost <= {bound}: "
                                         f"{union.why}, nothing pinned")
        prover.record(view, program, replace(least, reason="; ".join(
            part for part in (least.reason, pinned) if part)), began, bound)
        if union.complete and not union.exists:
            return prover.proven(view.index, f"no plan of cost <= {why}")
        if union.complete:
            offer = modify(task, offer, program.filtered, sorted(union.actions, key=str))
    if prover.out_of_time() or prover.left() is not None and \
            prover.left() < LAST_VIEW_SHARE * prover.budget:
        return prover.unfinished("too little time left for the last view")
    return _last_view(prover, offer)


def _last_view(prover: _Prover, offer: ActionOffer) -> Proof:
    """The last view (every predicate) in mode O under the unions' pins."""
    view = prover.spec.views[-1]
    began = view_begins(prover.on_event, view.index, prover.started)
    program = view_program(prover.task, view, offer, "O")
    outcome = prover.optimum(program)
    prover.record(view, program, outcome, began, prover.incumbent - 1)
    cheaper = outcome.status.has_plan and outcome.cost is not None \
        and outcome.cost < prover.incumbent
    how = "the optimum under the pins of every plan cheaper than the incumbent"
    if outcome.status is Status.UNSOLVABLE or (outcome.optimal and not cheaper):
        return prover.proven(view.index, f"no plan is cheaper: {how}")
    if cheaper and outcome.optimal:
        return prover.proven(view.index, how, outcome.cost, outcome.plan)
    return Proof(False, outcome.cost if cheaper and outcome.cost is not None
                 else prover.incumbent, outcome.plan if cheaper else (),
                 f"optimum not proven: the last view under the pins of every cheaper "
                 f"plan: {outcome.status} ({outcome.reason})")


def _offer_of(actions: Sequence[GroundAction],
              bindings: Sequence[frozenset[tuple[str, str]]]) -> ActionOffer:
    """The task's relevant actions (``relevance.lp`` on the full task), pinned, no
    schema considered yet: a plan cheaper than the incumbent keeps its relevant
    part, cheaper still."""
    used: dict[str, set[frozenset[tuple[str, str]]]] = {}
    for action, binding in zip(actions, bindings):
        used.setdefault(action.name, set()).add(binding)
    return ActionOffer(offered=frozenset(used), pins=pins_of(used))


class _Allows:
    """Whether an offer allows the full task's action of a schema with a binding:
    its pins indexed by the parameters they bind, so that each question is a
    few set lookups, not a scan of every pin."""

    def __init__(self, offer: ActionOffer) -> None:
        self.offered = offer.offered
        self.pins: dict[str, dict[frozenset[str], set[frozenset[tuple[str, str]]]]] = {}
        for schema, groundings in offer.pins.items():
            by_keys = self.pins.setdefault(schema, {})
            for grounding in groundings:
                by_keys.setdefault(frozenset(p for p, _ in grounding), set()).add(grounding)

    def __call__(self, schema: str, binding: frozenset[tuple[str, str]]) -> bool:
        if schema not in self.offered:
            return False
        by_keys = self.pins.get(schema)
        return by_keys is None or any(
            frozenset(pair for pair in binding if pair[0] in keys) in groundings
            for keys, groundings in by_keys.items())
