"""The grounded ``base`` program read back into Python, and the facts derived from it.

After gringo has grounded ``base`` (compiled task + ``reachability.lp`` +
``relevance.lp``), its symbolic atoms hold the ground task the step programs
will use: the candidate actions with their preconditions, effects and costs,
the initial state and the goal. :func:`read_ground_task` collects them;
from that the driver computes, outside ASP,

- an action order (:func:`order_facts`): ``aid(A,I)`` numbers the candidates by
  their layer in the relaxed planning graph (ties by the symbol order), and
  per fluent ``first/2``, ``next/3``, ``last/2`` chain the actions that change it
  in that order, ``reads/3`` and ``readslast/2`` link those that only read it
  (read by ``exists_step.lp``);
- the LM-cut bound and landmarks (:mod:`vbp_asp.search.lmcut`, :func:`landmark_facts`);
- the ground mutex groups of the verified invariants (:func:`mutex_groups`).

Both are added as facts through the backend before the first step is grounded.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from typing import NamedTuple

import clingo
from clingo import Function, Number, Symbol

from vbp_asp.asp.adl_ground import AdlGround, has_adl, read_adl
from vbp_asp.asp.groups import ActionGroups, group_facts
from vbp_asp.asp.symbols import atom_of, fluent_symbol, ground_action
from vbp_asp.search.lmcut import RelaxedAction, relaxed_levels
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.invariants import synthesize_invariants
from vbp_asp.task.model import Action, Atom, GroundAction, Task


class Grounded(NamedTuple):
    """The ground task read off a grounded ``base``, with clingo's symbol of each
    of its fluents and actions (same order), so facts about them need not be
    built from the task's terms again (~9 µs a symbol)."""

    task: GroundTask
    fluents: tuple[Symbol, ...]
    actions: tuple[Symbol, ...]
    adl: AdlGround | None = None
    #: The groups of interchangeable candidates (STRIPS only; :mod:`vbp_asp.asp.groups`).
    groups: ActionGroups | None = None


def read_ground_task(atoms: clingo.SymbolicAtoms, task: Task) -> Grounded:
    """Collect the ground task from a Control whose ``base`` part (``task``
    compiled) is grounded.

    The candidates, the initial state and the goal are read from clingo; a
    STRIPS candidate's preconditions, effects and cost are its schema's,
    instantiated here (:func:`instantiate`): the same atoms as the compiler's
    ``pre``/``add``/``del``/``cost`` rules derive, at a third of the time of
    reading those back (94 010 candidates in 3.2 s). Conditional effects and
    derived atoms are read back.
    """
    fluent_ids: dict[Atom, int] = {}

    def fid(atom: Atom) -> int:
        return fluent_ids.setdefault(atom, len(fluent_ids))

    def read(name: str) -> list[int]:
        return [fid(atom_of(sa.symbol.arguments[0])) for sa in atoms.by_signature(name, 1)]

    init, goal, ngoal = read("init"), read("goal"), read("ngoal")
    symbols = [sa.symbol.arguments[0] for sa in atoms.by_signature("candidate", 1)]
    steps = [ground_action(symbol) for symbol in symbols]
    # clingo's order of the act/N terms: by arity, then by name and arguments.
    candidates = sorted(range(len(steps)),
                        key=lambda i: (len(steps[i].args), steps[i].name, steps[i].args))
    symbols = [symbols[i] for i in candidates]
    steps = [steps[i] for i in candidates]
    adl = None
    if task.is_strips:
        tables, cost = instantiate(task, steps, fid)
    else:
        index = {act: i for i, act in enumerate(symbols)}
        tables, cost = _read_tables(atoms, index, fid)
        if has_adl(atoms):
            adl = read_adl(atoms, index, lambda symbol: fid(atom_of(symbol)), tables)
    # Order the candidates by relaxed layer: causal chains then mostly run forward.
    adds = tables["add"] if adl is None else [
        [*add, *adl.touched[i]] for i, add in enumerate(tables["add"])]
    relaxed = [RelaxedAction(tuple(p), tuple(a), 1) for p, a in zip(tables["pre"], adds)]
    levels = relaxed_levels(len(fluent_ids), init, relaxed)
    order = sorted(range(len(steps)), key=levels.__getitem__)  # stable: ties by term order

    def pick(table: list[list[int]]) -> tuple[tuple[int, ...], ...]:
        return tuple(tuple(table[i]) for i in order)

    fluents = tuple(sorted(fluent_ids, key=fluent_ids.__getitem__))
    ground = GroundTask(
        fluents=fluents, actions=tuple(steps[i] for i in order), pre=pick(tables["pre"]),
        npre=pick(tables["npre"]), add=pick(tables["add"]), delete=pick(tables["del"]),
        cost=tuple(cost[i] for i in order), init=tuple(init), goal=tuple(goal),
        ngoal=tuple(ngoal))
    if adl is not None:
        adl = adl.reordered(order)
        ground = ground._replace(effects=adl.effects, axioms=adl.axioms,
                                 derived=tuple(sorted(adl.derived)), exact=not adl.free)
    return Grounded(ground, tuple(fluent_symbol(f) for f in fluents),
                    tuple(symbols[i] for i in order), adl)


