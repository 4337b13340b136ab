"""The ASP compiler: generated rules ground to exactly the expected atoms.

Each test compiles an inline PDDL task, grounds the ``base`` part with the
shipped encodings and compares the ground atoms (poss/pre/add/del/cost...)
with what the task implies; pins must prune the grounding itself.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import clingo
import pytest
from clingo import Function, Number, String

from tests.strips_random import random_task
from tests.task_builder import BENCHMARKS
from vbp_asp.asp.compiler import CompiledTask, compile_task
from vbp_asp.asp.encodings import encoding_files
from vbp_asp.asp.grounding import landmark_facts, order_facts, read_ground_task
from vbp_asp.asp.program_text import program_text
from vbp_asp.asp.symbols import action_symbol, fluent_symbol
from vbp_asp.search.lmcut import lmcut_of
from vbp_asp.pddl.loader import load_task, parse_task
from vbp_asp.solver.solve import SolverOptions, solve
from vbp_asp.task.model import Atom

ROOT = Path(__file__).resolve().parents[1]

BLOCKS = """
(define (domain blocks) (:requirements :strips :typing :equality)
  (:types block)
  (:predicates (on ?x - block ?y - block) (clear ?x - block) (holding ?x - block)
               (ontable ?x - block) (handempty))
  (:action stack :parameters (?x - block ?y - block)
    :precondition (and (holding ?x) (clear ?y) (not (= ?x ?y)))
    :effect (and (on ?x ?y) (clear ?x) (handempty) (not (holding ?x)) (not (clear ?y))))
  (:action pickup :parameters (?x - block)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (holding ?x) (not (ontable ?x)) (not (clear ?x)) (not (handempty)))))
"""
BLOCKS_PROBLEM = """
(define (problem p) (:domain blocks) (:objects a b c - block)
  (:init (clear a) (clear b) (clear c) (ontable a) (ontable b) (handempty))
  (:goal (and (on a b))))
