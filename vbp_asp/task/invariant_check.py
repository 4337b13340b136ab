"""The induction that verifies a candidate invariant (:mod:`vbp_asp.task.invariants`).

A candidate is verified when (a) ``init`` has at most one true atom per
instantiation (:func:`initially_ok`) and (b) every action that adds one of its
atoms keeps that count at most one, in every way the action's terms can be equal
or distinct (:func:`kept_by`; the rules are in the docstring of
:mod:`vbp_asp.task.invariants`). Anything the check cannot decide counts as a
failure, so the search that proposes the candidates cannot make them unsound.
"""

from __future__ import annotations

import functools
import logging
from collections.abc import Callable, Iterator, Sequence

from vbp_asp.task.model import Action, Atom, Task, is_variable

log = logging.getLogger(__name__)

#: Most term partitions checked per action (the IPC benchmarks and the kitchen: 5).
MAX_PARTITIONS = 5000

# A candidate: sorted (predicate, pattern) pairs; pattern entries are parameter
# indices 0..k-1 or -1 for the counted position. Canonical: parameters numbered
# by first occurrence.
Pattern = tuple[int, ...]
Candidate = tuple[tuple[str, Pattern], ...]
#: (predicate, parameter positions) -> the initial atoms' instantiations there.
Thetas = Callable[[str, tuple[int, ...]], list[tuple[str, ...]]]


@functools.lru_cache(maxsize=4096)
def parameter_positions(pattern: Pattern) -> tuple[int, ...]:
    """Argument position of each parameter 0..k-1."""
    positions = {p: i for i, p in enumerate(pattern) if p >= 0}
    return tuple(positions[j] for j in range(len(positions)))


def instantiation(pattern: Pattern, args: Sequence[object]) -> tuple[object, ...]:
    """The values of the pattern's parameters in ``args`` (an atom's θ)."""
    return tuple(args[i] for i in parameter_positions(pattern))


def initial_instantiations(task: Task) -> Thetas:
    """The instantiations of a predicate's initial atoms, once per (predicate, positions)."""
    args: dict[str, list[tuple[str, ...]]] = {}
    for atom in task.init:
        args.setdefault(atom.predicate, []).append(atom.args)
    known: dict[tuple[str, tuple[int, ...]], list[tuple[str, ...]]] = {}

    def thetas(predicate: str, positions: tuple[int, ...]) -> list[tuple[str, ...]]:
        if (predicate, positions) not in known:
            known[predicate, positions] = [tuple(a[i] for i in positions)
                                           for a in args.get(predicate, ())]
        return known[predicate, positions]
    return thetas


def initially_ok(thetas: Thetas, candidate: Candidate) -> bool:
    """No two initial atoms of the candidate share a parameter instantiation."""
    seen: set[tuple[str, ...]] = set()
    counted = 0
    for pred, pattern in candidate:
        found = thetas(pred, parameter_positions(pattern))
        seen.update(found)
        counted += len(found)
        if len(seen) < counted:
            return False
    return True


