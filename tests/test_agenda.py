"""Mode S's goal agenda (vbp_asp.solver.agenda): its order, its plans, its hand-over."""

from __future__ import annotations

import random

import pytest

from vbp_asp.pddl.loader import parse_task
from vbp_asp.solver import satisficing
from vbp_asp.solver.agenda import agenda_plan, goal_agenda
from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.prepare import Prepared, prepare
from vbp_asp.solver.progress import Clock
from vbp_asp.solver.solve import solve
from vbp_asp.task.model import GroundAction, Task
from vbp_asp.task.validate import validate_plan

BLOCKS = """(define (domain blocks)
  (:requirements :strips)
  (:predicates (on ?x ?y) (ontable ?x) (clear ?x) (handempty) (holding ?x))
  (:action pick-up :parameters (?x)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down :parameters (?x)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack :parameters (?x ?y)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack :parameters (?x ?y)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty))
                 (not (on ?x ?y)))))"""


def towers(blocks: int, seed: int, extra_goal: str = "") -> Task:
    """``blocks`` blocks in random towers, to be rebuilt as other random towers."""
    rng = random.Random(seed)

    def stacks() -> list[list[str]]:
        names = [f"b{i}" for i in range(blocks)]
        rng.shuffle(names)
        cuts = sorted(rng.sample(range(1, blocks), rng.randint(1, blocks // 3)))
        return [names[a:b] for a, b in zip([0, *cuts], [*cuts, blocks])]

    init = ["(handempty)"]
    for tower in stacks():
        init += [f"(ontable {tower[0]})", f"(clear {tower[-1]})"]
        init += [f"(on {upper} {lower})" for lower, upper in zip(tower, tower[1:])]
    goal = [f"(on {upper} {lower})" for tower in stacks() for lower, upper in zip(tower, tower[1:])]
    problem = (f"(define (problem towers) (:domain blocks) (:objects "
               f"{' '.join(f'b{i}' for i in range(blocks))}) (:init {' '.join(init)}) "
               f"(:goal (and {' '.join(goal)} {extra_goal})))")
    return parse_task(BLOCKS, problem)


def prepared_s(task: Task) -> Prepared:
    prepared = prepare(task, "S", None, (), SolverOptions(), Clock(None), None)
    assert isinstance(prepared, Prepared)
    return prepared


def test_the_agenda_builds_towers_from_the_bottom() -> None:
    task = parse_task(BLOCKS, """(define (problem abc) (:domain blocks) (:objects a b c)
        (:init (ontable a) (ontable b) (ontable c) (clear a) (clear b) (clear c) (handempty))
        (:goal (and (on a b) (on b c))))""")
    prepared = prepared_s(task)
    ground = prepared.ground
    groups = [group for group, _ in prepared.session.mutexes.groups(ground)]
    assert [str(ground.fluents[g]) for g in goal_agenda(ground, groups)] == [
        "(on b c)", "(on a b)"]
    # Without the invariants the states after (on a b) would hold (holding b): no order.
    assert [str(ground.fluents[g]) for g in goal_agenda(ground)] == ["(on a b)", "(on b c)"]


@pytest.mark.parametrize("seed", range(4))
def test_agenda_plans_are_valid_plans_of_the_whole_task(seed: int) -> None:
    task = towers(12, seed)
    model = agenda_plan(prepared_s(task))
    assert model is not None
    report = validate_plan(task, model.plan)
    assert report.valid, report.message
    assert report.cost == model.cost == len(model.plan)


def test_negative_goal_literals_are_reached_by_the_last_chunk() -> None:
    task = towers(8, 7, extra_goal="(not (ontable b0)) (not (clear b1))")
    model = agenda_plan(prepared_s(task))
    assert model is not None
    assert validate_plan(task, model.plan).valid


def test_a_goal_true_initially_and_kept_needs_no_plan() -> None:
    task = parse_task(BLOCKS, """(define (problem kept) (:domain blocks) (:objects a b)
        (:init (on a b) (ontable b) (clear a) (handempty)) (:goal (on a b)))""")
    model = agenda_plan(prepared_s(task))
    assert model is not None and model.plan == ()


def test_no_agenda_under_nogoods() -> None:
    task = towers(6, 1)
    nogood = frozenset({GroundAction("pick-up", ("b0",))})
    prepared = prepare(task, "S", None, (nogood,), SolverOptions(), Clock(None), None)
    assert isinstance(prepared, Prepared)
    assert agenda_plan(prepared) is None


def test_a_stalled_first_plan_search_hands_over_to_the_agenda(
        monkeypatch: pytest.MonkeyPatch) -> None:
    task = towers(10, 3)
    monkeypatch.setattr(satisficing, "AGENDA_AFTER", 0)  # stalled at once
    outcome = solve(task, "S", options=SolverOptions(state_limit=0, timeout=60))
    assert outcome.status.has_plan
    assert outcome.proof.startswith("first plan along the goal agenda")
    assert validate_plan(task, outcome.plan).valid


ONE_WAY = """(define (domain one-way)
  (:requirements :strips)
  (:predicates (at ?p) (road ?p ?q) (flag ?p))
  (:action go :parameters (?p ?q)
    :precondition (and (at ?p) (road ?p ?q)) :effect (and (at ?q) (not (at ?p))))
  (:action raise :parameters (?p) :precondition (at ?p) :effect (flag ?p)))"""


def test_a_chunk_that_leads_into_a_dead_end_ends_the_agenda() -> None:
    # Roads a->b and a->c only: the first goal in order, the nearer (flag b), strands
    # the robot in b, from where (flag c) is unreachable; the whole goal has no plan.
    task = parse_task(ONE_WAY, """(define (problem fork) (:domain one-way) (:objects a b c)
        (:init (at a) (road a b) (road a c)) (:goal (and (flag b) (flag c))))""")
    assert agenda_plan(prepared_s(task)) is None
