"""Tests of invariant synthesis, its verification (soundness first) and goal analysis."""

from __future__ import annotations

import itertools
import os
import random
import time
from collections import deque

import pytest

from tests.task_builder import (
    BENCHMARKS,
    atom,
    lit,
    make_task,
    schema,
    steps,
)
from vbp_asp.task.invariants import Invariant, synthesize_invariants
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
from vbp_asp.task import invariant_check
from vbp_asp.task import invariants as inv_module
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.kept import refutes_ground
from vbp_asp.task.proofs import analyse_goal
from vbp_asp.task.validate import validate_plan


def names(task: Task) -> list[str]:
    return [str(i) for i in synthesize_invariants(task)]


TYPES = {"drink": ("object",), "food": ("object",), "device": ("object",)}
HEATER = schema("use_heater", "?d - device ?o - drink", pre=["(heater ?d)"],
                add=["(hot ?o)"], delete=["(cold ?o)", "(warm ?o)"])
COOLER = schema("use_cooler", "?d - device ?o - drink", pre=["(cooler ?d)"],
                add=["(cold ?o)"], delete=["(hot ?o)", "(warm ?o)"])
OBJECTS = "cola milk - drink h c - device"
STATIC = ["(heater h)", "(cooler c)"]
TEMPERATURE = "at most one of {cold(?x), hot(?x), warm(?x)}"


def temperature_task(*actions: Action, init=("(warm cola)",), goal=("(hot cola)", "(cold cola)"),
                     objects: str = OBJECTS) -> Task:
    return make_task(list(actions), objects, [*init, *STATIC], list(goal), types=TYPES)


# -- the headline case -------------------------------------------------------------


def test_hot_and_cold_goal_is_proven_unsolvable_with_the_invariant_named() -> None:
    task = temperature_task(HEATER, COOLER)
    start = time.perf_counter()
    proof = analyse_goal(task)
    seconds = time.perf_counter() - start
    assert proof is not None
    assert proof.reason == (
        "goal literals (hot cola) and (cold cola) are mutually exclusive under the verified "
        f"invariant '{TEMPERATURE}'"
    )
    assert proof.literals == (lit("(hot cola)"), lit("(cold cola)"))
    assert str(proof.invariant) == TEMPERATURE
    assert seconds < 0.5


def test_each_single_value_goal_is_not_refuted() -> None:
    assert analyse_goal(temperature_task(HEATER, COOLER, goal=("(hot cola)", "(cold milk)"))) is None
    assert analyse_goal(temperature_task(HEATER, COOLER, goal=("(cold cola)",))) is None


def test_ground_groups_over_reachable_atoms_and_given_atoms() -> None:
    task = temperature_task(HEATER, COOLER)
    (invariant,) = synthesize_invariants(task)
    assert invariant.parameters == ("?x",)
    assert invariant.predicates == ("cold", "hot", "warm")
    # milk is never warm in init, so its reachable temperatures are hot and cold
    assert list(invariant.ground_groups(task)) == [
        frozenset({atom("(cold cola)"), atom("(hot cola)"), atom("(warm cola)")}),
        frozenset({atom("(cold milk)"), atom("(hot milk)")}),
    ]
    given = [atom("(hot a)"), atom("(cold a)"), atom("(hot b)"), atom("(heater h)")]
    assert list(invariant.ground_groups(task, given)) == [frozenset(given[:2])]
    assert invariant.instance(atom("(warm milk)")) == ("milk",)
    assert invariant.instance(atom("(heater h)")) is None


# -- soundness: groups that look mutex but are not ---------------------------------


def test_heater_that_leaves_cold_true_breaks_the_invariant() -> None:
    leaky = schema("use_heater", "?d - device ?o - drink", pre=["(heater ?d)"],
                   add=["(hot ?o)"], delete=["(warm ?o)"])
    task = temperature_task(leaky, COOLER, init=("(cold cola)",))
    assert not any({"hot", "cold"} <= set(i.predicates) for i in synthesize_invariants(task))
    assert analyse_goal(task) is None
    assert validate_plan(task, steps("(use_heater h cola)")).valid  # really solvable


