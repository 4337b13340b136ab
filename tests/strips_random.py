"""Random small STRIPS tasks whose actions have witness parameters.

A witness parameter occurs in positive preconditions only (like the kitchen's
``pour ?l ?from ?to ?p ?h``, whose ``?p`` and ``?h`` no effect mentions), so the
instances that differ in it are interchangeable and the encodings choose one
representative of each group (:mod:`vbp_asp.asp.groups`). Objects, predicates
and the breadth-first optimum are those of :mod:`tests.adl_random` (its
reference semantics reads STRIPS tasks too); a witness may sit in one fluent
precondition or in two, and some actions have negative preconditions.
"""

from __future__ import annotations

import random

from tests.adl_random import BASIC, OBJECTS, T, optimum
from vbp_asp.task.model import Action, Atom, Literal, Predicate, Task, TypedName

__all__ = ["optimum", "random_task"]


def _atom(rng: random.Random, terms: list[str], must: str | None = None) -> Atom:
    """A basic atom over ``terms``; with ``must``, one that mentions it."""
    names = [p for p in BASIC if BASIC[p] > 0] if must else list(BASIC)
    pred = rng.choice(names)
    args = [rng.choice(terms) for _ in range(BASIC[pred])]
    if must:
        args[rng.randrange(len(args))] = must
    return Atom(pred, tuple(args))


def random_task(seed: int) -> Task:
    """A random STRIPS task (it may be unsolvable) with witness parameters."""
    rng = random.Random(seed)
    actions = []
    for number in range(rng.randint(4, 6)):
        acting = [f"?x{i}" for i in range(rng.randint(1, 2))]
        witnesses = [f"?w{i}" for i in range(rng.randint(0, 2))]
        terms = [*acting, *rng.sample(OBJECTS, 1)]
        pre = [Literal(_atom(rng, terms), rng.random() < 0.8)
               for _ in range(rng.randint(0, 2))]
        for witness in witnesses:  # in one positive fluent precondition or two
            pre.extend(Literal(_atom(rng, [*terms, witness], witness))
                       for _ in range(rng.randint(1, 2)))
        adds = tuple(dict.fromkeys(_atom(rng, terms) for _ in range(rng.randint(1, 2))))
        dels = tuple(a for a in (_atom(rng, terms) for _ in range(rng.randint(0, 1)))
                     if a not in adds)
        params = tuple(TypedName(name, T) for name in (*acting, *witnesses))
        actions.append(Action(f"act{number}", params, tuple(dict.fromkeys(pre)), (),
                              adds, dels))
    x = TypedName("?x", T)
    predicates = {"p": Predicate("p", (x,)), "q": Predicate("q", (x,)),
                  "r": Predicate("r", (x, TypedName("?y", T))), "flag": Predicate("flag")}
    init = frozenset(_atom(rng, list(OBJECTS)) for _ in range(5))
    goal: tuple[Literal, ...] = ()
    while not goal:  # literals the initial state does not satisfy already
        goal = tuple(dict.fromkeys(
            g for g in (Literal(_atom(rng, list(OBJECTS)), rng.random() < 0.8)
                        for _ in range(rng.randint(1, 3)))
            if (g.atom in init) != g.positive))
    return Task("random-strips", f"seed-{seed}", {"obj": ("object",)},
                {o: T for o in OBJECTS}, predicates, {}, tuple(actions), init, {}, goal)
