"""Choosing and improving plans beyond one clingo horizon: the fewest-objects
choice among a view's minimal-cost plans (vbp_asp.search.fewest_objects) and mode S's
object-restricted weighted A* (vbp_asp.search.improve)."""

from __future__ import annotations

import heapq
import random

import pytest

from tests.test_solver import replay
from tests.test_state_search import ROADS, ground
from vbp_asp.pddl.loader import parse_task
from vbp_asp.search.improve import RelaxedPlanHeuristic, improve, restricted_actions
from vbp_asp.search.problem import SearchProblem
from vbp_asp.search.pruning import members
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


def _reference_h_ff(problem: SearchProblem, allowed: list[int], state: int) -> tuple[int, int] | None:
    """h_FF written plainly (dicts, one queue; the rule of RelaxedPlanHeuristic):
    h_add with one per action on top of its cost, the supporter of a fluent the
    action that first reaches its value, fluents taken lowest value first, ties by
    number; the relaxed plan collected backwards from the open goals."""
    reached = dict.fromkeys(members(state), 0)
    supporter: dict[int, int] = {}
    queue = [(0, fluent) for fluent in sorted(reached)]
    missing = {i: len(members(problem.actions[i][0])) for i in allowed}
    summed = dict.fromkeys(allowed, 0)

    def support(i: int, value: int) -> None:
        for fluent in members(problem.actions[i][2]):
            if value < reached.get(fluent, value + 1):
                reached[fluent], supporter[fluent] = value, i
                heapq.heappush(queue, (value, fluent))

    for i in allowed:
        if not missing[i]:
            support(i, problem.actions[i][4] + 1)
    done: set[int] = set()
    while queue:
        value, fluent = heapq.heappop(queue)
        if fluent in done or value > reached[fluent]:
            continue
        done.add(fluent)
        for i in allowed:
            if problem.actions[i][0] >> fluent & 1:
                summed[i] += value
                missing[i] -= 1
                if not missing[i]:
                    support(i, summed[i] + problem.actions[i][4] + 1)
    chosen: set[int] = set()
    open_ = [f for f in members(problem.goal) if not state >> f & 1]
    needed = 0
    while open_:
        fluent = open_.pop()
        if needed >> fluent & 1 or state >> fluent & 1:
            continue
        needed |= 1 << fluent
        if fluent not in supporter:
            return None
        chosen.add(supporter[fluent])
        open_.extend(members(problem.actions[supporter[fluent]][0]))
    return sum(problem.actions[i][4] for i in chosen), needed


@pytest.mark.parametrize("seed", range(60))
def test_the_relaxed_plan_heuristic_equals_the_plain_rule_on_random_tasks(seed: int) -> None:
    """Same value, same helpful fluents, same dead ends, on every state a random
    walk visits: the fast version keeps the ties of the plain one, so the plans
    improve() finds do not change with it (a supporter replaced on a tie shows on
    12 of the 1 200 states)."""
    rng = random.Random(seed)
    fluents = rng.randint(5, 9)

    def pick(low: int, high: int) -> tuple[int, ...]:
        return tuple(sorted(rng.sample(range(fluents), rng.randint(low, high))))

    # Many actions over few fluents, mostly unit costs: many ties between supporters.
    rows = [(f"a{i}", pick(0, 2), (), pick(1, 2), pick(0, 2), rng.choice((0, 1, 1, 1, 2)))
            for i in range(rng.randint(8, 18))]
    init = pick(1, 2)
    goal = tuple(sorted(set(pick(2, 3)) - set(init))) or (fluents - 1,)
    problem = SearchProblem.of(ground(rows, init=init, goal=goal, fluents=fluents))
    allowed = sorted(rng.sample(range(len(rows)), rng.randint(len(rows) // 2, len(rows))))
    heuristic = RelaxedPlanHeuristic(problem, allowed)
    state = problem.init
    for _ in range(20):
        assert heuristic(state) == _reference_h_ff(problem, allowed, state), state
        applicable = [problem.actions[i] for i in allowed
                      if state & problem.actions[i][0] == problem.actions[i][0]]
        if not applicable:
            break
        _, _, add, delete, _ = rng.choice(applicable)
        state = (state & ~delete) | add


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