"""


def ground_base(compiled: CompiledTask, mode: str = "O") -> clingo.Control:
    """A fresh Control with the encodings of ``mode`` and ``compiled``, ``base`` grounded."""
    ctl = clingo.Control(["--warn=none"])
    for path in encoding_files(mode):
        ctl.load(str(path))
    with ctl.backend() as backend:
        for symbol in compiled.facts:
            backend.add_rule([backend.add_atom(symbol)])
    ctl.add("base", [], compiled.rules)
    ctl.ground([("base", [])])
    return ctl


def ground(text_task, pins=None, mode: str = "O") -> set[str]:
    """The atoms of the grounded base program (as text)."""
    ctl = ground_base(compile_task(text_task, pins), mode)
    return {str(sa.symbol) for sa in ctl.symbolic_atoms}


def signature(atoms: set[str], name: str) -> set[str]:
    return {a for a in atoms if a.startswith(name + "(")}


def blocks():
    return parse_task(BLOCKS, BLOCKS_PROBLEM)


def test_symbols_follow_the_naming_scheme() -> None:
    assert str(fluent_symbol(Atom("on", ("a", "b")))) == 'f("on","a","b")'
    assert str(fluent_symbol(Atom("handempty"))) == 'f("handempty")'


def test_facts_cover_types_init_and_goal() -> None:
    facts = {str(s) for s in compile_task(blocks()).facts}
    assert {'type("block","a")', 'type("object","a")',
            'init(f("clear","c"))', 'init(f("handempty"))', 'goal(f("on","a","b"))'} <= facts
    assert not any(f.startswith("static(") for f in facts)  # every predicate is a fluent


def test_poss_holds_exactly_the_relaxed_reachable_instances() -> None:
    atoms = ground(blocks())
    # c is not on the table and nothing else picks it up: holding(c) is unreachable.
    assert signature(atoms, "poss") == {
        'poss(act("pickup","a"))', 'poss(act("pickup","b"))',
        'poss(act("stack","a","b"))', 'poss(act("stack","a","c"))',
        'poss(act("stack","b","a"))', 'poss(act("stack","b","c"))',
    }
    assert 'reach(f("holding","c"))' not in atoms


def test_effects_preconditions_and_unit_costs_per_instance() -> None:
    atoms = ground(blocks())
    assert 'pre(act("stack","a","b"),f("holding","a"))' in atoms
    assert 'add(act("stack","a","b"),f("on","a","b"))' in atoms
    assert 'del(act("stack","a","b"),f("clear","b"))' in atoms
    assert 'cost(act("pickup","a"),1)' in atoms
    assert len(signature(atoms, "cost")) == 6


def test_relevance_keeps_only_actions_that_can_matter() -> None:
    domain = BLOCKS.replace("(handempty))", "(handempty) (shiny ?x - block))", 1).replace(
        "(:action pickup", "(:action polish :parameters (?x - block) :precondition (clear ?x)"
        " :effect (shiny ?x))\n  (:action pickup")
    atoms = ground(parse_task(domain, BLOCKS_PROBLEM))
    assert 'poss(act("polish","a"))' in atoms
    # polish adds only shiny, which no goal or relevant precondition mentions.
    assert not any("polish" in a for a in signature(atoms, "candidate"))
    assert len(signature(atoms, "candidate")) == 6


def test_pins_prune_the_grounding() -> None:
    pins = {"stack": frozenset({frozenset({("?y", "c")})})}
    atoms = ground(blocks(), pins)
    assert signature(atoms, "poss") == {
        'poss(act("pickup","a"))', 'poss(act("pickup","b"))',
        'poss(act("stack","a","c"))', 'poss(act("stack","b","c"))'}
    rules = compile_task(blocks(), pins).rules
    assert 'poss(act("stack",X,"c")) :- reach(f("holding",X)), reach(f("clear","c"))' in rules


def test_several_partial_groundings_and_the_empty_grounding() -> None:
    pins = {"stack": frozenset({frozenset({("?x", "a"), ("?y", "b")}),
                                frozenset({("?x", "b")})})}
    assert signature(ground(blocks(), pins), "poss") >= {
        'poss(act("stack","a","b"))', 'poss(act("stack","b","a"))', 'poss(act("stack","b","c"))'}
    assert 'poss(act("stack","a","c"))' not in ground(blocks(), pins)
    unrestricted = {"stack": frozenset({frozenset()})}
    assert signature(ground(blocks(), unrestricted), "poss") == signature(ground(blocks()), "poss")


def test_a_schema_pinned_to_nothing_gets_no_rules() -> None:
    pins = {"stack": frozenset()}
    assert "stack" not in compile_task(blocks(), pins).rules
    assert signature(ground(blocks(), pins), "poss") == {
        'poss(act("pickup","a"))', 'poss(act("pickup","b"))'}


def test_pins_naming_unknown_parameters_or_schemas_are_rejected() -> None:
    with pytest.raises(ValueError, match="'\\?z'"):
        compile_task(blocks(), {"stack": frozenset({frozenset({("?z", "a")})})})
    with pytest.raises(KeyError):
        compile_task(blocks(), {"fly": frozenset()})


STATIC = """
(define (domain d) (:requirements :strips :typing :negative-preconditions :equality :action-costs)
  (:types place robot vehicle - object car bike - vehicle)
  (:predicates (road ?a - place ?b - place) (closed ?a - place) (at ?v - object ?p - place))
  (:functions (total-cost) - number (len ?a - place ?b - place) - number)
  (:action go :parameters (?v - (either robot car) ?a - place ?b - place)
    :precondition (and (at ?v ?a) (road ?a ?b) (not (closed ?b)) (not (= ?a ?b)))
    :effect (and (at ?v ?b) (not (at ?v ?a)) (increase (total-cost) (len ?a ?b))
                 (increase (total-cost) 2))))
"""
STATIC_PROBLEM = """
(define (problem p) (:domain d)
  (:objects x y z - place r - robot c - car k - bike)
  (:init (road x y) (road y z) (road x z) (closed z) (at r x) (at c x) (at k x)
         (= (len x y) 5) (= (total-cost) 0))
  (:goal (and (at r y) (not (at c x)) (road x y)))
  (:metric minimize (total-cost)))
