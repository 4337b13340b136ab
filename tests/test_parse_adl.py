"""The PDDL front end beyond STRIPS: ADL conditions and effects, derived predicates.

Formulas (``or``, ``imply``, ``not`` over a non-atom, ``forall``, ``exists``) in
preconditions, goals, effect conditions and derived-predicate bodies;
``forall``/``when`` effects flattened into conditional effects; ``(:derived ...)``
rules with their checks (declared head, no action changes them, not in
``:init``, stratified); the requirements they need; and every shipped ADL and
derived-predicate benchmark, with the STRIPS ones still STRIPS.
"""

from __future__ import annotations

import csv
import logging
from pathlib import Path

import pytest

from vbp_asp.errors import PddlSemanticError, PddlSyntaxError, UnsupportedFeatureError, VbpError
from vbp_asp.pddl import parse_domain
from vbp_asp.pddl.loader import load_task, parse_goal, parse_task, replace_goal
from vbp_asp.task.formula import And, Eq, Exists, Forall, Imply, Lit, Not, Or
from vbp_asp.task.model import (
    Atom,
    ConditionalEffect,
    DerivedPredicate,
    Equality,
    Literal,
    TypedName,
)

BENCHMARKS = Path(__file__).resolve().parents[2] / "shared" / "benchmarks"
needs_benchmarks = pytest.mark.skipif(not BENCHMARKS.is_dir(), reason="no shared benchmarks")

# Positions in the error tests below refer to these two texts (and their edits).
DOMAIN = """\
(define (domain adl)
  (:requirements :adl :derived-predicates)
  (:types box room - object)
  (:constants hall - room)
  (:predicates (at ?b - box ?r - room) (open ?r - room) (lit ?r - room) (full ?r - room)
               (safe) (linked ?r ?s - room) (mark ?r) (done))
  (:action push
    :parameters (?b - box ?from ?to - room)
    :precondition (and (at ?b ?from) (or (open ?to) (= ?to hall)))
    :effect (and (not (at ?b ?from)) (at ?b ?to)))
  (:derived (full ?r - room) (exists (?b - box) (at ?b ?r)))
  (:derived (safe) (forall (?r - room) (imply (full ?r) (lit ?r)))))
"""
PROBLEM = """\
(define (problem p) (:domain adl)
  (:objects b1 b2 - box kitchen - room)
  (:init (at b1 kitchen) (open hall))
  (:goal (and (safe) (not (full kitchen)) (exists (?b - box) (at ?b hall)))))
"""

PRE = "(and (at ?b ?from) (or (open ?to) (= ?to hall)))"
EFFECT = "(and (not (at ?b ?from)) (at ?b ?to))"
BOX, ROOM = ("box",), ("room",)


def lit(predicate: str, *args: str, positive: bool = True) -> Lit:
    return Lit(Literal(Atom(predicate, args), positive))


def atom(predicate: str, *args: str) -> Atom:
    return Atom(predicate, args)


def edited(old: str, new: str, text: str = DOMAIN) -> str:
    assert text.count(old) == 1, old
    return text.replace(old, new)


def push(precondition: str = PRE, effect: str = EFFECT):
    """The action ``push`` of DOMAIN with another precondition and effect."""
    task = parse_task(edited(EFFECT, effect, edited(PRE, precondition)), PROBLEM)
    return task.action("push")


# -- the whole task --------------------------------------------------------------------


