"""The full task's optimum proven through the views (vbp_asp.vbp.optimum), checked
against brute force on random ring deliveries and against Fast Downward's
seq-opt-lmcut optima on the kitchen."""

from __future__ import annotations

import random
import time
from pathlib import Path

import pytest

import vbp_asp.vbp.learning as learning
import vbp_asp.vbp.optimum as optimum_module
from tests.test_plan_union import RING, brute_union, ring_problem, session_of
from vbp_asp.pddl.loader import parse_task
from vbp_asp.solver.options import DEFAULTS
from vbp_asp.solver.outcome import Status
from vbp_asp.solver.union import cost_outside, relevant_ground, union_within
from vbp_asp.task.model import GroundAction, Task
from vbp_asp.task.validate import validate_plan
from vbp_asp.vbp.catalog import load_catalog
from vbp_asp.vbp.optimum import prove_optimum
from vbp_asp.vbp.options import PlanOptions
from vbp_asp.vbp.planner import plan_task
from vbp_asp.vbp.program import view_program
from vbp_asp.vbp.views import ViewSpec
from vbp_asp.vbp.viewsfile import parse_views

KITCHEN = Path(__file__).resolve().parent.parent / "domains" / "kitchen" / "catalog.yaml"

#: View 1 sees the parcels only: the robot's position is dropped, so a parcel
#: is picked and dropped anywhere (pick and drop keep their room parameter).
RING_VIEWS = """
groups:
  parcels: [at, holding, free]
  robot: [at-robot, link]
views:
  - [parcels]
  - [parcels, robot]
"""


def ring(seed: int) -> tuple[Task, ViewSpec, int]:
    """A random ring delivery, its views and its optimum (brute force)."""
    rng = random.Random(seed)
    rooms = rng.randint(3, 5)
    parcels = [(rng.randrange(rooms), rng.randrange(rooms)) for _ in range(rng.randint(1, 2))]
    task = parse_task(RING, ring_problem(rooms, parcels, rng.randrange(rooms)))
    _, ground = session_of(task)
    best = next(b for b in range(0, 30) if brute_union(ground, b) or not ground.goal
                or set(ground.goal) <= set(ground.init))
    return task, parse_views(RING_VIEWS, task), best


def prove(task: Task, views: ViewSpec, incumbent: int) -> optimum_module.Proof:
    return prove_optimum(task, views, incumbent, DEFAULTS, time.monotonic() + 60,
                         lambda record: None)


@pytest.mark.parametrize("seed", range(6))
def test_the_incumbent_at_the_optimum_is_proven(seed: int) -> None:
    task, views, best = ring(seed)
    proof = prove(task, views, best)
    assert proof.proven and proof.cost == best and proof.plan == ()


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("extra", [1, 3])
def test_a_dear_incumbent_gives_way_to_the_proven_optimum(seed: int, extra: int) -> None:
    task, views, best = ring(seed)
    proof = prove(task, views, best + extra)
    assert proof.proven and proof.cost == best
    report = validate_plan(task, proof.plan)
    assert report.valid and report.cost == best


