"""Mode S's object-restricted plan improvement: weighted A* guided by h_FF.

clingo minimizes cost over the plans of one exists-step horizon, then the
next. Where a cheaper plan is built differently (another container, more
steps: it first exists at a much larger horizon), that stalls: kitchen 0+3,
view 2 with the microwave pinned for both liquids stays at cost 18 through
horizons 4 and 5, while cost 16 (both liquids heated in the glass) first
exists at horizon 8.

A cheaper plan seldom needs objects that the current plan and the goal leave
alone. :func:`improve` therefore searches the sub-task of the candidate
actions whose arguments all lie in the objects of the incumbent plan and of
the goal with weighted A* (f = g + 2 h_FF; Hoffmann & Nebel 2001; FF's
heuristic made cost-aware through h_add's best supporters, as in Fast
Downward): :func:`vbp_asp.search.best_first.best_first` with the queue key
(f, g, order of pushing), FF's helpful actions as the successors, and every
state with g + h_FF >= the incumbent's cost dropped. On that view (194 of
1 314 actions) it finds the 16 after 59 evaluated states (0.01 s). The search
is incomplete on purpose (restricted, inadmissible pruning, bounded): its
plans are only taken when cheaper, and mode S claims no optimality anyway.
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Iterable, Sequence

from vbp_asp.search.best_first import Halt, Step, best_first
from vbp_asp.search.problem import SearchProblem
from vbp_asp.search.pruning import members
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.model import GroundAction

#: Weight of h_FF in f = g + WEIGHT * h.
WEIGHT = 2
#: States whose h_FF is computed at most (0.11 ms each on the kitchen catalog's views).
MAX_EVALUATIONS = 500
#: The search's work at most, counted as evaluations times the actions each one
#: relaxes: MAX_EVALUATIONS up to 1 000 allowed actions, fewer above, where each
#: evaluation costs more and a cheaper plan was never found (on 145 STRIPS tasks,
#: every improvement came from at most 2 048 allowed actions and 250 000 units).
MAX_WORK = 500_000
#: How many evaluations pass between two looks at the clock.
_CHECK_EVERY = 16


def restricted_actions(ground: GroundTask, plan: Iterable[GroundAction]) -> list[int]:
    """The candidate actions whose arguments all lie in the objects of ``plan``
    and of the goal's atoms."""
    objects = {arg for step in plan for arg in step.args}
    for fluent in (*ground.goal, *ground.ngoal):
        objects.update(ground.fluents[fluent].args)
    return [index for index, action in enumerate(ground.actions)
            if all(arg in objects for arg in action.args)]


