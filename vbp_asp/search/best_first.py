"""The one best-first search loop over the bit-set states of a ground task.

:func:`best_first` pops the queue entry of least key, skips it if its state
has since been reached more cheaply, stops at a goal state, and expands the
state: every candidate action that applies gives a successor, which is kept if
it is new or reached more cheaply than before (then it is reopened), unless
the priority function prunes it. What differs between the searches is passed
in:

- the successor generator ``candidates(state)``: (action index, step) pairs to
  try, e.g. the successor index filtered by a stubborn set, FF's helpful
  actions, or an allowed subset;
- the priority ``priority(state, g, label)``: the queue entry of a successor,
  or None to prune it (no plan from there, or its bound exceeds the cost
  sought); the entry orders the queue and ends with ``-g`` and the state;
- path labels ``marks`` (LM-A*'s landmark hit sets, one bit set per action):
  along a path a label is the union of the marks of its actions; a state's
  label is the intersection over every path found to it, so a path that is
  not cheaper only narrows it, and a cheaper one reopens the state;
- limits: a number of nodes (checked before each expansion, or, ``eager_limit``,
  as each node is added), a ``stop`` check every ``check_every`` expansions,
  and :class:`Halt`, which any hook may raise (e.g. an evaluation budget);
- ``exhaust``: go on past goal states, without expanding them, until the
  queue is empty; the nodes found are then the region searched.

A node is a state. A search over (state, something gathered along the path)
pairs, such as :func:`vbp_asp.search.fewest_objects.fewest_objects`'s objects,
puts what it gathers into bits above the task's fluents, added by its actions
and never deleted.

The loop is the hot path of mode O's prover (up to 3 000 000 states in a
child process), so the step, the duplicate test and the label are written out
in it, and the hooks are called once per expansion (``candidates``) and once
per new or cheaper successor (``priority``), never per candidate action.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable, Iterable, Sequence
from heapq import heappop, heappush
from typing import NamedTuple

from vbp_asp.search.problem import SearchStatus

#: An action in stepping form (:meth:`vbp_asp.search.problem.SearchProblem.stepping`).
Step = tuple[int, int, int, int, int]
Candidates = Callable[[int], Iterable[tuple[int, Step]]]
Priority = Callable[[int, int, int], "tuple[int, ...] | None"]


class Halt(Exception):
    """Raised by a hook of :func:`best_first` to end the search (STOPPED)."""


class Outcome(NamedTuple):
    """How :func:`best_first` ended. ``goal``: the goal state taken from the
    queue (status OPTIMAL: minimal cost where the priority is admissible);
    ``nodes``: state -> (g, parent, action index, label) of every state found."""

    status: SearchStatus
    init: int
    goal: int | None
    nodes: dict[int, tuple[int, int, int, int]]

    @property
    def cost(self) -> int | None:
        return None if self.goal is None else self.nodes[self.goal][0]

    def plan(self) -> tuple[int, ...]:
        """The action indices from the start to :attr:`goal` (empty: no goal)."""
        if self.goal is None:
            return ()
        steps, state = [], self.goal
        while state != self.init:
            _, state, action, _ = self.nodes[state]
            steps.append(action)
        return tuple(reversed(steps))


def best_first(init: int, goal: int, ngoal: int, start: tuple[int, ...] | None,
               candidates: Candidates, priority: Priority, *,
               marks: Sequence[int] | None = None, exhaust: bool = False,
               max_nodes: int | None = None, eager_limit: bool = False,
               stop: Callable[[], bool] | None = None, check_every: int = 256) -> Outcome:
    """Best-first search from ``init`` to a state with every bit of ``goal`` and
    none of ``ngoal``; ``start``: the queue entry of ``init`` (None: nothing to
    search). See the module docstring for the parameters."""
    nodes: dict[int, tuple[int, int, int, int]] = {init: (0, init, -1, 0)}
    if start is None:
        return Outcome(SearchStatus.UNSOLVABLE, init, None, nodes)
    if marks is None:
        marks = defaultdict(int)  # no labels: every action marks nothing
    limit = -1 if max_nodes is None else max_nodes
    late_limit = limit >= 0 and not eager_limit
    eager_limit = limit >= 0 and eager_limit
    queue = [start]
    expansions = 0
    get = nodes.get
    try:
        while queue:
            entry = heappop(queue)
            state = entry[-1]
            g, _, _, label = nodes[state]
            if -entry[-2] > g:
                continue  # a cheaper path to this state was queued later
            if goal & state == goal and not ngoal & state:
                if exhaust:
                    continue
                return Outcome(SearchStatus.OPTIMAL, init, state, nodes)
            expansions += 1
            if late_limit and len(nodes) > limit:
                return Outcome(SearchStatus.LIMIT, init, None, nodes)
            if stop is not None and expansions % check_every == 0 and stop():
                return Outcome(SearchStatus.STOPPED, init, None, nodes)
            for index, (pre, npre, add, keep, cost) in candidates(state):
                if state & pre == pre and not state & npre:
                    successor = (state & keep) | add
                    g_next = g + cost
                    successor_label = label | marks[index]
                    known = get(successor)
                    if known is not None:
                        successor_label &= known[3]
                        if g_next >= known[0]:
                            if successor_label != known[3]:
                                nodes[successor] = (*known[:3], successor_label)
                            continue
                    queued = priority(successor, g_next, successor_label)
                    if queued is None:
                        continue
                    nodes[successor] = (g_next, state, index, successor_label)
                    if eager_limit and known is None and len(nodes) > limit:
                        return Outcome(SearchStatus.LIMIT, init, None, nodes)
                    heappush(queue, queued)
    except Halt:
        return Outcome(SearchStatus.STOPPED, init, None, nodes)
    return Outcome(SearchStatus.UNSOLVABLE, init, None, nodes)
