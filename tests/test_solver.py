"""The solver driver on inline tasks: semantics, proofs, statuses, limits.

Every plan is also replayed by a tiny simulator written here (independent of
both the encodings and vbp_asp.task.validate).
"""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from vbp_asp.errors import OptionError
from vbp_asp.pddl.loader import load_task, parse_task
from vbp_asp.solver.outcome import Status, Stop
from vbp_asp.solver.solve import SolverEvent, SolverOptions, solve
from vbp_asp.task.model import GroundAction, Task

BENCH = Path(__file__).resolve().parents[2] / "shared" / "benchmarks"


def replay(task: Task, plan: tuple[GroundAction, ...]) -> int:
    """Apply the plan step by step; assert applicability and the goal; return the cost."""
    state = set(task.init)
    cost = 0
    for step in plan:
        action = task.action(step.name)
        binding = dict(zip(action.parameter_names, step.args))
        for eq in action.equalities:
            assert (binding.get(eq.left, eq.left) == binding.get(eq.right, eq.right)) == eq.positive
        for lit in action.preconditions:
            assert (lit.atom.substitute(binding) in state) == lit.positive, (step, lit)
        state -= {a.substitute(binding) for a in action.del_effects}
        state |= {a.substitute(binding) for a in action.add_effects}
        cost += task.ground_cost(action, step.args)
    for lit in task.goal:
        assert (lit.atom in state) == lit.positive, lit
    return cost


ROADS = """
(define (domain roads) (:requirements :strips :typing :action-costs)
  (:types place)
  (:predicates (at ?p - place) (road ?a - place ?b - place))
  (:functions (total-cost) - number (len ?a - place ?b - place) - number)
  (:action drive :parameters (?a - place ?b - place)
    :precondition (and (at ?a) (road ?a ?b))
    :effect (and (at ?b) (not (at ?a)) (increase (total-cost) (len ?a ?b)))))
"""
ROADS_PROBLEM = """
(define (problem p) (:domain roads) (:objects a b c d - place)
  (:init (at a) (road a d) (road a b) (road b c) (road c d)
         (= (len a d) 10) (= (len a b) 2) (= (len b c) 3) (= (len c d) 1))
  (:goal (at d)) (:metric minimize (total-cost)))
"""


def test_mode_o_proves_a_longer_cheaper_plan_optimal() -> None:
    task = parse_task(ROADS, ROADS_PROBLEM)
    outcome = solve(task, "O", options=SolverOptions(timeout=30))
    assert outcome.status is Status.SOLVED_OPTIMALLY and outcome.optimal
    assert [str(s) for s in outcome.plan] == ["(drive a b)", "(drive b c)", "(drive c d)"]
    assert outcome.cost == replay(task, outcome.plan) == 6
    # The first horizon with a plan (1 step) costs 10: the proof must go beyond it.
    assert "optimal" in outcome.proof


def test_mode_s_gives_a_valid_plan_and_claims_no_optimality() -> None:
    task = parse_task(ROADS, ROADS_PROBLEM)
    outcome = solve(task, "S", options=SolverOptions(timeout=30))
    assert outcome.status is Status.SOLVED and not outcome.optimal
    assert outcome.cost == replay(task, outcome.plan)


SWITCH = """
(define (domain switch) (:requirements :strips :negative-preconditions :equality)
  (:predicates (on ?x) (lamp ?x) (broken ?x) (wire ?x ?y))
  (:action turn-on :parameters (?x) :precondition (and (lamp ?x) (not (on ?x)) (not (broken ?x)))
    :effect (on ?x))
  (:action repair :parameters (?x) :precondition (broken ?x) :effect (not (broken ?x)))
  (:action connect :parameters (?x ?y) :precondition (and (lamp ?x) (lamp ?y) (not (= ?x ?y)))
    :effect (wire ?x ?y))
  (:action turn-off :parameters (?x) :precondition (on ?x) :effect (not (on ?x))))
"""


def switch_task(goal: str, init: str = "(lamp a) (lamp b) (broken a) (on b)") -> Task:
    problem = f"(define (problem p) (:domain switch) (:objects a b) (:init {init}) (:goal {goal}))"
    return parse_task(SWITCH, problem)


@pytest.mark.parametrize("mode", ["O", "S"])
def test_negative_preconditions_must_be_made_true_first(mode: str) -> None:
    task = switch_task("(on a)")  # a is broken: repair, then turn on
    outcome = solve(task, mode, options=SolverOptions(timeout=30))
    assert outcome.status.has_plan
    assert [str(s) for s in outcome.plan] == ["(repair a)", "(turn-on a)"]
    replay(task, outcome.plan)


