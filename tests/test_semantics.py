"""The reference semantics of ADL and derived predicates (vbp_asp.task.semantics),
on tasks built by hand (no parser)."""

from __future__ import annotations

import random
import time

import pytest

from tests.task_builder import atom, lit, step, typed
from vbp_asp.task import semantics
from vbp_asp.task.formula import (
    And,
    Eq,
    Exists,
    Forall,
    Formula,
    Imply,
    Lit,
    Not,
    Or,
    holds,
    nnf,
    to_pddl,
)
from vbp_asp.task.model import (
    Action,
    Atom,
    ConditionalEffect,
    DerivedPredicate,
    Equality,
    Literal,
    Predicate,
    Task,
    TypedName,
)
from vbp_asp.task.validate import simulate, validate_plan


def make(objects: str, init=(), goal=(), actions=(), derived=(), conditions=(),
         types=None) -> Task:
    """A task over ``objects`` ('a b - t1 c - t2'); predicates are declared loosely."""
    init_atoms = frozenset(atom(a) for a in init)
    preds = {}
    for a in init_atoms:
        preds.setdefault(a.predicate, Predicate(a.predicate, ()))
    for d in derived:
        preds.setdefault(d.head.predicate, Predicate(d.head.predicate, d.parameters))
    objs = {t.name: t.types for t in typed(objects)}
    return Task("d", "p", types or {}, objs, preds, {}, tuple(actions), init_atoms, {},
                tuple(lit(g) for g in goal), False, goal_conditions=tuple(conditions),
                derived=tuple(derived))


def L(text: str) -> Lit:
    return Lit(lit(text))


def rule(head: str, params: str, body: Formula) -> DerivedPredicate:
    return DerivedPredicate(atom(head), typed(params), body)


# -- formula.holds against a brute-force truth table ------------------------------------

OBJECTS = {"t1": ("a", "b", "c"), "t2": ("d", "e")}
PREDS = {"p": ("t1",), "q": ("t1", "t2"), "r": ()}


def objects_of(types: tuple[str, ...]) -> tuple[str, ...]:
    return tuple(sorted({o for t in types for o in OBJECTS[t]}))


def random_formula(rng: random.Random, scope: dict[str, str], depth: int) -> Formula:
    def term(wanted: str) -> str:
        fitting = [v for v, t in scope.items() if t == wanted]
        if fitting and rng.random() < 0.7:
            return rng.choice(fitting)
        return rng.choice(OBJECTS[wanted])

    kinds = ["lit", "eq"] + (["and", "or", "not", "imply", *["forall", "exists"] * 2]
                             if depth else [])
    kind = rng.choice(kinds)
    if kind == "lit":
        name = rng.choice(sorted(PREDS))
        return Lit(Literal(Atom(name, tuple(term(t) for t in PREDS[name])), rng.random() < 0.7))
    if kind == "eq":
        t = rng.choice(sorted(OBJECTS))
        return Eq(Equality(term(t), term(t), rng.random() < 0.6))
    sub = lambda s=scope: random_formula(rng, s, depth - 1)  # noqa: E731
    if kind in ("and", "or"):
        return (And if kind == "and" else Or)(tuple(sub() for _ in range(rng.randint(0, 3))))
    if kind == "not":
        return Not(sub())
    if kind == "imply":
        return Imply(sub(), sub())
    name, t = f"?v{depth}{rng.randint(0, 9)}", rng.choice(sorted(OBJECTS))
    types = (t,) if rng.random() < 0.8 else ("t1", "t2")
    inner = dict(scope, **{name: types[0] if len(types) == 1 else "either"})
    body = random_formula(rng, inner, depth - 1)
    return (Forall if kind == "forall" else Exists)((TypedName(name, types),), body)


def expand(formula: Formula, binding: dict[str, str]) -> Formula:
    """Quantifiers replaced by and/or over the objects, variables by objects."""
    if isinstance(formula, Lit):
        return Lit(formula.literal.substitute(binding))
    if isinstance(formula, Eq):
        eq = formula.equality
        return Eq(Equality(binding.get(eq.left, eq.left), binding.get(eq.right, eq.right),
                           eq.positive))
    if isinstance(formula, (And, Or)):
        return type(formula)(tuple(expand(f, binding) for f in formula.items))
    if isinstance(formula, Not):
        return Not(expand(formula.item, binding))
    if isinstance(formula, Imply):
        return Imply(expand(formula.left, binding), expand(formula.right, binding))
    (var,) = formula.variables
    parts = tuple(expand(formula.body, {**binding, var.name: o}) for o in objects_of(var.types))
    return (And if isinstance(formula, Forall) else Or)(parts)