"""


def test_static_and_negative_static_preconditions_either_types_and_costs() -> None:
    task = parse_task(STATIC, STATIC_PROBLEM)
    facts = {str(s) for s in compile_task(task).facts}
    assert 'static(f("road","x","y"))' in facts and 'init(f("at","r","x"))' in facts
    assert 'type("(either car robot)","c")' in facts
    assert 'type("(either car robot)","k")' not in facts
    assert 'fvalue(f("len","x","y"),5)' in facts
    assert not any("total-cost" in f for f in facts)
    atoms = ground(task)
    # z is closed (a negative static precondition); the bike is no (either robot car).
    assert signature(atoms, "poss") == {'poss(act("go","r","x","y"))', 'poss(act("go","c","x","y"))'}
    # len x y = 5 plus the constant 2; a missing function value would count 0.
    assert 'cost(act("go","r","x","y"),7)' in atoms
    assert 'ngoal(f("at","c","x"))' in facts
    assert not any(f.startswith("goal(f(\"road\"") for f in facts)  # static and true: dropped


def test_false_static_goals_are_reported() -> None:
    problem = STATIC_PROBLEM.replace("(road x y))", "(road z x))")
    compiled = compile_task(parse_task(STATIC, problem))
    assert [str(lit) for lit in compiled.false_static_goals] == ["(road z x)"]


def test_a_delete_the_same_instance_adds_is_dropped() -> None:
    domain = """
    (define (domain t) (:requirements :strips)
      (:predicates (p ?x) (q))
      (:action flip :parameters (?x ?y) :precondition (q)
        :effect (and (p ?x) (not (p ?y)))))"""
    problem = "(define (problem t) (:domain t) (:objects a b) (:init (q)) (:goal (p a)))"
    atoms = ground(parse_task(domain, problem))
    assert 'del(act("flip","a","b"),f("p","b"))' in atoms
    assert 'del(act("flip","a","a"),f("p","a"))' not in atoms  # add wins, as in PDDL
    assert 'add(act("flip","a","a"),f("p","a"))' in atoms


def test_names_are_quoted_safely_and_variables_are_distinct() -> None:
    domain = """
    (define (domain t) (:requirements :strips)
      (:predicates (at-place ?from-a ?from_a))
      (:action mv :parameters (?from-a ?from_a) :precondition (at-place ?from-a ?from_a)
        :effect (not (at-place ?from-a ?from_a))))"""
    problem = ("(define (problem t) (:domain t) (:objects a b) (:init (at-place a b))"
               " (:goal (not (at-place a b))))")
    rules = compile_task(parse_task(domain, problem)).rules
    heads = re.findall(r'poss\(act\("mv",(\w+),(\w+)\)\)', rules)
    assert heads and heads[0][0] != heads[0][1]
    assert signature(ground(parse_task(domain, problem)), "poss") == {'poss(act("mv","a","b"))'}


def test_encoding_files_per_mode() -> None:
    assert [p.name for p in encoding_files("O")] == [
        "reachability.lp", "initial.lp", "relevance.lp", "transition.lp", "sequential.lp",
        "sequential_order.lp", "goal_count.lp", "landmarks.lp", "mutex.lp", "nogoods.lp",
        "goal.lp"]
    assert "exists_step.lp" in [p.name for p in encoding_files("s")]
    assert all(p.is_file() for mode in "OSZA" for p in encoding_files(mode))
    with pytest.raises(ValueError):
        encoding_files("X")


def test_every_encoding_opens_with_a_comment_naming_its_predicates() -> None:
    for path in {p for mode in "OSZ" for p in encoding_files(mode)}:
        text = path.read_text()
        assert text.startswith(f"% {path.name} --"), path
        assert "Reads:" in text and "Writes:" in text, path


def test_the_facts_derived_after_grounding_give_the_action_order_and_landmarks() -> None:
    compiled = compile_task(blocks())
    ctl = ground_base(compiled)  # keep it alive while its atoms are read
    grounded = read_ground_task(ctl.symbolic_atoms, blocks())
    facts = {str(s) for s in order_facts(grounded)
             + landmark_facts(grounded, lmcut_of(grounded.task).cuts)}
    # Ordered by relaxed layer (pickups at 0, stacks at 1), then by symbol.
    assert {'aid(act("pickup","a"),1)', 'aid(act("pickup","b"),2)',
            'aid(act("stack","a","b"),3)', 'lmcut(1)', 'lmcut(2)', 'lm_disjoint'} <= facts
    assert 'first(f("holding","a"),act("pickup","a"))' in facts
    assert 'next(f("holding","a"),act("pickup","a"),act("stack","a","b"))' in facts


@pytest.mark.parametrize("seed", [4, 5, 7, 8, 9, 10, 11])  # of 0-11, those with candidates
def test_the_chains_hold_the_changers_and_readers_take_the_next_changers_value(seed) -> None:
    """exists_step.lp chains only the actions that change a fluent; an action that
    only mentions it reads it before the first changer after it (reads/3) or, with
    none after it, at the step's end (readslast/2)."""
    task = random_task(seed)
    ctl = ground_base(compile_task(task))
    grounded = read_ground_task(ctl.symbolic_atoms, task)
    ground = grounded.task
    position = {symbol: i for i, symbol in enumerate(grounded.actions)}
    number = {symbol: i for i, symbol in enumerate(grounded.fluents)}

    def changes(fluent: clingo.Symbol, action: int) -> bool:
        return number[fluent] in (*ground.add[action], *ground.delete[action])

    def mentions(fluent: clingo.Symbol, action: int) -> bool:
        return number[fluent] in (*ground.pre[action], *ground.npre[action])

    readers = 0
    for fact in order_facts(grounded):
        f, *acts = fact.arguments if fact.name in ("first", "next", "last", "reads",
                                                   "readslast") else (None,)
        at = [position[a] for a in acts]
        if fact.name in ("first", "next", "last"):
            assert all(changes(f, a) for a in at), fact
            assert at == sorted(at), fact
        elif fact.name in ("reads", "readslast"):
            readers += 1
            reader, after = at[0], at[1] if fact.name == "reads" else len(ground.actions)
            assert mentions(f, reader) and not changes(f, reader), fact
            assert not any(changes(f, i) for i in range(reader + 1, after)), fact
            assert fact.name == "readslast" or changes(f, after), fact
    assert readers > 0


