"""Greedy action elimination keeps a valid subsequence without useless steps."""

from __future__ import annotations

from vbp_asp.pddl.loader import parse_task
from vbp_asp.task.elimination import eliminate_actions
from vbp_asp.task.model import GroundAction

DOMAIN = """
(define (domain lights) (:requirements :strips)
  (:predicates (on ?x) (seen ?x))
  (:action switch-on :parameters (?x) :precondition () :effect (on ?x))
  (:action switch-off :parameters (?x) :precondition (on ?x) :effect (not (on ?x)))
  (:action look :parameters (?x) :precondition (on ?x) :effect (seen ?x)))
"""
PROBLEM = "(define (problem p) (:domain lights) (:objects a b) (:init) (:goal (seen a)))"


def steps(*texts: str) -> tuple[GroundAction, ...]:
    return tuple(GroundAction(t.split()[0], tuple(t.split()[1:])) for t in texts)


def test_useless_steps_and_the_steps_depending_on_them_go() -> None:
    task = parse_task(DOMAIN, PROBLEM)
    plan = steps("switch-on b", "look b", "switch-on a", "switch-off b", "look a")
    assert eliminate_actions(task, plan) == steps("switch-on a", "look a")


def test_a_plan_without_useless_steps_is_unchanged() -> None:
    task = parse_task(DOMAIN, PROBLEM)
    plan = steps("switch-on a", "look a")
    assert eliminate_actions(task, plan) == plan