def improve(problem: SearchProblem, allowed: Sequence[int], bound: int,
            deadline: float | None) -> tuple[int, tuple[int, ...]] | None:
    """A plan (cost, action indices) of cost < ``bound`` over the ``allowed``
    actions of ``problem``, or None if the bounded search found none.

    Weighted A* on f = g + WEIGHT * h_FF. As in FF, a state's successors come
    from its helpful actions only (those adding a fluent its relaxed plan
    needs; every applicable action where the relaxed plan is empty but negative
    goal literals are still open), and a state whose g + h_FF reaches ``bound``
    is dropped: the search is a quick probe for a cheaper plan, not a proof
    that none exists. At most MAX_EVALUATIONS states are evaluated, fewer
    where the allowed actions are many (MAX_WORK); the clock is read every
    ``_CHECK_EVERY`` evaluations, which are what costs time here.
    """
    if not problem.searchable or problem.adl is not None or not allowed:  # FF reads STRIPS
        return None
    actions = []  # (index, (pre, npre, add, keep, cost)) as in SearchProblem.stepping
    for index in allowed:
        pre, npre, add, delete, cost = problem.actions[index]
        actions.append((index, (pre, npre, add, ~delete, cost)))
    heuristic = RelaxedPlanHeuristic(problem, allowed)
    admissible = problem.goal_bound()
    evaluations = min(MAX_EVALUATIONS, MAX_WORK // len(allowed))
    init = problem.init
    estimates = {init: heuristic(init)}  # state -> (h_FF, fluents its relaxed plan needs)
    if estimates[init] is None:
        return None
    pushed = 0  # the queue's tie-breaker after (f, g): first pushed, first taken

    def helpful(state: int) -> list[tuple[int, Step]]:
        estimate = estimates[state]
        assert estimate is not None
        needed = estimate[1]  # 0: only negative goal literals are open; try every action
        return [entry for entry in actions if entry[1][2] & needed] if needed else actions

    def priority(state: int, g: int, _label: int) -> tuple[int, ...] | None:
        nonlocal pushed
        lower = admissible(state)
        if lower is None or g + lower >= bound:
            return None
        if state not in estimates:
            if len(estimates) >= evaluations or (
                    len(estimates) % _CHECK_EVERY == 0 and deadline is not None
                    and time.monotonic() >= deadline):
                raise Halt
            estimates[state] = heuristic(state)
        estimate = estimates[state]
        if estimate is None or g + estimate[0] >= bound:
            return None
        pushed += 1  # the entry ends with -g and the state, as best_first reads it
        return (g + WEIGHT * estimate[0], g, pushed, -g, state)

    found = best_first(init, problem.goal, problem.ngoal, (0, 0, 0, 0, init), helpful,
                       priority)
    return None if found.cost is None else (found.cost, found.plan())


class RelaxedPlanHeuristic:
    """h_FF: the cost of a relaxed plan extracted along h_add's best supporters
    (negative preconditions and deletes ignored), with the mask of the fluents
    that plan needs and the state lacks (for the helpful actions); None: the
    goal is relaxed-unreachable from the state, so the state is a dead end."""

    def __init__(self, problem: SearchProblem, allowed: Sequence[int]) -> None:
        self._pre = [members(problem.actions[i][0]) for i in allowed]
        self._add = [members(problem.actions[i][2]) for i in allowed]
        self._cost = [problem.actions[i][4] for i in allowed]
        self._goal = members(problem.goal)
        # Fluent-indexed lists, not dicts: a state reached by the allowed actions
        # holds only fluents of the initial state and of their effects.
        self._size = max([problem.init.bit_length(), problem.goal.bit_length(),
                          *(max(pre, default=-1) + 1 for pre in self._pre),
                          *(max(add, default=-1) + 1 for add in self._add)])
        self._by_pre: list[list[int]] = [[] for _ in range(self._size)]
        for local, pre in enumerate(self._pre):
            for fluent in pre:
                self._by_pre[fluent].append(local)
        self._missing = [len(pre) for pre in self._pre]
        self._free = [local for local, pre in enumerate(self._pre) if not pre]

    def __call__(self, state: int) -> tuple[int, int] | None:
        pre, add, cost, by_pre = self._pre, self._add, self._cost, self._by_pre
        # h_add, counting one per action on top of its cost so that zero-cost
        # chains still prefer fewer actions; supporter[f]: the action reaching f
        # cheapest (-1: none yet); unreached fluents stay at `unreached`.
        unreached = 1 << 62
        reached = [unreached] * self._size
        supporter = [-1] * self._size
        start = members(state)
        for fluent in start:
            reached[fluent] = 0
        missing = self._missing.copy()
        summed = [0] * len(pre)
        queue: list[tuple[int, int]] = []
        push, pop = heapq.heappush, heapq.heappop
        for local in self._free:
            value = cost[local] + 1
            for fluent in add[local]:
                if value < reached[fluent]:
                    reached[fluent], supporter[fluent] = value, local
                    push(queue, (value, fluent))
        done = bytearray(self._size)
        # The fluents in the order of their final h_add value: the state's first,
        # lowest first (at 0, below anything an action reaches), then the queue's.
        pending = start[::-1]
        while pending or queue:
            if pending:
                value, fluent = 0, pending.pop()
            else:
                value, fluent = pop(queue)
                if done[fluent] or value > reached[fluent]:
                    continue
            done[fluent] = 1
            for local in by_pre[fluent]:
                summed[local] += value
                missing[local] -= 1
                if not missing[local]:
                    reached_by = summed[local] + cost[local] + 1
                    for added in add[local]:
                        if reached_by < reached[added]:
                            reached[added], supporter[added] = reached_by, local
                            push(queue, (reached_by, added))
        chosen: set[int] = set()
        open_ = [fluent for fluent in self._goal if not state >> fluent & 1]
        needed = 0
        while open_:
            fluent = open_.pop()
            if needed >> fluent & 1 or state >> fluent & 1:
                continue
            needed |= 1 << fluent
            local = supporter[fluent]
            if local < 0:
                return None
            if local not in chosen:
                chosen.add(local)
                open_.extend(pre[local])
        return sum(cost[local] for local in chosen), needed
