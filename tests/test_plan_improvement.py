"""Choosing and improving plans beyond one clingo horizon: the fewest-objects
choice among a view's minimal-cost plans (vbp_asp.search.fewest_objects) and mode S's
object-restricted weighted A* (vbp_asp.search.improve)."""

from __future__ import annotations

import pytest

from tests.test_solver import replay
from tests.test_state_search import ROADS, ground
from vbp_asp.pddl.loader import parse_task
from vbp_asp.search.improve import RelaxedPlanHeuristic, improve, restricted_actions
from vbp_asp.search.problem import SearchProblem
from vbp_asp.solver.solve import SolverOptions, solve
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.model import Atom, GroundAction

HEAT = """
(define (domain heat) (:requirements :strips :typing)
  (:types device food)
  (:predicates (can-heat ?d - device ?x - food) (hot ?x - food))
  (:action heat :parameters (?d - device ?x - food)
    :precondition (can-heat ?d ?x) :effect (hot ?x)))
"""
# Two plans of cost 2: the lamp heats a and the oven b, or the oven heats both.
HEAT_PROBLEM = """
(define (problem p) (:domain heat) (:objects lamp oven - device a b - food)
  (:init (can-heat lamp a) (can-heat oven a) (can-heat oven b))
  (:goal (and (hot a) (hot b))))
"""


@pytest.mark.parametrize("mode", ["S", "O"])
def test_a_refined_view_gets_the_minimal_plan_with_the_fewest_objects(mode: str) -> None:
    task = parse_task(HEAT, HEAT_PROBLEM)
    plain = solve(task, mode)
    chosen = solve(task, mode, options=SolverOptions(refined_later=True))
    assert plain.cost == chosen.cost == replay(task, chosen.plan) == 2
    assert chosen.optimal == plain.optimal == (mode == "O")
    assert [str(step) for step in plain.plan] == ["(heat lamp a)", "(heat oven b)"]
    assert [str(step) for step in chosen.plan] == ["(heat oven a)", "(heat oven b)"]


def test_the_relaxed_plan_heuristic_follows_the_cheapest_supporters() -> None:
    problem = SearchProblem.of(ROADS)  # 0 -(10)-> 3, or 0 -(2)-> 1 -(3)-> 2 -(1)-> 3
    heuristic = RelaxedPlanHeuristic(problem, range(len(problem.actions)))
    value, needed = heuristic(problem.init)
    assert value == 6 and needed == 0b1110  # fluents 1, 2, 3: the chain, not "direct"
    assert heuristic(0) is None  # nowhere: no action applies, the goal is a dead end


def test_improve_finds_a_cheaper_plan_below_the_bound_only() -> None:
    problem = SearchProblem.of(ROADS)
    everything = range(len(problem.actions))
    assert improve(problem, everything, bound=10, deadline=None) == (6, (1, 2, 3))
    assert improve(problem, everything, bound=6, deadline=None) is None
    assert improve(problem, [0], bound=11, deadline=None) == (10, (0,))


def act(name: str, *args: str) -> GroundAction:
    return GroundAction(name, args)


def fluent(predicate: str, *args: str) -> Atom:
    return Atom(predicate, args)


def test_the_restriction_keeps_actions_over_the_plans_and_the_goals_objects() -> None:
    task = ground([("x", (), (), (1,), (), 1)] * 4, init=(), goal=(1,), fluents=2)
    task = GroundTask(
        fluents=(fluent("at", "truck", "depot"), fluent("at", "parcel", "shop")),
        actions=(act("drive", "truck", "depot", "shop"), act("drive", "van", "depot", "shop"),
                 act("load", "parcel", "truck"), act("load", "parcel", "van")),
        pre=task.pre, npre=task.npre, add=task.add, delete=task.delete, cost=task.cost,
        init=(), goal=(1,))
    plan = [GroundAction("drive", ("truck", "depot", "shop"))]
    # parcel and shop come from the goal; the van is in neither.
    assert restricted_actions(task, plan) == [0, 2]


def test_improve_falsifies_open_negative_goals_although_the_relaxed_plan_is_empty() -> None:
    # f0 holds initially and must not hold at the end; only "off" (no add effect) helps.
    task = ground([("off", (), (), (), (0,), 1), ("noise", (), (), (1,), (), 1)],
                  init=(0,), goal=(), ngoal=(0,), fluents=2)
    problem = SearchProblem.of(task)
    assert improve(problem, [0, 1], bound=5, deadline=None) == (1, (0,))
