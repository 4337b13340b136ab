"""The unified-planning engine (:mod:`vbp_asp.up`): found by name, plans UP problems
(read from PDDL or built in Python), each plan checked by UP's own validator, the
statuses, the parameters, and what it refuses."""

from __future__ import annotations

import io
import re
import warnings
from fractions import Fraction
from pathlib import Path

import pytest

pytest.importorskip("unified_planning", reason="the UP engine needs unified-planning "
                    "(pip install '.[up]')")

import unified_planning.shortcuts as ups  # noqa: E402
from unified_planning.engines import OptimalityGuarantee  # noqa: E402
from unified_planning.engines import PlanGenerationResultStatus as UpStatus  # noqa: E402
from unified_planning.engines import ValidationResultStatus  # noqa: E402
from unified_planning.environment import Environment, get_environment  # noqa: E402
from unified_planning.exceptions import (  # noqa: E402
    UPNoSuitableEngineAvailableException,
    UPUsageError,
)
from unified_planning.io import PDDLReader  # noqa: E402

import vbp_asp.up  # noqa: E402  (registers "vbp-asp")
from tests.task_builder import BENCHMARKS  # noqa: E402
from vbp_asp.bench.suites import ipc_instances  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
KITCHEN = ROOT / "domains" / "kitchen"
BENCH = Path(BENCHMARKS)
needs_bench = pytest.mark.skipif(not (BENCH / "reference.csv").is_file(),
                                 reason="shared benchmarks absent")
REGRESSION = ipc_instances(BENCH, ["regression"]) if (BENCH / "reference.csv").is_file() else []


@pytest.fixture(autouse=True)
def quiet_up(monkeypatch: pytest.MonkeyPatch) -> None:
    """No credits on stdout; UP's validator warns that it "cannot establish" it
    handles real-valued cost functions (it does)."""
    monkeypatch.setattr(get_environment(), "credits_stream", None)
    warnings.filterwarnings("ignore", message="We cannot establish whether sequential_plan")


def solve(problem, params=None, timeout=None, **kwargs):
    with ups.OneshotPlanner(name="vbp-asp", params=params or {}) as planner:
        return planner.solve(problem, timeout=timeout, **kwargs)


def assert_valid(problem, result) -> None:
    assert result.plan is not None, result.log_messages
    with ups.PlanValidator(name="sequential_plan_validator") as validator:
        assert validator.validate(problem, result.plan).status is ValidationResultStatus.VALID


# -- found by name --------------------------------------------------------------------


def test_the_import_registers_the_engine_once() -> None:
    factory = get_environment().factory
    assert "vbp-asp" in factory.engines and factory.engine("vbp-asp") is vbp_asp.up.VbpAspEngine
    vbp_asp.up.register()
    assert factory.preference_list.count("vbp-asp") == 1


def test_a_up_ini_file_registers_it_too(tmp_path: Path) -> None:
    """UP 1.3.0 has no entry points: its configuration file is the import-free way."""
    config = tmp_path / "up.ini"
    config.write_text("[engine vbp-asp]\nmodule_name: vbp_asp.up\nclass_name: VbpAspEngine\n")
    environment = Environment()
    assert "vbp-asp" not in environment.factory.engines
    environment.factory.configure_from_file(str(config))
    assert environment.factory.engine("vbp-asp") is vbp_asp.up.VbpAspEngine


# -- IPC instances read with UP's PDDL reader -----------------------------------------

#: The IPC 2000 4-operator typed blocksworld and its instance 1 (optimum 6), inline
#: so that CI, which has no shared benchmarks, plans one IPC task through UP.
BLOCKS = """(define (domain BLOCKS) (:requirements :strips :typing) (:types block)
  (:predicates (on ?x - block ?y - block) (ontable ?x - block) (clear ?x - block)
               (handempty) (holding ?x - block))
  (:action pick-up :parameters (?x - block)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down :parameters (?x - block) :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack :parameters (?x - block ?y - block)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack :parameters (?x - block ?y - block)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty)) (not (on ?x ?y)))))
"""
BLOCKS_1 = """(define (problem BLOCKS-4-0) (:domain BLOCKS) (:objects D B A C - block)
  (:INIT (CLEAR C) (CLEAR A) (CLEAR B) (CLEAR D) (ONTABLE C) (ONTABLE A) (ONTABLE B)
         (ONTABLE D) (HANDEMPTY))
  (:goal (AND (ON D C) (ON C B) (ON B A))))
"""


