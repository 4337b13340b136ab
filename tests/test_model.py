"""The model's semantics, defined once: equality, literals, grounding a schema into an
operator (applicable / apply), the goal and plan cost (tiny hand-built tasks)."""

from __future__ import annotations

import pytest

from tests.task_builder import atom, lit, make_task, schema, step, steps
from vbp_asp.task.model import CostTerm, Equality, Literal

TYPES = {"thing": ("object",), "place": ("object",)}

MOVE = schema("move", "?t - thing ?a ?b - place", pre=["(at ?t ?a)", "(not (blocked ?b))"],
              add=["(at ?t ?b)", "(visited ?b)"], delete=["(at ?t ?a)"], eq=["?a != ?b"],
              cost=CostTerm(function=atom("(distance ?a ?b)")))
TOUCH = schema("touch", "?t - thing ?a - place", pre=["(at ?t ?a)"], add=["(at ?t ?a)"],
               delete=["(at ?t ?a)"], cost=CostTerm(constant=2))
STAY = schema("stay", "?a ?b - place", eq=["?a == ?b", "?a != home"])


def task(metric: bool = False, goal=("(at cup shelf)", "(not (at cup home))")):
    return make_task([MOVE, TOUCH, STAY], "cup - thing home shelf wall - place",
                     ["(at cup home)", "(blocked wall)"], list(goal), types=TYPES,
                     metric=metric, values={atom("(distance home shelf)"): 4})


# -- equality and literals ------------------------------------------------------------


def test_equality_holds_on_the_bound_values_and_on_constants() -> None:
    binding = {"?a": "home", "?b": "home", "?c": "shelf"}
    assert Equality("?a", "?b").holds(binding)
    assert not Equality("?a", "?c").holds(binding)
    assert Equality("?a", "?c", positive=False).holds(binding)
    assert not Equality("?a", "?b", positive=False).holds(binding)
    assert Equality("?a", "home").holds(binding) and not Equality("?c", "home").holds(binding)
    assert Equality("home", "home").holds({})


def test_literal_holds_and_substitutes() -> None:
    state = {atom("(at cup home)")}
    assert lit("(at cup home)").holds(state) and not lit("(not (at cup home))").holds(state)
    assert lit("(not (at cup shelf))").holds(state) and not lit("(at cup shelf)").holds(state)
    assert lit("(not (at ?t ?a))").substitute({"?t": "cup", "?a": "home"}) == Literal(
        atom("(at cup home)"), False)


# -- operators ------------------------------------------------------------------------


def test_bind_grounds_preconditions_and_effects_in_schema_order() -> None:
    operator = MOVE.bind(("cup", "home", "shelf"))
    assert operator.schema is MOVE and operator.args == ("cup", "home", "shelf")
    assert dict(operator.binding) == {"?t": "cup", "?a": "home", "?b": "shelf"}
    assert operator.preconditions == (lit("(at cup home)"), lit("(not (blocked shelf))"))
    assert operator.add_effects == (atom("(at cup shelf)"), atom("(visited shelf)"))
    assert operator.del_effects == (atom("(at cup home)"),)
    assert str(operator) == "(move cup home shelf)"


def test_operators_are_equal_by_schema_and_arguments() -> None:
    assert MOVE.bind(("cup", "home", "shelf")) == MOVE.bind(("cup", "home", "shelf"))
    assert MOVE.bind(("cup", "home", "shelf")) != MOVE.bind(("cup", "home", "wall"))
    assert len({MOVE.bind(("cup", "home", "shelf")), MOVE.bind(("cup", "home", "shelf"))}) == 1


def test_unmet_names_the_equality_first_then_the_first_false_precondition() -> None:
    state = {atom("(at cup home)"), atom("(blocked wall)")}
    # both the equality and (at cup shelf) fail: the equality is named
    assert MOVE.bind(("cup", "shelf", "shelf")).unmet(state) == Equality("?a", "?b", False)
    # both preconditions fail: the first in schema order is named
    assert MOVE.bind(("cup", "shelf", "wall")).unmet(state) == lit("(at cup shelf)")
    assert MOVE.bind(("cup", "home", "wall")).unmet(state) == lit("(not (blocked wall))")
    assert MOVE.bind(("cup", "home", "shelf")).unmet(state) is None
    assert STAY.bind(("home", "home")).unmet(set()) == Equality("?a", "home", False)


def test_applicable_is_exactly_nothing_unmet() -> None:
    state = {atom("(at cup home)"), atom("(blocked wall)")}
    assert MOVE.bind(("cup", "home", "shelf")).applicable(state)
    assert not MOVE.bind(("cup", "home", "wall")).applicable(state)
    assert not MOVE.bind(("cup", "home", "home")).applicable(state)
    assert STAY.bind(("shelf", "shelf")).applicable(set())
    assert not STAY.bind(("shelf", "wall")).applicable(set())


def test_apply_deletes_then_adds_and_leaves_the_rest() -> None:
    state = {atom("(at cup home)"), atom("(blocked wall)")}
    MOVE.bind(("cup", "home", "shelf")).apply(state)
    assert state == {atom("(at cup shelf)"), atom("(visited shelf)"), atom("(blocked wall)")}


def test_an_atom_both_deleted_and_added_holds_after_apply() -> None:
    state = {atom("(at cup shelf)")}
    TOUCH.bind(("cup", "shelf")).apply(state)
    assert state == {atom("(at cup shelf)")}


# -- the task: schemas, goal, plan cost ---------------------------------------------------


def test_action_finds_a_schema_by_name() -> None:
    assert task().action("touch") is TOUCH
    with pytest.raises(KeyError):
        task().action("fly")


def test_unmet_goal_is_the_first_goal_literal_that_fails() -> None:
    t = task()
    assert t.unmet_goal(t.init) == lit("(at cup shelf)")
    assert t.unmet_goal({atom("(at cup shelf)"), atom("(at cup home)")}) == lit(
        "(not (at cup home))")
    assert t.unmet_goal({atom("(at cup shelf)")}) is None
    assert task(goal=()).unmet_goal(set()) is None


def test_plan_cost_sums_ground_costs_with_missing_function_values_as_zero() -> None:
    plan = steps("(move cup home shelf)", "(touch cup shelf)", "(move cup shelf home)")
    assert task(metric=True).plan_cost(plan) == 4 + 2 + 0
    assert task(metric=True).plan_cost(plan) == sum(
        task(metric=True).ground_cost(task().action(s.name), s.args) for s in plan)
    assert task(metric=False).plan_cost(plan) == 3
    assert task(metric=True).plan_cost([]) == 0
    assert task(metric=True).plan_cost(iter(plan[:1])) == 4
    with pytest.raises(KeyError):
        task().plan_cost([step("(fly cup)")])