def test_the_task_holds_every_formula() -> None:
    task = parse_task(DOMAIN, PROBLEM)
    action = task.action("push")
    assert action.preconditions == (Literal(atom("at", "?b", "?from")),)
    assert action.equalities == ()
    assert action.conditions == (Or((lit("open", "?to"), Eq(Equality("?to", "hall")))),)
    assert action.add_effects == (atom("at", "?b", "?to"),)
    assert action.del_effects == (atom("at", "?b", "?from"),)
    assert action.effects == () and not action.is_strips
    assert task.derived == (
        DerivedPredicate(atom("full", "?r"), (TypedName("?r", ROOM),),
                         And((Exists((TypedName("?b", BOX),), lit("at", "?b", "?r")),))),
        DerivedPredicate(atom("safe"), (),
                         And((Forall((TypedName("?r", ROOM),),
                                     Imply(lit("full", "?r"), lit("lit", "?r"))),))),
    )
    assert [(d.pos.line, d.pos.col) for d in task.derived if d.pos] == [(11, 4), (12, 4)]
    assert task.goal == (Literal(atom("safe")), Literal(atom("full", "kitchen"), False))
    assert task.goal_conditions == (Exists((TypedName("?b", BOX),), lit("at", "?b", "hall")),)
    assert not task.is_strips
    assert task.derived_predicates == {"full", "safe"}
    assert task.fluent_predicates == {"at", "full", "safe"}
    assert task.static_predicates == {"open", "lit", "linked", "mark", "done"}


def test_replacing_the_goal_drops_the_goal_formulas() -> None:
    task = parse_task(DOMAIN, PROBLEM)
    replaced = replace_goal(task, (Literal(atom("safe")),))
    assert replaced.goal == (Literal(atom("safe")),) and replaced.goal_conditions == ()


def test_a_catalog_goal_stays_a_conjunction_of_literals() -> None:
    task = parse_task(DOMAIN, PROBLEM)
    assert parse_goal("(and (safe) (not (lit hall)))", task) == (
        Literal(atom("safe")), Literal(atom("lit", "hall"), False))
    with pytest.raises(UnsupportedFeatureError) as info:
        parse_goal("(and (safe) (or (lit hall) (open hall)))", task)
    assert info.value.render() == "<goal>:1:14: error: unsupported PDDL feature 'or'"


# -- conditions ---------------------------------------------------------------------------

CONDITIONS = [
    ("or", "(or (open ?to) (lit ?to))", Or((lit("open", "?to"), lit("lit", "?to")))),
    ("imply", "(imply (open ?to) (lit ?to))", Imply(lit("open", "?to"), lit("lit", "?to"))),
    ("not and", "(not (and (open ?to) (lit ?to)))",
     Not(And((lit("open", "?to"), lit("lit", "?to"))))),
    ("not or", "(not (or (open ?to) (not (lit ?to))))",
     Not(Or((lit("open", "?to"), lit("lit", "?to", positive=False))))),
    ("double negation of a tree", "(not (not (or (open ?to) (lit ?to))))",
     Or((lit("open", "?to"), lit("lit", "?to")))),
    ("literals inside a tree", "(or (not (not (open ?to))) (not (= ?to hall)) (= ?from ?to))",
     Or((lit("open", "?to"), Eq(Equality("?to", "hall", False)), Eq(Equality("?from", "?to"))))),
    ("forall", "(forall (?r - room) (open ?r))", Forall((TypedName("?r", ROOM),),
                                                       lit("open", "?r"))),
    ("exists over two variables", "(exists (?r ?s - room) (and (linked ?r ?s) (not (= ?r ?s))))",
     Exists((TypedName("?r", ROOM), TypedName("?s", ROOM)),
            And((lit("linked", "?r", "?s"), Eq(Equality("?r", "?s", False)))))),
    ("untyped variables and either", "(exists (?x - (either box room) ?y) (at ?x ?to))",
     Exists((TypedName("?x", ("box", "room")), TypedName("?y")), lit("at", "?x", "?to"))),
    ("empty variable list", "(forall () (open ?to))", Forall((), lit("open", "?to"))),
    ("shadowing a parameter", "(exists (?to - room) (lit ?to))",
     Exists((TypedName("?to", ROOM),), lit("lit", "?to"))),
    ("nested quantifiers", "(forall (?r - room) (exists (?r - room) (imply (open ?r) (safe))))",
     Forall((TypedName("?r", ROOM),), Exists((TypedName("?r", ROOM),),
                                             Imply(lit("open", "?r"), lit("safe"))))),
    ("empty or, empty and inside", "(or () (or))", Or((And(()), Or(())))),
]