@pytest.mark.parametrize("mode", ["O", "S"])
def test_the_program_text_runs_with_plain_clingo_and_matches_solve(tmp_path, mode) -> None:
    task = blocks()
    view = tmp_path / "view.lp"
    view.write_text(program_text(task, None, mode, horizon=2))
    run = subprocess.run([sys.executable, "-m", "clingo", str(view)],
                         capture_output=True, text=True, timeout=60)
    assert "OPTIMUM FOUND" in run.stdout, run.stdout + run.stderr
    costs = [int(c) for c in re.findall(r"^Optimization: (\d+)$", run.stdout, re.M)]
    plan = re.findall(r"occurs\(act\(\"(\w+)\"", run.stdout.split("Answer:")[-1])
    outcome = solve(task, mode, options=SolverOptions(timeout=30))
    assert costs[-1] == outcome.cost == 2
    assert sorted(plan) == ["pickup", "stack"]


def test_the_program_text_sets_the_horizon_and_shows_occurs() -> None:
    text = program_text(blocks(), None, "O", horizon=30)
    assert "#const horizon=30." in text and "#program" not in text
    assert "#show occurs/2." in text


def test_aux_types_of_either_lists_cover_exactly_their_members() -> None:
    task = parse_task(STATIC, STATIC_PROBLEM)
    facts = [s for s in compile_task(task).facts if s.name == "type"]
    either = {s.arguments[1].string for s in facts
              if s.arguments[0] == String("(either car robot)")}
    assert either == {"c", "r"}
    assert Function("fvalue", [fluent_symbol(Atom("len", ("x", "y"))), Number(5)]) in \
        compile_task(task).facts


def _ground_tables_of_atoms(ctl) -> dict[str, set[tuple[str, str]]]:
    """What the compiler's rules derive for the candidates, read from clingo."""
    atoms = ctl.symbolic_atoms
    candidates = {str(sa.symbol.arguments[0]) for sa in atoms.by_signature("candidate", 1)}
    out: dict[str, set[tuple[str, str]]] = {}
    for name in ("pre", "npre", "add", "del", "cost"):
        out[name] = {(str(a), str(b)) for a, b in
                     (sa.symbol.arguments for sa in atoms.by_signature(name, 2))
                     if str(a) in candidates}
    return out


@pytest.mark.parametrize("domain,problem", [
    ("domains/kitchen/domain.pddl", "domains/kitchen/scene.pddl"),
    *[(f"{BENCHMARKS}/{d}/domain.pddl", f"{BENCHMARKS}/{d}/instance-{n}.pddl")
      for d, n in (("blocksworld", 1), ("elevators", 2), ("rovers", 3), ("childsnack", 3),
                   ("extended/tidybot", 1))],
    (f"{BENCHMARKS}/extended/trucks/domain-2.pddl", f"{BENCHMARKS}/extended/trucks/instance-2.pddl"),
    (f"{BENCHMARKS}/extended/airport/domain-2.pddl",
     f"{BENCHMARKS}/extended/airport/instance-2.pddl")])
def test_the_schemas_instantiated_in_python_match_the_compiled_rules(domain, problem) -> None:
    """read_ground_task instantiates STRIPS schemas itself; the compiler's pre, npre,
    add, del and cost rules derive exactly those atoms (effective deletes,
    preconditions on fluents only, costs from the function values)."""
    domain, problem = str(ROOT / domain), str(ROOT / problem)  # absolute paths stay
    if not Path(domain).is_file():
        pytest.skip("shared benchmarks absent")
    task = load_task(domain, problem)
    ctl = ground_base(compile_task(task))
    ground = read_ground_task(ctl.symbolic_atoms, task).task
    names = [str(fluent_symbol(f)) for f in ground.fluents]
    acts = [str(action_symbol(a)) for a in ground.actions]
    mine = {name: {(acts[i], names[f]) for i, row in enumerate(table) for f in row}
            for name, table in (("pre", ground.pre), ("npre", ground.npre),
                                ("add", ground.add), ("del", ground.delete))}
    mine["cost"] = {(acts[i], str(c)) for i, c in enumerate(ground.cost)}
    assert mine == _ground_tables_of_atoms(ctl)
