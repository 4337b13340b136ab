"""Tests of FILTER: kept literals, obsolete parameters, removed actions, the map back."""

from __future__ import annotations

import pytest

from vbp_asp.pddl.loader import parse_task
from vbp_asp.task.model import (
    Atom,
    CostTerm,
    Equality,
    GroundAction,
    Literal,
    TypedName,
)
from vbp_asp.vbp.filter import filter_task

DOMAIN = """
(define (domain mini)
  (:requirements :strips :typing :negative-preconditions :equality :action-costs)
  (:types device container - item hand)
  (:predicates (present ?x - item) (hot ?x - item) (cold ?x - item) (wet ?x - item)
               (inside ?x - item ?y - item) (closed ?d - device) (on ?d - device)
               (road ?a - item ?b - item))
  (:functions (total-cost) - number (dist ?a - item ?b - item) - number)
  (:action heat
    :parameters (?m - device ?o - item ?c - container)
    :precondition (and (present ?m) (wet ?o) (inside ?c ?m) (inside ?o ?c)
                       (not (= ?o ?c)) (not (= ?m ?o)) (closed ?m) (on ?m))
    :effect (and (hot ?o) (not (cold ?o)) (increase (total-cost) 2)))
  (:action switch_on
    :parameters (?d - device)
    :precondition (and (present ?d) (not (on ?d)))
    :effect (and (on ?d) (increase (total-cost) 1)))
  (:action drive
    :parameters (?t - item ?a - item ?b - item)
    :precondition (and (present ?t) (road ?a ?b) (not (= ?a ?b)))
    :effect (and (wet ?t) (increase (total-cost) (dist ?a ?b))))
  (:action wait
    :parameters (?o - item ?h - hand)
    :precondition (present ?o)
    :effect (and (wet ?o) (increase (total-cost) 1)))
)
"""

PROBLEM = """
(define (problem mini-1) (:domain mini)
  (:objects microwave - device pitcher - container water table - item hand - hand)
  (:init (present microwave) (wet water) (inside water pitcher) (inside pitcher table)
         (closed microwave) (road table microwave) (= (dist table microwave) 3))
  (:goal (and (hot water) (inside pitcher microwave) (on microwave)))
  (:metric minimize (total-cost)))
"""

ELEMENTARY = frozenset({"present", "hot", "cold", "wet"})


@pytest.fixture(scope="module")
def task():
    return parse_task(DOMAIN, PROBLEM, domain_path="d.pddl", problem_path="p.pddl")


def test_literals_of_other_predicates_leave_init_goal_and_actions(task) -> None:
    result = filter_task(task, ELEMENTARY)
    small = result.task
    assert set(small.predicates) == ELEMENTARY
    assert small.init == frozenset({Atom("present", ("microwave",)), Atom("wet", ("water",))})
    assert small.goal == (Literal(Atom("hot", ("water",))),)
    heat = small.action("heat")
    assert heat.preconditions == (Literal(Atom("present", ("?m",))),
                                  Literal(Atom("wet", ("?o",))))
    assert heat.add_effects == (Atom("hot", ("?o",)),)
    assert heat.del_effects == (Atom("cold", ("?o",)),)


def test_obsolete_parameter_goes_with_its_type_and_equalities(task) -> None:
    heat = filter_task(task, ELEMENTARY).task.action("heat")
    assert heat.parameters == (TypedName("?m", ("device",)), TypedName("?o", ("item",)))
    assert heat.equalities == (Equality("?m", "?o", positive=False),)


def test_action_without_effects_is_removed_whole(task) -> None:
    result = filter_task(task, frozenset({"present", "wet", "closed"}))
    assert result.removed_actions == ("heat", "switch_on")
    assert [a.name for a in result.task.actions] == ["drive", "wait"]
    assert set(result.kept_parameters) == {"drive", "wait"}


def test_costs_stay(task) -> None:
    small = filter_task(task, ELEMENTARY).task
    assert small.metric
    assert small.action("heat").cost == (CostTerm(constant=2),)
    assert small.function_values == task.function_values


def test_parameter_in_the_cost_term_is_kept_but_free(task) -> None:
    # (road ?a ?b) is filtered out, but (dist ?a ?b) prices the step: ?a and ?b stay
    # (with the equality between them) so every instance costs a real cost, and
    # they are free -- binding() leaves them out, so MODIFY never pins them
    result = filter_task(task, ELEMENTARY)
    drive = result.task.action("drive")
    assert drive.parameter_names == ("?t", "?a", "?b")
    assert drive.preconditions == (Literal(Atom("present", ("?t",))),)
    assert drive.equalities == (Equality("?a", "?b", positive=False),)
    assert result.bound_parameters["drive"] == ("?t",)
    assert result.task.ground_cost(drive, ("water", "table", "microwave")) == 3
    assert result.binding(GroundAction("drive", ("water", "table", "microwave"))) == (
        frozenset({("?t", "water")}))


def test_cost_parameter_in_a_kept_literal_is_bound(task) -> None:
    result = filter_task(task, ELEMENTARY | {"road"})
    assert result.bound_parameters["drive"] == ("?t", "?a", "?b")


def test_parameter_occurring_in_no_literal_of_the_original_is_kept_and_free(task) -> None:
    result = filter_task(task, ELEMENTARY)
    assert result.kept_parameters["wait"] == ("?o", "?h")
    assert result.bound_parameters["wait"] == ("?o",)
    assert result.binding(GroundAction("wait", ("water", "hand"))) == frozenset(
        {("?o", "water")})


def test_every_predicate_is_the_identity(task) -> None:
    result = filter_task(task, frozenset(task.predicates))
    assert result.removed_actions == ()
    assert result.task.actions == task.actions
    assert result.task.init == task.init
    assert result.task.goal == task.goal
    assert result.kept_parameters == {a.name: a.parameter_names for a in task.actions}


def test_binding_names_original_parameters(task) -> None:
    result = filter_task(task, ELEMENTARY | {"on"})
    assert result.binding(GroundAction("heat", ("microwave", "water"))) == frozenset(
        {("?m", "microwave"), ("?o", "water")})
    assert result.binding(GroundAction("switch_on", ("microwave",))) == frozenset(
        {("?d", "microwave")})


@pytest.mark.parametrize("step, message", [
    (GroundAction("switch_on", ("microwave",)),
     "step (switch_on microwave) names no action of the filtered task"),
    (GroundAction("heat", ("microwave", "water", "pitcher")),
     "step (heat microwave water pitcher): the filtered schema 'heat' takes 2 arguments, "
     "not 3"),
    (GroundAction("heat", ("water", "water")),
     "step (heat water water): 'water' is not an object of type device for ?m"),
    (GroundAction("heat", ("microwave", "ghost")),
     "step (heat microwave ghost): 'ghost' is not an object of type item for ?o"),
])
def test_binding_rejects_steps_that_do_not_fit(task, step, message) -> None:
    result = filter_task(task, ELEMENTARY)
    with pytest.raises(ValueError) as info:
        result.binding(step)
    assert str(info.value) == message


def test_filter_leaves_the_original_task_alone(task) -> None:
    before = task.action("heat")
    filter_task(task, ELEMENTARY)
    assert task.action("heat") == before
    assert len(task.predicates) == 8
