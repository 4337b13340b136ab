"""The state-space problem: a ground task as bit masks, and how a search ends.

:class:`SearchProblem` holds a :class:`vbp_asp.task.ground.GroundTask` as
numbers: a state is an int whose bit i says that fluent i holds, an action is
(pre, npre, add, del, cost) as masks and its cost. It is picklable and
clingo-free, so a forked child can search it (:mod:`vbp_asp.search.prover`).
Its goal-count bound (:meth:`SearchProblem.goal_bound`) is the lower bound
every search of this package prunes with. :class:`SearchResult` and
:class:`SearchStatus` say how one search ended; :func:`budget` lowers a state
budget where many actions make each state dear.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Sequence
from enum import Enum
from typing import NamedTuple

from vbp_asp.search.adl import AdlDynamics
from vbp_asp.task.ground import GroundTask


def budget(states: int, work: int, actions: int) -> int:
    """``states``, or fewer where each state has many actions to test:
    at most ``work // actions``."""
    return max(1, min(states, work // max(1, actions)))


class SearchStatus(str, Enum):
    """How one search ended."""

    OPTIMAL = "optimal"        # a goal state at minimal cost
    UNSOLVABLE = "unsolvable"  # every reachable state expanded, none satisfies the goal
    LIMIT = "limit"            # the state budget ran out
    STOPPED = "stopped"        # time ran out or the caller stopped it


class SearchResult(NamedTuple):
    """``cost`` and ``plan`` (indices of ground actions): a minimal-cost plan
    (OPTIMAL only); ``states``: how many distinct states were generated;
    ``guidance``: the lower bound that guided the search, in words."""

    status: SearchStatus
    cost: int | None = None
    plan: tuple[int, ...] = ()
    states: int = 0
    seconds: float = 0.0
    guidance: str = ""


class SearchProblem(NamedTuple):
    """A ground task as bit masks over fluent numbers (picklable, clingo-free)."""

    actions: tuple[tuple[int, int, int, int, int], ...]  # (pre, npre, add, del, cost)
    init: int
    goal: int
    ngoal: int
    #: Disjunctive action landmarks of the initial state with their cost shares
    #: (LM-cut's cuts, :meth:`with_landmarks`); empty: the goal-count bound only.
    landmarks: tuple[tuple[tuple[int, ...], int], ...] = ()
    #: False where the ground task is not exact (``GroundTask.exact``): no search.
    exact: bool = True
    #: Conditional effects and derived atoms (:mod:`vbp_asp.search.adl`); None: STRIPS.
    adl: AdlDynamics | None = None

    @staticmethod
    def of(ground: GroundTask) -> SearchProblem:
        actions = tuple((_mask(p), _mask(q), _mask(a), _mask(d), c) for p, q, a, d, c in zip(
            ground.pre, ground.npre, ground.add, ground.delete, ground.cost))
        adl = None if ground.strips else AdlDynamics(ground)
        init = _mask(ground.init) if adl is None else adl.closure(_mask(ground.init))
        return SearchProblem(actions, init, _mask(ground.goal), _mask(ground.ngoal),
                             exact=ground.exact, adl=adl)

    def with_nogoods(self, nogoods: Sequence[Collection[int]], fluents: int) -> SearchProblem:
        """The same task in which every plan escapes each nogood (a set of action
        indices): nogood i gets the new fluent ``fluents + i``, which every action
        outside it adds and the goal requires. The searches then need nothing of
        their own for the recovering planner's nogoods (``nogoods.lp`` is the
        same rule in ASP); the goal-count bound stays admissible."""
        if not nogoods:
            return self
        actions = list(self.actions)
        goal = self.goal
        for number, nogood in enumerate(nogoods):
            bit = 1 << (fluents + number)
            goal |= bit
            for index, (pre, npre, add, delete, cost) in enumerate(actions):
                if index not in nogood:
                    actions[index] = (pre, npre, add | bit, delete, cost)
        return self._replace(actions=tuple(actions), goal=goal)

    def with_landmarks(self, cuts: Sequence[Sequence[int]],
                       shares: Sequence[int]) -> SearchProblem:
        """The same task with LM-cut's cuts (action indices) and their cost
        shares, for :func:`astar`'s landmark bound."""
        return self._replace(landmarks=tuple((tuple(cut), share)
                                             for cut, share in zip(cuts, shares) if share > 0))

    @property
    def guidance(self) -> str:
        """The lower bound :func:`astar` uses on this problem, in words."""
        if self.landmarks:
            return "admissible bound: the larger of goal count and LM-cut's landmarks"
        return "consistent goal-count bound"

    @property
    def per_state(self) -> int:
        """What one expansion tests: every action, and with derived atoms every
        ground rule of the fixpoint each successor needs (the unit of
        :func:`budget`'s work)."""
        return len(self.actions) + (0 if self.adl is None else self.adl.rules)

    @property
    def searchable(self) -> bool:
        """A* needs an exact ground task (no free effect) and non-negative costs."""
        return self.exact and all(action[4] >= 0 for action in self.actions)

    def stepping(self) -> list[tuple[int, int, int, int, int]]:
        """The actions as (pre, npre, add, keep, cost), keep = ~del: applicable iff
        state & pre == pre and not state & npre; successor (state & keep) | add,
        as in PDDL (an atom both added and deleted holds)."""
        return [(pre, npre, add, ~delete, cost) for pre, npre, add, delete, cost in self.actions]

    def goal_count(self) -> tuple[int, int]:
        """(c_min, k) of :meth:`goal_bound`: the least action cost and the most
        goal literals one action can make true (with conditional effects or
        derived goal atoms: all of them)."""
        goal, ngoal = self.goal, self.ngoal
        c_min = min((action[4] for action in self.actions), default=0)
        if self.adl is not None:
            return c_min, max(1, goal.bit_count() + ngoal.bit_count())
        k = max(((add & goal).bit_count() + (delete & ngoal).bit_count()
                 for _, _, add, delete, _ in self.actions), default=0)
        return c_min, k

    def goal_bound(self) -> Callable[[int], int | None]:
        """The consistent lower bound on a state's cost to the goal,
        c_min * ceil(open goal literals / k); None: no plan from that state."""
        goal, ngoal = self.goal, self.ngoal
        c_min, k = self.goal_count()

        def bound(state: int) -> int | None:
            open_literals = (goal & ~state).bit_count() + (ngoal & state).bit_count()
            if open_literals == 0:
                return 0
            if k == 0:
                return None
            return c_min * -(-open_literals // k)
        return bound


def unsolvable_reason(result: SearchResult) -> str:
    """The reason of an ``unsolvable`` outcome proven by an exhausted search."""
    return (f"no reachable state satisfies the goal (exhaustive search of all "
            f"{result.states} states of the ground task)")


def _mask(fluents: tuple[int, ...]) -> int:
    mask = 0
    for fluent in fluents:
        mask |= 1 << fluent
    return mask
