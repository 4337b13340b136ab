"""Which of a view's minimal-cost plans MODIFY refines: the one with the fewest objects.

A view often has several plans of minimal cost, and the next view's cost
depends on which one MODIFY pins: every object an abstract plan uses must be
handled in the next views (fetched, carried, opened, switched on). Kitchen
0+3, view 1 (cost 4): the cola is heated by the hair dryer or by the microwave
that heats the water anyway. With the hair dryer the run ends at cost 27, with
the microwave at 24 (lama-first's cost on the full task).

:func:`fewest_objects` therefore picks, among the plans of minimal cost, one
that mentions the fewest distinct objects (Occam's razor for abstract plans).
It explores only actions that lie on some minimal-cost plan
(:func:`vbp_asp.search.alternatives.optimal_actions`), with Dijkstra over pairs
(state, objects used so far) ordered by (cost, number of objects): both grow
along a path, so the first goal reached minimizes the cost first and then the
objects. It is meant for small views (view 1); on larger state spaces it gives
up and the plan stays as it is.
"""

from __future__ import annotations

import heapq
from collections.abc import Sequence

from vbp_asp.search.alternatives import optimal_actions
from vbp_asp.search.problem import SearchProblem
from vbp_asp.task.ground import GroundTask

#: Nodes (state, objects used) the choice may look at.
MAX_NODES = 20_000


def fewest_objects(ground: GroundTask, problem: SearchProblem, cost: int,
                   plan: Sequence[int]) -> tuple[int, ...] | None:
    """A plan (action indices) of cost ``cost`` (the minimum) that mentions fewer
    distinct objects than ``plan``, or None if there is none or the spaces are too
    large to tell."""
    if not problem.searchable:
        return None
    allowed = optimal_actions(problem, cost, MAX_NODES)
    if allowed is None:
        return None
    numbers: dict[str, int] = {}
    objects = [0] * len(ground.actions)
    for index in allowed | set(plan):
        for argument in ground.actions[index].args:
            objects[index] |= 1 << numbers.setdefault(argument, len(numbers))
    current = 0
    for index in plan:
        current |= objects[index]
    found = _search(problem, sorted(allowed), objects, cost)
    if found is None:
        return None
    used, steps = found
    return steps if used < current.bit_count() else None


def _search(problem: SearchProblem, allowed: list[int], objects: list[int],
            cost: int) -> tuple[int, tuple[int, ...]] | None:
    """(objects used, plan) of the plan of cost <= ``cost`` over ``allowed`` that
    is cheapest first and uses the fewest objects second; None past MAX_NODES."""
    stepping = problem.stepping()
    bound = problem.goal_bound()
    goal, ngoal = problem.goal, problem.ngoal
    start = (problem.init, 0)
    parent: dict[tuple[int, int], tuple[tuple[int, int], int] | None] = {start: None}
    best = {start: (0, 0)}
    queue = [(0, 0, start)]
    while queue:
        g, used_count, node = heapq.heappop(queue)
        if best[node] < (g, used_count):
            continue
        state, used = node
        if goal & state == goal and not ngoal & state:
            steps = []
            link = parent[node]
            while link is not None:
                node, action = link
                steps.append(action)
                link = parent[node]
            return used_count, tuple(reversed(steps))
        for index in allowed:
            pre, npre, add, keep, action_cost = stepping[index]
            if state & pre != pre or state & npre:
                continue
            successor = (state & keep) | add
            g_next = g + action_cost
            h = bound(successor)
            if h is None or g_next + h > cost:
                continue
            following = (successor, used | objects[index])
            key = (g_next, following[1].bit_count())
            if key < best.get(following, (cost + 1, 0)):
                best[following] = key
                parent[following] = (node, index)
                if len(best) > MAX_NODES:
                    return None
                heapq.heappush(queue, (*key, following))
    return None
