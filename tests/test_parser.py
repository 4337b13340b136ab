"""PDDL front end: lexer positions, the supported fragment, golden error messages,
and every shipped IPC benchmark."""

from __future__ import annotations

import logging
from collections.abc import Iterator
from pathlib import Path

import pytest

from vbp_asp.errors import (
    InputFileError,
    PddlSemanticError,
    PddlSyntaxError,
    UnsupportedFeatureError,
    VbpError,
)
from vbp_asp.pddl import parse_domain, tokenize
from vbp_asp.pddl.loader import load_task, parse_task
from vbp_asp.task.model import Atom, CostTerm, Equality, Literal, TypedName

BENCHMARKS = Path(__file__).resolve().parents[2] / "shared" / "benchmarks"
needs_benchmarks = pytest.mark.skipif(not BENCHMARKS.is_dir(), reason="no shared benchmarks")

# Positions in the golden tests below refer to these two texts.
DOMAIN = """\
(define (domain d)
  (:requirements :strips :typing :negative-preconditions :equality :action-costs)
  (:types block table - object)
  (:constants t0 - table)
  (:predicates (on ?x - block ?y - block) (clear ?x - block) (free))
  (:functions (total-cost) - number (len ?x ?y - block) - number)
  (:action move
    :parameters (?x - block ?y - block)
    :precondition (and (clear ?x) (not (on ?x ?y)) (not (= ?x ?y)))
    :effect (and (on ?x ?y) (not (clear ?y)) (increase (total-cost) (len ?x ?y)))))
"""
PROBLEM = """\
(define (problem p) (:domain d)
  (:objects a b - block)
  (:init (clear a) (clear b) (= (len a b) 3))
  (:goal (and (on a b) (not (clear b))))
  (:metric minimize (total-cost)))
"""


# -- lexer -------------------------------------------------------------------------


def test_tokens_keep_positions_lower_case_and_skip_comments() -> None:
    tokens = tokenize("(Define ; a comment (ignored\n\t(Domain X))")
    assert [(t.text, t.line, t.col) for t in tokens] == [
        ("(", 1, 1), ("define", 1, 2), ("(", 2, 2), ("domain", 2, 3), ("x", 2, 10),
        (")", 2, 11), (")", 2, 12), ("", 2, 13)]


def test_tokens_start_at_a_given_position() -> None:
    tokens = tokenize("(a\n b)", line=7, col=12)
    assert [(t.text, t.line, t.col) for t in tokens] == [
        ("(", 7, 12), ("a", 7, 13), ("b", 8, 2), (")", 8, 3), ("", 8, 4)]


def test_a_question_mark_begins_a_variable_even_without_a_space() -> None:
    # IPC zenotravel's refuel has "(aircraft?a)"; Fast Downward reads it as (aircraft ?a)
    tokens = tokenize("(aircraft?a) (p ?x?y) ?")
    assert [(t.text, t.col) for t in tokens] == [
        ("(", 1), ("aircraft", 2), ("?a", 10), (")", 12), ("(", 14), ("p", 15),
        ("?x", 17), ("?y", 19), (")", 21), ("?", 23), ("", 24)]
    action = ("(define (domain d) (:predicates (p ?x))"
              " (:action a :parameters (?x) :precondition (p?x) :effect (not (p ?x))))")
    (precondition,) = parse_domain(action).actions[0].preconditions
    assert (precondition.atom.predicate, precondition.atom.args) == ("p", ("?x",))


# -- the fragment ---------------------------------------------------------------------


def test_inline_task_is_parsed_completely() -> None:
    task = parse_task(DOMAIN, PROBLEM)
    assert task.domain_name == "d" and task.problem_name == "p"
    assert task.types == {"object": (), "block": ("object",), "table": ("object",)}
    assert task.objects == {"t0": ("table",), "a": ("block",), "b": ("block",)}
    assert task.predicates["on"].parameters == (TypedName("?x", ("block",)),
                                                TypedName("?y", ("block",)))
    assert set(task.functions) == {"total-cost", "len"}
    move = task.action("move")
    assert move.parameters == (TypedName("?x", ("block",)), TypedName("?y", ("block",)))
    assert move.preconditions == (Literal(Atom("clear", ("?x",))),
                                  Literal(Atom("on", ("?x", "?y")), False))
    assert move.equalities == (Equality("?x", "?y", False),)
    assert move.add_effects == (Atom("on", ("?x", "?y")),)
    assert move.del_effects == (Atom("clear", ("?y",)),)
    assert move.cost == (CostTerm(function=Atom("len", ("?x", "?y"))),)
    assert move.pos is not None and (move.pos.line, move.pos.col) == (7, 12)
    assert task.init == frozenset({Atom("clear", ("a",)), Atom("clear", ("b",))})
    assert task.function_values == {Atom("len", ("a", "b")): 3}
    assert task.goal == (Literal(Atom("on", ("a", "b"))), Literal(Atom("clear", ("b",)), False))
    assert task.metric is True
    assert task.ground_cost(move, ("a", "b")) == 3