def instantiate(task: Task, steps: Sequence[GroundAction], fid: Callable[[Atom], int]
                ) -> tuple[dict[str, list[list[int]]], list[int]]:
    """The ``pre``/``npre``/``add``/``del`` tables (fluent numbers by ``fid``) and
    costs of STRIPS actions, as the compiler's rules define them: preconditions
    on fluent predicates only, the effective deletes (not also added)."""
    fluents = task.fluent_predicates
    known: dict[tuple[str, ...], int] = {}  # (predicate, *args) -> number: no Atom per lookup
    templates = {action.name: _templates(action, fluents) for action in task.actions}
    schemas = {action.name: action for action in task.actions}
    tables: dict[str, list[list[int]]] = {name: [] for name in ("pre", "npre", "add", "del")}
    cost: list[int] = []
    for step in steps:
        values = step.args
        rows: dict[str, list[int]] = {}
        for name, atoms in templates[step.name]:
            row: list[int] = []
            for predicate, slots in atoms:
                key = (predicate, *(values[i] if i >= 0 else c for i, c in slots))
                number = known.get(key)
                if number is None:
                    number = known[key] = fid(Atom(predicate, key[1:]))
                if number not in row:
                    row.append(number)
            rows[name] = row
        added = rows["add"]
        tables["pre"].append(rows["pre"])
        tables["npre"].append(rows["npre"])
        tables["add"].append(added)
        tables["del"].append([f for f in rows["del"] if f not in added])
        cost.append(task.ground_cost(schemas[step.name], values))
    return tables, cost


def _templates(action: Action, fluents: frozenset[str]
               ) -> tuple[tuple[str, tuple[tuple[str, tuple[tuple[int, str], ...]], ...]], ...]:
    """Per table the atoms of ``action`` as (predicate, slots): each argument a
    parameter's position (and "") or -1 and a constant."""
    position = {name: i for i, name in enumerate(action.parameter_names)}

    def slots(atom: Atom) -> tuple[str, tuple[tuple[int, str], ...]]:
        return atom.predicate, tuple((position[a], "") if a in position else (-1, a)
                                     for a in atom.args)

    fluent_pre = [lit for lit in action.preconditions if lit.atom.predicate in fluents]
    return (("pre", tuple(slots(lit.atom) for lit in fluent_pre if lit.positive)),
            ("npre", tuple(slots(lit.atom) for lit in fluent_pre if not lit.positive)),
            ("add", tuple(slots(atom) for atom in action.add_effects)),
            ("del", tuple(slots(atom) for atom in action.del_effects)))


def _read_tables(atoms: clingo.SymbolicAtoms, index: dict[Symbol, int],
                 fid: Callable[[Atom], int]) -> tuple[dict[str, list[list[int]]], list[int]]:
    """The tables and costs of the candidates in ``index`` read back from clingo."""
    tables: dict[str, list[list[int]]] = {}
    for name in ("pre", "npre", "add", "del"):
        table: list[list[int]] = [[] for _ in index]
        for sa in atoms.by_signature(name, 2):
            act, fluent = sa.symbol.arguments
            if act in index:
                table[index[act]].append(fid(atom_of(fluent)))
        tables[name] = table
    cost = [0] * len(index)
    for sa in atoms.by_signature("cost", 2):
        act, value = sa.symbol.arguments
        if act in index:
            cost[index[act]] += value.number
    return tables, cost


