"""Verified mutex invariants: groups of atoms of which at most one is ever true.

An *invariant* is a group of predicates, each with every invariant parameter
at one argument position and at most one *counted* position (``*``), read as
"for every instantiation of the parameters, at most one atom of the group is
true", e.g. ``at most one of {cold(?x), hot(?x), warm(?x)}`` or, in
blocksworld, ``at most one of {holding(?x), on(?x, *), ontable(?x)}``.
The goal refutations that use them are in :mod:`vbp_asp.task.proofs`.

Synthesis follows Helmert's invariant synthesis in the Fast Downward
translator: start from single fluent predicates and, whenever an action adds
an atom of the group without deleting a group atom it requires (FD's balance
rule), refine the candidate by a predicate the action deletes (one at a time,
and all at once as a shortcut), within a budget of candidates.

Soundness does not depend on the search: every candidate is *verified* by
induction (:mod:`vbp_asp.task.invariant_check`) before it is used. (a) ``init``
has at most one true atom per instantiation. (b) For every action, every way
its terms can be equal or distinct (a partition of the terms respecting types,
constants and ``(= ...)``/``(not (= ...))``) is examined; in each, the ground
atoms are compared exactly, and for every add effect of the group with
instantiation θ: no other distinct add effect has the same θ; and either a
precondition atom with the same θ is the added atom or is deleted (FD's rule:
under the hypothesis it is the only true one), or every other atom of the group
at θ is deleted or required false (the covering rule, which needs parts without
a counted argument). Partitions in which the preconditions contradict each
other or the hypothesis are skipped: such an action cannot fire in a state that
satisfies the invariant. Anything the check cannot decide counts as a failure.
"""

from __future__ import annotations

import itertools
import logging
import weakref
from collections import deque
from collections.abc import Iterable, Iterator, Sequence
from typing import NamedTuple

from vbp_asp.task.invariant_check import (
    Candidate,
    Pattern,
    initial_instantiations,
    initially_ok,
    instantiation,
    kept_by,
)
from vbp_asp.task.model import Action, Atom, Task
from vbp_asp.task.reachability import relaxed_reachable

log = logging.getLogger(__name__)

COUNTED = "*"
_NAMES = ("?x", "?y", "?z", "?u", "?v", "?w")
#: Candidates examined per task before the search stops (verification stays sound).
#: The IPC benchmarks and the kitchen examine at most 82, except the propositional
#: IPC trucks (one predicate per atom), which reaches it (:class:`_Adders`).
MAX_CANDIDATES = 3000
#: Largest group considered (there: at most 5 parts).
MAX_PARTS = 16


class InvariantPart(NamedTuple):
    """One predicate of a group: its arguments are parameters or ``*``."""

    predicate: str
    args: tuple[str, ...]

    def __str__(self) -> str:
        return self.predicate + ("(" + ", ".join(self.args) + ")" if self.args else "")


class Invariant(NamedTuple):
    """A verified "at most one true atom per parameter instantiation" group."""

    parts: tuple[InvariantPart, ...]
    parameters: tuple[str, ...]

    @property
    def predicates(self) -> tuple[str, ...]:
        return tuple(part.predicate for part in self.parts)

    def __str__(self) -> str:
        return "at most one of {" + ", ".join(str(p) for p in self.parts) + "}"

    def instance(self, atom: Atom) -> tuple[str, ...] | None:
        """The parameter values θ of a ground atom of the group (None if not in it)."""
        for part in self.parts:
            if part.predicate == atom.predicate and len(part.args) == len(atom.args):
                value = dict(zip(part.args, atom.args))
                return tuple(value[p] for p in self.parameters)
        return None

    def ground_groups(self, task: Task, atoms: Iterable[Atom] | None = None) -> Iterator[frozenset[Atom]]:
        """The ground mutex groups with at least two atoms, sorted by instantiation.

        ``atoms`` are the candidates to group (default: the delete-relaxed
        reachable fluent atoms, so no group mentions an impossible atom).
        """
        if atoms is None:
            atoms = relaxed_reachable(task)[0]
        groups: dict[tuple[str, ...], set[Atom]] = {}
        for atom in atoms:
            theta = self.instance(atom)
            if theta is not None:
                groups.setdefault(theta, set()).add(atom)
        for theta in sorted(groups):
            if len(groups[theta]) > 1:
                yield frozenset(groups[theta])


# -- candidates -----------------------------------------------------------------


def _canonical(parts: Iterable[tuple[str, Pattern]]) -> Candidate:
    ordered = sorted(parts)
    rename: dict[int, int] = {}
    for _, pattern in ordered:
        for p in pattern:
            if p >= 0 and p not in rename:
                rename[p] = len(rename)
    return tuple((pred, tuple(rename.get(p, -1) for p in pattern)) for pred, pattern in ordered)


def _to_invariant(candidate: Candidate) -> Invariant:
    arity = max((max(p, default=-1) + 1 for _, p in candidate), default=0)
    names = tuple(_NAMES[j] if j < len(_NAMES) else f"?p{j}" for j in range(arity))
    parts = tuple(
        InvariantPart(pred, tuple(COUNTED if p < 0 else names[p] for p in pattern))
        for pred, pattern in candidate
    )
    return Invariant(parts, names)


def _embeds(small: Candidate, big: Candidate) -> bool:
    """True if ``small``'s parts are parts of ``big`` under one renaming of parameters."""
    patterns = dict(big)
    mapping: dict[int, int] = {}
    for pred, pattern in small:
        other = patterns.get(pred)
        if other is None or len(other) != len(pattern):
            return False
        for p, q in zip(pattern, other):
            if (p < 0) != (q < 0) or (p >= 0 and mapping.setdefault(p, q) != q):
                return False
    return len(set(mapping.values())) == len(mapping)