def test_untyped_domain_gives_every_object_type_object() -> None:
    domain = """(define (domain u) (:predicates (p ?x) (q ?x ?y))
      (:action a :parameters (?x ?y) :precondition (p ?x) :effect (q ?x ?y)))"""
    task = parse_task(domain, "(define (problem u1) (:domain u) (:objects o1 o2) "
                              "(:init (p o1)) (:goal (q o1 o2)))")
    assert task.types == {"object": ()}
    assert task.objects == {"o1": ("object",), "o2": ("object",)}
    assert task.action("a").parameters == (TypedName("?x"), TypedName("?y"))
    assert task.metric is False and task.ground_cost(task.action("a"), ("o1", "o2")) == 1


def test_either_types_hierarchy_and_implicit_parent_types() -> None:
    domain = """(define (domain e) (:requirements :typing)
      (:types car bike - vehicle truck - car)
      (:predicates (fast ?v - (either car bike)) (heavy ?t - truck))
      (:action go :parameters (?v - (either car bike)) :effect (fast ?v)))"""
    task = parse_task(domain, "(define (problem e1) (:domain e) (:objects t - truck b - bike)"
                              " (:init (heavy t)) (:goal (and (fast t) (fast b))))")
    assert task.types["vehicle"] == ("object",) and task.types["truck"] == ("car",)
    assert task.predicates["fast"].parameters[0].types == ("car", "bike")
    assert task.has_type("t", ("vehicle",)) and not task.has_type("b", ("car",))


def test_a_type_in_its_own_parent_list_is_not_a_cycle() -> None:
    domain = """(define (domain s) (:requirements :typing)
      (:types thing hand food - thing) (:predicates (held ?f - food)))"""
    assert parse_domain(domain).types == {"object": (), "thing": ("object",),
                                          "hand": ("thing",), "food": ("thing",)}


def test_constant_costs_add_after_delete_and_duplicates() -> None:
    domain = """(define (domain c) (:requirements :strips :action-costs)
      (:predicates (p) (q))
      (:functions (total-cost))
      (:action a :precondition (and (p) (p) (and (q)))
        :effect (and (not (q)) (q) (not (p))
                     (increase (total-cost) 2) (increase (total-cost) 5))))"""
    task = parse_task(domain, "(define (problem c1) (:domain c) (:init (p) (q)) (:goal (q)) "
                              "(:metric minimize (total-cost)))")
    a = task.action("a")
    assert a.preconditions == (Literal(Atom("p")), Literal(Atom("q")))
    assert a.add_effects == (Atom("q"),) and a.del_effects == (Atom("p"),)
    assert a.cost == (CostTerm(2), CostTerm(5)) and task.ground_cost(a, ()) == 7


def test_actions_and_predicates_have_separate_namespaces() -> None:
    domain = """(define (domain n) (:predicates (open ?d) (closed ?d))
      (:action open :parameters (?d) :precondition (closed ?d)
        :effect (and (open ?d) (not (closed ?d)))))"""
    task = parse_task(domain, "(define (problem n1) (:domain n) (:objects door) "
                              "(:init (closed door)) (:goal (open door)))")
    assert task.action("open").add_effects == (Atom("open", ("?d",)),)


def test_constants_in_actions_and_equality_with_constants() -> None:
    domain = """(define (domain k) (:requirements :typing :equality)
      (:types place) (:constants home - place) (:predicates (at ?p - place))
      (:action go :parameters (?from ?to - place)
        :precondition (and (at ?from) (= ?from home) (not (= ?to home)))
        :effect (and (not (at ?from)) (at ?to))))"""
    task = parse_task(domain, "(define (problem k1) (:domain k) (:objects shop - place) "
                              "(:init (at home)) (:goal (at shop)))")
    assert list(task.objects) == ["home", "shop"]
    assert task.action("go").equalities == (Equality("?from", "home"),
                                            Equality("?to", "home", False))


