"""The LM-cut lower bound (Helmert & Domshlak 2009) on a ground relaxed task.

Mode O uses it twice: its value is an admissible lower bound on the cost of
every plan (so a plan of that cost is proven optimal, with or without zero-cost
actions), and its cuts are disjunctive action landmarks (every plan contains an
action of every cut), which the encodings turn into redundant constraints.

The input is the delete relaxation as the grounder computed it: facts and
actions as integers, each action with its positive preconditions, add effects
and cost (negative preconditions and deletes are ignored, which only weakens
the bound). Each round computes h^max under the current costs, picks for every
action one precondition of maximal h^max (its *pcf*), finds the facts from which
the goal is reached through zero-cost pcf edges (the goal zone), and cuts the
actions leading from the facts reachable without entering the goal zone into
it; the cut's cheapest cost is added to the bound and subtracted from every
action of the cut.
"""

from __future__ import annotations

import heapq
from collections.abc import Callable, Iterable, Sequence
from typing import NamedTuple

from vbp_asp.task.ground import GroundTask

INFINITY = float("inf")


class RelaxedAction(NamedTuple):
    """One ground action of the delete relaxation."""

    pre: tuple[int, ...]
    add: tuple[int, ...]
    cost: int


class LmCut(NamedTuple):
    """``value``: the bound (None: goal relaxed-unreachable); ``cuts``: action
    indices; ``costs``: each cut's share of the bound (they sum to ``value``, and
    the shares of the cuts an action is in sum to at most its cost: a cost
    partitioning, which the state-space search's landmark bound relies on)."""

    value: int | None
    cuts: tuple[tuple[int, ...], ...]
    costs: tuple[int, ...] = ()


def lmcut(fact_count: int, init: Sequence[int], goal: Sequence[int],
          actions: Sequence[RelaxedAction], max_rounds: int = 100_000) -> LmCut:
    """LM-cut of the relaxed task; facts are ``0..fact_count-1``."""
    # Two artificial facts: START (true initially, a precondition of every
    # action without one) and GOAL (added by an artificial goal action).
    start, goal_fact = fact_count, fact_count + 1
    pres = [a.pre if a.pre else (start,) for a in actions]
    adds = [a.add for a in actions]
    pres.append(tuple(goal) if goal else (start,))
    adds.append((goal_fact,))
    costs = [a.cost for a in actions] + [0]
    facts = fact_count + 2
    init_facts = (*init, start)
    by_pre: list[list[int]] = [[] for _ in range(facts)]
    for index, pre in enumerate(pres):
        for fact in set(pre):
            by_pre[fact].append(index)
    value = 0
    cuts: list[tuple[int, ...]] = []
    shares: list[int] = []
    goal_action = len(actions)
    for _ in range(max_rounds):
        hmax, pcf = _hmax(facts, init_facts, pres, adds, costs, by_pre)
        if hmax[goal_fact] == INFINITY:
            return LmCut(None, ())
        if hmax[goal_fact] == 0:
            break
        cut = _cut(facts, init_facts, pres, adds, costs, pcf, hmax, goal_fact)
        cut = [a for a in cut if a != goal_action]
        if not cut:
            break
        least = min(costs[a] for a in cut)
        value += least
        for a in cut:
            costs[a] -= least
        cuts.append(tuple(sorted(cut)))
        shares.append(least)
    return LmCut(value, tuple(cuts), tuple(shares))


def lmcut_of(ground: GroundTask) -> LmCut:
    """LM-cut of a ground task's delete relaxation (cuts as indices into its actions)."""
    return lmcut(len(ground.fluents), ground.init, ground.goal,
                 [RelaxedAction(p, a, c) for p, a, c in zip(ground.pre, ground.add, ground.cost)])


def relaxed_levels(fact_count: int, init: Sequence[int],
                   actions: Sequence[RelaxedAction]) -> list[float]:
    """Per action, the relaxed-planning-graph layer where it first becomes applicable
    (infinity if never): h^max of its preconditions with unit costs."""
    levels = fact_levels(fact_count, [a.pre for a in actions], [a.add for a in actions])(init)
    return [max((levels[f] for f in a.pre), default=0) for a in actions]


def fact_levels(fact_count: int, pres: Sequence[tuple[int, ...]],
                adds: Sequence[tuple[int, ...]]) -> Callable[[Iterable[int]], list[float]]:
    """A function of a state: per fact, the relaxed-planning-graph layer where it
    first holds from there (infinity if never), h^max with unit costs. The index
    of the actions' preconditions is built once, for every state asked."""
    start = fact_count  # a fact true in every state: the precondition of the free actions
    padded = [pre if pre else (start,) for pre in pres]
    by_pre: list[list[int]] = [[] for _ in range(fact_count + 1)]
    for index, pre in enumerate(padded):
        for fact in set(pre):
            by_pre[fact].append(index)
    listed, costs = list(adds), [1] * len(padded)

    def levels(state: Iterable[int]) -> list[float]:
        return _hmax(fact_count + 1, (*state, start), padded, listed, costs, by_pre)[0]
    return levels


def _hmax(facts: int, init: Sequence[int], pres: list[tuple[int, ...]],
          adds: list[tuple[int, ...]], costs: list[int],
          by_pre: list[list[int]]) -> tuple[list[float], list[int]]:
    """h^max of every fact and, per applicable action, a precondition of maximal h^max."""
    hmax = [INFINITY] * facts
    missing = [len(set(pre)) for pre in pres]
    pcf = [-1] * len(pres)
    queue: list[tuple[float, int]] = []
    for fact in init:
        if hmax[fact] > 0:
            hmax[fact] = 0
            heapq.heappush(queue, (0, fact))
    while queue:
        level, fact = heapq.heappop(queue)
        if level > hmax[fact]:
            continue
        for action in by_pre[fact]:
            missing[action] -= 1
            if missing[action] == 0:
                pcf[action] = fact  # popped last: a precondition of maximal h^max
                reached = level + costs[action]
                for added in adds[action]:
                    if reached < hmax[added]:
                        hmax[added] = reached
                        heapq.heappush(queue, (reached, added))
    return hmax, pcf


def _cut(facts: int, init: Sequence[int], pres: list[tuple[int, ...]],
         adds: list[tuple[int, ...]], costs: list[int], pcf: list[int],
         hmax: list[float], goal_fact: int) -> list[int]:
    """The actions from the before-goal zone into the goal zone (justification graph)."""
    # Goal zone: facts from which GOAL is reached by zero-cost pcf edges.
    into: list[list[int]] = [[] for _ in range(facts)]  # added fact -> actions adding it
    for action, fact in enumerate(pcf):
        if fact >= 0:
            for added in adds[action]:
                into[added].append(action)
    goal_zone = {goal_fact}
    stack = [goal_fact]
    while stack:
        fact = stack.pop()
        for action in into[fact]:
            if costs[action] == 0 and pcf[action] not in goal_zone:
                goal_zone.add(pcf[action])
                stack.append(pcf[action])
    # Before-goal zone: reached from init along pcf edges without entering the goal zone.
    out: list[list[int]] = [[] for _ in range(facts)]  # pcf -> actions
    for action, fact in enumerate(pcf):
        if fact >= 0:
            out[fact].append(action)
    seen = set(init)
    stack = list(init)
    cut: set[int] = set()
    while stack:
        fact = stack.pop()
        for action in out[fact]:
            if any(added in goal_zone for added in adds[action]):
                cut.add(action)
            for added in adds[action]:
                if added not in goal_zone and added not in seen:
                    seen.add(added)
                    stack.append(added)
    return sorted(cut)
