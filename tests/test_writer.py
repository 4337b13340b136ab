"""Writing a problem back as PDDL: re-parsing gives the same task."""

from __future__ import annotations

from pathlib import Path

import pytest

from vbp_asp.pddl import parse_domain, problem_to_pddl
from vbp_asp.pddl.loader import load_task, parse_goal, parse_task
from vbp_asp.task.model import Task

BENCHMARKS = Path(__file__).resolve().parents[2] / "shared" / "benchmarks"

DOMAIN = """(define (domain w) (:requirements :typing :action-costs :negative-preconditions)
  (:types box ball - thing room)
  (:constants hall - room spare - thing)
  (:predicates (at ?t - thing ?r - room) (red ?x - (either box ball)) (lit ?r - room))
  (:functions (total-cost) - number (dist ?a ?b - room) - number)
  (:action move :parameters (?t - thing ?a ?b - room)
    :precondition (and (at ?t ?a) (not (lit ?b)))
    :effect (and (at ?t ?b) (not (at ?t ?a)) (increase (total-cost) (dist ?a ?b)))))
"""
PROBLEM = """(define (problem w1) (:domain w)
  (:objects kitchen - room b1 - box odd - (either box ball) x)
  (:init (at b1 hall) (red odd) (= (dist hall kitchen) 4) (= (total-cost) 0))
  (:goal (and (at b1 kitchen) (not (lit kitchen))))
  (:metric minimize (total-cost)))
"""


def same_problem(a: Task, b: Task) -> None:
    assert b.problem_name == a.problem_name and b.domain_name == a.domain_name
    assert b.objects == a.objects
    assert b.init == a.init and b.function_values == a.function_values
    assert b.goal == a.goal and b.metric == a.metric


def test_round_trip_with_domain_constants() -> None:
    task = parse_task(DOMAIN, PROBLEM)
    text = problem_to_pddl(task, constants=parse_domain(DOMAIN).constants)
    assert "hall" not in text.split("(:init")[0] and "odd - (either box ball)" in text
    same_problem(task, parse_task(DOMAIN, text))


def test_without_constants_only_schema_constants_are_left_out() -> None:
    domain = DOMAIN.replace("(:constants hall - room spare - thing)", "(:constants hall - room)")
    domain = domain.replace("(not (lit ?b))", "(not (lit ?b)) (lit hall)")
    task = parse_task(domain, PROBLEM)
    same_problem(task, parse_task(domain, problem_to_pddl(task)))


def test_goal_override() -> None:
    task = parse_task(DOMAIN, PROBLEM)
    goal = parse_goal("(and (red b1) (lit hall))", task)
    text = problem_to_pddl(task, goal, constants={"hall", "spare"})
    assert parse_task(DOMAIN, text).goal == goal


def _instances() -> list[Path]:
    return sorted(BENCHMARKS.glob("*/instance-*.pddl")) if BENCHMARKS.is_dir() else []


@pytest.mark.skipif(not BENCHMARKS.is_dir(), reason="no shared benchmarks")
@pytest.mark.parametrize("problem", _instances(), ids=lambda p: f"{p.parent.name}/{p.stem}")
def test_benchmark_round_trip(problem: Path, tmp_path: Path) -> None:
    task = load_task(problem.parent / "domain.pddl", problem)
    written = tmp_path / "problem.pddl"
    written.write_text(problem_to_pddl(task), encoding="utf-8")
    same_problem(task, load_task(problem.parent / "domain.pddl", written))
