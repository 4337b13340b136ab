"""A tiny task builder for unit tests: atoms as "(p a ?x)", negations as "(not (p a))".

Shared by the tests that build :class:`vbp_asp.task.model.Task` objects by hand
(validator, reachability, invariants), independent of the PDDL parser.
"""

from __future__ import annotations

from pathlib import Path

from vbp_asp.task.model import (
    Action,
    Atom,
    Equality,
    GroundAction,
    Literal,
    Predicate,
    Task,
    TypedName,
)

#: The shared IPC benchmarks beside the project (absent: tests using them skip).
BENCHMARKS = str(Path(__file__).resolve().parents[2] / "shared" / "benchmarks")


def atom(text: str) -> Atom:
    words = text.strip().strip("()").split()
    return Atom(words[0], tuple(words[1:]))


def lit(text: str) -> Literal:
    text = text.strip()
    if text.startswith("(not"):
        return Literal(atom(text[4:].strip()[:-1]), False)
    return Literal(atom(text))


def typed(text: str) -> tuple[TypedName, ...]:
    """'?a ?b - block ?h - hand|arm' ('|' separates the types of an either)."""
    out: list[TypedName] = []
    pending: list[str] = []
    words = text.split()
    i = 0
    while i < len(words):
        if words[i] == "-":
            out.extend(TypedName(n, tuple(words[i + 1].split("|"))) for n in pending)
            pending, i = [], i + 2
        else:
            pending.append(words[i])
            i += 1
    return (*out, *(TypedName(n) for n in pending))


def schema(name: str, params: str = "", pre=(), add=(), delete=(), eq=(), cost=None) -> Action:
    equalities = tuple(
        Equality(*e.split(" != "), positive=False) if "!=" in e else Equality(*e.split(" == "))
        for e in eq
    )
    terms = () if cost is None else (cost,)
    return Action(name, typed(params), tuple(lit(p) for p in pre), equalities,
                  tuple(atom(a) for a in add), tuple(atom(d) for d in delete), terms)


def make_task(actions, objects: str, init, goal, types=None, metric=False, values=None) -> Task:
    init_atoms = frozenset(atom(a) for a in init)
    goal_lits = tuple(lit(g) for g in goal)
    preds: dict[str, Predicate] = {}
    for a in [*init_atoms, *(g.atom for g in goal_lits), *(x for s in actions for x in s.atoms())]:
        params = tuple(TypedName(f"?a{i}") for i in range(len(a.args)))
        preds.setdefault(a.predicate, Predicate(a.predicate, params))
    objs = {t.name: t.types for t in typed(objects)}
    return Task("d", "p", types or {}, objs, preds, {}, tuple(actions), init_atoms,
                values or {}, goal_lits, metric)


def step(text: str) -> GroundAction:
    a = atom(text)
    return GroundAction(a.predicate, a.args)


def steps(*texts: str) -> list[GroundAction]:
    return [GroundAction(atom(t).predicate, atom(t).args) for t in texts]