@pytest.mark.parametrize("modes", [None, "S", "O"])
def test_an_inline_ipc_instance(modes: str | None) -> None:
    problem = PDDLReader().parse_problem_string(BLOCKS, BLOCKS_1)
    result = solve(problem, None if modes is None else {"modes": modes})
    assert_valid(problem, result)
    if modes == "O":
        assert result.status is UpStatus.SOLVED_OPTIMALLY and result.metrics["cost"] == "6"
    else:
        assert result.status in (UpStatus.SOLVED_SATISFICING, UpStatus.SOLVED_OPTIMALLY)
    assert {step.action.name for step in result.plan.actions} <= {
        "pick-up", "put-down", "stack", "unstack"}


@needs_bench
@pytest.mark.parametrize("instance", REGRESSION or [None], ids=lambda i: getattr(i, "key", ""))
def test_every_ipc_regression_instance_is_solved_optimally(instance) -> None:
    problem = PDDLReader().parse_problem(instance.domain, instance.problem)
    result = solve(problem, {"modes": "O", "timeout": 60})
    assert_valid(problem, result)
    if instance.reference_opt is not None:
        assert result.status is UpStatus.SOLVED_OPTIMALLY, result.log_messages
        assert int(result.metrics["cost"]) == instance.reference_opt


# -- a problem built with UP's Python API ---------------------------------------------


def corridor(*, locked_goal: bool = False) -> ups.Problem:
    """A robot goes from r0 to r3: through Hall-2, which it has to unlock first
    (each step costs 1: 4), or around through r4 and r5 (moves cost the static
    ``dist``: 1 + 3 + 1). Hierarchical types, negative preconditions, equality, a
    constant and a static-fluent cost, and names UP's PDDL writer has to mangle
    (capitals, hyphens). ``locked_goal``: the goal also asks for the hall visited
    and still locked, and nothing locks it again (no plan)."""
    room = ups.UserType("Room")
    hall = ups.UserType("Hall", room)
    at = ups.Fluent("Robot-At", ups.BoolType(), r=room)
    locked = ups.Fluent("locked", ups.BoolType(), r=room)
    adjacent = ups.Fluent("adjacent", ups.BoolType(), a=room, b=room)
    visited_hall = ups.Fluent("visited-hall", ups.BoolType())
    dist = ups.Fluent("dist", ups.IntType(), a=room, b=room)
    move = ups.InstantaneousAction("Move-To", a=room, b=room)
    a, b = move.parameters
    move.add_precondition(at(a))
    move.add_precondition(adjacent(a, b))
    move.add_precondition(ups.Not(ups.Equals(a, b)))
    move.add_precondition(ups.Not(locked(b)))
    move.add_effect(at(a), False)
    move.add_effect(at(b), True)
    enter = ups.InstantaneousAction("enter_hall", a=room, h=hall)
    a2, h = enter.parameters
    enter.add_precondition(at(a2))
    enter.add_precondition(adjacent(a2, h))
    enter.add_precondition(ups.Not(locked(h)))
    enter.add_effect(at(a2), False)
    enter.add_effect(at(h), True)
    enter.add_effect(visited_hall, True)
    unlock = ups.InstantaneousAction("Unlock", a=room, h=hall)
    a3, h3 = unlock.parameters
    unlock.add_precondition(at(a3))
    unlock.add_precondition(adjacent(a3, h3))
    unlock.add_precondition(locked(h3))
    unlock.add_effect(locked(h3), False)
    problem = ups.Problem("corridor")
    for fluent in (at, locked, adjacent, visited_hall):
        problem.add_fluent(fluent, default_initial_value=False)
    problem.add_fluent(dist, default_initial_value=1)
    for action in (move, enter, unlock):
        problem.add_action(action)
    rooms = {name: ups.Object(name, hall if name == "Hall-2" else room)
             for name in ("r0", "R1", "Hall-2", "r3", "r4", "r5")}
    problem.add_objects(rooms.values())
    for x, y in [("r0", "R1"), ("R1", "Hall-2"), ("Hall-2", "r3"), ("r0", "r4"), ("r4", "r5"),
                 ("r5", "r3")]:
        problem.set_initial_value(adjacent(rooms[x], rooms[y]), True)
        problem.set_initial_value(adjacent(rooms[y], rooms[x]), True)
    problem.set_initial_value(dist(rooms["r4"], rooms["r5"]), 3)
    problem.set_initial_value(at(rooms["r0"]), True)
    problem.set_initial_value(locked(rooms["Hall-2"]), True)
    problem.add_goal(at(rooms["r3"]))
    if locked_goal:
        problem.add_goal(visited_hall)
        problem.add_goal(locked(rooms["Hall-2"]))
    problem.add_quality_metric(ups.MinimizeActionCosts(
        {move: dist(a, b), enter: ups.Int(1), unlock: ups.Int(1)}))
    return problem