@pytest.mark.parametrize(("name", "text", "formula"), CONDITIONS, ids=[c[0] for c in CONDITIONS])
def test_a_condition_becomes_one_formula_tree(name: str, text: str, formula) -> None:
    action = push(precondition=f"(and (at ?b ?from) {text})")
    assert action.preconditions == (Literal(atom("at", "?b", "?from")),)
    assert action.equalities == ()
    assert action.conditions == (formula,)


def test_top_level_literals_stay_literals_and_formulas_keep_their_order() -> None:
    action = push(precondition="(and (or (lit ?to)) (not (open ?to)) (and (= ?from hall) "
                               "(not (not (lit ?from)))) (forall (?r - room) (lit ?r)) "
                               "(or (lit ?to)) (not (= ?from ?to)))")
    assert action.preconditions == (Literal(atom("open", "?to"), False),
                                    Literal(atom("lit", "?from")))
    assert action.equalities == (Equality("?from", "hall"), Equality("?from", "?to", False))
    assert action.conditions == (Or((lit("lit", "?to"),)),
                                 Forall((TypedName("?r", ROOM),), lit("lit", "?r")))
    assert push(precondition="(and (at ?b ?from) (not (not (open ?to))))").conditions == ()


def test_goal_formulas_may_hold_equalities() -> None:
    task = parse_task(DOMAIN, edited("(at ?b hall)", "(and (at ?b hall) (not (= ?b b1)))",
                                     PROBLEM))
    assert task.goal_conditions == (Exists((TypedName("?b", BOX),), And((
        lit("at", "?b", "hall"), Eq(Equality("?b", "b1", False))))),)


# -- effects -------------------------------------------------------------------------------


def test_forall_and_when_effects() -> None:
    action = push(effect="(and (forall (?x - box) (not (at ?x ?to))) (when (open ?to) (lit ?to)))")
    assert action.add_effects == () and action.del_effects == ()
    assert action.effects == (
        ConditionalEffect(variables=(TypedName("?x", BOX),),
                          del_effects=(atom("at", "?x", "?to"),)),
        ConditionalEffect(literals=(Literal(atom("open", "?to")),),
                          add_effects=(atom("lit", "?to"),)),
    )


def test_nested_whens_and_foralls_are_flattened_and_grouped() -> None:
    action = push(effect="""(and (lit ?to)
        (forall (?x - box)
          (and (when (at ?x ?from) (and (not (at ?x ?from)) (at ?x ?to)))
               (when (at ?x ?from) (when (and (open ?to) (not (= ?from ?to))
                                              (or (lit ?from) (safe)))
                                     (forall (?r) (not (mark ?r)))))
               (when (at ?x ?from) (not (lit ?from)))))
        (when (open ?to) (done))
        (not (open ?from)))""")
    assert action.add_effects == (atom("lit", "?to"),)
    assert action.del_effects == (atom("open", "?from"),)
    x, r = TypedName("?x", BOX), TypedName("?r")
    at_x = Literal(atom("at", "?x", "?from"))
    assert action.effects == (
        ConditionalEffect((x,), (at_x,), add_effects=(atom("at", "?x", "?to"),),
                          del_effects=(atom("at", "?x", "?from"), atom("lit", "?from"))),
        ConditionalEffect((x, r), (at_x, Literal(atom("open", "?to"))),
                          (Equality("?from", "?to", False),),
                          (Or((lit("lit", "?from"), lit("safe"))),),
                          del_effects=(atom("mark", "?r"),)),
        ConditionalEffect(literals=(Literal(atom("open", "?to")),),
                          add_effects=(atom("done"),)),
    )


def test_inside_a_conditional_effect_add_wins_and_atoms_are_kept_once() -> None:
    action = push(effect="(and (when (open ?to) (and (not (lit ?to)) (lit ?to) (lit ?to) "
                         "(not (done)) (not (done)))) (when (and (open ?to) (open ?to)) "
                         "(done)))")
    assert action.effects == (ConditionalEffect(
        literals=(Literal(atom("open", "?to")),),
        add_effects=(atom("lit", "?to"), atom("done")), del_effects=()),)