class _Adders:
    """The actions adding an atom of each predicate, so that a candidate is checked
    and refined against those alone (task order kept: the same refinements in the
    same order). A propositional domain such as IPC trucks, with one predicate per
    atom, examines its 3 000 candidates in 0.95 s instead of 2.5 s."""

    def __init__(self, task: Task) -> None:
        self._actions = task.actions
        self._of: dict[str, list[int]] = {}
        for index, action in enumerate(task.actions):
            for predicate in {a.predicate for a in action.add_effects}:
                self._of.setdefault(predicate, []).append(index)

    def of(self, candidate: Candidate) -> list[Action]:
        """The actions adding an atom of one of ``candidate``'s predicates, in task order."""
        indices = {i for predicate, _ in candidate for i in self._of.get(predicate, ())}
        return [self._actions[i] for i in sorted(indices)]


# -- synthesis ------------------------------------------------------------------


def _mappings(atom: Atom, theta: tuple[object, ...]) -> Iterator[Pattern]:
    """Patterns placing each θ term at one of ``atom``'s positions, <= 1 left over."""
    extra = len(atom.args) - len(theta)
    if extra not in (0, 1):
        return
    for positions in itertools.permutations(range(len(atom.args)), len(theta)):
        if all(atom.args[pos] == term for pos, term in zip(positions, theta)):
            pattern = [-1] * len(atom.args)
            for j, pos in enumerate(positions):
                pattern[pos] = j
            yield tuple(pattern)


def _refinements(candidate: Candidate,
                 actions: Sequence[Action]) -> tuple[list[Candidate], list[Candidate]]:
    """(all-at-once, one-at-a-time) refinements for add effects FD would call
    unbalanced; ``actions``: those that add an atom of the candidate."""
    patterns = dict(candidate)
    batches: list[Candidate] = []
    singles: list[Candidate] = []
    parts: set[tuple[str, Pattern]] = set()  # the singles' new parts, each made once
    for action in actions:
        for add in action.add_effects:
            pattern = patterns.get(add.predicate)
            if pattern is None:
                continue
            theta = instantiation(pattern, add.args)
            balanced = any(
                p.predicate in patterns
                and instantiation(patterns[p.predicate], p.args) == theta
                and (p == add or p in action.del_effects)
                for p in (lit.atom for lit in action.preconditions if lit.positive)
            )
            if balanced:
                continue
            batch = dict(patterns)
            for delete in action.del_effects:
                if delete.predicate in patterns:
                    continue
                for new in _mappings(delete, theta):
                    if (delete.predicate, new) not in parts:
                        parts.add((delete.predicate, new))
                        singles.append(_canonical((*candidate, (delete.predicate, new))))
                    batch.setdefault(delete.predicate, new)
            if len(batch) > len(patterns) + 1:
                batches.append(_canonical(batch.items()))
    return batches, singles


#: Invariants of live tasks by identity (a view's goal analysis and mutex groups share them).
_KNOWN: dict[int, tuple[weakref.ref[Task], tuple[Invariant, ...]]] = {}


def synthesize_invariants(task: Task, max_candidates: int = MAX_CANDIDATES) -> tuple[Invariant, ...]:
    """The verified, maximal, non-trivial mutex invariants found for ``task``
    (none outside STRIPS: the induction reads unconditional effects only);
    computed once per task object for the default budget."""
    if max_candidates != MAX_CANDIDATES:
        return _synthesize(task, max_candidates)
    key = id(task)
    known = _KNOWN.get(key)
    if known is not None and known[0]() is task:
        return known[1]
    found = _synthesize(task, max_candidates)
    _KNOWN[key] = (weakref.ref(task, lambda _: _KNOWN.pop(key, None)), found)
    return found


def _synthesize(task: Task, max_candidates: int) -> tuple[Invariant, ...]:
    if not task.is_strips:
        return ()
    queue: deque[Candidate] = deque()
    added = {a.predicate: len(a.args) for act in task.actions for a in act.add_effects}
    for pred in sorted(added):
        arity = task.predicates[pred].arity if pred in task.predicates else added[pred]
        for counted in (None, *range(arity)):
            params = iter(range(arity))
            queue.append(((pred, tuple(-1 if i == counted else next(params) for i in range(arity))),))
    seen: set[Candidate] = set(queue)
    verified: list[Candidate] = []
    # Predicates of each verified candidate: a candidate can only embed into one
    # that has all of its predicates (a cheap test before _embeds).
    verified_preds: list[frozenset[str]] = []
    examined = 0
    init_thetas = initial_instantiations(task)
    adders = _Adders(task)
    while queue and examined < max_candidates:
        candidate = queue.popleft()
        preds = frozenset(pred for pred, _ in candidate)
        if any(preds <= vp and _embeds(candidate, v) for v, vp in zip(verified, verified_preds)) \
                or not initially_ok(init_thetas, candidate):
            continue
        examined += 1
        trivial = len(candidate) == 1 and -1 not in candidate[0][1]
        actions = adders.of(candidate)
        if not trivial and kept_by(task, candidate, actions):
            verified.append(candidate)
            verified_preds.append(preds)
        batches, singles = _refinements(candidate, actions)
        for new in reversed(batches):
            if new not in seen and len(new) <= MAX_PARTS:
                seen.add(new)
                queue.appendleft(new)
        for new in singles:
            if new not in seen and len(new) <= MAX_PARTS:
                seen.add(new)
                queue.append(new)
    if queue:
        log.debug("invariant search stopped after %d candidates", examined)
    maximal = [c for c in verified if not any(c != v and _embeds(c, v) for v in verified)]
    return tuple(sorted((_to_invariant(c) for c in maximal), key=str))