def python(formula: Formula, atoms: list[Atom]) -> str:
    """A ground, quantifier-free formula as a Python expression over S (the state)."""
    if isinstance(formula, Lit):
        atoms.append(formula.literal.atom)
        test = f"(A[{len(atoms) - 1}] in S)"
        return test if formula.literal.positive else f"(not {test})"
    if isinstance(formula, Eq):
        eq = formula.equality
        return str((eq.left == eq.right) == eq.positive)
    if isinstance(formula, And):
        return "(" + " and ".join(["True", *(python(f, atoms) for f in formula.items)]) + ")"
    if isinstance(formula, Or):
        return "(" + " or ".join(["False", *(python(f, atoms) for f in formula.items)]) + ")"
    if isinstance(formula, Not):
        return f"(not {python(formula.item, atoms)})"
    assert isinstance(formula, Imply)
    return f"((not {python(formula.left, atoms)}) or {python(formula.right, atoms)})"


def all_atoms() -> list[Atom]:
    out = [Atom("r")]
    out += [Atom("p", (o,)) for o in OBJECTS["t1"]]
    out += [Atom("q", (x, y)) for x in OBJECTS["t1"] for y in OBJECTS["t2"]]
    return out


@pytest.mark.parametrize("seed", range(200))
def test_holds_agrees_with_a_truth_table(seed: int) -> None:
    rng = random.Random(seed)
    binding = {"?x": rng.choice(OBJECTS["t1"]), "?y": rng.choice(OBJECTS["t2"])}
    formula = random_formula(rng, {"?x": "t1", "?y": "t2"}, rng.randint(1, 3))
    atoms: list[Atom] = []
    expression = compile(python(expand(formula, binding), atoms), "<formula>", "eval")
    for _ in range(8):
        state = frozenset(a for a in all_atoms() if rng.random() < 0.5)
        expected = eval(expression, {"A": atoms, "S": state})
        assert holds(formula, state, binding, objects_of) == expected, to_pddl(formula)
        assert holds(nnf(formula), state, binding, objects_of) == expected, to_pddl(formula)
        assert holds(nnf(formula, False), state, binding, objects_of) == (not expected)


def test_either_quantifier_ranges_over_both_types() -> None:
    body = Exists((TypedName("?z", ("t1", "t2")),), Eq(Equality("?z", "e")))
    assert holds(body, frozenset(), {}, objects_of)
    assert not holds(Forall((TypedName("?z", ("t2",)),), Eq(Equality("?z", "e"))),
                     frozenset(), {}, objects_of)


# -- derived predicates --------------------------------------------------------------------

REACH = (
    rule("(reach ?x ?y)", "?x ?y - node", L("(edge ?x ?y)")),
    rule("(reach ?x ?y)", "?x ?y - node",
         Exists(typed("?z - node"), And((L("(edge ?x ?z)"), L("(reach ?z ?y)"))))),
)


def test_transitive_closure_is_the_least_fixpoint() -> None:
    task = make("n1 n2 n3 n4 n5 - node",
                init=["(edge n1 n2)", "(edge n2 n3)", "(edge n3 n1)", "(edge n4 n5)"],
                derived=REACH)
    closed = semantics.derived_closure(task, task.init)
    cycle = ("n1", "n2", "n3")
    expected = {Atom("reach", (x, y)) for x in cycle for y in cycle} | {atom("(reach n4 n5)")}
    assert closed == task.init | expected
    assert semantics.strata(task) == [["reach"]]
    # Derived atoms given with the state are recomputed, not kept.
    assert semantics.derived_closure(task, {*task.init, atom("(reach n5 n4)")}) == closed


def test_stratified_negation() -> None:
    derived = (rule("(p)", "", Not(L("(q)"))), rule("(q)", "", L("(r)")))
    with_r = make("", init=["(r)"], derived=derived)
    assert semantics.strata(with_r) == [["q"], ["p"]]
    assert semantics.derived_closure(with_r, with_r.init) == {atom("(r)"), atom("(q)")}
    without = make("", init=[], derived=derived)
    assert semantics.derived_closure(without, without.init) == {atom("(p)")}


def test_negation_read_in_negation_normal_form() -> None:
    # (imply (q) (s)) uses q negatively: p comes after q; s only positively.
    derived = (rule("(p)", "", Imply(L("(q)"), L("(s)"))), rule("(q)", "", L("(r)")),
               rule("(s)", "", L("(p)")))
    task = make("", init=["(r)"], derived=derived)
    assert semantics.strata(task) == [["q"], ["p", "s"]]
    assert semantics.derived_closure(task, task.init) == {atom("(r)"), atom("(q)")}


def test_several_rules_for_one_predicate_are_a_disjunction() -> None:
    derived = (rule("(s ?x)", "?x - t", L("(a ?x)")), rule("(s ?x)", "?x - t", L("(b ?x)")))
    task = make("o1 o2 o3 - t", init=["(a o1)", "(b o2)"], derived=derived)
    closed = semantics.derived_closure(task, task.init)
    assert {x for x in closed if x.predicate == "s"} == {atom("(s o1)"), atom("(s o2)")}