def test_action_adding_two_group_atoms_breaks_the_invariant() -> None:
    shock = schema("shock", "?o - drink", add=["(hot ?o)", "(cold ?o)"], delete=["(warm ?o)"])
    task = temperature_task(HEATER, COOLER, shock)
    assert not any({"hot", "cold"} <= set(i.predicates) for i in synthesize_invariants(task))
    assert analyse_goal(task) is None


def test_init_violating_the_group_is_not_an_invariant() -> None:
    task = temperature_task(HEATER, COOLER, init=("(hot cola)", "(cold cola)"))
    assert not any({"hot", "cold"} <= set(i.predicates) for i in synthesize_invariants(task))
    assert analyse_goal(task) is None
    assert validate_plan(task, []).valid


SWAP_EFFECTS = dict(add=["(hot ?a)", "(cold ?b)"],
                    delete=["(cold ?a)", "(warm ?a)", "(hot ?b)", "(warm ?b)"])


def test_distinct_variables_that_may_be_equal_break_the_invariant() -> None:
    swap = schema("swap", "?a ?b - drink", **SWAP_EFFECTS)
    task = temperature_task(HEATER, COOLER, swap)
    assert TEMPERATURE not in names(task)
    assert analyse_goal(task) is None
    assert validate_plan(task, steps("(swap cola cola)")).valid  # hot and cold at once


def test_inequality_or_disjoint_types_separate_the_variables() -> None:
    guarded = schema("swap", "?a ?b - drink", eq=["?a != ?b"], **SWAP_EFFECTS)
    assert TEMPERATURE in names(temperature_task(HEATER, COOLER, guarded))
    typed_apart = schema("swap", "?a - drink ?b - food", **SWAP_EFFECTS)
    task = temperature_task(HEATER, COOLER, typed_apart, objects=OBJECTS + " bread - food")
    assert TEMPERATURE in names(task)


def test_either_types_that_overlap_do_not_separate() -> None:
    swap = schema("swap", "?a - drink ?b - food|drink", **SWAP_EFFECTS)
    task = temperature_task(HEATER, COOLER, swap, objects=OBJECTS + " bread - food")
    assert TEMPERATURE not in names(task)


def test_negative_precondition_covers_an_atom_it_does_not_delete() -> None:
    careful = schema("heat", "?o - drink", pre=["(not (cold ?o))"], add=["(hot ?o)"],
                     delete=["(warm ?o)"])
    assert TEMPERATURE in names(temperature_task(careful, COOLER))
    careless = schema("heat", "?o - drink", add=["(hot ?o)"], delete=["(warm ?o)"])
    assert TEMPERATURE not in names(temperature_task(careless, COOLER))


MOVE_TYPES = {"robot": ("object",), "room": ("object",)}
ROOMS = "r1 - robot k l m - room"


def test_counted_argument_needs_the_consumed_precondition() -> None:
    move = schema("move", "?r - robot ?a ?b - room", pre=["(at ?r ?a)", "(door ?a ?b)"],
                  add=["(at ?r ?b)"], delete=["(at ?r ?a)"])
    init = ["(at r1 k)", "(door k l)", "(door l m)"]
    task = make_task([move], ROOMS, init, ["(at r1 m)", "(at r1 k)"], types=MOVE_TYPES)
    assert names(task) == ["at most one of {at(?x, *)}"]
    assert analyse_goal(task).reason == (
        "goal literals (at r1 m) and (at r1 k) are mutually exclusive under the verified "
        "invariant 'at most one of {at(?x, *)}'"
    )
    teleport = schema("teleport", "?r - robot ?b - room", add=["(at ?r ?b)"])
    assert names(make_task([move, teleport], ROOMS, init, [], types=MOVE_TYPES)) == []
    sticky = schema("move", "?r - robot ?a ?b - room", pre=["(at ?r ?a)"], add=["(at ?r ?b)"])
    assert names(make_task([sticky], ROOMS, init, [], types=MOVE_TYPES)) == []


