"""Operator counting: a lower bound on every plan's cost, an integer program solved by clingo.

How often each action occurs in a plan meets linear constraints that hold for
every plan (operator counting: Pommerening, Röger, Helmert and Bonet, ICAPS 2014):

- **the state equation**: a fluent's net change over the plan is its last value
  minus its first (the goal fixes the last value, or a goal fluent of a common
  mutex group makes it false). An occurrence of an action *always* changes a
  fluent it adds whose false value its precondition implies (a negative
  precondition, or a precondition in a common mutex group of the verified
  invariants, :mod:`vbp_asp.task.invariants`), and one it deletes and requires;
  an add or a delete the precondition says nothing about *maybe* changes it, and
  how many occurrences do is an unknown of its own;
- **LM-cut's landmarks**: every cut holds an action of the plan;
- **support**: a precondition false initially is changed to true by some
  occurrence (the delete relaxation's first achievers, without their order).

The least cost of counts meeting all three bounds every plan's cost from below
and often lies above LM-cut, which sees neither how often a fluent is consumed
nor the mutexes. ``operator_counting.lp`` states it over integer counts (unary,
one class per set of actions with equal preconditions, effects and cost), and
clingo minimizes it with core-guided optimization (``usc``), whose lower bound
is proven even where the conflict budget ends the search. Only counts of cost
at most a budget B are encoded: if none meets the constraints, B + 1 is the
bound. Positive costs and STRIPS tasks only (with a zero cost no budget bounds
a count).

Measured on the kitchen's pinned last views (OSO, the 15 solvable goals): above
LM-cut on 12, equal to the optimum on 4 (0+5 and 2+5: 21 -> 23), each in under
40 ms.
"""

from __future__ import annotations

import contextlib
import time
from collections.abc import Iterable, Sequence

import clingo

from vbp_asp.asp.encodings import encoding_path
from vbp_asp.asp.shield import shielded
from vbp_asp.task.ground import GroundTask

#: The integer program is not built beyond this many literals in its constraints
#: (the unary counts times the fluents each changes): grounding and solving it
#: take about 5 µs a literal, so it stays under ~0.2 s.
MAX_LITERALS = 40_000

#: clasp conflicts one bound may take (work, not seconds: the same bound on any machine).
COUNTING_CONFLICTS = 2_000

_WAIT_SLICE = 0.1


class OperatorCounting:
    """The counting bound of one ground task, asked for under falling budgets: a
    bound solved to its optimum is not asked for again (a smaller budget gives the
    same optimum, or ``budget + 1`` where the budget falls below it)."""

    def __init__(self, ground: GroundTask, mutex_groups: Iterable[frozenset[int]],
                 cuts: Sequence[Sequence[int]]) -> None:
        self._ground, self._groups, self._cuts = ground, list(mutex_groups), cuts
        self._optimum: int | None = None  # the program's optimum, once solved to it
        self._asked: int | None = None    # the smallest budget asked for

    def bound(self, budget: int, deadline: float | None = None) -> int | None:
        """:func:`counting_bound` under ``budget``; None where it was not built, or
        where no smaller budget than one asked before could tell more."""
        if self._optimum is not None:
            return min(self._optimum, budget + 1)
        if self._asked is not None and budget >= self._asked:
            return None
        self._asked = budget
        bound, exact = _bound(self._ground, self._groups, self._cuts, budget,
                              COUNTING_CONFLICTS, deadline)
        if exact and bound is not None and bound <= budget:
            self._optimum = bound
        return bound


def counting_bound(ground: GroundTask, mutex_groups: Iterable[frozenset[int]],
                   cuts: Sequence[Sequence[int]], budget: int,
                   conflicts: int = COUNTING_CONFLICTS,
                   deadline: float | None = None) -> int | None:
    """A lower bound on the cost of every plan of ``ground`` (module docstring):
    the least cost of action counts meeting the state equation and the landmarks
    ``cuts`` (action indices), ``budget + 1`` if no counts of cost <= ``budget``
    do, or what clingo proved within ``conflicts``; None where the program is
    not built (costs not positive, not STRIPS, too large) or time ran out first."""
    return _bound(ground, list(mutex_groups), cuts, budget, conflicts, deadline)[0]