def test_an_effect_without_variables_and_condition_is_plain() -> None:
    action = push(effect="(and (when () (lit ?to)) (forall () (not (done))) (when (and) (done)))")
    assert action.add_effects == (atom("lit", "?to"), atom("done"))
    assert action.del_effects == () and action.effects == ()


def test_a_forall_variable_that_shadows_is_renamed_apart() -> None:
    action = push(effect="(forall (?b - box) (when (and (at ?b ?from) (exists (?b - box) "
                         "(at ?b ?to))) (forall (?b ?to - box) (not (at ?b ?from)))))")
    outer, inner, to = TypedName("?b@1", BOX), TypedName("?b@2", BOX), TypedName("?to@1", BOX)
    assert action.effects == (ConditionalEffect(
        (outer, inner, to), (Literal(atom("at", "?b@1", "?from")),), (),
        (Exists((TypedName("?b", BOX),), lit("at", "?b", "?to")),),
        del_effects=(atom("at", "?b@2", "?from"),)),)


def test_costs_outside_whens_still_count() -> None:
    domain = edited("(:constants", "(:functions (total-cost) - number)\n  (:constants")
    domain = edited(EFFECT, "(and (when (open ?to) (lit ?to)) (increase (total-cost) 4))", domain)
    task = parse_task(domain, PROBLEM.replace("))))", ")))) (:metric minimize (total-cost))"))
    assert task.ground_cost(task.action("push"), ("b1", "hall", "kitchen")) == 4


# -- derived predicates ----------------------------------------------------------------------


def test_derived_rules_anywhere_several_per_predicate() -> None:
    domain = edited("  (:action push", "  (:derived (lit ?x) (open ?x))\n  (:action push")
    domain = edited("(:derived (safe)", "(:derived (lit ?r - room) (and (= ?r hall) (safe) "
                    "(or (open ?r))))\n  (:derived (safe)", domain)
    rules = parse_domain(domain).derived
    assert [rule.head for rule in rules] == [atom("lit", "?x"), atom("full", "?r"),
                                             atom("lit", "?r"), atom("safe")]
    assert rules[0].parameters == (TypedName("?x"),)
    assert rules[0].body == And((lit("open", "?x"),))
    assert rules[2].body == And((lit("safe"), Eq(Equality("?r", "hall")), Or((lit("open", "?r"),))))


def test_stratified_rules_with_positive_cycles_are_accepted() -> None:
    domain = edited("(:derived (safe)", "(:derived (lit ?r - room) (or (full ?r) "
                    "(not (linked ?r ?r))))\n"
                    "  (:derived (open ?r - room) (and (lit ?r) (not (linked ?r hall))))\n"
                    "  (:derived (linked ?r ?s - room) (or (= ?r ?s) (linked ?s ?r)))\n"
                    "  (:derived (safe)")
    domain = domain.replace("(or (open ?to) (= ?to hall))", "(= ?to hall)")
    assert len(parse_domain(domain).derived) == 5


def test_a_negation_through_imply_is_a_negative_dependency() -> None:
    domain = edited("(imply (full ?r) (lit ?r))", "(imply (safe) (lit ?r))")
    with pytest.raises(PddlSemanticError) as info:
        parse_domain(domain)
    assert info.value.render() == ("domain.pddl:12:4: error: derived predicate 'safe' depends "
                                   "negatively on 'safe', which depends on 'safe': the rules "
                                   "are not stratified")


# -- errors at their positions -------------------------------------------------------------