@pytest.mark.parametrize("mode", ["O", "S"])
def test_negative_goals(mode: str) -> None:
    task = switch_task("(and (not (on b)) (not (broken a)))")
    outcome = solve(task, mode, options=SolverOptions(timeout=30))
    assert sorted(str(s) for s in outcome.plan) == ["(repair a)", "(turn-off b)"]
    assert replay(task, outcome.plan) == 2


@pytest.mark.parametrize("mode", ["O", "S"])
def test_equality_constraints_exclude_instances(mode: str) -> None:
    task = switch_task("(and (wire a b) (wire b a))")
    outcome = solve(task, mode, options=SolverOptions(timeout=30))
    assert sorted(str(s) for s in outcome.plan) == ["(connect a b)", "(connect b a)"]
    self_loop = switch_task("(wire a a)")
    assert solve(self_loop, mode).status is Status.UNSOLVABLE


def test_an_unreachable_goal_atom_is_unsolvable_with_the_atom_named() -> None:
    outcome = solve(switch_task("(on a)", init="(lamp b) (broken a)"), "O")
    assert outcome.status is Status.UNSOLVABLE
    assert outcome.reason == ("goal atom (on a) is unreachable even when deletes are "
                              "ignored (delete relaxation)")


def test_a_negative_goal_nothing_can_delete_is_unsolvable() -> None:
    outcome = solve(switch_task("(not (lamp a))"), "S")
    assert outcome.status is Status.UNSOLVABLE
    assert "(not (lamp a))" in outcome.reason


def test_a_false_goal_on_a_static_predicate_is_unsolvable() -> None:
    domain = SWITCH.replace("(:action repair :parameters (?x) :precondition (broken ?x) "
                            ":effect (not (broken ?x)))", "")
    problem = "(define (problem p) (:domain switch) (:objects a) (:init (lamp a)) (:goal (broken a)))"
    outcome = solve(parse_task(domain, problem), "O")
    assert outcome.status is Status.UNSOLVABLE
    assert "(broken a)" in outcome.reason and "static" in outcome.reason


def seesaw() -> Task:
    """Each action makes one goal atom true and the other false: relaxed-reachable,
    no plan; 3 reachable states."""
    domain = """
    (define (domain seesaw) (:requirements :strips)
      (:predicates (left) (right))
      (:action l :parameters () :precondition () :effect (and (left) (not (right))))
      (:action r :parameters () :precondition () :effect (and (right) (not (left)))))"""
    problem = "(define (problem p) (:domain seesaw) (:init) (:goal (and (left) (right))))"
    return parse_task(domain, problem)


def test_no_plan_up_to_the_horizon_is_a_timeout_not_unsolvable() -> None:
    task = seesaw()
    for mode in "OS":  # without the state-space search, which proves it unsolvable (below)
        outcome = solve(task, mode, options=SolverOptions(max_horizon=5, state_limit=0))
        assert outcome.status is Status.TIMEOUT
        assert outcome.reason == "no plan up to horizon 5"
        assert outcome.stopped is Stop.HORIZON_CAP


def test_an_exhausted_state_space_proves_unsolvable() -> None:
    for mode in "OS":  # the state-space search visits all 3 reachable states
        outcome = solve(seesaw(), mode, options=SolverOptions(max_horizon=5))
        assert outcome.status is Status.UNSOLVABLE
        assert outcome.reason == ("no reachable state satisfies the goal (exhaustive search of "
                                  "all 3 states of the ground task)")


def test_the_goal_true_initially_needs_no_step() -> None:
    outcome = solve(switch_task("(on b)"), "O")
    assert outcome.status is Status.SOLVED_OPTIMALLY and outcome.plan == () and outcome.cost == 0


ZERO = """
(define (domain ferry) (:requirements :strips :typing :action-costs)
  (:types place car)
  (:predicates (at-ferry ?p - place) (at ?c - car ?p - place) (on ?c - car) (empty))
  (:functions (total-cost) - number)
  (:action sail :parameters (?a - place ?b - place) :precondition (at-ferry ?a)
    :effect (and (at-ferry ?b) (not (at-ferry ?a)) (increase (total-cost) 4)))
  (:action board :parameters (?c - car ?p - place)
    :precondition (and (at ?c ?p) (at-ferry ?p) (empty))
    :effect (and (on ?c) (not (at ?c ?p)) (not (empty))))
  (:action debark :parameters (?c - car ?p - place) :precondition (and (on ?c) (at-ferry ?p))
    :effect (and (at ?c ?p) (empty) (not (on ?c)))))
"""
ZERO_PROBLEM = """
(define (problem p) (:domain ferry) (:objects x y - place c1 c2 - car)
  (:init (at-ferry x) (at c1 x) (at c2 x) (empty) (= (total-cost) 0))
  (:goal (and (at c1 y) (at c2 y))) (:metric minimize (total-cost)))
"""


