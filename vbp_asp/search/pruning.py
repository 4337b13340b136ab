"""Pruning for the state-space searches (:mod:`vbp_asp.search.best_first`).

:class:`SuccessorIndex` narrows the actions tested in a state to those filed
under its true fluents; :class:`StubbornSets` prunes the interleavings of
independent actions and keeps an optimal plan. Both work on the bit-mask form
of a ground task (:class:`vbp_asp.search.problem.SearchProblem`).
"""

from __future__ import annotations

from itertools import compress
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from vbp_asp.search.problem import SearchProblem


class SuccessorIndex:
    """The actions worth testing in a state: each action is filed under one of
    its preconditions (the lowest fluent), so a state looks only at the actions
    filed under its true fluents, plus those without preconditions: kitchen
    0+2, view 2 tests 305 of its 1 308 candidate actions per state."""

    def __init__(self, actions: list[tuple[int, int, int, int, int]]) -> None:
        self._free: list[tuple[int, tuple[int, int, int, int, int]]] = []
        #: the lowest precondition's bit -> the actions filed under it
        self._filed: dict[int, list[tuple[int, tuple[int, int, int, int, int]]]] = {}
        for index, action in enumerate(actions):
            pre = action[0]
            if pre:
                self._filed.setdefault(pre & -pre, []).append((index, action))
            else:
                self._free.append((index, action))
        self._keys = 0
        for key in self._filed:
            self._keys |= key

    def candidates(self, state: int) -> list[tuple[int, tuple[int, int, int, int, int]]]:
        """The actions filed under the true fluents of ``state``, lowest fluent first."""
        found = list(self._free)
        filed, keys = self._filed, state & self._keys
        while keys:  # members(keys), written out: this runs once per expansion
            low = keys & -keys
            found += filed[low]
            keys ^= low
        return found


def bit_set(indices: list[int]) -> int:
    """The bit set of ``indices``, built in one pass: OR-ing one bit at a time
    into a growing set copies it each time, which is quadratic over tens of
    thousands of actions (0.25 s of a 47 000-action task)."""
    if not indices:
        return 0
    buffer = bytearray((max(indices) >> 3) + 1)
    for index in indices:
        buffer[index >> 3] |= 1 << (index & 7)
    return int.from_bytes(buffer, "little")


#: Turns the digits of ``bin(mask)`` into bytes 0 and 1 for ``itertools.compress``.
_DIGITS = bytes.maketrans(b"01", b"\0\1")
#: A mask with at least one set bit per this many positions is read through its
#: binary digits; a sparser one bit by bit.
_DENSE = 8


def members(mask: int) -> list[int]:
    """The indices of the set bits of ``mask``, lowest first.

    Each step of the bit-by-bit loop copies the whole integer, so a dense mask
    (a state: the kitchen's hold half their ~200 fluents) is read through its
    binary digits instead, in C (the kitchen catalog's 150 000 calls, SSS and
    OSO: 117 ms, against 184 ms bit by bit)."""
    if mask.bit_count() * _DENSE < mask.bit_length():
        found = []
        while mask:
            low = mask & -mask
            found.append(low.bit_length() - 1)
            mask ^= low
        return found
    digits = bin(mask)[:1:-1].encode().translate(_DIGITS)
    return list(compress(range(len(digits)), digits))


