"""search.alternatives: TODO docstring."""

from __future__ import annotations

import heapq

from vbp_asp.search.problem import SearchProblem
from vbp_asp.search.pruning import SuccessorIndex


def optimal_actions(problem: SearchProblem, cost: int, max_states: int) -> set[int] | None:
    """Every action that occurs in some plan of cost ``cost`` (the minimum), or
    None if more than ``max_states`` states would have to be looked at.

    The states with g + bound <= cost are explored (Dijkstra, no pruning: every
    plan counts), exact costs to the goal computed backwards over the edges
    found, and an edge s -a-> t is on a cheapest plan iff
    g(s) + cost(a) + h*(t) == cost. Every state of a cheapest plan lies in the
    explored region (the bound is admissible), so nothing is missed, and every
    edge reported is on a real plan of that cost.
    """
    goal, ngoal = problem.goal, problem.ngoal
    actions = problem.stepping()
    bound = problem.goal_bound()
    successors = SuccessorIndex(actions)
    g = {problem.init: 0}
    edges: list[tuple[int, int, int, int]] = []  # (state, action, successor, action cost)
    queue = [(0, problem.init)]
    while queue:
        g_state, state = heapq.heappop(queue)
        if g_state > g[state]:
            continue
        if goal & state == goal and not ngoal & state:
            continue  # plans end here; a cheapest plan does not pass through a goal
        for index, (pre, npre, add, keep, action_cost) in successors.candidates(state):
            if state & pre == pre and not state & npre:
                successor = (state & keep) | add
                g_next = g_state + action_cost
                h = bound(successor)
                if h is None or g_next + h > cost:
                    continue
                edges.append((state, index, successor, action_cost))
                if g_next < g.get(successor, cost + 1):
                    g[successor] = g_next
                    if len(g) > max_states:
                        return None
                    heapq.heappush(queue, (g_next, successor))
    # Exact cost to the goal within the region, backwards from the goal states.
    into: dict[int, list[tuple[int, int]]] = {}
    for state, _, successor, action_cost in edges:
        into.setdefault(successor, []).append((state, action_cost))
    to_goal = {state: 0 for state in g if goal & state == goal and not ngoal & state}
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