def test_adl_flag_alone_is_accepted_and_covers_negation() -> None:
    domain = """(define (domain a) (:requirements :adl :conditional-effects :fluents)
      (:predicates (p) (q)) (:action x :precondition (not (p)) :effect (p)))"""
    task = parse_task(domain, "(define (problem a1) (:domain a) (:init) (:goal (and)))")
    assert task.goal == () and task.init == frozenset()


class _Collect(logging.Handler):
    def __init__(self) -> None:
        super().__init__(logging.WARNING)
        self.records: list[logging.LogRecord] = []

    def emit(self, record: logging.LogRecord) -> None:
        self.records.append(record)


@pytest.fixture
def warnings() -> Iterator[list[logging.LogRecord]]:
    """Warnings of the PDDL front end, captured whatever the CLI did to logging."""
    logger = logging.getLogger("vbp_asp.pddl")
    handler, old_level, old_propagate = _Collect(), logger.level, logger.propagate
    logger.addHandler(handler)
    logger.setLevel(logging.WARNING)
    logger.propagate = False
    yield handler.records
    logger.removeHandler(handler)
    logger.setLevel(old_level)
    logger.propagate = old_propagate


def test_undeclared_requirement_is_a_warning(warnings: list[logging.LogRecord]) -> None:
    domain = """(define (domain w) (:requirements :strips)
      (:types t) (:predicates (p ?x - t)) (:action x :parameters (?x - t)
      :precondition (not (p ?x)) :effect (p ?x)))"""
    parse_domain(domain, "w.pddl")
    assert [r.getMessage() for r in warnings] == [
        "w.pddl:2:7: warning: requirement ':typing' used but not declared",
        "w.pddl:3:27: warning: requirement ':negative-preconditions' used but not declared"]


def test_negative_init_facts_are_checked_and_dropped() -> None:
    task = parse_task(DOMAIN, PROBLEM.replace("(:init", "(:init (not (free))"))
    assert Atom("free") not in task.init


# -- golden errors ---------------------------------------------------------------------


def in_domain(old: str, new: str) -> tuple[str, str]:
    """DOMAIN with one edit, and PROBLEM."""
    assert old in DOMAIN
    return DOMAIN.replace(old, new, 1), PROBLEM


def in_problem(old: str, new: str) -> tuple[str, str]:
    """DOMAIN, and PROBLEM with one edit."""
    assert old in PROBLEM
    return DOMAIN, PROBLEM.replace(old, new, 1)


GOAL = "(:goal (and (on a b) (not (clear b))))"
COST = "(increase (total-cost)"
PRE = "(clear ?x) (not"

