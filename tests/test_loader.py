"""Loading tasks from files and texts, goal formulas for catalogs, goal replacement."""

from __future__ import annotations

from pathlib import Path

import pytest

from vbp_asp.errors import InputFileError, PddlSemanticError, PddlSyntaxError
from vbp_asp.pddl.loader import load_task, parse_goal, parse_task, replace_goal
from vbp_asp.task.model import Atom, Literal

DOMAIN = """(define (domain kitchen-mini) (:requirements :strips :typing :negative-preconditions)
  (:types liquid container)
  (:predicates (mint ?l - liquid) (cold ?l - liquid) (inside ?l - liquid ?c - container))
  (:action chill :parameters (?l - liquid) :effect (cold ?l)))
"""
PROBLEM = """(define (problem scene) (:domain kitchen-mini)
  (:objects water - liquid glass - container)
  (:init (mint water))
  (:goal (cold water)))
"""


@pytest.fixture
def files(tmp_path: Path) -> tuple[Path, Path]:
    domain, problem = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    domain.write_text(DOMAIN, encoding="utf-8")
    problem.write_text(PROBLEM, encoding="utf-8")
    return domain, problem


def test_load_task_keeps_the_paths(files: tuple[Path, Path]) -> None:
    task = load_task(*files)
    assert task.domain_path == str(files[0]) and task.problem_path == str(files[1])
    assert task.goal == (Literal(Atom("cold", ("water",))),)
    assert parse_task(DOMAIN, PROBLEM).problem_path == "problem.pddl"


def test_parse_errors_name_the_file(files: tuple[Path, Path]) -> None:
    files[1].write_text(PROBLEM.replace("(mint water)", "(mint glass)"), encoding="utf-8")
    with pytest.raises(PddlSemanticError) as info:
        load_task(*files)
    assert info.value.render() == (f"{files[1]}:3:16: error: object 'glass' has type "
                                   "'container', but argument 1 of predicate 'mint' needs "
                                   "type 'liquid'")


@pytest.mark.parametrize("make", ["missing", "directory", "empty", "bad-utf8"])
def test_unreadable_files_are_input_errors(files: tuple[Path, Path], make: str) -> None:
    domain = files[0]
    if make == "missing":
        domain.unlink()
    elif make == "directory":
        domain.unlink()
        domain.mkdir()
    elif make == "empty":
        domain.write_text("")
    else:
        domain.write_bytes(b"(define\n  (domain \xe9t\xe9)")
    with pytest.raises(InputFileError) as info:
        load_task(*files)
    assert info.value.pos is not None and info.value.pos.path == str(domain)
    expected = (2, 11) if make == "bad-utf8" else (1, 1)
    assert (info.value.pos.line, info.value.pos.col) == expected


def test_parse_goal_reads_conjunctions_and_negations() -> None:
    task = parse_task(DOMAIN, PROBLEM)
    goal = parse_goal("(and (mint water) (not (cold water)) (inside water glass) (mint water))",
                      task)
    assert goal == (Literal(Atom("mint", ("water",))), Literal(Atom("cold", ("water",)), False),
                    Literal(Atom("inside", ("water", "glass"))))
    assert parse_goal("(COLD Water)", task) == (Literal(Atom("cold", ("water",))),)


def test_parse_goal_positions_are_offset_into_the_enclosing_file() -> None:
    task = parse_task(DOMAIN, PROBLEM)
    with pytest.raises(PddlSemanticError) as info:
        parse_goal("(and (mint water) (cold tea))", task, "catalog.yaml", 12, 11)
    assert info.value.render() == "catalog.yaml:12:35: error: unknown object 'tea'"
    with pytest.raises(PddlSemanticError) as info:
        parse_goal("(and (mint water)\n  (hot water))", task, "catalog.yaml", 12, 11)
    assert info.value.render() == "catalog.yaml:13:4: error: unknown predicate 'hot'"
    with pytest.raises(PddlSyntaxError) as syntax:
        parse_goal("(mint water) (cold water)", task, "catalog.yaml", 3, 9)
    assert syntax.value.render() == ("catalog.yaml:3:22: error: expected end of goal formula, "
                                     "got '('")
    with pytest.raises(PddlSyntaxError) as syntax:
        parse_goal("", task, "catalog.yaml", 3, 9)
    assert syntax.value.render() == "catalog.yaml:3:9: error: expected '(', got end of file"


def test_replace_goal_changes_only_the_goal() -> None:
    task = parse_task(DOMAIN, PROBLEM)
    goal = parse_goal("(inside water glass)", task)
    new = replace_goal(task, goal)
    assert new.goal == goal and task.goal == (Literal(Atom("cold", ("water",))),)
    assert new.init == task.init and new.objects == task.objects and new.actions == task.actions