ERRORS: list[tuple[str, tuple[str, str], type[VbpError], str]] = [
    ("duplicate variable", (edited("(?r - room) (imply", "(?r ?s ?r - room) (imply"), PROBLEM),
     PddlSemanticError, "domain.pddl:12:35: error: duplicate variable '?r' in 'forall'"),
    ("duplicate variable in an effect forall",
     (edited(EFFECT, "(forall (?x ?x) (safe))"), PROBLEM),
     PddlSemanticError, "domain.pddl:10:25: error: duplicate variable '?x' in 'forall'"),
    ("variable out of its scope", (edited(PRE, "(and (exists (?r - room) (open ?r)) (lit ?r))"),
                                   PROBLEM),
     PddlSemanticError, "domain.pddl:9:60: error: unknown variable '?r'"),
    ("unknown type in a quantifier", (edited("(?b - box) (at ?b ?r)", "(?b - crate) (at ?b ?r)"),
                                      PROBLEM),
     PddlSemanticError, "domain.pddl:11:44: error: unknown type 'crate'"),
    ("no variable list", (DOMAIN, edited("(exists (?b - box) (at ?b hall))",
                                         "(exists ?b (at ?b hall))", PROBLEM)),
     PddlSyntaxError, "problem.pddl:4:51: error: expected a variable list '(...)' after "
                      "'exists', got '?b'"),
    ("no quantifier body", (edited("(exists (?b - box) (at ?b ?r))", "(exists (?b - box))"),
                            PROBLEM),
     PddlSyntaxError, "domain.pddl:11:48: error: expected a body after the variables of "
                      "'exists', got ')'"),
    ("imply with one side", (edited("(imply (full ?r) (lit ?r))", "(imply (full ?r))"), PROBLEM),
     PddlSyntaxError, "domain.pddl:12:56: error: expected a second condition after 'imply', "
                      "got ')'"),
    ("unknown predicate in a tree", (edited("(open ?to)", "(opened ?to)"), PROBLEM),
     PddlSemanticError, "domain.pddl:9:43: error: unknown predicate 'opened'"),
    ("numeric comparison in a tree", (edited("(open ?to)", "(> (f) 1)"), PROBLEM),
     UnsupportedFeatureError, "domain.pddl:9:43: error: unsupported PDDL feature "
                              "'numeric comparison'"),
    ("when in a precondition", (edited("(open ?to)", "(when (safe) (safe))"), PROBLEM),
     UnsupportedFeatureError, "domain.pddl:9:43: error: unsupported PDDL feature 'when'"),
    ("too deep", (edited("(open ?to)", "(or " * 300 + "(open ?to)" + ")" * 300), PROBLEM),
     PddlSemanticError, f"domain.pddl:9:{43 + 4 * 199}: error: formula nested deeper than "
                        "200 levels"),
    ("cost in a when", (edited("(at ?b ?to))", "(when (done) (increase (total-cost) 1)))"),
                        PROBLEM),
     UnsupportedFeatureError, "domain.pddl:10:52: error: unsupported PDDL feature "
                              "'conditional action costs'"),
    ("cost in a forall", (edited("(at ?b ?to))", "(forall () (and (increase (total-cost) 1))))"),
                          PROBLEM),
     UnsupportedFeatureError, "domain.pddl:10:55: error: unsupported PDDL feature "
                              "'conditional action costs'"),
    ("numeric effect in a when", (edited("(at ?b ?to))", "(when (done) (assign (f) 1)))"),
                                  PROBLEM),
     UnsupportedFeatureError, "domain.pddl:10:52: error: unsupported PDDL feature 'assign'"),
    ("when under not", (edited("(not (at ?b ?from))", "(not (when (done) (done)))"), PROBLEM),
     PddlSyntaxError, "domain.pddl:10:24: error: expected an atom, got 'when'"),
    ("derived predicate not declared", (edited("(:derived (safe)", "(:derived (sound)"), PROBLEM),
     PddlSemanticError, "domain.pddl:12:14: error: derived predicate 'sound' is not declared "
                        "in ':predicates'"),
    ("derived predicate with another arity",
     (edited("(:derived (safe)", "(:derived (safe ?r)"), PROBLEM),
     PddlSemanticError, "domain.pddl:12:14: error: derived predicate 'safe' has 1 parameter, "
                        "but ':predicates' declares it with 0"),
    ("a constant in a derived head", (edited("(:derived (safe)", "(:derived (lit hall)"), PROBLEM),
     PddlSyntaxError, "domain.pddl:12:18: error: expected a variable like '?x', got 'hall'"),
    ("derived predicate without a body", (edited(" (exists (?b - box) (at ?b ?r))", ""), PROBLEM),
     PddlSyntaxError, "domain.pddl:11:29: error: expected a condition after the derived "
                      "predicate, got ')'"),
    ("an action adds a derived predicate", (edited("(at ?b ?to))", "(at ?b ?to) (safe))"), PROBLEM),
     PddlSemanticError, "domain.pddl:10:51: error: predicate 'safe' is derived (:derived at "
                        "domain.pddl:12:4), so no action may change it"),
    ("a conditional effect deletes one",
     (edited("(at ?b ?to))", "(forall (?r - room) (when (open ?r) (not (full ?r)))))"), PROBLEM),
     PddlSemanticError, "domain.pddl:10:80: error: predicate 'full' is derived (:derived at "
                        "domain.pddl:11:4), so no action may change it"),
    ("a derived predicate in :init", (DOMAIN, edited("(open hall)", "(open hall) (full hall)",
                                                     PROBLEM)),
     PddlSemanticError, "problem.pddl:3:39: error: predicate 'full' is derived (:derived at "
                        "domain.pddl:11:4), so it may not appear in ':init'"),
    ("a negated derived predicate in :init",
     (DOMAIN, edited("(open hall)", "(not (safe))", PROBLEM)),
     PddlSemanticError, "problem.pddl:3:32: error: predicate 'safe' is derived (:derived at "
                        "domain.pddl:12:4), so it may not appear in ':init'"),
    ("not stratified", (edited("(exists (?b - box) (at ?b ?r))",
                               "(and (exists (?b - box) (at ?b ?r)) (safe))"), PROBLEM),
     PddlSemanticError, "domain.pddl:12:4: error: derived predicate 'safe' depends negatively "
                        "on 'full', which depends on 'safe': the rules are not stratified"),
    ("not stratified through a third rule",
     (edited("  (:derived (safe)", "  (:derived (lit ?r - room) (exists (?s - room) "
                                   "(not (full ?s))))\n  (:derived (safe)",
             edited("(exists (?b - box) (at ?b ?r))", "(or (lit ?r) (linked ?r ?r))")),
      PROBLEM),
     PddlSemanticError, "domain.pddl:12:4: error: derived predicate 'lit' depends negatively "
                        "on 'full', which depends on 'lit': the rules are not stratified"),
    ("axiom stays refused", (edited("  (:action push", "  (:axiom (safe))\n  (:action push"),
                             PROBLEM),
     UnsupportedFeatureError, "domain.pddl:7:4: error: unsupported PDDL feature ':axiom'"),
]