def _partitions(task: Task, action: Action, terms: list[str]) -> Iterator[dict[str, int]] | None:
    """Every consistent way the terms can coincide, as term -> block number.

    None when there are more than MAX_PARTITIONS (the caller then gives up).
    """
    types = {p.name: p.types for p in action.parameters}
    domain = {t: frozenset(task.objects_of(types[t])) if is_variable(t) and t in types
              else frozenset({t}) for t in terms}
    must_differ: set[frozenset[str]] = set()
    parent = {t: t for t in terms}

    def find(t: str) -> str:
        while parent[t] != t:
            t = parent[t]
        return t

    for eq in action.equalities:
        if eq.left in parent and eq.right in parent:
            if eq.positive:
                parent[find(eq.left)] = find(eq.right)
            else:
                must_differ.add(frozenset((eq.left, eq.right)))
    nodes: dict[str, list[str]] = {}
    for t in terms:
        nodes.setdefault(find(t), []).append(t)
    groups = list(nodes.values())
    results: list[dict[str, int]] = []
    blocks: list[tuple[list[str], frozenset[str]]] = []

    def compatible(members: list[str], group: list[str]) -> bool:
        return not any(frozenset((a, b)) in must_differ for a in members for b in group)

    def assign(i: int) -> bool:
        """Place groups i.. into blocks; False once there are too many partitions."""
        if i == len(groups):
            results.append({t: b for b, (members, _) in enumerate(blocks) for t in members})
            return len(results) <= MAX_PARTITIONS
        group = groups[i]
        objects = frozenset.intersection(*(domain[t] for t in group))
        if not objects or any(frozenset((a, b)) in must_differ for a in group for b in group):
            return True  # this group can never be bound consistently: no partitions
        for b, (members, block_objects) in enumerate(blocks):
            shared = block_objects & objects
            if shared and compatible(members, group):
                blocks[b] = (members + group, shared)
                if not assign(i + 1):
                    return False
                blocks[b] = (members, block_objects)
        blocks.append((list(group), objects))
        ok = assign(i + 1)
        blocks.pop()
        return ok

    if not assign(0):
        return None
    return iter(results)


def _action_ok(task: Task, candidate: Candidate, action: Action) -> bool:
    """Condition (b) of the module docstring for one action."""
    patterns = dict(candidate)
    adds = [a for a in action.add_effects if a.predicate in patterns]
    if not adds:
        return True
    dels = [a for a in action.del_effects if a.predicate in patterns]
    pre_pos = [l.atom for l in action.preconditions if l.positive and l.atom.predicate in patterns]
    pre_neg = [l.atom for l in action.preconditions if not l.positive and l.atom.predicate in patterns]
    terms = list(dict.fromkeys(t for a in (*adds, *dels, *pre_pos, *pre_neg) for t in a.args))
    partitions = _partitions(task, action, terms)
    if partitions is None:
        log.debug("too many term partitions in %s; candidate not verified", action.name)
        return False
    return all(
        _ok_under(candidate, patterns, block, adds, dels, pre_pos, pre_neg) for block in partitions
    )


def _ok_under(candidate: Candidate, patterns: dict[str, Pattern], block: dict[str, int],
              adds: list[Atom], dels: list[Atom], pre_pos: list[Atom], pre_neg: list[Atom]) -> bool:
    """Condition (b) for one partition of the action's terms (ground atoms exactly)."""

    def image(atom: Atom) -> tuple[str, tuple[int, ...]]:
        return atom.predicate, tuple(block[t] for t in atom.args)

    def theta(im: tuple[str, tuple[int, ...]]) -> tuple[object, ...]:
        return instantiation(patterns[im[0]], im[1])

    required = {image(a) for a in pre_pos}
    forbidden = {image(a) for a in pre_neg}
    if required & forbidden:
        return True  # inapplicable under this partition
    held: dict[tuple[object, ...], tuple[str, tuple[int, ...]]] = {}
    for im in required:
        if held.setdefault(theta(im), im) != im:
            return True  # requires two group atoms at one θ: no state satisfies that
    added: dict[tuple[object, ...], tuple[str, tuple[int, ...]]] = {}
    for im in {image(a) for a in adds}:
        if added.setdefault(theta(im), im) != im:
            return False  # two distinct group atoms made true at one θ
    deleted = {image(a) for a in dels}
    for th, atom in added.items():
        if th in held:
            if held[th] != atom and held[th] not in deleted:
                return False
            continue
        for pred, pattern in candidate:
            if -1 in pattern:
                return False  # a counted part cannot be covered by finitely many deletes
            other = (pred, tuple(th[p] for p in pattern))
            if other != atom and other not in deleted and other not in forbidden:
                return False
    return True


def kept_by(task: Task, candidate: Candidate, actions: Sequence[Action]) -> bool:
    """Every action keeps the candidate's count at most one (init is checked
    already); ``actions``: those that add an atom of the candidate (the others
    keep it, :func:`_action_ok`)."""
    return all(_action_ok(task, candidate, a) for a in actions)
