"""Interchangeable candidate actions, one choice per step for each group.

Two candidates with the same adds, deletes, negative preconditions and cost
(and in the same nogoods) can stand in for each other in any plan wherever
the preconditions of either hold: they differ only in parameters that occur
in positive preconditions alone, such as the kitchen's ``pour ?l ?from ?to ?p
?h``, whose ``?p`` (where ``?to`` stands) and ``?h`` no effect mentions. The
ground step programs would otherwise hold one choice atom per instance and
per step (in the kitchen scene grown three times, 10 044 of view 2's 11 436
candidates are such ``pour`` instances in 324 groups), and clasp would branch
over instances that make the same plan.

So a group of two or more has one *representative*, its first member in aid
order, the only one that ``exists_step.lp`` and ``sequential.lp`` may choose.
Its preconditions are those every member has (``pre`` minus ``opre``), plus
one constraint per step: the rest of some member's preconditions holds where
it runs. That is one rule per group and step, where the instances had one
choice, its precondition checks and its chain links each. A model's
representative stands for the first member that can run there
(:func:`pick_members`; ``groups_show.lp`` does the same for the clingo
pipeline), so every plan names real actions. The ground task
(:class:`~vbp_asp.task.ground.GroundTask`), and with it the state-space
searches and LM-cut, keeps every instance.

An exact invariant can decide a group's check. When every member's rest is
one fluent of an exactly-one mutex group E (:func:`vbp_asp.asp.grounding.mutex_groups`),
some member runs exactly where none of the fluents X of E that no member has
holds: one fluent of E holds in every reachable state, and if it is not in X
a member has it. The kitchen's ``pour ?l ?from ?to ?p ?h`` in view 2 is one:
?to is inside exactly one thing, and pouring needs it inside a place, not the
hand, so X = {(inside ?to robot_hand)}. Such a group is *implied*: its
representative is checked for X (``altnot(A,F)``: F must not hold where it
runs) and its step programs chain X, not the rest of every member (kitchen
k = 4, goal 0+2, view 2: 1 152 groups, 1 fluent each instead of 39). Where the
one-fluent rests of some members cover all of E, some member runs everywhere:
X is empty, nothing is checked.
Which member an implied representative stands for is the state's choice, so a
union of plans (:meth:`vbp_asp.asp.session.HorizonSession.plan_union`) takes
all its members: in the next view the container may stand elsewhere. The
clingo pipeline's programs (``groups_show.lp`` names the member in clingo)
imply no group.

A task with conditional effects or derived atoms is not grouped: its
encodings read each action's effects from ``ceff/2`` and its derived reads
from ``dsupp/2``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from clingo import Function, Number, Symbol

from vbp_asp.task.ground import GroundTask
from vbp_asp.task.model import Nogoods


@dataclass(frozen=True)
class ActionGroups:
    """The groups of interchangeable candidates of a ground task.

    ``rep[i]`` is the representative of action ``i`` (``i`` itself when its
    group has one member); ``members[r]`` lists the members of the group of
    representative ``r`` in aid order (``r`` first), for groups of two or more;
    ``common[r]`` the preconditions every member of that group has.
    """

    rep: tuple[int, ...]
    members: dict[int, tuple[int, ...]]
    common: dict[int, frozenset[int]]
    #: The implied groups (the module docstring): representative -> the fluents
    #: none of which may hold where it runs (empty: nothing to check).
    implied: dict[int, frozenset[int]] = dataclasses.field(default_factory=dict)

    def merged(self) -> int:
        """How many candidates are never chosen themselves (not representatives)."""
        return sum(len(group) - 1 for group in self.members.values())

    def mentioned(self, rep: int, task: GroundTask) -> set[int]:
        """The preconditions the step programs check for ``rep``: of every member
        of its group, or the common ones and those it excludes if it is implied."""
        if rep in self.implied:
            return {*self.common[rep], *self.implied[rep]}
        return {f for member in self.members.get(rep, (rep,)) for f in task.pre[member]}

    def named(self) -> ActionGroups:
        """These groups with none implied: for programs that name each member in clingo."""
        return dataclasses.replace(self, implied={})

    def with_invariants(self, task: GroundTask,
                        exact: Callable[[], Iterable[frozenset[int]]]) -> ActionGroups:
        """These groups with the implied ones marked; ``exact`` gives the
        exactly-one mutex groups (fluent numbers), asked only if some member's
        rest is one fluent."""
        rests = {r: [set(task.pre[m]) - self.common[r] for m in group]
                 for r, group in self.members.items()}
        singles = {r: {f for rest in group if len(rest) == 1 for f in rest}
                   for r, group in rests.items()}
        if not any(singles.values()):
            return self
        containing: dict[int, list[frozenset[int]]] = {}
        for group in exact():
            for fluent in group:
                containing.setdefault(fluent, []).append(group)
        implied: dict[int, frozenset[int]] = {}
        for r, fluents in singles.items():
            around = {group for f in fluents for group in containing.get(f, ())}
            if any(group <= fluents for group in around):
                implied[r] = frozenset()  # some member runs in every reachable state
            elif all(len(rest) == 1 for rest in rests[r]):
                left = [group - fluents for group in around if fluents <= group]
                if left:
                    implied[r] = min(left, key=lambda x: (len(x), sorted(x)))
        return dataclasses.replace(self, implied=implied)


def action_groups(task: GroundTask, nogoods: Nogoods = ()) -> ActionGroups:
    """Group the candidates of a STRIPS ground task (see the module docstring)."""
    first: dict[tuple, int] = {}
    rep: list[int] = []
    members: dict[int, list[int]] = {}
    for i, action in enumerate(task.actions):
        key = (frozenset(task.add[i]), frozenset(task.delete[i]), frozenset(task.npre[i]),
               task.cost[i], tuple(n for n, nogood in enumerate(nogoods) if action in nogood))
        r = first.setdefault(key, i)
        rep.append(r)
        members.setdefault(r, []).append(i)
    groups = {r: tuple(group) for r, group in members.items() if len(group) > 1}
    common = {r: frozenset.intersection(*(frozenset(task.pre[m]) for m in group))
              for r, group in groups.items()}
    return ActionGroups(tuple(rep), groups, common)


def group_facts(groups: ActionGroups, task: GroundTask, actions: tuple[Symbol, ...],
                fluents: tuple[Symbol, ...]) -> list[Symbol]:
    """The facts of the groups (``actions``/``fluents``: clingo's symbols, by index):
    ``grouped(A)`` per representative of a group that is not implied, ``merged(B)``
    per other member, ``altnot(A,F)`` for the fluents an implied one excludes,
    ``opre(A,F)`` for the representative's preconditions beyond the common ones,
    ``member(A,I,B)`` (I from 1, aid order) and ``altpre(A,I,F)`` for member I's;
    ``alt1(A,F)`` for a member whose rest is F alone, ``altn(A,I)`` for one
    whose rest has several fluents, and ``alts(A)`` if no member's rest is
    empty (else the common preconditions suffice)."""
    facts: list[Symbol] = []
    for r, group in groups.members.items():
        rep, common = actions[r], groups.common[r]
        facts.extend(Function("opre", [rep, fluents[f]]) for f in task.pre[r] if f not in common)
        if r in groups.implied:  # its invariant decides: no member named
            facts.extend(Function("merged", [actions[m]]) for m in group if m != r)
            facts.extend(Function("altnot", [rep, fluents[f]]) for f in sorted(groups.implied[r]))
            continue
        facts.append(Function("grouped", [rep]))
        rests = [[f for f in task.pre[m] if f not in common] for m in group]
        if all(rests):
            facts.append(Function("alts", [rep]))
        for number, (m, rest) in enumerate(zip(group, rests), start=1):
            index = Number(number)
            if m != r:
                facts.append(Function("merged", [actions[m]]))
            facts.append(Function("member", [rep, index, actions[m]]))
            facts.extend(Function("altpre", [rep, index, fluents[f]]) for f in rest)
            if len(rest) == 1:
                facts.append(Function("alt1", [rep, fluents[rest[0]]]))
            elif rest:
                facts.append(Function("altn", [rep, index]))
    return facts


def pick_members(groups: ActionGroups, task: GroundTask, steps: list[list[int]],
                 start: Iterable[int] | None = None) -> list[list[int]]:
    """``steps`` (action indices, each step in the order its actions run) with each
    representative replaced by the first member of its group whose preconditions
    hold where it runs, in the state the steps before it reach from ``start``
    (default: the initial state; the goal agenda's chunks start elsewhere). The
    encodings guarantee there is one."""
    state = set(task.init if start is None else start)
    picked: list[list[int]] = []
    for step in steps:
        taken: list[int] = []
        for i in step:
            for m in groups.members.get(i, (i,)):
                if state.issuperset(task.pre[m]):
                    i = m
                    break
            state.difference_update(task.delete[i])
            state.update(task.add[i])
            taken.append(i)
        picked.append(taken)
    return picked
