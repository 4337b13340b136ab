"""Exhaustive search of a ground task's state space: mode O's lower-bound prover.

clingo proves a cost U optimal by refuting "cost < U" over every plan of up to
floor((U-1)/c_min) steps. On a small ground task with long plans that
refutation must rule out every ordering of the plan's actions, and it can take
minutes, although the task has only tens of thousands of reachable states. The
pinned last view of a view-based run is the typical case (kitchen 1+5, view 3:
28 candidate actions, 26 steps, 46 000 states; IPC logistics-4: 72 actions, 27
steps, 93 000 states). Searching the states themselves settles such a task in
a second.

:func:`astar` runs A* over bit-set states of the ground task clingo grounded
(the same candidate actions: after reachability, relevance and MODIFY's pins),
with the bound ``c_min * ceil(open goal literals / k)``, where k is the most
goal literals one action can make true, and, where the problem carries
LM-cut's landmarks (mode O), the larger path-dependent landmark bound of
:class:`LandmarkBound`. Both are admissible and states reached more cheaply
are reopened, so the first goal state taken from the queue is reached at
minimal cost, also with zero-cost actions; an empty queue proves that no
reachable state satisfies the goal. Negative action costs are not searched.
Strong stubborn sets (:class:`vbp_asp.search.pruning.StubbornSets`) prune the
interleavings of independent actions without losing an optimal plan; they
shrink kitchen 3+5's last view from 1 020 000 states to 1 751.

The search contributes the minimal cost (a lower bound that is exact) and a
plan of that cost; :mod:`vbp_asp.solver.optimal` proves clingo's incumbent
with the former, or, when clingo has none that cheap, takes the latter. It is
bounded by a number of states, so its outcome does not depend on the machine's
speed; :mod:`vbp_asp.search.prover` runs it in process and in a child process
next to clingo. Mode S uses it on small tasks
(:func:`vbp_asp.solver.satisficing.settled_small`).
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Callable, Sequence

from vbp_asp.search.problem import SearchProblem, SearchResult, SearchStatus
from vbp_asp.search.pruning import StubbornSets, SuccessorIndex, members

#: How many expansions pass between two looks at the clock and the stop request.
_CHECK_EVERY = 256














def astar(problem: SearchProblem, max_states: int, deadline: float | None = None,
          should_stop: Callable[[], bool] = lambda: False, prune: bool = True) -> SearchResult:
    """A* from the initial state; see the module docstring for the bound and
    :class:`vbp_asp.search.pruning.StubbornSets` for the pruning (``prune``)."""
    started = time.monotonic()
    goal, ngoal = problem.goal, problem.ngoal
    actions = problem.stepping()
    bound = problem.goal_bound()

    def result(status: SearchStatus, cost: int | None = None,
               plan: tuple[int, ...] = ()) -> SearchResult:
        return SearchResult(status, cost, plan, len(best), time.monotonic() - started,
                            problem.guidance)

    def plan_to(state: int) -> tuple[int, ...]:
        steps: list[int] = []
        while state != init:
            _, state, action, _ = best[state]
            steps.append(action)
        return tuple(reversed(steps))

    init = problem.init
    landmarks = LandmarkBound(problem.landmarks, len(actions))
    hits = landmarks.hits
    # state -> (cost so far, predecessor on a cheapest known path, action from it,
    # the landmarks every path found to it has hit)
    best: dict[int, tuple[int, int, int, int]] = {init: (0, init, -1, 0)}
    h0 = bound(init)
    queue: list[tuple[int, int, int]] = [] if h0 is None else [
        (max(h0, landmarks.left(0)), 0, init)]
    expansions = 0
    successors = SuccessorIndex(actions)
    pruning = StubbornSets(problem, successors) if prune and problem.actions else None
    candidates: list[tuple[int, tuple[int, int, int, int, int]]] = []
    while queue:
        _, negative_cost, state = heapq.heappop(queue)
        cost, _, _, hit = best[state]
        if -negative_cost > cost:
            continue  # a cheaper path to this state was queued later
        if goal & state == goal and not ngoal & state:
            return result(SearchStatus.OPTIMAL, cost, plan_to(state))
        expansions += 1
        if len(best) > max_states:
            return result(SearchStatus.LIMIT)
        if expansions % _CHECK_EVERY == 0 and (
                (deadline is not None and time.monotonic() >= deadline) or should_stop()):
            return result(SearchStatus.STOPPED)
        if pruning is not None:
            chosen = pruning.stubborn(state)
            if chosen is None:
                pruning = None  # it did not pay: expand everything from now on
            else:  # T holds many inapplicable actions: filter the few indexed ones
                candidates = [entry for entry in successors.candidates(state)
                              if chosen >> entry[0] & 1]
        for index, (pre, npre, add, keep, action_cost) in (
                successors.candidates(state) if pruning is None else candidates):
            if state & pre == pre and not state & npre:
                successor = (state & keep) | add
                successor_cost = cost + action_cost
                successor_hit = hit | hits[index]
                known = best.get(successor)
                if known is not None:
                    successor_hit &= known[3]
                    if successor_cost >= known[0]:
                        if successor_hit != known[3]:
                            best[successor] = (*known[:3], successor_hit)
                        continue
                h = bound(successor)
                if h is None:
                    continue
                best[successor] = (successor_cost, state, index, successor_hit)
                heapq.heappush(queue, (successor_cost + max(h, landmarks.left(successor_hit)),
                                       -successor_cost, successor))
    return result(SearchStatus.UNSOLVABLE)


class LandmarkBound:
    """The path-dependent landmark bound of LM-A* (Karpas & Domshlak 2009).

    Every plan contains an action of each landmark (a cut of LM-cut in the
    initial state). A landmark that some path to a state s has not hit must be
    hit after s, by every plan that continues from s; so the cost shares of
    the landmarks outside the intersection of the hit sets of all paths found
    to s bound the cost still to pay. The shares partition the action costs
    (an action pays at most its cost over all cuts it is in), hence the bound
    is admissible; it is not consistent (a hit set only shrinks as paths are
    found), which A* absorbs by reopening states reached more cheaply. Where
    LM-cut's value is close to the optimum this prunes hard: kitchen 0+2, view
    2 (1308 candidate actions, LM-cut 12, optimum 13) is settled with 150 000
    states, not in 1 500 000 with the goal-count bound alone.
    """

    def __init__(self, landmarks: Sequence[tuple[tuple[int, ...], int]], actions: int) -> None:
        self.hits = [0] * actions  # action -> the landmarks it hits (bit set)
        for number, (cut, _) in enumerate(landmarks):
            for action in cut:
                self.hits[action] |= 1 << number
        self._all = (1 << len(landmarks)) - 1
        self._shares = [share for _, share in landmarks]
        same = set(self._shares)
        self._uniform = same.pop() if len(same) == 1 else None
        self._left: dict[int, int] = {}

    def left(self, hit: int) -> int:
        """The cost shares of the landmarks not in ``hit``."""
        if not self._all:
            return 0
        if self._uniform is not None:
            return self._uniform * (self._all & ~hit).bit_count()
        found = self._left.get(hit)
        if found is None:
            found = sum(self._shares[number] for number in members(self._all & ~hit))
            self._left[hit] = found
        return found