class StubbornSets:
    """Strong stubborn sets (Wehrle & Helmert 2014): partial-order pruning that
    keeps an optimal plan reachable, so A* stays optimal.

    In a state s that is not a goal, the set T starts with every action that
    makes one open goal literal true; an inapplicable action of T brings the
    achievers of one of its unsatisfied preconditions (a necessary enabling
    set), an applicable one every action it interferes with (one disables or
    conflicts with the other). Only the applicable actions of T are expanded.
    Independent sub-tasks, whose interleavings make up most of a pinned view's
    states, are then expanded in one order: kitchen 3+5's last view has
    1 020 000 states without pruning, 1 751 with it.

    Computing T costs time; where it prunes little (kitchen 0+2, view 2: 7 %
    of the applicable actions), :meth:`stubborn` gives up after a trial of
    :data:`TRIAL` states and returns None, as Fast Downward's minimum pruning
    ratio does. In Python, T costs far more per state than generating the
    successors it saves, so the ratio required is higher than Fast Downward's
    20 %: kitchen 1+2, view 2 (1308 candidate actions) prunes 32 % and is
    settled in 14.8 s if pruning is kept, 4.6 s once the trial gives it up;
    2+5, view 2 prunes 78 % and needs it (2.3 s; more than 1 500 000 states
    without).
    """

    TRIAL = 1000
    MIN_RATIO = 0.5

    def __init__(self, problem: SearchProblem, successors: SuccessorIndex) -> None:
        self._actions = problem.actions
        self._successors = successors
        self._goal, self._ngoal = problem.goal, problem.ngoal
        width = max([problem.goal.bit_length(), problem.ngoal.bit_length(),
                     problem.init.bit_length()]
                    + [max(p.bit_length(), q.bit_length(), a.bit_length(), d.bit_length())
                       for p, q, a, d, _ in problem.actions])
        # fluent -> the actions adding it, deleting it, with it as a precondition, with
        # it as a negative one: each as a bit set of action indices
        filed: tuple[list[list[int]], ...] = tuple([[] for _ in range(width)] for _ in range(4))
        for index, (pre, npre, add, delete, _) in enumerate(problem.actions):
            for table, mask in zip(filed, (add, delete, pre, npre)):
                for fluent in members(mask):
                    table[fluent].append(index)
        self._adders, self._deleters, self._needers, self._forbidders = (
            [bit_set(indices) for indices in table] for table in filed)
        self._interference: dict[int, int] = {}
        self._seen = self._kept = self._states = 0

    def _interferes(self, index: int) -> int:
        """Actions that disable ``index``, that it disables, or that conflict with it."""
        found = self._interference.get(index)
        if found is None:
            pre, npre, add, delete, _ = self._actions[index]
            found = 0
            for fluent in members(delete):  # it disables users, conflicts with adders
                found |= self._needers[fluent] | self._adders[fluent]
            for fluent in members(add):
                found |= self._forbidders[fluent] | self._deleters[fluent]
            for fluent in members(pre):  # others disable it
                found |= self._deleters[fluent]
            for fluent in members(npre):
                found |= self._adders[fluent]
            found &= ~(1 << index)
            self._interference[index] = found
        return found

    def stubborn(self, state: int) -> int | None:
        """T for a non-goal ``state`` as a bit set of action indices, or None once
        the trial showed that pruning does not pay."""
        open_goal = self._goal & ~state
        if open_goal:
            chosen = self._adders[(open_goal & -open_goal).bit_length() - 1]
        else:
            true_ngoal = self._ngoal & state
            chosen = self._deleters[(true_ngoal & -true_ngoal).bit_length() - 1]
        todo = chosen
        while todo:
            low = todo & -todo
            todo ^= low
            index = low.bit_length() - 1
            pre, npre, _, _, _ = self._actions[index]
            missing = pre & ~state
            if missing:
                new = self._adders[(missing & -missing).bit_length() - 1]
            elif npre & state:
                blocking = npre & state
                new = self._deleters[(blocking & -blocking).bit_length() - 1]
            else:
                new = self._interferes(index)
            new &= ~chosen
            chosen |= new
            todo |= new
        if self._states < self.TRIAL:
            self._states += 1
            applicable = [index for index, (p, q, _, _, _) in self._successors.candidates(state)
                          if state & p == p and not state & q]
            self._seen += len(applicable)
            self._kept += sum(1 for index in applicable if chosen >> index & 1)
            if self._states == self.TRIAL and self._seen and \
                    self._kept > (1 - self.MIN_RATIO) * self._seen:
                return None
        return chosen