def test_giving_up_on_too_many_partitions_verifies_nothing(monkeypatch) -> None:
    monkeypatch.setattr(invariant_check, "MAX_PARTITIONS", 0)
    assert synthesize_invariants(temperature_task(HEATER, COOLER)) == ()


# -- blocksworld: counted arguments and a nullary predicate ---------------------------

BLOCKS = [
    schema("pick-up", "?x - block", pre=["(clear ?x)", "(ontable ?x)", "(handempty)"],
           add=["(holding ?x)"], delete=["(ontable ?x)", "(clear ?x)", "(handempty)"]),
    schema("put-down", "?x - block", pre=["(holding ?x)"],
           add=["(clear ?x)", "(handempty)", "(ontable ?x)"], delete=["(holding ?x)"]),
    schema("stack", "?x ?y - block", pre=["(holding ?x)", "(clear ?y)"],
           add=["(clear ?x)", "(handempty)", "(on ?x ?y)"], delete=["(holding ?x)", "(clear ?y)"]),
    schema("unstack", "?x ?y - block", pre=["(on ?x ?y)", "(clear ?x)", "(handempty)"],
           add=["(holding ?x)", "(clear ?y)"], delete=["(on ?x ?y)", "(clear ?x)", "(handempty)"]),
]
BLOCKS_INIT = ["(on a b)", "(ontable b)", "(ontable c)", "(clear a)", "(clear c)", "(handempty)"]


def blocks_task(goal) -> Task:
    return make_task(BLOCKS, "a b c - block", BLOCKS_INIT, goal, types={"block": ("object",)})


def test_blocksworld_invariants() -> None:
    assert names(blocks_task([])) == [
        "at most one of {clear(?x), holding(?x), on(*, ?x)}",
        "at most one of {handempty, holding(*)}",
        "at most one of {holding(?x), on(?x, *), ontable(?x)}",
    ]


def test_blocksworld_goal_analysis() -> None:
    proof = analyse_goal(blocks_task(["(on a b)", "(ontable a)"]))
    assert proof.reason == (
        "goal literals (on a b) and (ontable a) are mutually exclusive under the verified "
        "invariant 'at most one of {holding(?x), on(?x, *), ontable(?x)}'"
    )
    assert analyse_goal(blocks_task(["(on b a)", "(on c b)"])) is None
    assert analyse_goal(blocks_task(["(holding a)", "(holding c)"])).invariant is not None


# -- the other proofs -----------------------------------------------------------------


def test_unreachable_goal_atom() -> None:
    task = temperature_task(HEATER, goal=("(cold cola)",))
    assert analyse_goal(task).reason == "goal atom (cold cola) is unreachable (delete relaxation)"


def test_static_goal_literals() -> None:
    task = temperature_task(HEATER, COOLER, goal=("(not (heater h))",))
    proof = analyse_goal(task)
    assert proof.reason == (
        "negative goal (not (heater h)) holds in no reachable state: heater(h) is static and "
        "true in init"
    )
    assert proof.literals == (lit("(not (heater h))"),)
    assert analyse_goal(temperature_task(HEATER, COOLER, goal=("(heater c)",))).reason == (
        "goal atom (heater c) holds in no reachable state: heater(c) is static and false in init"
    )


def test_contradictory_goal() -> None:
    task = temperature_task(HEATER, COOLER, goal=("(hot cola)", "(not (hot cola))"))
    assert analyse_goal(task).reason == "goal contains both (hot cola) and (not (hot cola))"