def test_a_problem_built_in_python_is_solved_and_mapped_back() -> None:
    problem = corridor()
    assert vbp_asp.up.VbpAspEngine.supports(problem.kind)
    fast = solve(problem)
    assert fast.status in (UpStatus.SOLVED_OPTIMALLY, UpStatus.SOLVED_SATISFICING)
    assert_valid(problem, fast)
    result = solve(problem, {"modes": "O"})
    assert result.status is UpStatus.SOLVED_OPTIMALLY and result.metrics["cost"] == "4"
    assert_valid(problem, result)
    steps = [str(step) for step in result.plan.actions]
    assert steps[:2] == ["Move-To(r0, R1)", "Unlock(R1, Hall-2)"] and len(steps) == 4
    assert all(step.action in problem.actions for step in result.plan.actions)


def test_asking_for_optimality_runs_mode_o(monkeypatch: pytest.MonkeyPatch) -> None:
    factory = get_environment().factory
    monkeypatch.setattr(factory, "preference_list", ["vbp-asp"])
    problem = corridor()
    with ups.OneshotPlanner(problem_kind=problem.kind,
                            optimality_guarantee=OptimalityGuarantee.SOLVED_OPTIMALLY) as planner:
        assert planner.name == "vbp-asp"
        result = planner.solve(problem)
    assert result.status is UpStatus.SOLVED_OPTIMALLY and result.metrics["cost"] == "4"


def test_an_unsolvable_problem_is_proven_so() -> None:
    problem = corridor(locked_goal=True)
    result = solve(problem, {"modes": "O"})
    assert result.status is UpStatus.UNSOLVABLE_PROVEN and result.plan is None
    assert any("unsolvable" in m.message for m in result.log_messages)


@pytest.mark.parametrize("metric, cost", [(None, "3"), ("length", "3"), (Fraction(3), "8"),
                                          (Fraction(5, 2), None)])
def test_other_metrics_and_real_costs(metric, cost: str | None) -> None:
    """No metric or the plan length: fewest steps; a real cost of Move-To (UP's
    PDDL reader makes every PDDL number real): whole is fine, 2.5 unsupported."""
    problem = corridor()
    problem.clear_quality_metrics()
    if metric == "length":
        problem.add_quality_metric(ups.MinimizeSequentialPlanLength())
    elif metric is not None:
        problem.add_quality_metric(ups.MinimizeActionCosts(
            {problem.action("Move-To"): ups.Real(metric), problem.action("enter_hall"): 1,
             problem.action("Unlock"): 1}))
    result = solve(problem, {"modes": "O"})
    if cost is None:
        assert result.status is UpStatus.UNSUPPORTED_PROBLEM
        assert "must be a non-negative integer, got '2.5'" in result.log_messages[-1].message
    else:
        assert result.status is UpStatus.SOLVED_OPTIMALLY and result.metrics["cost"] == cost
        assert_valid(problem, result)


