"""Random small ADL tasks and their exact optimum, for the solver's property tests.

A task has one type of 3 objects, unary fluents ``p`` and ``q``, a binary ``r``
and a flag; a derived ``d(?x)`` and a 0-ary ``e`` whose rule may negate ``d``
(stratified). Actions draw precondition formulas (``or``, ``imply``,
``forall``, ``exists``, ``not`` over formulas, ``=``), unconditional effects
and ``forall``/``when`` effects; the goal has literals and a formula. The
optimum comes from breadth-first search over the basic states with the
reference semantics (:mod:`vbp_asp.task.semantics`), so the solver's normal
form, compiler and encodings are checked against code they share nothing with.
"""

from __future__ import annotations

import random
from collections import deque

from vbp_asp.task.formula import And, Eq, Exists, Forall, Formula, Imply, Lit, Not, Or
from vbp_asp.task.model import (
    Action, Atom, ConditionalEffect, DerivedPredicate, Equality, GroundAction, Literal,
    Predicate, Task, TypedName)
from vbp_asp.task.semantics import successor, unmet_goal, unmet_precondition

OBJECTS = ("a", "b", "c")
T = ("obj",)
BASIC = {"p": 1, "q": 1, "r": 2, "flag": 0}
DERIVED = {"d": 1, "e": 0}


def _atom(rng: random.Random, names: list[str], terms: list[str]) -> Atom:
    pred = rng.choice(names)
    arity = {**BASIC, **DERIVED}[pred]
    return Atom(pred, tuple(rng.choice(terms) for _ in range(arity)))


def _formula(rng: random.Random, terms: list[str], depth: int, preds: list[str],
             fresh: list[int]) -> Formula:
    if depth == 0 or rng.random() < 0.3:
        if len(terms) >= 2 and rng.random() < 0.15:
            return Eq(Equality(rng.choice(terms), rng.choice(terms), rng.random() < 0.5))
        return Lit(Literal(_atom(rng, preds, terms), rng.random() < 0.7))
    kind = rng.choice(("and", "or", "not", "imply", "forall", "exists"))
    if kind in ("forall", "exists"):
        fresh[0] += 1
        var = f"?v{fresh[0]}"
        body = _formula(rng, [*terms, var, var], depth - 1, preds, fresh)
        return (Forall if kind == "forall" else Exists)((TypedName(var, T),), body)
    if kind == "not":
        return Not(_formula(rng, terms, depth - 1, preds, fresh))
    if kind == "imply":
        return Imply(_formula(rng, terms, depth - 1, preds, fresh),
                     _formula(rng, terms, depth - 1, preds, fresh))
    items = tuple(_formula(rng, terms, depth - 1, preds, fresh) for _ in range(2))
    return (And if kind == "and" else Or)(items)


def random_task(seed: int) -> Task:
    """A random task (it may be unsolvable)."""
    rng = random.Random(seed)
    fresh = [0]
    basic = list(BASIC)
    readable = [*basic, "d", "e"]
    actions = []
    for number in range(rng.randint(3, 5)):
        params = tuple(TypedName(f"?x{i}", T) for i in range(rng.randint(1, 2)))
        names = [p.name for p in params]
        terms = [*names, *rng.sample(OBJECTS, 1)]
        pre = tuple(Literal(_atom(rng, readable, terms), rng.random() < 0.6)
                    for _ in range(rng.randint(0, 1)))
        conditions = tuple(_formula(rng, terms, 2, readable, fresh)
                           for _ in range(rng.randint(0, 1)))
        adds = tuple(_atom(rng, basic, terms) for _ in range(rng.randint(1, 2)))
        dels = tuple(a for a in (_atom(rng, basic, terms) for _ in range(rng.randint(0, 1)))
                     if a not in adds)
        effects = []
        for _ in range(rng.randint(0, 2)):
            z = TypedName(f"?z{number}", T)
            quantified = rng.random() < 0.8
            inner = [*terms, z.name, z.name] if quantified else terms
            cond = _formula(rng, inner, 1, readable, fresh)
            literals, formulas = ((cond.literal,), ()) if isinstance(cond, Lit) else ((), (cond,))
            add = tuple(_atom(rng, basic, inner) for _ in range(rng.randint(0, 1)))
            delete = tuple(a for a in (_atom(rng, basic, inner) for _ in range(rng.randint(0, 1)))
                           if a not in add)
            if add or delete:
                effects.append(ConditionalEffect((z,) if quantified else (), literals,
                                                 (), formulas, add, delete))
        if adds or dels or effects:
            actions.append(Action(f"act{number}", params, pre, (), adds, dels,
                                  conditions=conditions, effects=tuple(effects)))
    x = TypedName("?x", T)
    derived = [DerivedPredicate(Atom("d", ("?x",)), (x,),
                                _formula(rng, ["?x", "?x", "a"], 2, basic, fresh))]
    if rng.random() < 0.5:  # a second rule: the union
        derived.append(DerivedPredicate(Atom("d", ("?x",)), (x,),
                                        _formula(rng, ["?x", "b"], 1, basic, fresh)))
    derived.append(DerivedPredicate(Atom("e"), (), _formula(rng, ["a", "b"], 2,
                                                            [*basic, "d"], fresh)))
    predicates = {"p": Predicate("p", (x,)), "q": Predicate("q", (x,)),
                  "r": Predicate("r", (x, TypedName("?y", T))), "flag": Predicate("flag"),
                  "d": Predicate("d", (x,)), "e": Predicate("e")}
    init = frozenset(a for a in (_atom(rng, basic, list(OBJECTS)) for _ in range(3)))
    goal = tuple(dict.fromkeys(
        Literal(_atom(rng, readable if rng.random() < 0.3 else basic, list(OBJECTS)),
                rng.random() < 0.8) for _ in range(rng.randint(2, 3))))
    goal_conditions = tuple(_formula(rng, list(OBJECTS), 2, readable, fresh)
                            for _ in range(rng.randint(0, 1)))
    return Task("random-adl", f"seed-{seed}", {"obj": ("object",)},
                {o: T for o in OBJECTS}, predicates, {}, tuple(actions), init, {}, goal,
                goal_conditions=goal_conditions, derived=tuple(derived))


def optimum(task: Task, max_depth: int = 12) -> int | None:
    """The length of a shortest plan (unit costs) by breadth-first search, None if
    no plan of at most ``max_depth`` steps exists."""
    steps = [(action, args) for action in task.actions
             for args in _arguments(len(action.parameters))]
    start = frozenset(task.init)
    depth = {start: 0}
    queue = deque([start])
    while queue:
        state = queue.popleft()
        if unmet_goal(task, state) is None:
            return depth[state]
        if depth[state] >= max_depth:
            continue
        for action, args in steps:
            if unmet_precondition(task, action, args, state) is None:
                nxt = frozenset(successor(task, action, args, state))
                if nxt not in depth:
                    depth[nxt] = depth[state] + 1
                    queue.append(nxt)
    return None


def _arguments(arity: int) -> list[tuple[str, ...]]:
    if arity == 0:
        return [()]
    return [(o, *rest) for o in OBJECTS for rest in _arguments(arity - 1)]


def step(action: Action, args: tuple[str, ...]) -> GroundAction:
    return GroundAction(action.name, args)