GOLDEN: list[tuple[str, tuple[str, str], type[VbpError], str]] = [
    # syntax
    ("missing paren", (DOMAIN.rstrip()[:-1], PROBLEM), PddlSyntaxError,
     "domain.pddl:1:1: error: expected ')' to close this '(', got end of file"),
    ("extra paren", (DOMAIN, PROBLEM + ")"), PddlSyntaxError,
     "problem.pddl:6:1: error: expected end of file, got ')'"),
    ("no opening paren", ("domain d", PROBLEM), PddlSyntaxError,
     "domain.pddl:1:1: error: expected '(', got 'domain'"),
    ("problem as domain", (PROBLEM, PROBLEM), PddlSyntaxError,
     "domain.pddl:1:10: error: expected 'domain', got 'problem'"),
    ("unknown section", in_domain("(:constants", "(:consts"), PddlSyntaxError,
     "domain.pddl:4:4: error: expected a domain section (one of :requirements, :types, "
     ":constants, :predicates, :functions, :action), got ':consts'"),
    ("missing goal", in_problem(GOAL, ""), PddlSyntaxError,
     "problem.pddl:5:34: error: expected a '(:goal ...)' section, got ')'"),
    ("comments only", (DOMAIN, "; nothing here\n"), PddlSyntaxError,
     "problem.pddl:2:1: error: expected '(', got end of file"),
    # semantic
    ("unknown predicate", in_problem("(on a b)", "(onn a b)"), PddlSemanticError,
     "problem.pddl:4:16: error: unknown predicate 'onn'"),
    ("arity mismatch", in_problem("(on a b)", "(on a)"), PddlSemanticError,
     "problem.pddl:4:16: error: predicate 'on' takes 2 arguments, got 1"),
    ("unknown object in goal", in_problem("(on a b)", "(on a c)"), PddlSemanticError,
     "problem.pddl:4:21: error: unknown object 'c'"),
    ("wrong type in init", in_problem("(clear b)", "(clear t0)"), PddlSemanticError,
     "problem.pddl:3:27: error: object 't0' has type 'table', but argument 1 of predicate "
     "'clear' needs type 'block'"),
    ("undeclared variable in effect", in_domain("(not (clear ?y))", "(not (clear ?w))"),
     PddlSemanticError, "domain.pddl:10:41: error: unknown variable '?w'"),
    ("unknown constant in action", in_domain(PRE, "(clear t1) (not"), PddlSemanticError,
     "domain.pddl:9:31: error: unknown constant 't1'"),
    ("unknown type", in_domain("?y - block)\n", "?y - blok)\n"), PddlSemanticError,
     "domain.pddl:8:34: error: unknown type 'blok'"),
    ("duplicate action",
     in_domain("(:action move", "(:action move :effect (free))\n  (:action move"),
     PddlSemanticError,
     "domain.pddl:8:12: error: duplicate action 'move' (first declared at domain.pddl:7:12)"),
    ("duplicate parameter", in_domain("(?x - block ?y", "(?x - block ?x"), PddlSemanticError,
     "domain.pddl:8:29: error: duplicate parameter '?x' in action 'move'"),
    ("duplicate predicate", in_domain("(free))", "(free) (on ?z))"), PddlSemanticError,
     "domain.pddl:5:70: error: duplicate predicate 'on' (first declared at domain.pddl:5:17)"),
    ("constant redeclared as object", in_problem("a b - block", "a b - block t0"),
     PddlSemanticError,
     "problem.pddl:2:25: error: duplicate object 't0' (first declared at domain.pddl:4:15)"),
    ("cyclic types", in_domain("block table - object", "block - table table - block"),
     PddlSemanticError, "domain.pddl:3:19: error: cyclic type hierarchy: table - block - table"),
    ("domain name mismatch", in_problem("(:domain d)", "(:domain e)"), PddlSemanticError,
     "problem.pddl:1:30: error: problem is for domain 'e', but the domain file defines 'd'"),
    ("conflicting function values", in_problem("3))", "3) (= (len a b) 4))"), PddlSemanticError,
     "problem.pddl:3:50: error: conflicting values for (len a b): 3 (set at "
     "problem.pddl:3:34) and 4"),
    ("fractional value", in_problem("b) 3)", "b) 2.5)"), PddlSemanticError,
     "problem.pddl:3:43: error: a function value must be a non-negative integer, got '2.5'"),
    # outside the fragment
    # (or, imply, forall, exists, when and :derived are parsed: tests/test_parse_adl.py)
    ("decrease", in_domain(COST, "(decrease (total-cost)"), UnsupportedFeatureError,
     "domain.pddl:10:47: error: unsupported PDDL feature 'decrease'"),
    ("when in a precondition", in_domain(PRE, "(when (free) (clear ?x)) (not"),
     UnsupportedFeatureError, "domain.pddl:9:25: error: unsupported PDDL feature 'when'"),
    ("preference", in_domain(PRE, "(preference p (free)) (not"), UnsupportedFeatureError,
     "domain.pddl:9:25: error: unsupported PDDL feature 'preference'"),
    ("equality in goal", in_problem("(on a b)", "(= a b)"), UnsupportedFeatureError,
     "problem.pddl:4:16: error: unsupported PDDL feature 'equality in goal'"),
    (":axiom", in_domain("(:action", "(:axiom (free) (clear t0))\n  (:action"),
     UnsupportedFeatureError, "domain.pddl:7:4: error: unsupported PDDL feature ':axiom'"),
    ("durative action", in_domain("(:action", "(:durative-action"), UnsupportedFeatureError,
     "domain.pddl:7:4: error: unsupported PDDL feature ':durative-action'"),
    ("numeric precondition", in_domain(PRE, "(> (len ?x ?y) 2) (not"), UnsupportedFeatureError,
     "domain.pddl:9:25: error: unsupported PDDL feature 'numeric comparison'"),
    ("increase of a static function", in_domain(COST, "(increase (len ?x ?y)"),
     UnsupportedFeatureError,
     "domain.pddl:10:57: error: unsupported PDDL feature 'numeric fluents'"),
    ("assign", in_domain(COST, "(assign (total-cost)"), UnsupportedFeatureError,
     "domain.pddl:10:47: error: unsupported PDDL feature 'assign'"),
    ("object fluent", in_domain("- number (len", "- number (loc ?x) - table (len"),
     UnsupportedFeatureError,
     "domain.pddl:6:48: error: unsupported PDDL feature 'object fluents'"),
    ("maximize", in_problem("minimize", "maximize"), UnsupportedFeatureError,
     "problem.pddl:5:12: error: unsupported PDDL feature 'maximize'"),
    ("constraints", in_problem("(:goal", "(:constraints (free)) (:goal"),
     UnsupportedFeatureError, "problem.pddl:4:4: error: unsupported PDDL feature ':constraints'"),
    # unreadable input
    ("empty file", (" \n\t\n", PROBLEM), InputFileError, "domain.pddl:1:1: error: file is empty"),
]


