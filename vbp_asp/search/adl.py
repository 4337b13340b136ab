"""The successor function of a ground task with conditional effects and derived atoms.

For :class:`vbp_asp.search.problem.SearchProblem` a state is a bit set of
fluents; here it holds the basic fluents and the derived atoms they imply,
so preconditions and the goal test read derived atoms like any other bit.
A step (:meth:`AdlDynamics.candidates`) checks the action's precondition,
fires every conditional effect whose condition holds in the state before it
(deletes first, then adds: an atom both deleted and added holds), and
recomputes the derived atoms: the least fixpoint of the ground rules,
stratum after stratum (a rule's negated derived atoms lie in earlier
strata, so each stratum is monotone). The search loop then sees an ordinary
step whose add mask is the whole successor, so every search of the package
runs on these tasks unchanged.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence

from vbp_asp.task.ground import GroundTask

#: An action in stepping form (pre, npre, add, keep, cost), as the search loop reads it.
Step = tuple[int, int, int, int, int]


def _mask(fluents: Iterable[int]) -> int:
    mask = 0
    for fluent in fluents:
        mask |= 1 << fluent
    return mask


class AdlDynamics:
    """Conditional effects and derived atoms of a ground task, as bit masks."""

    def __init__(self, ground: GroundTask) -> None:
        self.derived = _mask(ground.derived)
        self.effects = [tuple((_mask(c), _mask(n), _mask(a), _mask(d)) for c, n, a, d in effects)
                        for effects in ground.effects] or [() for _ in ground.actions]
        self.strata = _strata(ground.axioms, set(ground.derived))
        self.rules = len(ground.axioms)

    def closure(self, state: int) -> int:
        """``state``'s basic fluents and the derived atoms they imply."""
        state &= ~self.derived
        for rules in self.strata:
            changed = True
            while changed:
                changed = False
                for head, body, nbody in rules:
                    if not state & head and state & body == body and not state & nbody:
                        state |= head
                        changed = True
        return state

    def candidates(self, actions: Sequence[tuple[int, int, int, int, int]]
                   ) -> Callable[[int], list[tuple[int, Step]]]:
        """The search loop's candidate generator: every applicable action of a
        state with the successor as its add mask (pre, npre and keep empty)."""
        effects = self.effects

        def candidates(state: int) -> list[tuple[int, Step]]:
            out = []
            for index, (pre, npre, add, delete, cost) in enumerate(actions):
                if state & pre == pre and not state & npre:
                    for cond, ncond, c_add, c_delete in effects[index]:
                        if state & cond == cond and not state & ncond:
                            add |= c_add
                            delete |= c_delete
                    out.append((index, (0, 0, self.closure((state & ~delete) | add), 0, cost)))
            return out
        return candidates


def _strata(axioms: Sequence[tuple[int, tuple[int, ...], tuple[int, ...]]],
            derived: set[int]) -> list[list[tuple[int, int, int]]]:
    """The rules grouped by stratum: a head's stratum is at least that of every
    derived atom in its body, and above that of every negated one."""
    level = dict.fromkeys(derived, 0)
    changed = True
    rounds = 0
    while changed:
        changed = False
        rounds += 1
        if rounds > len(derived) + 1:
            raise ValueError("the ground rules of the derived atoms are not stratified")
        for head, body, nbody in axioms:
            need = max([level[f] for f in body if f in derived] +
                       [level[f] + 1 for f in nbody if f in derived] + [0])
            if level[head] < need:
                level[head] = need
                changed = True
    strata: dict[int, list[tuple[int, int, int]]] = {}
    for head, body, nbody in axioms:
        strata.setdefault(level[head], []).append((1 << head, _mask(body), _mask(nbody)))
    return [strata[k] for k in sorted(strata)]