def test_unstratified_rules_are_rejected() -> None:
    derived = (rule("(p)", "", Not(L("(q)"))), rule("(q)", "", Not(L("(p)"))))
    with pytest.raises(ValueError, match="not stratified"):
        semantics.strata(make("", derived=derived))


def test_many_zero_ary_rules_are_fast() -> None:
    """A chain of 600 0-ary predicates (psr-middle has ~500), rules listed backwards."""
    n = 600
    derived = [rule("(d0)", "", L("(base)"))]
    derived += [rule(f"(d{i})", "", And((L(f"(d{i - 1})"), L("(base)")))) for i in range(1, n)]
    derived += [rule(f"(e{i})", "", Not(L(f"(d{i})"))) for i in range(n)]
    task = make("", init=["(base)"], derived=tuple(reversed(derived)))
    start = time.perf_counter()
    closed = semantics.derived_closure(task, task.init)
    assert len(closed) == n + 1
    for k in range(20):
        state = frozenset() if k % 2 else task.init
        closed = semantics.derived_closure(task, state)
    assert closed == {*(atom(f"(e{i})") for i in range(n))}
    assert time.perf_counter() - start < 5


# -- conditional effects -----------------------------------------------------------------

MOVE_BOX = Action(
    "move-box", typed("?from ?to - room"), (lit("(at box ?from)"),),
    add_effects=(atom("(at box ?to)"),), del_effects=(atom("(at box ?from)"),),
    effects=(ConditionalEffect(typed("?o - item"), (lit("(in ?o box)"),),
                               add_effects=(atom("(at ?o ?to)"),),
                               del_effects=(atom("(at ?o ?from)"),)),))
BOX_OBJECTS = "r1 r2 - room box - thing pen cup key - item"
BOX_INIT = ["(at box r1)", "(in pen box)", "(in cup box)", "(at pen r1)", "(at cup r1)",
            "(at key r1)"]


def test_forall_when_moves_everything_in_the_box() -> None:
    task = make(BOX_OBJECTS, init=BOX_INIT, actions=[MOVE_BOX])
    after = semantics.successor(task, MOVE_BOX, ("r1", "r2"), task.init)
    assert after == {atom(a) for a in ["(at box r2)", "(in pen box)", "(in cup box)",
                                       "(at pen r2)", "(at cup r2)", "(at key r1)"]}


def test_an_atom_both_added_and_deleted_holds() -> None:
    action = Action("flip", (), del_effects=(atom("(p)"),), effects=(
        ConditionalEffect(literals=(lit("(s)"),), add_effects=(atom("(p)"),)),
        ConditionalEffect(literals=(lit("(s)"),), del_effects=(atom("(q)"),)),
        ConditionalEffect(add_effects=(atom("(q)"),)),
    ))
    task = make("", init=["(p)", "(q)", "(s)"], actions=[action])
    assert semantics.successor(task, action, (), task.init) == {atom("(p)"), atom("(q)"),
                                                               atom("(s)")}
    assert semantics.successor(task, action, (), {atom("(q)")}) == {atom("(q)")}


def test_conditions_are_read_in_the_state_before_the_step() -> None:
    action = Action("go", (), del_effects=(atom("(flag)"),), effects=(
        ConditionalEffect(literals=(lit("(flag)"),), add_effects=(atom("(done)"),)),
        ConditionalEffect(literals=(lit("(x)"),), del_effects=(atom("(x)"),)),
        ConditionalEffect(formulas=(L("(x)"),), add_effects=(atom("(y)"),)),
        ConditionalEffect(literals=(lit("(not (y))"),), add_effects=(atom("(z)"),)),
    ))
    task = make("", init=["(flag)", "(x)"], actions=[action])
    assert semantics.successor(task, action, (), task.init) == {atom(a) for a in
                                                                ["(done)", "(y)", "(z)"]}


def test_effect_conditions_see_derived_atoms_and_equalities() -> None:
    action = Action("mark", typed("?a - t"), effects=(ConditionalEffect(
        typed("?b - t"), equalities=(Equality("?a", "?b", False),),
        formulas=(L("(s ?b)"),), add_effects=(atom("(marked ?a ?b)"),)),))
    derived = (rule("(s ?x)", "?x - t", L("(a ?x)")),)
    task = make("o1 o2 o3 - t", init=["(a o1)", "(a o2)"], actions=[action], derived=derived)
    after = semantics.successor(task, action, ("o1",), task.init)
    assert after == {*task.init, atom("(marked o1 o2)")}