def test_a_view_whose_union_runs_out_of_budget_adds_no_pins_and_the_proof_holds(
        monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(optimum_module, "UNION_CONFLICTS", 1)
    task, views, best = ring(3)
    proof = prove(task, views, best + 2)
    assert proof.proven and proof.cost == best and validate_plan(task, proof.plan).valid


@pytest.mark.parametrize("seed", range(3))
def test_all_views_in_mode_o_report_the_proven_optimum(seed: int) -> None:
    task, views, best = ring(seed)
    result = plan_task(task, views, PlanOptions(modes="O", timeout=60))
    assert result.status is Status.SOLVED_OPTIMALLY and result.cost == best
    assert validate_plan(task, result.plan).valid
    assert "optimal for the task" in result.reason
    assert any(record.bound is not None for record in result.attempts)
    strict = plan_task(task, views, PlanOptions(modes="O", chain="strict", timeout=60))
    assert strict.status is Status.SOLVED  # the paper's chain claims no optimum


@pytest.mark.parametrize("goal, cost", [("4", 8), ("5", 15), ("2", 8)])
def test_kitchen_goals_get_seq_opt_lmcuts_optimum_proven(goal: str, cost: int) -> None:
    catalog = load_catalog(KITCHEN)
    entry = next(e for e in catalog.entries if e.id == goal)
    task = catalog.task_for(entry)
    result = plan_task(task, catalog.views, PlanOptions(modes="O", timeout=60))
    assert result.status is Status.SOLVED_OPTIMALLY and result.cost == cost
    assert validate_plan(task, result.plan).valid


#: Charging is irrelevant in view 1 (nothing there needs a charged battery)
#: but the cheap way to install one in view 2: its instances must stay offered.
LAMP = """
(define (domain lamp)
  (:requirements :strips :typing :action-costs)
  (:types battery)
  (:predicates (charged ?b - battery) (installed ?b - battery) (lit))
  (:functions (total-cost))
  (:action charge :parameters (?b - battery) :precondition (and)
    :effect (and (charged ?b) (increase (total-cost) 1)))
  (:action install :parameters (?b - battery) :precondition (and (charged ?b))
    :effect (and (installed ?b) (increase (total-cost) 1)))
  (:action install_hard :parameters (?b - battery) :precondition (and)
    :effect (and (installed ?b) (increase (total-cost) 3)))
  (:action light :parameters (?b - battery) :precondition (and (installed ?b))
    :effect (and (lit) (increase (total-cost) 1))))
"""
LAMP_PROBLEM = """
(define (problem dark) (:domain lamp) (:objects b1 b2 - battery)
  (:init (= (total-cost) 0)) (:goal (and (lit))) (:metric minimize (total-cost)))
"""
LAMP_VIEWS = """
groups:
  light: [charged, lit]
  hardware: [installed]
views:
  - [light]
  - [light, hardware]
"""


def test_an_action_irrelevant_to_a_view_but_on_the_optimum_stays_offered() -> None:
    task = parse_task(LAMP, LAMP_PROBLEM)
    views = parse_views(LAMP_VIEWS, task)
    proof = prove(task, views, 4)  # install_hard, light
    assert proof.proven and proof.cost == 3
    assert [str(step) for step in proof.plan][-1].startswith("(light")


def full_plans(task: Task, bound: int) -> list[tuple]:
    """Every sequential plan of the ground task of cost <= bound (brute force)."""
    _, ground = session_of(task)
    plans: list[tuple] = []

    def visit(state: frozenset[int], g: int, used: tuple) -> None:
        if set(ground.goal) <= state:
            plans.append(tuple(ground.actions[i] for i in used))
        for i in range(len(ground.actions)):
            if g + ground.cost[i] > bound or not set(ground.pre[i]) <= state:
                continue
            visit((state - set(ground.delete[i])) | set(ground.add[i]), g + ground.cost[i],
                  (*used, i))

    visit(frozenset(ground.init), 0, ())
    return plans


@pytest.mark.parametrize("seed", range(4))
def test_view_ones_union_holds_every_cheaper_plan_of_the_task(seed: int) -> None:
    task, views, best = ring(seed)
    incumbent = best + 2
    full = view_program(task, views.views[-1], None, "O")
    ground = relevant_ground(full.filtered.task, full.pins)
    offer = optimum_module._offer_of(ground.actions, [full.filtered.binding(a)
                                                      for a in ground.actions])
    program = view_program(task, views.views[0], offer, "O")
    outside = cost_outside(ground, range(len(ground.actions)),
                           {a.name for a in program.filtered.task.actions})
    assert outside is not None
    union = union_within(program.filtered.task, program.pins, incumbent - 1 - outside,
                         DEFAULTS, None)
    assert union.complete and union.exists
    kept = program.filtered.kept_parameters
    relevant = set(ground.actions)
    plans = [plan for plan in full_plans(task, incumbent - 1) if set(plan) <= relevant]
    assert plans
    for plan in plans:
        for step in plan:
            if step.name not in kept:
                continue  # a step view 1 does not see (move)
            names = [p.name for p in task.action(step.name).parameters]
            args = dict(zip(names, step.args))
            seen = GroundAction(step.name, tuple(args[p] for p in kept[step.name]))
            assert seen in union.actions, (plan, seen)


def solvable_by_search(task: Task) -> bool:
    """Exhaustive breadth-first search of the ground task (tiny tasks only)."""
    _, ground = session_of(task)
    start = frozenset(ground.init)
    seen, frontier = {start}, [start]
    while frontier:
        state = frontier.pop()
        if set(ground.goal) <= state:
            return True
        for i in range(len(ground.actions)):
            if set(ground.pre[i]) <= state:
                after = (state - set(ground.delete[i])) | set(ground.add[i])
                if after not in seen:
                    seen.add(after)
                    frontier.append(after)
    return False


def broken_ring(seed: int) -> Task:
    """Rooms joined by random one-way links: view 1 (no robot) often delivers
    where the robot cannot go, so view 2 fails and the chain backtracks."""
    rng = random.Random(seed)
    rooms = rng.randint(3, 5)
    links = " ".join(f"(link r{a} r{b})" for a in range(rooms) for b in range(rooms)
                     if a != b and rng.random() < 0.3)
    parcels = [(rng.randrange(rooms), rng.randrange(rooms)) for _ in range(rng.randint(1, 2))]
    objects = " ".join(f"r{i}" for i in range(rooms)) + " - room " + \
        " ".join(f"p{i}" for i in range(len(parcels))) + " - parcel"
    init = " ".join(f"(at p{i} r{a})" for i, (a, _) in enumerate(parcels))
    goal = " ".join(f"(at p{i} r{b})" for i, (_, b) in enumerate(parcels))
    return parse_task(RING, f"(define (problem broken) (:domain ring) (:objects {objects}) "
                            f"(:init (at-robot r{rng.randrange(rooms)}) (free) {links} {init}) "
                            f"(:goal (and {goal})))")


@pytest.mark.parametrize("seed", range(12))
@pytest.mark.parametrize("backjumps", [True, False])
def test_an_unsolvable_answer_of_the_views_is_a_proof(seed: int, backjumps: bool,
                                                      monkeypatch: pytest.MonkeyPatch) -> None:
    if not backjumps:  # every failure goes back one view, until view 1 runs out of plans
        monkeypatch.setattr(learning, "unrefuted_ground", relevant_ground)
    task = broken_ring(seed)
    views = parse_views(RING_VIEWS, task)
    result = plan_task(task, views, PlanOptions(timeout=60, backtracks=50))
    truth = solvable_by_search(task)
    assert result.status.has_plan == truth, result.reason
    if result.status.has_plan:
        assert validate_plan(task, result.plan).valid
    else:
        assert result.status is Status.UNSOLVABLE


#: visitall's trap: the robot must pass a cell that no goal names, so view 1
#: (the goal cells only) finds its move there irrelevant.
CORRIDOR = """
(define (domain corridor)
  (:requirements :strips :typing)
  (:types cell)
  (:predicates (at-robot ?c - cell) (visited ?c - cell) (connected ?a - cell ?b - cell))
  (:action move :parameters (?from - cell ?to - cell)
    :precondition (and (at-robot ?from) (connected ?from ?to))
    :effect (and (at-robot ?to) (not (at-robot ?from)) (visited ?to))))
"""
CORRIDOR_PROBLEM = """
(define (problem walk) (:domain corridor) (:objects c0 c1 c2 c3 - cell)
  (:init (at-robot c0) (visited c0) (connected c0 c1) (connected c1 c0) (connected c1 c2)
         (connected c2 c1) (connected c2 c3) (connected c3 c2))
  (:goal (and (visited c0) (visited c3))))
"""
CORRIDOR_VIEWS = """
groups:
  coverage: [visited]
  robot: [at-robot, connected]
views:
  - [coverage]
  - [coverage, robot]
"""


@pytest.mark.parametrize("modes", ["S", "O"])
def test_a_cell_no_goal_names_does_not_make_the_task_unsolvable(modes: str) -> None:
    task = parse_task(CORRIDOR, CORRIDOR_PROBLEM)
    views = parse_views(CORRIDOR_VIEWS, task)
    result = plan_task(task, views, PlanOptions(modes=modes, timeout=60))
    assert result.status.has_plan and validate_plan(task, result.plan).valid
    assert result.cost == 3
    if modes == "O":
        assert result.status is Status.SOLVED_OPTIMALLY
    assert prove(task, views, 4).cost == 3 and prove(task, views, 3).proven