def test_zero_cost_actions_get_a_global_proof_from_the_relaxation() -> None:
    task = parse_task(ZERO, ZERO_PROBLEM)
    # Without the state-space search (which settles this task first, see below).
    outcome = solve(task, "O", options=SolverOptions(timeout=60, state_limit=0))
    # sail, (back), sail again: two cars, one place on the ferry: 3 sails = 12.
    assert outcome.cost == replay(task, outcome.plan) == 12
    assert outcome.status is Status.SOLVED_OPTIMALLY, outcome.proof
    assert "zero-cost" in outcome.proof


def test_the_state_space_search_proves_zero_cost_tasks_too() -> None:
    task = parse_task(ZERO, ZERO_PROBLEM)
    outcome = solve(task, "O", options=SolverOptions(timeout=60))
    assert outcome.cost == replay(task, outcome.plan) == 12
    assert outcome.status is Status.SOLVED_OPTIMALLY
    assert outcome.proof == ("optimal: cost 12 is the minimum found by an exhaustive A* search "
                             "of the ground task's state space (15 states, admissible "
                             "bound: the larger of goal count and LM-cut's landmarks)")
    assert outcome.stats.searched_states == 15


def test_pins_restrict_the_plan() -> None:
    task = parse_task(ROADS, ROADS_PROBLEM)
    pins = {"drive": frozenset({frozenset({("?b", "d")})})}  # only drives into d
    outcome = solve(task, "O", pins=pins)
    assert [str(s) for s in outcome.plan] == ["(drive a d)"] and outcome.cost == 10
    assert solve(task, "O", pins={"drive": frozenset()}).status is Status.UNSOLVABLE


def test_events_stats_and_determinism() -> None:
    task = parse_task(ROADS, ROADS_PROBLEM)
    events: list[SolverEvent] = []
    first = solve(task, "O", on_event=events.append)
    # The state-space search settles this small task: clingo grounds, solves no horizon.
    assert {e.kind for e in events} == {"state-search", "plan"}
    assert [e.cost for e in events if e.kind == "plan"][-1] == 6
    assert first.stats.horizon >= 3 and first.stats.shots == 0
    assert first.stats.searched_states > 0
    assert first.stats.ground_rules > 0 and first.stats.ground_atoms > 0
    assert first.stats.ground_seconds > 0
    again = solve(task, "O")
    assert again.plan == first.plan
    clingo_events: list[SolverEvent] = []
    by_clingo = solve(task, "O", options=SolverOptions(state_limit=0),
                      on_event=clingo_events.append)
    assert {e.kind for e in clingo_events} >= {"horizon", "plan"}
    assert by_clingo.cost == 6 and by_clingo.stats.shots >= 1
    assert by_clingo.stats.searched_states == 0 and by_clingo.stats.ground_rules > 0


def test_a_bad_mode_letter_is_an_option_error() -> None:
    with pytest.raises(OptionError, match="'X'"):
        solve(parse_task(ROADS, ROADS_PROBLEM), "X")


def bench_task(name: str) -> Task:
    domain, instance = name.split("/")
    if not (BENCH / domain).is_dir():
        pytest.skip("shared benchmarks absent")
    return load_task(BENCH / domain / "domain.pddl", BENCH / domain / f"{instance}.pddl")


def test_the_timeout_is_honoured() -> None:
    task = bench_task("logistics/instance-17")  # far beyond a second for mode O
    started = time.monotonic()
    outcome = solve(task, "O", options=SolverOptions(timeout=1.0))
    assert time.monotonic() - started < 2.5
    assert outcome.status in (Status.TIMEOUT, Status.SOLVED)
    assert not outcome.optimal
    if outcome.status is Status.SOLVED:
        assert replay(task, outcome.plan) == outcome.cost
        assert "time limit" in outcome.proof
    assert outcome.stopped is Stop.TIME_LIMIT


@pytest.mark.parametrize("name,optimum", [("elevators/instance-2", 26),
                                          pytest.param("elevators/instance-1", 42,
                                                       marks=pytest.mark.slow)])
def test_zero_cost_elevators_reach_the_reference_optimum(name: str, optimum: int) -> None:
    task = bench_task(name)
    # instance-1: 84 000 states for the state-space search; clingo alone needed 25-110 s.
    outcome = solve(task, "O", options=SolverOptions(timeout=300))
    assert outcome.cost == replay(task, outcome.plan) == optimum
    assert outcome.status is Status.SOLVED_OPTIMALLY, outcome.proof