def test_negative_goal_on_an_atom_nothing_deletes() -> None:
    grow = schema("grow", "?o - drink", pre=["(warm ?o)"], add=["(big ?o)"])
    task = temperature_task(HEATER, grow, init=("(warm cola)", "(big milk)"),
                            goal=("(not (big milk))",))
    assert analyse_goal(task).reason == (
        "negative goal (not (big milk)) holds in no reachable state: (big milk) is true in init "
        "and no reachable action deletes it"
    )
    shrink = schema("shrink", "?o - drink", pre=["(hot ?o)"], delete=["(big ?o)"])
    assert analyse_goal(temperature_task(HEATER, grow, shrink, init=("(warm cola)", "(big milk)"),
                                         goal=("(not (big milk))",))) is None


BREAD = {"food": ("object",), "dish": ("object",)}
TOAST = schema("toast", "?b - food", add=["(brown ?b)", "(crumbs)"], delete=["(soft ?b)"])
GRILL = schema("grill", "?b - food ?d - dish", add=["(brown ?b)"], delete=["(clean ?d)"])
WASH = schema("wash", "?d - dish", pre=["(crumbs)"], add=["(clean ?d)"])


def bread_task(*actions: Action) -> Task:
    return make_task(list(actions), "bread - food plate - dish", ["(soft bread)", "(clean plate)"],
                     ["(soft bread)", "(clean plate)", "(brown bread)"], types=BREAD)


def test_a_kept_goal_atom_rules_out_its_deleters_until_the_goal_is_unreachable() -> None:
    # soft is kept (nothing adds it): no toast; then nothing makes crumbs, so wash is
    # unreachable and clean is kept too: no grill, and brown is unreachable.
    proof = analyse_goal(bread_task(TOAST, GRILL, WASH))
    assert proof.reason == (
        "goal atom (brown bread) is unreachable once the actions that delete (soft bread), "
        "(clean plate) are dropped: a plan cannot make a deleted kept goal true again (true in "
        "init, no action left adds it; delete relaxation)")
    assert proof.literals == (lit("(brown bread)"), lit("(soft bread)"), lit("(clean plate)"))
    # with a way to make bread soft again, or crumbs without the toaster, a plan exists
    moisten = schema("moisten", "?b - food", add=["(soft ?b)"])
    spill = schema("spill", "", add=["(crumbs)"])
    for task in (bread_task(TOAST, GRILL, WASH, moisten), bread_task(TOAST, GRILL, WASH, spill),
                 bread_task(GRILL, WASH, spill)):
        assert analyse_goal(task) is None
    plan = [GroundAction("spill"), GroundAction("grill", ("bread", "plate")),
            GroundAction("wash", ("plate",))]
    assert validate_plan(bread_task(GRILL, WASH, spill), plan).valid


def test_the_kept_goal_argument_on_a_ground_task() -> None:
    # the bread task numbered: 0 soft, 1 clean, 2 brown, 3 crumbs; toast, grill, wash, spill
    actions = {"toast": ((), (2, 3), (0,)), "grill": ((), (2,), (1,)), "wash": ((3,), (1,), ()),
               "spill": ((), (3,), ())}

    def ground(*names: str) -> GroundTask:
        pre, add, delete = zip(*(actions[n] for n in names))
        return GroundTask(
            fluents=tuple(Atom(p, (o,)) for p, o in [("soft", "bread"), ("clean", "plate"),
                                                     ("brown", "bread"), ("crumbs", "x")]),
            actions=tuple(GroundAction(n) for n in names), pre=pre, npre=((),) * len(names),
            add=add, delete=delete, cost=(1,) * len(names), init=(0, 1), goal=(0, 1, 2))

    assert refutes_ground(ground("toast", "grill", "wash")) == (
        "goal atom (brown bread) is unreachable once the actions that delete (soft bread), "
        "(clean plate) are dropped: a plan cannot make a deleted kept goal true again (true in "
        "init, no action left adds it; delete relaxation)",
        (Atom("brown", ("bread",)), Atom("soft", ("bread",)), Atom("clean", ("plate",))))
    assert refutes_ground(ground("toast", "grill", "wash", "spill")) is None  # grill, spill, wash
    assert refutes_ground(ground("wash", "spill")) is None  # nothing deletes a goal