@pytest.mark.parametrize(("name", "texts", "kind", "expected"), ERRORS, ids=[e[0] for e in ERRORS])
def test_error_position(name: str, texts: tuple[str, str], kind: type[VbpError],
                        expected: str) -> None:
    with pytest.raises(VbpError) as info:
        parse_task(*texts)
    assert type(info.value) is kind
    assert info.value.render() == expected


# -- requirements ----------------------------------------------------------------------------


class _Collect(logging.Handler):
    def __init__(self) -> None:
        super().__init__(logging.WARNING)
        self.records: list[logging.LogRecord] = []

    def emit(self, record: logging.LogRecord) -> None:
        self.records.append(record)


REQUIREMENTS_DOMAIN = """\
(define (domain r) (:requirements FLAGS)
  (:predicates (p ?x) (q ?x) (d))
  (:derived (d) (exists (?x) (p ?x)))
  (:action a :parameters (?y)
    :precondition (and (or (p ?y) (not (q ?y))) (forall (?x) (imply (p ?x) (q ?x)))
                       (not (and (p ?y) (q ?y))))
    :effect (and (forall (?x) (p ?x)) (when (q ?y) (not (q ?y))))))
"""


def _warned(flags: str) -> list[str]:
    logger = logging.getLogger("vbp_asp.pddl")
    handler = _Collect()
    logger.addHandler(handler)
    old_level, old_propagate = logger.level, logger.propagate
    logger.setLevel(logging.WARNING)
    logger.propagate = False
    try:
        parse_domain(REQUIREMENTS_DOMAIN.replace("FLAGS", flags), "r.pddl")
    finally:
        logger.removeHandler(handler)
        logger.setLevel(old_level)
        logger.propagate = old_propagate
    return [r.getMessage().removeprefix("r.pddl:").removesuffix(" used but not declared")
            for r in handler.records]