def _bound(ground: GroundTask, mutex_groups: list[frozenset[int]],
           cuts: Sequence[Sequence[int]], budget: int, conflicts: int,
           deadline: float | None) -> tuple[int | None, bool]:
    """The bound, and whether clingo finished (the bound is then the program's
    optimum, or ``budget + 1``)."""
    if not (ground.strips and ground.exact and ground.actions) or min(ground.cost) <= 0 \
            or budget < 0:
        return None, False
    classes, of_action = _classes(ground)
    literals = sum((budget // ground.cost[a]) * (1 + len(ground.add[a]) + len(ground.delete[a]))
                   for a in classes)
    if literals > MAX_LITERALS:
        return None, False
    facts = _facts(ground, mutex_groups, cuts, budget, classes, of_action)
    ctl = clingo.Control(["--opt-strategy=usc", f"--solve-limit={conflicts}", "--warn=none"])
    with shielded():
        ctl.load(str(encoding_path("operator_counting.lp")))
        ctl.add("base", [], facts)
        ctl.ground([("base", [])])
    result = _solve(ctl, deadline)
    if result is None:
        return None, False
    if result.unsatisfiable:
        return budget + 1, True
    # usc's lower bound holds for the counts within the budget; where there are
    # none it may pass budget + 1, which is the bound that holds then.
    summary = ctl.statistics["summary"]
    if result.exhausted:
        return int(summary["costs"][0]), True
    lower = summary.get("lower", [])
    return min(int(lower[0]) if lower else 0, budget + 1), False


def _classes(ground: GroundTask) -> tuple[list[int], list[int]]:
    """One representative action per set of actions with equal preconditions,
    effects and cost, and each action's representative."""
    first: dict[tuple[object, ...], int] = {}
    of_action = []
    for a in range(len(ground.actions)):
        key = (ground.pre[a], ground.npre[a], ground.add[a], ground.delete[a], ground.cost[a])
        of_action.append(first.setdefault(key, a))
    return list(first.values()), of_action


def _facts(ground: GroundTask, mutex_groups: Iterable[frozenset[int]],
           cuts: Sequence[Sequence[int]], budget: int, classes: list[int],
           of_action: list[int]) -> str:
    partners: dict[int, set[int]] = {}
    for members in mutex_groups:
        for fluent in members:
            partners.setdefault(fluent, set()).update(members)
    lines = [f"budget({budget})."]
    touched: set[int] = set()
    for a in classes:
        lines.append(f"act({a},{ground.cost[a]},{budget // ground.cost[a]}).")
        pre, npre, add = set(ground.pre[a]), set(ground.npre[a]), set(ground.add[a])
        implied_false = npre | {f for p in pre for f in partners.get(p, ()) if f != p}
        for fluent in add - pre:
            kind = "always" if fluent in implied_false else "maybe"
            lines.append(f"{kind}({a},{fluent},1).")
            touched.add(fluent)
        for fluent in set(ground.delete[a]) - add - implied_false:
            kind = "always" if fluent in pre else "maybe"
            lines.append(f"{kind}({a},{fluent},-1).")
            touched.add(fluent)
    init, goal, ngoal = set(ground.init), set(ground.goal), set(ground.ngoal)
    lines.extend(f"needs({a},{fluent})." for a in classes
                 for fluent in sorted(set(ground.pre[a]) - init))
    for fluent in sorted(touched):
        first = 1 if fluent in init else 0
        low = (1 if fluent in goal else 0) - first
        last_false = fluent in ngoal or any(o in goal for o in partners.get(fluent, ()) if o != fluent)
        high = (0 if last_false else 1) - first
        lines.append(f"change({fluent},{low},{high}).")
    for number, cut in enumerate(cuts):
        lines.extend(f"lm({number},{a})." for a in sorted({of_action[a] for a in cut}))
    return "\n".join(lines)


def _solve(ctl: clingo.Control, deadline: float | None) -> clingo.SolveResult | None:
    """Solve within the conflict budget (set at the Control) and ``deadline``; None
    if the deadline came first."""
    with contextlib.ExitStack() as closing:
        with shielded():
            handle = closing.enter_context(ctl.solve(async_=True))  # type: ignore[call-overload]
        while not handle.wait(_WAIT_SLICE if deadline is None
                              else max(0.0, min(_WAIT_SLICE, deadline - time.monotonic()))):
            if deadline is not None and time.monotonic() >= deadline:
                handle.cancel()
                return None
        return handle.get()
