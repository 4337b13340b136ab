"""The object focus of refined views (:mod:`vbp_asp.vbp.focus`)."""

from __future__ import annotations

from pathlib import Path

import pytest

from vbp_asp.bench.scale import grow_scene
from vbp_asp.pddl.loader import load_task, parse_task
from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.outcome import Status, Stop
from vbp_asp.solver.solve import solve
from vbp_asp.task.validate import validate_plan
from vbp_asp.vbp.focus import focused_tasks, restricted
from vbp_asp.vbp.options import PlanOptions
from vbp_asp.vbp.planner import plan_task
from vbp_asp.vbp.viewsfile import load_views, parse_views

from .task_builder import BENCHMARKS

ROOT = Path(__file__).resolve().parents[1]
KITCHEN = ROOT / "domains" / "kitchen"

# Six locked doors and three keys; a key opens the door it fits (a binary fact,
# so the focus links it to its door) or, in MASTER, every door (a unary fact:
# nothing links the keys to a door).
DOORS = """
(define (domain doors)
  (:requirements :strips :typing)
  (:types door key)
  (:predicates (locked ?d - door) (unlocked ?d - door) (free ?k - key)
               (have ?k - key) (fits ?k - key ?d - door) (master ?k - key))
  (:action take
    :parameters (?k - key)
    :precondition (free ?k)
    :effect (and (have ?k) (not (free ?k))))
  (:action unlock
    :parameters (?d - door ?k - key)
    :precondition (and (locked ?d) (have ?k) (fits ?k ?d))
    :effect (and (unlocked ?d) (not (locked ?d)))))
"""
MASTER = DOORS.replace("(fits ?k ?d))", "(master ?k))")

DOORS_PROBLEM = """
(define (problem doors-1) (:domain doors)
  (:objects d1 d2 d3 d4 d5 d6 - door k1 k2 k3 - key)
  (:init (locked d1) (locked d2) (locked d3) (locked d4) (locked d5) (locked d6)
         (free k1) (free k2) (free k3) (fits k1 d1) (fits k2 d2) (fits k3 d3)
         (master k1) (master k2) (master k3))
  (:goal (unlocked d1)))
"""

DOOR_VIEWS = """
groups:
  doors: [locked, unlocked]
  keys: [free, have, fits, master]
views:
  - [doors]
  - [doors, keys]
"""


def doors(domain: str = DOORS):
    problem = DOORS_PROBLEM if domain == DOORS else \
        DOORS_PROBLEM.replace("(fits k1 d1) (fits k2 d2) (fits k3 d3)", "")
    task = parse_task(domain, problem)
    return task, parse_views(DOOR_VIEWS, task)


def test_the_key_that_fits_is_in_the_focus_and_the_other_keys_are_not() -> None:
    task, views = doors()
    result = plan_task(task, views, PlanOptions(modes="SS"))
    assert result.status is Status.SOLVED and result.cost == 2
    assert [str(step) for step in result.plan] == ["(take k1)", "(unlock d1 k1)"]
    assert result.views[1].focus == 2  # d1 and k1 of 9 objects
    assert validate_plan(task, result.plan).valid


def test_a_focus_without_a_plan_makes_way_for_the_whole_view() -> None:
    task, views = doors(MASTER)  # no fact links a key to d1: the focus is d1 alone
    (focused,) = focused_tasks(task, {})
    assert set(focused.objects) == {"d1"}
    result = plan_task(task, views, PlanOptions(modes="SS"))
    assert result.status is Status.SOLVED and result.cost == 2
    assert result.views[1].focus is None
    assert validate_plan(task, result.plan).valid


def test_a_focus_keeps_the_goal_its_neighbours_and_the_objects_alone_in_their_type() -> None:
    scene = grow_scene(load_task(KITCHEN / "domain.pddl", KITCHEN / "scene.pddl"), 3,
                       ["a_food", "a_tea_bag", "a_container"])
    (focused, *_) = focused_tasks(scene, {})  # the scene's goal: goal 4
    objects = set(focused.objects)
    assert {"white_bread", "plate", "tray", "table"} <= objects  # the goal; its table
    assert {"robot_hand", "toaster", "hair_dryer"} <= objects  # alone in their types
    assert not any(name.endswith(("_2", "_3")) for name in objects)  # no copy
    assert 2 * len(objects) <= len(scene.objects)
    assert all(all(arg in objects for arg in atom.args) for atom in focused.init)


def test_a_task_with_quantified_conditions_is_never_focused() -> None:
    domain = DOORS.replace("(fits ?k ?d))", "(fits ?k ?d) (forall (?o - door) (locked ?o)))")
    task = parse_task(domain.replace(":typing", ":typing :universal-preconditions"),
                      DOORS_PROBLEM)
    assert not task.is_strips
    assert list(focused_tasks(task, {})) == []


def test_restricted_drops_the_facts_of_the_objects_left_out() -> None:
    task, _ = doors()
    small = restricted(task, frozenset({"d1", "k1"}))
    assert set(small.objects) == {"d1", "k1"}
    assert {str(atom) for atom in small.init} == {
        "(locked d1)", "(free k1)", "(fits k1 d1)", "(master k1)"}


@pytest.mark.parametrize("copies", [2, 4])
def test_the_grown_kitchen_plans_its_second_view_over_a_focus(copies: int) -> None:
    scene = grow_scene(load_task(KITCHEN / "domain.pddl", KITCHEN / "scene.pddl"), copies,
                       ["a_food", "a_tea_bag", "a_container"])
    views = load_views(ROOT / "views" / "kitchen.yaml", scene)
    result = plan_task(scene, views, PlanOptions(modes="OSO", timeout=60))
    assert result.status.has_plan and result.cost == 8  # lama-first's cost at k = 1..3
    assert result.views[1].focus is not None and 2 * result.views[1].focus <= len(scene.objects)
    assert result.views[0].focus is None and result.views[2].focus is None  # view 1; mode O
    assert validate_plan(scene, result.plan).valid


@pytest.mark.skipif(not Path(BENCHMARKS).is_dir(), reason="shared benchmarks absent")
def test_mode_s_gives_up_its_first_plan_after_its_budget_of_conflicts() -> None:
    folder = Path(BENCHMARKS) / "blocksworld"
    task = load_task(folder / "domain.pddl", folder / "instance-13.pddl")
    options = SolverOptions(state_limit=0, s_first_conflicts=1)
    outcome = solve(task, "S", options=options)
    assert outcome.status is Status.TIMEOUT and outcome.stopped is Stop.WORK_BUDGET
    assert solve(task, "S", options=SolverOptions(state_limit=0)).status is Status.SOLVED
