"""Fact landmarks of one fluent, by backchaining over its first achievers.

A fact landmark of reaching fluent t from a state s is a fluent that every
plan from s to t makes true on the way. Backchaining finds some of them
(Porteous, Sebastia and Hoffmann 2001; the first-achiever refinement of
Richter, Helmert and Westphal 2008): the *first achievers* of t are the
actions that add t and can run before t first holds, in the delete
relaxation (their preconditions are reached without any action that adds t);
a fluent every first achiever requires is a landmark of t, and the argument
repeats on it. Every step is sound: a plan reaches t a first time, by a first
achiever, whose preconditions hold just before.

IPC termes: the tower of height 3 at a position needs height 2 there first,
and height 1 before that (each block goes on the one before it), while the
robot's position and the stairs beside the tower differ from plan to plan (no
landmark). The goal agenda (:mod:`vbp_asp.solver.agenda`) reaches a goal's
landmarks one chunk at a time before the goal itself.
"""

from __future__ import annotations

from collections.abc import Collection, Iterable

from vbp_asp.task.ground import GroundTask


class Backchaining:
    """The landmark chains of one ground task's fluents (STRIPS preconditions and
    adds; deletes and negative preconditions ignored), from any state."""

    def __init__(self, ground: GroundTask) -> None:
        self._ground = ground
        self._by_pre: dict[int, list[int]] = {}
        self.achievers: dict[int, list[int]] = {}  # per fluent, the actions adding it
        self.deleters: dict[int, set[int]] = {}  # per fluent, the actions deleting it
        for index, (pre, add, delete) in enumerate(zip(ground.pre, ground.add, ground.delete)):
            for fluent in set(pre):
                self._by_pre.setdefault(fluent, []).append(index)
            for fluent in add:
                self.achievers.setdefault(fluent, []).append(index)
            for fluent in delete:
                self.deleters.setdefault(fluent, set()).add(index)

    def closure(self, state: Iterable[int], banned: Collection[int] = ()) -> set[int]:
        """The fluents the delete relaxation reaches from ``state`` with the
        actions outside ``banned``."""
        pre, add = self._ground.pre, self._ground.add
        reached = set(state)
        missing = [len(set(p)) for p in pre]
        for fluent in reached:
            for index in self._by_pre.get(fluent, ()):
                missing[index] -= 1
        ready = [index for index, left in enumerate(missing) if left == 0]
        while ready:
            index = ready.pop()
            if index in banned:
                continue
            for fluent in add[index]:
                if fluent not in reached:
                    reached.add(fluent)
                    for waiting in self._by_pre.get(fluent, ()):
                        missing[waiting] -= 1
                        if missing[waiting] == 0:
                            ready.append(waiting)
        return reached

    def landmarks(self, state: Collection[int], target: int, most: int = 64) -> list[int]:
        """Fact landmarks of reaching ``target`` from ``state`` that are false in
        it, each after the landmarks it needs (deepest first), ``target`` not
        among them; at most ``most`` are looked for."""
        order: list[int] = []
        seen = {target}

        def visit(fluent: int) -> None:
            for needed in sorted(self._shared(state, fluent)):
                if needed not in seen and len(seen) < most:
                    seen.add(needed)
                    visit(needed)
                    order.append(needed)

        visit(target)
        return order

    def _shared(self, state: Collection[int], fluent: int) -> set[int]:
        """The preconditions every first achiever of ``fluent`` has, false in ``state``."""
        achievers = self.achievers.get(fluent, [])
        before = self.closure(state, set(achievers))
        shared: set[int] | None = None
        for index in achievers:
            pre = set(self._ground.pre[index])
            if pre <= before:
                shared = pre if shared is None else shared & pre
        return {f for f in shared or () if f not in state}
