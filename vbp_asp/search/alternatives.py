"""Every action of some minimal-cost plan (:func:`optimal_actions`).

A view's plan of minimal cost is one of possibly many; the fewest-objects
choice (:mod:`vbp_asp.search.fewest_objects`) picks among them. The forward part is :func:`best_first` as Dijkstra
over the states with g + bound <= cost, without pruning (every plan counts);
the backward part computes exact costs to the goal over the edges of that
region.
"""

from __future__ import annotations

import heapq

from vbp_asp.search.best_first import best_first
from vbp_asp.search.problem import SearchProblem, SearchStatus
from vbp_asp.search.pruning import SuccessorIndex


def optimal_actions(problem: SearchProblem, cost: int, max_states: int) -> set[int] | None:
    """Every action that occurs in some plan of cost ``cost`` (the minimum), or
    None if more than ``max_states`` states would have to be looked at.

    The states with g + bound <= cost are explored (goal states are not
    expanded: a cheapest plan does not pass through a goal), exact costs to the
    goal computed backwards over the edges between them, and an edge s -a-> t
    is on a cheapest plan iff g(s) + cost(a) + h*(t) == cost. Every state of a
    cheapest plan lies in the explored region (the bound is admissible), so
    nothing is missed, and every edge reported is on a real plan of that cost.
    """
    goal, ngoal = problem.goal, problem.ngoal
    candidates = SuccessorIndex(problem.stepping()).candidates if problem.adl is None else \
        problem.adl.candidates(problem.actions)
    bound = problem.goal_bound()

    def priority(state: int, g: int, _label: int) -> tuple[int, int, int] | None:
        h = bound(state)
        return None if h is None or g + h > cost else (g, -g, state)

    region = best_first(problem.init, goal, ngoal, (0, 0, problem.init),
                        candidates, priority, exhaust=True,
                        max_nodes=max_states, eager_limit=True)
    if region.status is SearchStatus.LIMIT:
        return None
    g = {state: record[0] for state, record in region.nodes.items()}
    # The region's edges: each non-goal state of it was expanded once, at its
    # final g (Dijkstra, costs >= 0), so these are the edges the search
    # followed. Then exact costs to the goal within it, backwards.
    edges: list[tuple[int, int, int, int]] = []  # (state, action, successor, action cost)
    into: dict[int, list[tuple[int, int]]] = {}
    to_goal: dict[int, int] = {}
    for state, g_state in g.items():
        if goal & state == goal and not ngoal & state:
            to_goal[state] = 0
            continue
        for index, (pre, npre, add, keep, action_cost) in candidates(state):
            if state & pre == pre and not state & npre:
                successor = (state & keep) | add
                h = bound(successor) if successor in g else None
                if h is not None and g_state + action_cost + h <= cost:
                    edges.append((state, index, successor, action_cost))
                    into.setdefault(successor, []).append((state, action_cost))
    queue = [(0, state) for state in to_goal]
    while queue:
        h_state, state = heapq.heappop(queue)
        if h_state > to_goal[state]:
            continue
        for before, action_cost in into.get(state, ()):
            h_before = h_state + action_cost
            if h_before < to_goal.get(before, cost + 1):
                to_goal[before] = h_before
                heapq.heappush(queue, (h_before, before))
    return {index for state, index, successor, action_cost in edges
            if successor in to_goal and g[state] + action_cost + to_goal[successor] == cost}