def briefcase_problem() -> ups.Problem:
    """A briefcase whose contents move with it (a forall/when effect); the goal is a
    universal condition."""
    obj, loc = ups.UserType("Obj"), ups.UserType("Loc")
    at = ups.Fluent("at", ups.BoolType(), o=obj, l=loc)
    inside = ups.Fluent("inside", ups.BoolType(), o=obj)
    case = ups.Fluent("case", ups.BoolType(), l=loc)
    move = ups.InstantaneousAction("move", src=loc, dst=loc)
    src, dst = move.parameters
    move.add_precondition(case(src))
    move.add_effect(case(src), False)
    move.add_effect(case(dst), True)
    o = ups.Variable("o", obj)
    move.add_effect(at(o, dst), True, inside(o), forall=[o])
    move.add_effect(at(o, src), False, inside(o), forall=[o])
    put_in = ups.InstantaneousAction("put_in", o=obj, l=loc)
    item, place = put_in.parameters
    put_in.add_precondition(ups.Or(at(item, place), inside(item)))
    put_in.add_precondition(case(place))
    put_in.add_effect(inside(item), True)
    problem = ups.Problem("briefcase")
    for fluent in (at, inside, case):
        problem.add_fluent(fluent, default_initial_value=False)
    problem.add_actions([move, put_in])
    home, office = ups.Object("home", loc), ups.Object("office", loc)
    problem.add_objects([home, office, *(ups.Object(n, obj) for n in ("pen", "book"))])
    for name in ("pen", "book"):
        problem.set_initial_value(at(problem.object(name), home), True)
    problem.set_initial_value(case(home), True)
    x = ups.Variable("x", obj)
    problem.add_goal(ups.Forall(at(x, office), x))
    return problem


def test_conditional_effects_and_quantified_conditions() -> None:
    problem = briefcase_problem()
    assert vbp_asp.up.VbpAspEngine.supports(problem.kind)
    result = solve(problem, {"modes": "O"})
    assert result.status is UpStatus.SOLVED_OPTIMALLY
    assert len(result.plan.actions) == 3  # two put_in, one move
    with ups.PlanValidator(problem_kind=problem.kind) as validator:
        assert validator.validate(problem, result.plan).status is ValidationResultStatus.VALID


# -- what it refuses ------------------------------------------------------------------


def numeric_problem() -> ups.Problem:
    """A battery that runs down: a numeric fluent with a decrease effect."""
    battery = ups.Fluent("battery", ups.IntType(0, 10))
    done = ups.Fluent("done", ups.BoolType())
    work = ups.InstantaneousAction("work")
    work.add_precondition(ups.GE(battery, 1))
    work.add_decrease_effect(battery, 1)
    work.add_effect(done, True)
    problem = ups.Problem("numeric")
    problem.add_fluent(battery, default_initial_value=3)
    problem.add_fluent(done, default_initial_value=False)
    problem.add_action(work)
    problem.add_goal(done)
    return problem


def test_a_numeric_problem_is_not_supported(monkeypatch: pytest.MonkeyPatch) -> None:
    problem = numeric_problem()
    assert not vbp_asp.up.VbpAspEngine.supports(problem.kind)
    monkeypatch.setattr(get_environment().factory, "preference_list", ["vbp-asp"])
    with pytest.raises(UPNoSuitableEngineAvailableException):
        ups.OneshotPlanner(problem_kind=problem.kind)
    with pytest.warns(UserWarning, match="cannot establish whether vbp-asp"):
        result = solve(problem)
    assert result.status is UpStatus.UNSUPPORTED_PROBLEM and result.plan is None
    assert "DECREASE_EFFECTS, INT_FLUENTS" in result.log_messages[-1].message
    with ups.OneshotPlanner(name="vbp-asp") as planner:  # vbp-asp's own parser refuses it too
        planner.skip_checks = True
        result = planner.solve(problem)
    assert result.status is UpStatus.UNSUPPORTED_PROBLEM
    assert "unsupported PDDL feature" in result.log_messages[-1].message


def test_a_durative_action_is_not_supported() -> None:
    problem = ups.Problem("temporal")
    done = ups.Fluent("done")
    problem.add_fluent(done, default_initial_value=False)
    work = ups.DurativeAction("work")
    work.set_fixed_duration(3)
    work.add_effect(ups.EndTiming(), done, True)
    problem.add_action(work)
    problem.add_goal(done)
    assert not vbp_asp.up.VbpAspEngine.supports(problem.kind)
    with pytest.warns(UserWarning):
        assert solve(problem).status is UpStatus.UNSUPPORTED_PROBLEM


def test_a_cost_outside_the_fragment_is_unsupported() -> None:
    """A summed cost passes UP's kind check; vbp-asp's PDDL fragment refuses it."""
    problem = corridor()
    (metric,) = problem.quality_metrics
    move = problem.action("Move-To")
    a, b = move.parameters
    problem.clear_quality_metrics()
    problem.add_quality_metric(ups.MinimizeActionCosts(
        {move: ups.Plus(problem.fluent("dist")(a, b), 1),
         problem.action("enter_hall"): ups.Int(1), problem.action("Unlock"): ups.Int(1)}))
    result = solve(problem)
    assert result.status is UpStatus.UNSUPPORTED_PROBLEM
    assert "numeric expressions" in result.log_messages[-1].message