def test_invariant_text() -> None:
    invariant = Invariant(
        (inv_module.InvariantPart("handempty", ()), inv_module.InvariantPart("on", ("?x", "*"))),
        ("?x",),
    )
    assert str(invariant) == "at most one of {handempty, on(?x, *)}"


# -- random tasks (as in test_reachability) ----------------------------------------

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


# -- soundness sweeps: random tasks against explicit search, benchmarks by random walks --


def violations(invariants, state) -> list[str]:
    found = []
    for invariant in invariants:
        seen: set[tuple[str, ...]] = set()
        for fact in state:
            theta = invariant.instance(fact)
            if theta is not None:
                if theta in seen:
                    found.append(str(invariant))
                seen.add(theta)
    return found


def sweep(count: int, limit: int, seed: int) -> int:
    """Check ``count`` random tasks; returns how many multi-part invariants were exercised."""
    rng = random.Random(seed)
    exercised = 0
    for number in range(count):
        task = random_task(rng, dense=number % 2 == 1)
        invariants = synthesize_invariants(task)
        exercised += sum(1 for i in invariants if len(i.parts) > 1)
        states, _ = explore(task, limit)
        for state in states:
            assert not violations(invariants, state), (number, violations(invariants, state))
        state = rng.choice(sorted(states, key=sorted))
        universe = sorted({a for s in states for a in s})
        goal = [Literal(a) for a in rng.sample(sorted(state), min(2, len(state)))]
        goal += [Literal(a, False) for a in universe if a not in state][:1]
        task = Task(task.domain_name, task.problem_name, task.types, task.objects,
                    task.predicates, {}, task.actions, task.init, {}, tuple(goal))
        assert analyse_goal(task, invariants) is None, (number, goal)
    return exercised


def test_random_tasks_never_violate_verified_invariants() -> None:
    assert sweep(300, limit=300, seed=11) > 40


@pytest.mark.slow
def test_random_tasks_never_violate_verified_invariants_long() -> None:
    assert sweep(2000, limit=1000, seed=12) > 250


def benchmark_tasks():
    if not os.path.isdir(BENCHMARKS):
        pytest.skip("benchmarks not present")
    from vbp_asp.pddl.loader import load_task

    for domain in sorted(os.listdir(BENCHMARKS)):
        folder = os.path.join(BENCHMARKS, domain)
        if os.path.isfile(os.path.join(folder, "domain.pddl")):
            for name in sorted(os.listdir(folder)):
                if name.startswith("instance-"):
                    yield load_task(os.path.join(folder, "domain.pddl"), os.path.join(folder, name))


def test_benchmark_goals_are_not_refuted_and_invariants_survive_random_walks() -> None:
    from vbp_asp.task.reachability import relaxed_reachable
    from vbp_asp.task.validate import validate_plan

    rng = random.Random(5)
    for task in benchmark_tasks():
        invariants = synthesize_invariants(task)
        assert invariants, task.problem_path
        assert analyse_goal(task, invariants) is None, task.problem_path
        ground = relaxed_reachable(task)[1]
        for _ in range(2):
            plan: list[GroundAction] = []
            state = task.init
            for _ in range(20):
                options = [g for g in rng.sample(ground, min(len(ground), 150))
                           if _applicable(task, g, state)]
                if not options:
                    break
                plan.append(rng.choice(options))
                state = _successor(task, plan[-1], state)
                assert not violations(invariants, state), (task.problem_path, plan)
            assert validate_plan(task, plan).step is None  # the walk agrees with the validator


def _successor(task: Task, step: GroundAction, state):
    action = task.action(step.name)
    binding = dict(zip(action.parameter_names, step.args))
    return (state - {a.substitute(binding) for a in action.del_effects}) | {
        a.substitute(binding) for a in action.add_effects}


def _applicable(task: Task, step: GroundAction, state) -> bool:
    action = task.action(step.name)
    binding = dict(zip(action.parameter_names, step.args))
    return equalities_hold(action, binding) and all(
        (lit.atom.substitute(binding) in state) == lit.positive for lit in action.preconditions)