@pytest.mark.parametrize(("name", "texts", "kind", "expected"), GOLDEN,
                         ids=[g[0] for g in GOLDEN])
def test_golden_error(name: str, texts: tuple[str, str], kind: type[VbpError],
                      expected: str) -> None:
    with pytest.raises(VbpError) as info:
        parse_task(*texts)
    assert type(info.value) is kind
    assert info.value.render() == expected


def test_bad_utf8_file_reports_the_byte_position(tmp_path: Path) -> None:
    domain = tmp_path / "domain.pddl"
    domain.write_bytes(DOMAIN.encode().replace(b"(free)", b"(fr\xffee)"))
    (tmp_path / "problem.pddl").write_text(PROBLEM)
    with pytest.raises(InputFileError) as info:
        load_task(domain, tmp_path / "problem.pddl")
    assert info.value.pos is not None
    assert (info.value.pos.line, info.value.pos.col) == (5, 65)
    assert info.value.render().startswith(f"{domain}:5:65: error: ")


# -- shipped IPC benchmarks ----------------------------------------------------------------

EXPECTED_ACTIONS = {"blocksworld": 4, "childsnack": 6, "elevators": 6, "logistics": 6,
                    "miconic": 4, "rovers": 9, "visitall": 1}


def _instances() -> list[Path]:
    if not BENCHMARKS.is_dir():
        return []
    return sorted(BENCHMARKS.glob("*/instance-*.pddl"))


@needs_benchmarks
def test_all_seven_benchmark_domains_are_present() -> None:
    assert {p.parent.name for p in _instances()} == set(EXPECTED_ACTIONS)


@needs_benchmarks
@pytest.mark.parametrize("problem", _instances(), ids=lambda p: f"{p.parent.name}/{p.stem}")
def test_benchmark_instance_parses(problem: Path) -> None:
    task = load_task(problem.parent / "domain.pddl", problem)
    assert len(task.actions) == EXPECTED_ACTIONS[problem.parent.name]
    assert task.goal and task.init
    assert task.metric == (problem.parent.name == "elevators")
    for atom in task.init:
        predicate = task.predicates[atom.predicate]
        assert all(task.has_type(o, p.types) for o, p in zip(atom.args, predicate.parameters))


@needs_benchmarks
def test_blocksworld_names_are_lower_case() -> None:
    task = load_task(BENCHMARKS / "blocksworld/domain.pddl",
                     BENCHMARKS / "blocksworld/instance-1.pddl")
    assert task.domain_name == "blocks" and task.problem_name == "blocks-4-0"
    assert list(task.objects) == ["d", "b", "a", "c"]
    assert len(task.init) == 9 and Atom("handempty") in task.init
    assert task.goal[0] == Literal(Atom("on", ("d", "c")))


@needs_benchmarks
def test_elevators_costs_come_from_static_functions() -> None:
    task = load_task(BENCHMARKS / "elevators/domain.pddl",
                     BENCHMARKS / "elevators/instance-1.pddl")
    assert task.metric and len(task.objects) == 15 and len(task.function_values) == 30
    up_slow = task.action("move-up-slow")
    assert up_slow.cost == (CostTerm(function=Atom("travel-slow", ("?f1", "?f2"))),)
    assert task.ground_cost(up_slow, ("slow0-0", "n0", "n2")) == 7
    assert task.ground_cost(task.action("move-up-fast"), ("fast0", "n0", "n4")) == 13
    assert task.ground_cost(task.action("board"), ("p0", "fast0", "n0", "n0", "n1")) == 0
    assert task.types["slow-elevator"] == ("elevator",)


@needs_benchmarks
def test_childsnack_constant_and_miconic_warning(warnings: list[logging.LogRecord]) -> None:
    snack = load_task(BENCHMARKS / "childsnack/domain.pddl",
                      BENCHMARKS / "childsnack/instance-1.pddl")
    assert len(snack.objects) == 32 and snack.objects["kitchen"] == ("place",)
    load_task(BENCHMARKS / "miconic/domain.pddl", BENCHMARKS / "miconic/instance-1.pddl")
    assert [r.getMessage() for r in warnings] == [
        f"{BENCHMARKS / 'miconic/domain.pddl'}:3:3: warning: "
        "requirement ':typing' used but not declared"]