# -- parameters -----------------------------------------------------------------------


@pytest.mark.parametrize("params, message", [
    ({"view": "auto"}, "unknown parameter"),
    ({"modes": "X"}, "modes must be letters S or O"),
    ({"timeout": "soon"}, "timeout must be a number"),
    ({"timeout": 0}, "timeout must be positive"),
    ({"views": "/no/such/views.yaml"}, "does not exist"),
    ({"chain": "loose"}, "chain must be one of"),
    ({"clingo_args": "--no-such-option"}, "clingo refuses"),
])
def test_bad_parameters_are_refused_at_once(params: dict, message: str) -> None:
    with pytest.raises(UPUsageError, match=message):
        ups.OneshotPlanner(name="vbp-asp", params=params)


def test_modes_that_do_not_fit_the_views_are_a_usage_error() -> None:
    with pytest.raises(UPUsageError, match="has 2 letters but there are 1 views"):
        solve(corridor(), {"modes": "OS"})


def kitchen(goal: str | None = None) -> ups.Problem:
    """The kitchen scene (its goal: goal 4 of the catalog, or ``goal``) read by UP.
    Two UP quirks: its reader takes ``(:types a_thing a_hand ... - a_thing)`` for a
    type declared its own subtype, and it refuses the action ``open`` beside the
    predicate ``open`` unless names may repeat (``error_used_name``)."""
    domain = re.sub(r"\(:types\s+a_thing\s", "(:types a_thing - object\n",
                    (KITCHEN / "domain.pddl").read_text(), count=1)
    scene = (KITCHEN / "scene.pddl").read_text()
    if goal is not None:
        scene = scene[:scene.index("(:goal")] + f"(:goal {goal}))\n"
    return PDDLReader().parse_problem_string(domain, scene)


@pytest.fixture
def repeated_names(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(get_environment(), "error_used_name", False)
    warnings.filterwarnings("ignore", message="Name .* already defined")


@pytest.mark.usefixtures("repeated_names")
@pytest.mark.parametrize("params, views", [
    ({"views": str(ROOT / "views" / "kitchen.yaml"), "modes": "OSO"}, "3"),
    ({"views": "auto"}, "3"),
    ({"views": "auto", "modes": "O"}, "3"),
])
def test_kitchen_with_views(params: dict, views: str) -> None:
    problem = kitchen()
    stream = io.StringIO()
    result = solve(problem, params, timeout=30, output_stream=stream)
    assert_valid(problem, result)
    assert result.metrics["views"] == views and result.metrics["cost"] == "8"
    assert stream.getvalue().count("view ") >= 3
    if params.get("modes") == "O":
        assert result.status is UpStatus.SOLVED_OPTIMALLY
    names = {step.action.name for step in result.plan.actions}
    assert {"put_in", "use_toaster"} <= names


@pytest.mark.usefixtures("repeated_names")
def test_kitchen_unsolvable_goal_is_proven_in_view_one() -> None:
    result = solve(kitchen("(and (hot cola) (cold cola) (inside cola glass))"),
                   {"views": str(ROOT / "views" / "kitchen.yaml"), "modes": "OSO"}, timeout=30)
    assert result.status is UpStatus.UNSOLVABLE_PROVEN
    assert any("view 1" in m.message for m in result.log_messages)


@pytest.mark.usefixtures("repeated_names")
@pytest.mark.parametrize("where", ["param", "solve"])
def test_a_tiny_timeout_is_a_timeout(where: str) -> None:
    """Goals 5, 3 and 2 at once in one O view: no plan within a hundredth of a
    second (grounding cannot be interrupted: the call takes about a second)."""
    problem = kitchen("(and (hot white_bread) (hard white_bread) (brown white_bread) "
                      "(salty white_bread) (inside white_bread plate) (inside plate tray) "
                      "(mint water) (cold water) (inside water glass) (inside glass tray) "
                      "(hot milk) (inside milk mug) (inside mug tray))")
    params = {"modes": "O", **({"timeout": 0.01} if where == "param" else {})}
    result = solve(problem, params, timeout=0.01 if where == "solve" else None)
    assert result.status is UpStatus.TIMEOUT and result.plan is None
    assert any("time limit" in m.message for m in result.log_messages)
