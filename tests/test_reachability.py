"""Tests of delete-relaxed reachability: exact results on small tasks, agreement with a
brute-force fixpoint and with explicit state-space search on random tasks, benchmarks."""

from __future__ import annotations

import itertools
import os
import random
from collections import deque

import pytest

from tests.task_builder import BENCHMARKS, atom, make_task, schema, steps, typed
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
from vbp_asp.task.reachability import relaxed_reachable

TYPES = {"block": ("object",), "hand": ("object",)}


def test_small_task_exact_atoms_and_actions() -> None:
    task = make_task(
        [
            schema("pick", "?b - block ?h - hand", pre=["(on_table ?b)", "(free ?h)"],
                   add=["(holding ?h ?b)"], delete=["(on_table ?b)", "(free ?h)"]),
            schema("stack", "?b ?c - block ?h - hand",
                   pre=["(holding ?h ?b)", "(clear ?c)"], add=["(on ?b ?c)"], eq=["?b != ?c"]),
        ],
        "a b - block left - hand",
        ["(on_table a)", "(free left)", "(clear b)"],
        [], types=TYPES,
    )
    atoms, actions = relaxed_reachable(task)
    # (clear b) is static: the result lists fluent atoms only
    assert atoms == {atom("(on_table a)"), atom("(free left)"), atom("(holding left a)"),
                     atom("(on a b)")}
    assert actions == steps("(pick a left)", "(stack a b left)")


def test_static_negative_preconditions_are_exact_fluent_ones_ignored() -> None:
    task = make_task(
        [
            schema("go", "?x ?y - block", pre=["(at ?x)", "(not (wall ?x ?y))", "(not (at ?y))"],
                   add=["(at ?y)"], delete=["(at ?x)"]),
        ],
        "a b c - block", ["(at a)", "(wall a b)"], [], types=TYPES,
    )
    atoms, actions = relaxed_reachable(task)
    assert atoms == {atom("(at a)"), atom("(at c)"), atom("(at b)")}
    # only (go a b) is excluded (the wall); (go a a) is kept because (not (at ?y))
    # is a fluent negative precondition, which the relaxation ignores
    assert actions == steps("(go a a)", "(go a c)", "(go b a)", "(go b b)", "(go b c)",
                            "(go c a)", "(go c b)", "(go c c)")


def test_parameters_without_preconditions_range_over_their_type() -> None:
    task = make_task(
        [schema("spawn", "?b - block ?h - hand", add=["(holding ?h ?b)"]),
         schema("noop", "", add=["(done)"])],
        "a b - block left - hand", [], [], types=TYPES,
    )
    atoms, actions = relaxed_reachable(task)
    assert actions == steps("(noop)", "(spawn a left)", "(spawn b left)")
    assert atom("(done)") in atoms


def test_constants_repeated_variables_and_positive_equality() -> None:
    task = make_task(
        [
            schema("loop", "?x - block", pre=["(edge ?x ?x)"], add=["(self ?x)"]),
            schema("home", "?x - block", pre=["(edge a ?x)"], add=["(near ?x)"]),
            schema("same", "?x ?y - block", pre=["(near ?x)"], add=["(pair ?x ?y)"],
                   eq=["?x == ?y"]),
        ],
        "a b c - block",
        ["(edge a b)", "(edge c c)", "(edge b a)"], [], types=TYPES,
    )
    atoms, actions = relaxed_reachable(task)
    assert actions == steps("(home b)", "(loop c)", "(same b b)")
    assert atoms == {atom("(self c)"), atom("(near b)"), atom("(pair b b)")}


def test_types_filter_bindings_from_atoms() -> None:
    task = make_task(
        [schema("grab", "?h - hand ?b - block", pre=["(touch ?h ?b)"], add=["(held ?b)"])],
        "a - block left - hand", ["(touch left a)", "(touch a a)", "(touch left left)"], [],
        types=TYPES,
    )
    assert relaxed_reachable(task)[1] == steps("(grab left a)")


