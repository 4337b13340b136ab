"""Operator counting (vbp_asp.asp.counting): a lower bound on every plan's cost.

Exact values where LM-cut is weaker, soundness against the optimum on random
ground tasks (with mutexes found by exhausting their state spaces) and on
random lifted tasks (with the verified invariants), the budget, the cases where
no bound is built, and the proof it gives mode O.
"""

from __future__ import annotations

import itertools
import random

import pytest

from tests.strips_random import optimum, random_task as random_lifted
from tests.test_state_search import ground, random_task
from vbp_asp.asp import counting
from vbp_asp.asp.counting import OperatorCounting, counting_bound
from vbp_asp.pddl.loader import parse_task
from vbp_asp.search.astar import astar
from vbp_asp.search.lmcut import lmcut_of
from vbp_asp.search.problem import SearchProblem, SearchStatus
from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.prepare import Prepared, prepare
from vbp_asp.solver.progress import Clock
from vbp_asp.solver.solve import solve
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.model import Task
from vbp_asp.task.validate import validate_plan

# Fluents: 0 light on, 1 light off, 2 done. "work" needs the light off, the goal
# wants it on again. LM-cut (deletes ignored) sees off + work = 2; the state
# equation sees that "off" consumes "on", so "on" must come back: 3.
LIGHT = ground([("off", (0,), (), (1,), (0,), 1), ("work", (1,), (), (2,), (), 1),
                ("on", (1,), (), (0,), (1,), 1)], init=(0,), goal=(0, 2), fluents=3)
LIGHT_GROUPS = [frozenset({0, 1})]


def reachable_mutex_groups(task: GroundTask) -> list[frozenset[int]]:
    """Every pair of fluents never true together in a reachable state."""
    seen = {frozenset(task.init)}
    frontier = list(seen)
    while frontier:
        state = frontier.pop()
        for a in range(len(task.actions)):
            if set(task.pre[a]) <= state and not set(task.npre[a]) & state:
                after = frozenset((state - set(task.delete[a])) | set(task.add[a]))
                if after not in seen:
                    seen.add(after)
                    frontier.append(after)
    return [frozenset(pair) for pair in itertools.combinations(range(len(task.fluents)), 2)
            if not any(set(pair) <= state for state in seen)]


def test_the_state_equation_sees_what_the_delete_relaxation_misses() -> None:
    assert lmcut_of(LIGHT).value == 2
    cuts = lmcut_of(LIGHT).cuts
    assert counting_bound(LIGHT, LIGHT_GROUPS, cuts, budget=10) == 3
    # Without the landmarks and the state equation's consumption of "on", work
    # alone would do: the goal's "on" holds initially.
    assert counting_bound(LIGHT, LIGHT_GROUPS, (), budget=10) == 3


def test_a_budget_below_the_bound_gives_the_budget_plus_one() -> None:
    cuts = lmcut_of(LIGHT).cuts
    assert counting_bound(LIGHT, LIGHT_GROUPS, cuts, budget=1) == 2
    assert counting_bound(LIGHT, LIGHT_GROUPS, cuts, budget=2) == 3


def test_an_optimum_once_solved_answers_every_smaller_budget() -> None:
    bounds = OperatorCounting(LIGHT, LIGHT_GROUPS, lmcut_of(LIGHT).cuts)
    assert bounds.bound(10) == 3
    assert bounds.bound(5) == 3 and bounds.bound(1) == 2


def test_no_bound_with_zero_costs_or_beyond_the_size_limit(
        monkeypatch: pytest.MonkeyPatch) -> None:
    free = ground([("off", (0,), (), (1,), (0,), 0), ("work", (1,), (), (2,), (), 1)],
                  init=(0,), goal=(2,), fluents=3)
    assert counting_bound(free, [], (), budget=10) is None
    monkeypatch.setattr(counting, "MAX_LITERALS", 5)
    assert counting_bound(LIGHT, LIGHT_GROUPS, (), budget=10) is None


def test_the_bound_never_exceeds_the_optimum_on_random_ground_tasks() -> None:
    rng = random.Random(5)
    checked = raised = 0
    for _ in range(600):
        drawn = random_task(rng, density=0.3, max_actions=7, max_cost=3)
        task = drawn._replace(cost=tuple(max(1, c) for c in drawn.cost))
        if lmcut_of(task).value is None:
            continue
        best = astar(SearchProblem.of(task), 10**5, prune=False)
        if best.status is not SearchStatus.OPTIMAL or best.cost == 0:
            continue
        cuts = lmcut_of(task).cuts
        groups = reachable_mutex_groups(task)
        for budget in (best.cost - 1, best.cost, 2 * best.cost + 3):
            bound = counting_bound(task, groups, cuts, budget)
            assert bound is not None and bound <= best.cost, (task, budget)
        checked += 1
        raised += counting_bound(task, groups, cuts, 2 * best.cost + 3) > lmcut_of(task).value
    assert checked > 100 and raised > 5  # the check saw tasks where the bound matters


def prepared_o(task: Task) -> Prepared:
    prepared = prepare(task, "O", None, (), SolverOptions(), Clock(None), None)
    assert isinstance(prepared, Prepared)
    return prepared


def test_the_bound_never_exceeds_the_optimum_on_random_lifted_tasks() -> None:
    checked = 0
    for seed in range(60):
        task = random_lifted(seed)
        best = optimum(task)
        if best is None:
            continue
        prepared = prepare(task, "O", None, (), SolverOptions(), Clock(None), None)
        if not isinstance(prepared, Prepared) or prepared.bound is None:
            continue
        groups = [members for members, _ in prepared.session.mutexes.groups(prepared.ground)]
        bound = counting_bound(prepared.ground, groups, prepared.bound.cuts, 2 * best + 3)
        assert bound is None or bound <= best, seed
        checked += bound is not None
    assert checked >= 15


SWITCH = """(define (domain switch) (:requirements :strips :action-costs)
  (:predicates (on) (off) (done))
  (:functions (total-cost))
  (:action turn-off :precondition (on) :effect (and (off) (not (on)) (increase (total-cost) 2)))
  (:action work :precondition (off) :effect (and (done) (increase (total-cost) 1)))
  (:action turn-on :precondition (off) :effect (and (on) (not (off)) (increase (total-cost) 3))))"""


def test_mode_o_proves_an_optimum_by_counting() -> None:
    # Costs 2 + 1 + 3: LM-cut is 3, the first plan (horizon 3) costs 6 and is proven
    # at once by the counting bound, not by refuting horizons up to 5.
    task = parse_task(SWITCH, """(define (problem p) (:domain switch) (:init (on))
      (:goal (and (on) (done))) (:metric minimize (total-cost)))""")
    outcome = solve(task, "O", options=SolverOptions(timeout=20, state_limit=0))
    assert outcome.optimal and outcome.cost == 6
    assert "operator counting 6" in outcome.proof
    validate_plan(task, outcome.plan)
