"""Tests of the independent plan validator (hand-built tasks, no parser needed)."""

from __future__ import annotations

import pytest

from tests.task_builder import atom, make_task, schema, step
from vbp_asp.task.model import (
    CostTerm,
    Task,
)
from vbp_asp.task.validate import simulate, validate_plan

# -- the task under test --------------------------------------------------------

TYPES = {"thing": ("object",), "container": ("thing",), "hand": ("object",), "arm": ("object",)}

ACTIONS = (
    schema("grab", "?o - thing ?h - hand|arm", pre=["(free ?h)", "(on_table ?o)"],
           add=["(holding ?h ?o)"], delete=["(free ?h)", "(on_table ?o)"],
           cost=CostTerm(function=atom("(effort ?o)"))),
    schema("put_in", "?o - thing ?c - container ?h - hand|arm",
           pre=["(holding ?h ?o)", "(open ?c)", "(not (full ?c))"],
           add=["(inside ?o ?c)", "(free ?h)"], delete=["(holding ?h ?o)"], eq=["?o != ?c"],
           cost=CostTerm(constant=3)),
    schema("shut", "?c - container", pre=["(open ?c)"], add=["(closed ?c)"],
           delete=["(open ?c)"], cost=CostTerm(constant=1)),
    schema("refresh", "?c - container", pre=["(closed ?c)"], add=["(closed ?c)"],
           delete=["(closed ?c)"], cost=CostTerm(constant=0)),
)

OBJECTS = "cup - thing box jar - container left - hand crane - arm"
INIT = ["(free left)", "(on_table cup)", "(on_table box)", "(open box)", "(open jar)", "(full jar)"]
GOAL = ["(inside cup box)", "(closed box)", "(not (holding left cup))"]


@pytest.fixture()
def task() -> Task:
    return make_task(ACTIONS, OBJECTS, INIT, GOAL, types=TYPES, metric=True,
                     values={atom("(effort cup)"): 5})


GOOD = [step("(grab cup left)"), step("(put_in cup box left)"), step("(shut box)")]


def test_valid_plan_with_general_cost(task: Task) -> None:
    report = validate_plan(task, GOOD)
    assert report.valid
    assert report.cost == 5 + 3 + 1
    assert report.message == "plan valid: 3 steps, cost 9"
    assert report.step is None


def test_unit_cost_without_metric() -> None:
    unit = make_task(ACTIONS, OBJECTS, INIT, GOAL, types=TYPES)
    assert validate_plan(unit, GOOD).cost == 3


def test_either_type_accepts_an_arm() -> None:
    task = make_task(ACTIONS, OBJECTS, ["(free crane)", "(on_table cup)", "(open box)"],
                     ["(inside cup box)"], types=TYPES)
    assert validate_plan(task, [step("(grab cup crane)"), step("(put_in cup box crane)")]).valid


def test_add_wins_over_delete(task: Task) -> None:
    plan = [*GOOD, step("(refresh box)")]
    report = validate_plan(task, plan)
    assert report.valid and report.cost == 9


def test_simulate_returns_every_state(task: Task) -> None:
    states = simulate(task, GOOD)
    assert len(states) == 4
    assert states[0] == task.init
    assert atom("(holding left cup)") in states[1]
    assert atom("(holding left cup)") not in states[2]
    assert atom("(closed box)") in states[3] and atom("(open box)") not in states[3]


def test_simulate_raises_at_a_bad_step(task: Task) -> None:
    with pytest.raises(ValueError, match=r"^step 1 \(shut cup\): object 'cup' is not of type"):
        simulate(task, [step("(shut cup)")])


@pytest.mark.parametrize(
    ("plan", "index", "message"),
    [
        (["(grab cup left)", "(fly cup)"], 2, "step 2 (fly cup): unknown action 'fly'"),
        (["(grab cup)"], 1,
         "step 1 (grab cup): wrong number of arguments: 'grab' takes 2, got 1"),
        (["(grab mug left)"], 1, "step 1 (grab mug left): unknown object 'mug'"),
        (["(grab cup box)"], 1,
         "step 1 (grab cup box): object 'box' is not of type (either hand arm) (parameter ?h)"),
        (["(shut cup)"], 1,
         "step 1 (shut cup): object 'cup' is not of type container (parameter ?c)"),
        (["(grab cup crane)"], 1, "step 1 (grab cup crane): precondition (free crane) is false"),
        (["(grab cup left)", "(put_in cup jar left)"], 2,
         "step 2 (put_in cup jar left): negative precondition (not (full jar)) is violated: "
         "(full jar) is true"),
        (["(grab box left)", "(put_in box box left)"], 2,
         "step 2 (put_in box box left): equality (not (= ?o ?c)) is violated"),
        (["(grab cup left)", "(shut box)", "(put_in cup box left)"], 3,
         "step 3 (put_in cup box left): precondition (open box) is false"),
    ],
)
def test_broken_plans_name_the_failing_step(task: Task, plan, index: int, message: str) -> None:
    report = validate_plan(task, [step(s) for s in plan])
    assert not report.valid
    assert report.step == index
    assert report.message == message


def test_cost_counts_the_steps_applied_before_the_failure(task: Task) -> None:
    report = validate_plan(task, [step("(grab cup left)"), step("(fly)")])
    assert report.cost == 5


@pytest.mark.parametrize(
    ("plan", "message"),
    [
        (GOOD[:2], "goal literal (closed box) is not satisfied after 2 steps"),
        (GOOD[:1], "goal literal (inside cup box) is not satisfied after 1 steps"),
    ],
)
def test_unmet_goal(task: Task, plan, message: str) -> None:
    report = validate_plan(task, plan)
    assert (report.valid, report.step, report.message) == (False, None, message)


def test_negative_goal_checked() -> None:
    task = make_task(ACTIONS, OBJECTS, INIT, ["(not (holding left cup))", "(not (free left))"],
                     types=TYPES)
    report = validate_plan(task, [step("(grab cup left)")])
    assert report.message == "goal literal (not (holding left cup)) is not satisfied after 1 steps"
    assert validate_plan(task, [step("(grab cup left)"), step("(put_in cup box left)")]).message == (
        "goal literal (not (free left)) is not satisfied after 2 steps"
    )


def test_positive_equality_and_constants_in_schemas() -> None:
    same = schema("mark", "?a ?b - thing", pre=["(on_table ?a)"], add=["(marked ?b home)"],
                  eq=["?a == ?b"])
    task = make_task([same], "cup plate - thing home - object", ["(on_table cup)"],
                     ["(marked cup home)"], types=TYPES)
    assert validate_plan(task, [step("(mark cup cup)")]).valid
    assert validate_plan(task, [step("(mark cup plate)")]).message == (
        "step 1 (mark cup plate): equality (= ?a ?b) is violated"
    )