def test_each_construct_needs_its_requirement() -> None:
    assert _warned(":strips") == [
        "3:4: warning: requirement ':derived-predicates'",
        "3:18: warning: requirement ':existential-preconditions'",
        "5:25: warning: requirement ':disjunctive-preconditions'",
        "5:36: warning: requirement ':negative-preconditions'",
        "5:50: warning: requirement ':universal-preconditions'",
        "7:19: warning: requirement ':conditional-effects'",
    ]


@pytest.mark.parametrize(("flags", "left"), [
    (":adl", [":derived-predicates"]),
    (":adl :derived-predicates", []),
    (":strips :quantified-preconditions :disjunctive-preconditions :conditional-effects "
     ":derived-predicates", []),
    (":existential-preconditions :derived-predicates :conditional-effects",
     [":disjunctive-preconditions", ":negative-preconditions", ":universal-preconditions"]),
])
def test_adl_and_quantified_preconditions_cover_their_parts(flags: str, left: list[str]) -> None:
    assert [w.split("requirement ")[1].strip("'") for w in _warned(flags)] == left


# -- shipped benchmarks -----------------------------------------------------------------------


def _rows(reference: Path) -> list[dict[str, str]]:
    if not reference.is_file():
        return []
    with reference.open(newline="") as f:
        return list(csv.DictReader(f))


def _beyond_strips() -> list[tuple[Path, Path]]:
    if not (BENCHMARKS / "extended").is_dir():
        return []
    pairs = []
    for folder in sorted((BENCHMARKS / "extended").iterdir()):
        if folder.name.startswith(("adl-", "derived-")):
            for problem in sorted(folder.glob("instance-*.pddl")):
                number = problem.stem.removeprefix("instance-")
                own = folder / f"domain-{number}.pddl"
                pairs.append((own if own.is_file() else folder / "domain.pddl", problem))
    return pairs


def _strips() -> list[tuple[Path, Path]]:
    rows = [(BENCHMARKS / r["domain"], BENCHMARKS / r["problem"])
            for r in _rows(BENCHMARKS / "reference.csv")]
    extended = BENCHMARKS / "extended"
    rows += [(extended / r["domain"], extended / r["problem"])
             for r in _rows(extended / "reference.csv")
             if not r["domain"].startswith(("adl-", "derived-"))]
    return rows


def _id(pair: tuple[Path, Path]) -> str:
    return f"{pair[1].parent.name}/{pair[1].stem}"


@needs_benchmarks
def test_the_benchmark_lists_are_complete() -> None:
    assert len(_beyond_strips()) == 19
    assert len(_rows(BENCHMARKS / "reference.csv")) == 64


@needs_benchmarks
@pytest.mark.parametrize("pair", _beyond_strips(), ids=_id)
def test_adl_and_derived_benchmarks_parse(pair: tuple[Path, Path]) -> None:
    task = load_task(*pair)
    assert not task.is_strips
    derived = pair[1].parent.name.startswith("derived-")
    assert bool(task.derived) == derived
    if derived:
        assert task.derived_predicates <= task.fluent_predicates
        assert not task.derived_predicates & {a.predicate for a in task.init}
    else:
        assert any(a.conditions or a.effects for a in task.actions) or task.goal_conditions


@needs_benchmarks
@pytest.mark.parametrize("pair", _strips(), ids=_id)
def test_strips_benchmarks_stay_strips(pair: tuple[Path, Path]) -> None:
    task = load_task(*pair)
    assert task.is_strips
    assert task.goal_conditions == () and task.derived == ()
    assert all(a.conditions == () and a.effects == () for a in task.actions)
