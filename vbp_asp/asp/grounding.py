"""The grounded ``base`` program read back into Python, and the facts derived from it.

After gringo has grounded ``base`` (compiled task + ``reachability.lp`` +
``relevance.lp``), its symbolic atoms hold the ground task the step programs
will use: the candidate actions with their preconditions, effects and costs,
the initial state and the goal. :func:`read_ground_task` collects them;
from that the driver computes, outside ASP,

- an action order (:func:`order_facts`): ``aid(A,I)`` numbers the candidates by
  their layer in the relaxed planning graph (ties by the symbol order), and
  per fluent ``first/2``, ``next/3``, ``last/2`` chain the actions that mention or
  change it in that order (read by ``exists_step.lp``);
- the LM-cut bound and landmarks (:mod:`vbp_asp.search.lmcut`, :func:`landmark_facts`);
- the ground mutex groups of the verified invariants (:func:`mutex_facts`).

Both are added as facts through the backend before the first step is grounded.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import clingo
from clingo import Function, Number, Symbol

from vbp_asp.asp.adl_ground import AdlGround, has_adl, read_adl
from vbp_asp.asp.groups import ActionGroups, group_facts
from vbp_asp.asp.symbols import atom_of, fluent_symbol, ground_action
from vbp_asp.search.lmcut import RelaxedAction, relaxed_levels
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.invariants import synthesize_invariants
from vbp_asp.task.model import Task


@dataclass(frozen=True)
class Grounded:
    """The ground task read off a grounded ``base``, with clingo's symbol of each
    of its fluents and actions (same order), so facts about them need not be
    built from the task's terms again (~9 µs a symbol)."""

    task: GroundTask
    fluents: tuple[Symbol, ...]
    actions: tuple[Symbol, ...]
    adl: AdlGround | None = None
    #: The groups of interchangeable candidates (STRIPS only; :mod:`vbp_asp.asp.groups`).
    groups: ActionGroups | None = None


def read_ground_task(atoms: clingo.SymbolicAtoms) -> Grounded:
    """Collect the ground task from a Control whose ``base`` part is grounded."""
    fluent_ids: dict[Symbol, int] = {}

    def fid(symbol: Symbol) -> int:
        return fluent_ids.setdefault(symbol, len(fluent_ids))

    init = [fid(sa.symbol.arguments[0]) for sa in atoms.by_signature("init", 1)]
    goal = [fid(sa.symbol.arguments[0]) for sa in atoms.by_signature("goal", 1)]
    ngoal = [fid(sa.symbol.arguments[0]) for sa in atoms.by_signature("ngoal", 1)]
    candidates = sorted(sa.symbol.arguments[0] for sa in atoms.by_signature("candidate", 1))
    index = {act: i for i, act in enumerate(candidates)}
    tables: dict[str, list[list[int]]] = {}
    for name in ("pre", "npre", "add", "del"):
        table: list[list[int]] = [[] for _ in candidates]
        for sa in atoms.by_signature(name, 2):
            act, fluent = sa.symbol.arguments
            if act in index:
                table[index[act]].append(fid(fluent))
        tables[name] = table
    cost = [0] * len(candidates)
    for sa in atoms.by_signature("cost", 2):
        act, value = sa.symbol.arguments
        if act in index:
            cost[index[act]] += value.number
    adl = read_adl(atoms, index, fid, tables) if has_adl(atoms) else None
    # Order the candidates by relaxed layer: causal chains then mostly run forward.
    adds = tables["add"] if adl is None else [
        [*add, *adl.touched[i]] for i, add in enumerate(tables["add"])]
    relaxed = [RelaxedAction(tuple(p), tuple(a), 1) for p, a in zip(tables["pre"], adds)]
    levels = relaxed_levels(len(fluent_ids), init, relaxed)
    order = sorted(range(len(candidates)), key=lambda i: (levels[i], candidates[i]))

    def pick(table: list[list[int]]) -> tuple[tuple[int, ...], ...]:
        return tuple(tuple(table[i]) for i in order)

    fluents = tuple(sorted(fluent_ids, key=fluent_ids.__getitem__))
    actions = tuple(candidates[i] for i in order)
    task = GroundTask(
        fluents=tuple(atom_of(f) for f in fluents),
        actions=tuple(ground_action(act) for act in actions), pre=pick(tables["pre"]),
        npre=pick(tables["npre"]), add=pick(tables["add"]), delete=pick(tables["del"]),
        cost=tuple(cost[i] for i in order), init=tuple(init), goal=tuple(goal),
        ngoal=tuple(ngoal))
    if adl is not None:
        adl = adl.reordered(order)
        task = dataclasses.replace(task, effects=adl.effects, axioms=adl.axioms,
                                   derived=tuple(sorted(adl.derived)), exact=not adl.free)
    return Grounded(task, fluents, actions, adl)