def test_chains_need_many_rounds() -> None:
    n = 60
    objects = " ".join(f"c{i}" for i in range(n)) + " - block"
    task = make_task(
        [schema("move", "?x ?y - block", pre=["(at ?x)", "(next ?x ?y)"], add=["(at ?y)"],
                delete=["(at ?x)"])],
        objects, ["(at c0)", *(f"(next c{i} c{i + 1})" for i in range(n - 1))], [], types=TYPES,
    )
    atoms, actions = relaxed_reachable(task)
    assert len(atoms) == n and len(actions) == n - 1


# -- random tasks: brute force and state-space search agree -------------------------

RANDOM_TYPES = {"a": ("object",), "b": ("object",), "c": ("a",)}


def random_task(rng: random.Random, dense: bool = False) -> Task:
    """A small random typed STRIPS task (negative preconditions, equalities, constants)."""
    objects = {f"o{i}": (rng.choice(["a", "b", "c"]),) for i in range(rng.randint(2, 4))}
    preds = {}
    for i in range(rng.randint(2, 3) if dense else rng.randint(3, 5)):
        arity = rng.choice([1, 1, 2]) if dense else rng.choice([0, 1, 1, 2, 2])
        preds[f"p{i}"] = Predicate(f"p{i}", tuple(TypedName(f"?x{j}") for j in range(arity)))
    actions = []
    for k in range(rng.randint(2, 5)):
        params = tuple(
            TypedName(f"?v{j}", (rng.choice(["object", "a", "b", "c"]),) if rng.random() < 0.7
                      else ("a", "b"))
            for j in range(rng.randint(1, 3))
        )
        terms = [p.name for p in params]

        def rand_atom() -> Atom:
            name = rng.choice(list(preds))
            return Atom(name, tuple(rng.choice(terms) if rng.random() < 0.9
                                    else rng.choice(list(objects))
                                    for _ in range(preds[name].arity)))

        pre = tuple(Literal(rand_atom(), rng.random() < 0.75) for _ in range(rng.randint(0, 3)))
        eqs = (Equality(terms[0], terms[1], rng.random() < 0.3),) if len(terms) > 1 and rng.random() < 0.3 else ()
        add = tuple(sorted({rand_atom() for _ in range(rng.randint(1, 3))}))
        dels = tuple(sorted({rand_atom() for _ in range(rng.randint(1, 4) if dense else rng.randint(0, 3))}))
        actions.append(Action(f"act{k}", params, pre, eqs, add, dels))
    ground = [Atom(p, args) for p, sig in preds.items()
              for args in itertools.product(objects, repeat=sig.arity)]
    init = frozenset(a for a in ground if rng.random() < 0.3)
    return Task("r", "r", RANDOM_TYPES, objects, preds, {}, tuple(actions), init, {}, (), False)


def all_ground_actions(task: Task):
    for action in task.actions:
        for args in itertools.product(*(task.objects_of(p.types) for p in action.parameters)):
            yield action, args, dict(zip(action.parameter_names, args))


def equalities_hold(action: Action, binding: dict[str, str]) -> bool:
    return all((binding.get(e.left, e.left) == binding.get(e.right, e.right)) == e.positive
               for e in action.equalities)


def brute_force_relaxed(task: Task):
    reached, found = set(task.init), set()
    ground = list(all_ground_actions(task))
    changed = True
    while changed:
        changed = False
        for action, args, binding in ground:
            if GroundAction(action.name, args) in found or not equalities_hold(action, binding):
                continue
            if all(lit.atom.substitute(binding) in reached if lit.positive
                   else lit.atom.predicate not in task.static_predicates
                   or lit.atom.substitute(binding) not in task.init
                   for lit in action.preconditions):
                found.add(GroundAction(action.name, args))
                reached.update(a.substitute(binding) for a in action.add_effects)
                changed = True
    atoms = frozenset(a for a in reached if a.predicate not in task.static_predicates)
    return atoms, sorted(found)


