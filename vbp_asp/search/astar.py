"""A* over a ground task's state space: mode O's lower-bound prover.

clingo proves a cost U optimal by refuting "cost < U" over every plan of up to
floor((U-1)/c_min) steps; on a small ground task with long plans that
refutation must rule out every ordering of the plan's actions and can take
minutes, although the task has few reachable states. The pinned last view of
a view-based run is the typical case: kitchen 1+5, view 3 has 28 candidate
actions, a 26-step optimum and 46 000 reachable states, which the search
settles in under a second.

:func:`astar` is :func:`vbp_asp.search.best_first.best_first` on the ground
task clingo grounded (the same candidate actions: after reachability,
relevance and MODIFY's pins) with the queue key (f, -g, state): f = g + the
larger of the goal-count bound ``c_min * ceil(open goal literals / k)`` (k:
the most goal literals one action makes true) and, where the problem carries
LM-cut's landmarks (mode O), the path-dependent :class:`LandmarkBound`; of
equal f, the deepest state first. Both bounds are admissible and states
reached more cheaply are reopened, so the first goal state taken from the
queue is reached at minimal cost, also with zero-cost actions; an empty queue
proves that no reachable state satisfies the goal. Negative action costs are
not searched. With conditional effects and derived atoms the successors come
from :mod:`vbp_asp.search.adl`, and neither landmarks nor stubborn sets are
used (both read STRIPS actions). Strong stubborn sets
(:class:`vbp_asp.search.pruning.StubbornSets`) prune the interleavings of independent actions without losing an optimal
plan: kitchen 3+5's last view has 1 021 000 states without them, 1 047 with
them.

The search contributes the minimal cost (a lower bound that is exact) and a
plan of that cost; :mod:`vbp_asp.solver.optimal` proves clingo's incumbent
with the former, or, when clingo has none that cheap, takes the latter. It is
bounded by a number of states, so its outcome does not depend on the machine's
speed; :mod:`vbp_asp.search.prover` runs it in process and in a child process
next to clingo. Mode S uses it on small tasks
(:func:`vbp_asp.solver.satisficing.settled_small`).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence

from vbp_asp.search.best_first import Candidates, Priority, best_first
from vbp_asp.search.problem import SearchProblem, SearchResult
from vbp_asp.search.pruning import StubbornSets, SuccessorIndex, members

#: How many expansions pass between two looks at the clock and the stop request.
_CHECK_EVERY = 256


def astar(problem: SearchProblem, max_states: int, deadline: float | None = None,
          should_stop: Callable[[], bool] = lambda: False, prune: bool = True) -> SearchResult:
    """A* from the initial state; see the module docstring for the bound and
    :class:`vbp_asp.search.pruning.StubbornSets` for the pruning (``prune``)."""
    started = time.monotonic()
    actions = problem.stepping()
    landmarks = LandmarkBound(problem.landmarks, len(actions))
    priority = _priority(problem, landmarks)

    def stop() -> bool:
        return (deadline is not None and time.monotonic() >= deadline) or should_stop()

    successors = SuccessorIndex(actions)
    candidates = _candidates(problem, successors, prune) if problem.adl is None else \
        problem.adl.candidates(problem.actions)  # no stubborn sets: they read STRIPS actions
    found = best_first(problem.init, problem.goal, problem.ngoal,
                       priority(problem.init, 0, 0), candidates,
                       priority, marks=landmarks.hits, max_nodes=max_states, stop=stop,
                       check_every=_CHECK_EVERY)
    return SearchResult(found.status, found.cost, found.plan(), len(found.nodes),
                        time.monotonic() - started, problem.guidance)


def _priority(problem: SearchProblem, landmarks: LandmarkBound) -> Priority:
    """The queue entry (f, -g, state), of equal f the deepest first, with
    f = g + the larger of :meth:`SearchProblem.goal_bound` and the landmark
    bound; None where the goal bound says no plan. The goal bound is written
    out here: this runs for every new state."""
    goal, ngoal = problem.goal, problem.ngoal
    c_min, k = problem.goal_count()
    left = landmarks.left

    def priority(state: int, g: int, hit: int) -> tuple[int, int, int] | None:
        open_literals = (goal & ~state).bit_count() + (ngoal & state).bit_count()
        if open_literals == 0:
            h = 0
        elif k == 0:
            return None
        else:
            h = c_min * -(-open_literals // k)
        return (g + max(h, left(hit)), -g, state)

    def goal_count_only(state: int, g: int, _hit: int) -> tuple[int, int, int] | None:
        open_literals = (goal & ~state).bit_count() + (ngoal & state).bit_count()
        if open_literals == 0:
            return (g, -g, state)
        if k == 0:
            return None
        return (g + c_min * -(-open_literals // k), -g, state)
    return priority if problem.landmarks else goal_count_only


def _candidates(problem: SearchProblem, successors: SuccessorIndex, prune: bool) -> Candidates:
    """The indexed actions of a state, with ``prune`` only those of its stubborn set."""
    if not prune or not problem.actions:
        return successors.candidates
    pruning: StubbornSets | None = StubbornSets(problem, successors)

    def candidates(state: int) -> list[tuple[int, tuple[int, int, int, int, int]]]:
        nonlocal pruning
        if pruning is not None:
            chosen = pruning.stubborn(state)
            if chosen is not None:  # T holds many inapplicable actions: filter the indexed ones
                return [entry for entry in successors.candidates(state)
                        if chosen >> entry[0] & 1]
            pruning = None  # it did not pay: expand everything from now on
        return successors.candidates(state)
    return candidates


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
