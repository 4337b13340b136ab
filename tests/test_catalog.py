"""Goal catalogs: loading, combining, errors with positions, export names."""

from __future__ import annotations

from pathlib import Path

import pytest

from vbp_asp.errors import CatalogError, PddlSemanticError
from vbp_asp.solver.outcome import Status
from vbp_asp.vbp.catalog import export_file_name, load_catalog, run_catalog
from vbp_asp.vbp.options import PlanOptions

DOMAIN = """
(define (domain lamp)
  (:requirements :strips :typing)
  (:types lamp)
  (:predicates (on ?l - lamp) (off ?l - lamp) (hot ?l - lamp) (cold ?l - lamp))
  (:action switch_on :parameters (?l - lamp)
    :precondition (and (off ?l)) :effect (and (on ?l) (not (off ?l))))
  (:action heat :parameters (?l - lamp)
    :precondition (and (on ?l)) :effect (and (hot ?l) (not (cold ?l))))
  (:action cool :parameters (?l - lamp)
    :precondition (and (on ?l)) :effect (and (cold ?l) (not (hot ?l)))))
"""
SCENE = """
(define (problem scene) (:domain lamp) (:objects a b - lamp)
  (:init (off a) (off b) (cold a) (cold b)) (:goal (and (on a))))
"""
GOALS = """domain: domain.pddl
scene: scene.pddl
goals:
  - id: "hot"
    description: a is hot
    goal: (and (hot a))
  - id: "on-b"
    goal: (on b)
  - id: "hot+on-b"
    combine: ["hot", "on-b"]
  - id: "cold"
    goal: (and (cold a))
  - id: "hot+cold"
    combine: ["hot", "cold"]
    expect: unsolvable
"""


def write_catalog(tmp_path: Path, text: str) -> Path:
    (tmp_path / "domain.pddl").write_text(DOMAIN)
    (tmp_path / "scene.pddl").write_text(SCENE)
    path = tmp_path / "catalog.yaml"
    path.write_text(text)
    return path


def test_load_and_combine(tmp_path: Path) -> None:
    catalog = load_catalog(write_catalog(tmp_path, GOALS))
    assert [e.id for e in catalog.entries] == ["hot", "on-b", "hot+on-b", "cold", "hot+cold"]
    combined = catalog.entries[2]
    assert combined.combine == ("hot", "on-b")
    assert [str(lit) for lit in combined.goal] == ["(hot a)", "(on b)"]
    assert catalog.views is None
    assert export_file_name(combined) == "hot+on-b.pddl"


def test_run_meets_expectations(tmp_path: Path) -> None:
    catalog = load_catalog(write_catalog(tmp_path, GOALS))
    runs = run_catalog(catalog, PlanOptions(modes="O"))
    assert [r.result.status for r in runs] == [Status.SOLVED_OPTIMALLY] * 4 + [Status.UNSOLVABLE]
    assert [r.result.cost for r in runs[:4]] == [2, 1, 3, 0]
    assert all(r.as_expected for r in runs)
    only = run_catalog(catalog, PlanOptions(modes="S"), only=("on-b",))
    assert [r.entry.id for r in only] == ["on-b"]


@pytest.mark.parametrize("text, message", [
    (GOALS.replace('combine: ["hot", "on-b"]', 'combine: ["hot", "nope"]'),
     "catalog.yaml:10:22: error: unknown goal id 'nope' (ids must be defined before they are combined)"),
    (GOALS.replace("expect: unsolvable", "expect: maybe"),
     "catalog.yaml:15:13: error: 'expect' must be one of solvable, unsolvable (got 'maybe')"),
    (GOALS.replace('id: "cold"', 'id: "hot"'),
     "catalog.yaml:11:9: error: duplicate goal id 'hot'"),
    (GOALS.replace("goals:", "goal:"),
     "catalog.yaml:3:1: error: unknown key 'goal' (expected one of: domain, goals, scene, views)"),
    (GOALS.replace("    goal: (on b)\n", ""),
     "catalog.yaml:7:5: error: entry 'on-b' needs exactly one of 'goal' and 'combine'"),
    (GOALS.replace("description: a is hot", "colour: red"),
     "catalog.yaml:5:5: error: unknown key 'colour' in a catalog entry (expected one of: combine, description, expect, goal, id)"),
    ("domain: [x", "catalog.yaml:1:11: error: YAML syntax error: expected ',' or ']', but got '<stream end>'"),
])
def test_catalog_errors_have_positions(tmp_path: Path, text: str, message: str) -> None:
    path = write_catalog(tmp_path, text)
    with pytest.raises(CatalogError) as info:
        load_catalog(path)
    assert info.value.render() == f"{path.parent}/{message}"


def test_goal_errors_point_into_the_catalog(tmp_path: Path) -> None:
    path = write_catalog(tmp_path, GOALS.replace("goal: (on b)", "goal: (on c)"))
    with pytest.raises(PddlSemanticError) as info:
        load_catalog(path)
    rendered = info.value.render()
    assert rendered.startswith(f"{path}:8:15: error: ")
    assert "'c'" in rendered