def order_facts(grounded: Grounded, numbered: bool = True) -> list[Symbol]:
    """With ``numbered`` ``aid(A,I)`` (1-based position); the per-fluent chains
    first/next/last and ``chained(F)`` over the candidates that can be chosen and
    change F, and ``reads/3``, ``readslast/2`` (:func:`_reader_facts`) for those that
    only mention it (a group's representative: the preconditions it is checked
    for, :meth:`~vbp_asp.asp.groups.ActionGroups.mentioned`); the facts of the
    groups (:func:`vbp_asp.asp.groups.group_facts`). A task with conditional
    effects chains every action that mentions F (``exists_step_adl.lp``)."""
    task, actions, adl, groups = grounded.task, grounded.actions, grounded.adl, grounded.groups
    facts = [Function("aid", [act, Number(i)])
             for i, act in enumerate(actions, start=1)] if numbered else []
    touching: dict[int, list[int]] = {}
    for i in range(len(actions)):
        if groups is not None and groups.rep[i] != i:
            continue  # only the representative is chosen
        if groups is not None and i in groups.implied:  # no member's rest is checked
            mentioned = {*groups.mentioned(i, task), *task.npre[i], *task.add[i], *task.delete[i]}
        else:  # built in this order on purpose: the set's order is the chain facts' order,
            # and clasp's search follows it (another order changed 9 IPC plans of mode S)
            mentioned = {*task.pre[i], *task.npre[i], *task.add[i], *task.delete[i]}
            if groups is not None:
                mentioned |= groups.mentioned(i, task)
        if adl is not None:
            mentioned = (mentioned | adl.touched[i] | adl.support[i]) - adl.derived
        for fluent in mentioned:
            touching.setdefault(fluent, []).append(i)
    for fluent, chain in touching.items():
        f = grounded.fluents[fluent]
        if adl is None:  # a reader takes the value before the next changer
            changers = [i for i in chain if fluent in task.add[i] or fluent in task.delete[i]]
            facts.extend(_reader_facts(f, chain, set(changers), actions))
            chain = changers
            if not chain:
                continue  # no candidate changes it: holds/2 carries it over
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


def _reader_facts(fluent: Symbol, chain: list[int], changers: set[int],
                  actions: tuple[Symbol, ...]) -> list[Symbol]:
    """``reads(F,R,B)`` for each action R of ``chain`` (in aid order) that mentions
    but does not change F, with B the first changer after it; ``readslast(F,R)``
    where no changer follows (``exists_step.lp``: R sees F as B does before it
    runs, or as the step leaves it)."""
    facts: list[Symbol] = []
    following: int | None = None
    for i in reversed(chain):
        if i in changers:
            following = i
        elif following is None:
            facts.append(Function("readslast", [fluent, actions[i]]))
        else:
            facts.append(Function("reads", [fluent, actions[i], actions[following]]))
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


def mutex_groups(task: Task, ground: GroundTask) -> list[tuple[frozenset[int], bool]]:
    """The ground groups of the task's verified invariants (:mod:`vbp_asp.task.invariants`:
    at most one atom of a group holds in any reachable state) as fluent numbers
    of ``ground``, each with whether it is *exact*: exactly one holds always,
    since one atom of it is true initially and every candidate action that
    deletes an atom of it adds another one (so the count never drops below one)."""
    atoms = list(ground.fluents)
    index = {atom: i for i, atom in enumerate(atoms)}
    init = set(ground.init)
    deleters: dict[int, list[int]] = {}
    for i, dels in enumerate(ground.delete):
        for fluent in dels:
            deleters.setdefault(fluent, []).append(i)
    groups: list[tuple[frozenset[int], bool]] = []
    for invariant in synthesize_invariants(task):
        for group in invariant.ground_groups(task, atoms):
            members = frozenset(index[atom] for atom in group)
            exact = len(members & init) == 1 and all(
                members.intersection(ground.add[i])
                for fluent in members for i in deleters.get(fluent, ()))
            groups.append((members, exact))
    return groups


class Mutexes:
    """The ground mutex groups of a task's verified invariants (:func:`mutex_groups`),
    computed on first use and then shared by every session of the task (they
    all ground the same ground task): a task the state-space search settles at
    once never needs them, and their synthesis takes ~0.05 s per kitchen view."""

    def __init__(self, task: Task) -> None:
        self._task = task
        self._groups: list[tuple[frozenset[int], bool]] | None = None

    def groups(self, ground: GroundTask) -> list[tuple[frozenset[int], bool]]:
        """The groups of ``ground`` (the task's ground task), with their exactness."""
        if self._groups is None:
            self._groups = mutex_groups(self._task, ground)
        return self._groups

    def facts(self, grounded: Grounded) -> list[Symbol]:
        """``mutex(G,F)`` for every group (read by ``mutex.lp``) and
        ``mutex_exact(G)`` for the exact ones."""
        facts: list[Symbol] = []
        for number, (members, exact) in enumerate(self.groups(grounded.task), start=1):
            facts.extend(Function("mutex", [Number(number), grounded.fluents[fluent]])
                         for fluent in sorted(members))
            if exact:
                facts.append(Function("mutex_exact", [Number(number)]))
        return facts