def test_a_free_effect_has_no_determined_semantics() -> None:
    action = Action("f", typed("?a - t"), effects=(ConditionalEffect(
        typed("?b - t"), (lit("(a ?b)"),), add_effects=(atom("(s ?a ?b)"),), free=True),))
    task = make("o1 - t", actions=[action])
    with pytest.raises(ValueError, match=r"\(forall \(\?b - t\) \(when \(a \?b\) \(s \?a \?b\)\)\)"
                                         r" of \(f o1\) is free"):
        semantics.successor(task, action, ("o1",), task.init)


# -- the validator on ADL tasks --------------------------------------------------------------

PACK = Action("pack", typed("?o - item ?r - room"),
              (lit("(at box ?r)"), lit("(at ?o ?r)")),
              conditions=(Or((L("(small ?o)"), Not(L("(heavy-box)")))),),
              add_effects=(atom("(in ?o box)"),))
HEAVY = rule("(heavy-box)", "", Exists(typed("?o - item"), And((L("(in ?o box)"),
                                                               Not(L("(small ?o)"))))))
ALL_IN_R2 = Forall(typed("?o - item"), L("(at ?o r2)"))


def adl_task(init=BOX_INIT, goal=("(at box r2)",), conditions=(ALL_IN_R2,)) -> Task:
    return make(BOX_OBJECTS, init=[*init, "(small pen)", "(small key)"], goal=goal,
                actions=[MOVE_BOX, PACK], derived=[HEAVY], conditions=conditions)


def test_a_valid_adl_plan() -> None:
    task = adl_task()
    plan = [step("(pack key r1)"), step("(move-box r1 r2)")]
    report = validate_plan(task, plan)
    assert report.valid, report.message
    assert report.message == "plan valid: 2 steps, cost 2"


def test_an_adl_precondition_fails_at_its_step() -> None:
    # cup is not small: once it is in the box the box is heavy (derived), so a
    # further pack of a non-small item fails the disjunction.
    init = [a for a in BOX_INIT if a != "(in cup box)"]
    task = make(BOX_OBJECTS + " lamp - item", goal=["(at box r2)"], actions=[MOVE_BOX, PACK],
                init=[*init, "(at lamp r1)", "(small pen)", "(small key)"], derived=[HEAVY])
    plan = [step("(pack cup r1)"), step("(pack lamp r1)"), step("(move-box r1 r2)")]
    report = validate_plan(task, plan)
    assert not report.valid and report.step == 2
    assert report.message == ("step 2 (pack lamp r1): precondition "
                              "(or (small lamp) (not (heavy-box))) is false")
    assert report.cost == 1
    report = validate_plan(task, [step("(pack cup r2)")])
    assert report.message == "step 1 (pack cup r2): precondition (at box r2) is false"


def test_goal_conditions_are_checked() -> None:
    task = adl_task()
    report = validate_plan(task, [step("(move-box r1 r2)")])
    assert not report.valid and report.step is None
    assert report.message == ("goal condition (forall (?o - item) (at ?o r2)) "
                              "is not satisfied after 1 steps")
    report = validate_plan(adl_task(goal=("(not (heavy-box))", "(at box r2)")), [
        step("(move-box r1 r2)")])
    assert report.message == "goal literal (not (heavy-box)) is not satisfied after 1 steps"
    assert semantics.unmet_goal(task, task.init) == "goal literal (at box r2) is not satisfied"


def test_simulate_returns_basic_states() -> None:
    task = adl_task()
    plan = [step("(pack key r1)"), step("(move-box r1 r2)")]
    states = simulate(task, plan)
    assert len(states) == 3
    assert all(a.predicate != "heavy-box" for s in states for a in s)
    assert semantics.derived_closure(task, states[0]) == states[0] | {atom("(heavy-box)")}
    assert atom("(at key r2)") in states[2] and atom("(at box r2)") in states[2]
    with pytest.raises(ValueError, match="step 1 \\(pack key r2\\)"):
        simulate(task, [step("(pack key r2)")])


def test_writer_writes_the_goal_conditions() -> None:
    # Imported here: the rest of this file does not depend on the PDDL package.
    from vbp_asp.pddl.writer import problem_to_pddl, schema_constants

    task = adl_task(conditions=(ALL_IN_R2, Or((L("(small cup)"), Eq(Equality("pen", "cup"))))))
    text = problem_to_pddl(task)
    assert "    (at box r2)\n    (forall (?o - item) (at ?o r2))\n" \
           "    (or (small cup) (= pen cup))\n  ))" in text
    assert "forall" not in problem_to_pddl(task, goal=(lit("(at box r1)"),))
    const = Action("c", (), conditions=(Exists(typed("?o - item"), L("(at ?o hall)")),))
    assert schema_constants(make("hall - room", actions=[const])) == {"hall"}