def explore(task: Task, limit: int = 1500):
    """Reachable states (at most ``limit``) and the ground actions applied in them."""
    ground = list(all_ground_actions(task))
    start = frozenset(task.init)
    seen, todo, used = {start}, deque([start]), set()
    while todo and len(seen) < limit:
        state = todo.popleft()
        for action, args, binding in ground:
            if equalities_hold(action, binding) and all(
                (lit.atom.substitute(binding) in state) == lit.positive for lit in action.preconditions
            ):
                used.add(GroundAction(action.name, args))
                succ = (state - {a.substitute(binding) for a in action.del_effects}) | {
                    a.substitute(binding) for a in action.add_effects}
                if succ not in seen:
                    seen.add(succ)
                    todo.append(succ)
    return seen, used


def test_random_tasks_match_brute_force_and_cover_search() -> None:
    rng = random.Random(7)
    for number in range(300):
        task = random_task(rng, dense=number % 2 == 1)
        atoms, actions = relaxed_reachable(task)
        assert (atoms, actions) == brute_force_relaxed(task), number
        states, used = explore(task, limit=300)
        assert used <= set(actions), number
        assert all(a in atoms or a.predicate in task.static_predicates for s in states for a in s)


def test_kitchen_sized_task_matches_brute_force() -> None:
    """~25 objects, 50 predicates, 20 three-parameter schemas."""
    rng = random.Random(3)
    types = {"item": ("object",), "place": ("object",), "device": ("place",)}
    objects = ({f"i{k}": ("item",) for k in range(15)} | {f"p{k}": ("place",) for k in range(6)}
               | {f"d{k}": ("device",) for k in range(4)})
    unary, binary = [f"u{k}" for k in range(40)], [f"b{k}" for k in range(10)]
    preds = {u: Predicate(u, (TypedName("?x"),)) for u in unary}
    preds |= {b: Predicate(b, (TypedName("?x"), TypedName("?y"))) for b in binary}
    actions = []
    for k in range(20):
        b1, b2 = rng.sample(binary, 2)
        pre = (Literal(Atom(b1, ("?o", "?c"))), Literal(Atom(b2, ("?c", "?d"))),
               Literal(Atom(rng.choice(unary), ("?o",))),
               Literal(Atom(rng.choice(unary), ("?o",)), False))
        add = (Atom(rng.choice(unary), ("?o",)), Atom(rng.choice(binary), ("?o", "?c")),
               Atom(rng.choice(binary), ("?c", "?o")))
        actions.append(Action(f"a{k}", typed("?d - device ?o - item ?c - place"), pre, (), add,
                              (Atom(rng.choice(unary), ("?o",)),)))
    names = list(objects)
    init = {Atom(u, (o,)) for o in objects for u in rng.sample(unary, 20)}
    init |= {Atom(b, (rng.choice(names), rng.choice(names))) for b in binary for _ in range(120)}
    task = Task("k", "k", types, objects, preds, {}, tuple(actions), frozenset(init), {}, (), False)
    atoms, ground = relaxed_reachable(task)
    assert len(ground) > 100
    assert (atoms, ground) == brute_force_relaxed(task)


@pytest.mark.skipif(not os.path.isdir(BENCHMARKS), reason="benchmarks not present")
def test_every_benchmark_goal_atom_is_relaxed_reachable() -> None:
    from vbp_asp.pddl.loader import load_task

    for domain in sorted(os.listdir(BENCHMARKS)):
        folder = os.path.join(BENCHMARKS, domain)
        if not os.path.isfile(os.path.join(folder, "domain.pddl")):
            continue
        for name in sorted(os.listdir(folder)):
            if name.startswith("instance-"):
                task = load_task(os.path.join(folder, "domain.pddl"), os.path.join(folder, name))
                atoms, actions = relaxed_reachable(task)
                assert actions, name
                assert all(g.atom in atoms for g in task.goal if g.positive), (domain, name)