def order_facts(grounded: Grounded) -> list[Symbol]:
    """``aid(A,I)`` (1-based position), the per-fluent chains first/next/last and
    ``chained(F)`` for every fluent some candidate that can be chosen mentions or
    changes (a group's representative: the preconditions of all its members), and
    the facts of the groups (:func:`vbp_asp.asp.groups.group_facts`)."""
    task, actions, adl, groups = grounded.task, grounded.actions, grounded.adl, grounded.groups
    facts = [Function("aid", [act, Number(i)]) for i, act in enumerate(actions, start=1)]
    touching: dict[int, list[int]] = {}
    for i in range(len(actions)):
        if groups is not None and groups.rep[i] != i:
            continue  # only the representative is chosen
        mentioned = {*task.pre[i], *task.npre[i], *task.add[i], *task.delete[i]}
        if groups is not None:
            mentioned |= groups.mentioned(i, task)
        if adl is not None:
            mentioned = (mentioned | adl.touched[i] | adl.support[i]) - adl.derived
        for fluent in mentioned:
            touching.setdefault(fluent, []).append(i)
    for fluent, chain in touching.items():
        f = grounded.fluents[fluent]
        facts.append(Function("chained", [f]))
        facts.append(Function("first", [f, actions[chain[0]]]))
        for a, b in zip(chain, chain[1:]):
            facts.append(Function("next", [f, actions[a], actions[b]]))
        facts.append(Function("last", [f, actions[chain[-1]]]))
    if adl is not None:
        facts.extend(Function("dsupp", [actions[i], grounded.fluents[f]])
                     for i in range(len(actions)) for f in sorted(adl.support[i]))
    if groups is not None:
        facts.extend(group_facts(groups, task, actions, grounded.fluents))
    return facts


def landmark_facts(grounded: Grounded, cuts: Iterable[Sequence[int]]) -> list[Symbol]:
    """``lmcut(I)`` and ``lm(I,A)`` per cut (indices into ``task.actions``),
    ``lm_disjoint`` if no action is in two cuts. A grouped action counts as its
    group's representative, the one the encodings choose: any plan still hits
    every cut then."""
    rep = None if grounded.groups is None else grounded.groups.rep
    facts: list[Symbol] = []
    seen: set[int] = set()
    disjoint = True
    for number, cut in enumerate(cuts, start=1):
        facts.append(Function("lmcut", [Number(number)]))
        for action in sorted({a if rep is None else rep[a] for a in cut}):
            disjoint = disjoint and action not in seen
            seen.add(action)
            facts.append(Function("lm", [Number(number), grounded.actions[action]]))
    if facts and disjoint:
        facts.append(Function("lm_disjoint"))
    return facts


def mutex_facts(task: Task, ground: GroundTask) -> list[Symbol]:
    """``mutex(G,F)`` for the ground groups of the task's verified invariants
    (:mod:`vbp_asp.task.invariants`: at most one atom of a group holds in any
    reachable state), and ``mutex_exact(G)`` when exactly one always holds: one
    atom of G is true initially and every candidate action that deletes an atom
    of G adds another one (so the count never drops below one)."""
    atoms = list(ground.fluents)
    index = {atom: i for i, atom in enumerate(atoms)}
    init = set(ground.init)
    facts: list[Symbol] = []
    number = 0
    for invariant in synthesize_invariants(task):
        for group in invariant.ground_groups(task, atoms):
            number += 1
            members = {index[atom] for atom in group}
            for fluent in sorted(members):
                facts.append(Function("mutex", [Number(number),
                                                fluent_symbol(ground.fluents[fluent])]))
            if len(members & init) == 1 and all(
                    not members.intersection(dels) or members.intersection(adds)
                    for adds, dels in zip(ground.add, ground.delete)):
                facts.append(Function("mutex_exact", [Number(number)]))
    return facts


class Mutexes:
    """The ground mutex groups of a task's verified invariants as facts
    (:func:`vbp_asp.asp.grounding.mutex_facts`), computed on first use and then
    shared by every session of the task: a task the state-space search settles
    at once never needs them, and their synthesis takes ~0.05 s per kitchen view."""

    def __init__(self, task: Task, ground: GroundTask) -> None:
        self._task, self._ground = task, ground
        self._facts: list[clingo.Symbol] | None = None

    def facts(self) -> list[clingo.Symbol]:
        if self._facts is None:
            self._facts = mutex_facts(self._task, self._ground)
        return self._facts
