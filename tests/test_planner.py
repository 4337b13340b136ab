"""View-based planning end to end: statuses, per-view records, callbacks."""

from __future__ import annotations

import pytest

from vbp_asp.errors import OptionError
from vbp_asp.pddl.loader import parse_task
from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.outcome import Status
from vbp_asp.task.validate import validate_plan
from vbp_asp.vbp.planner import PlanOptions, expand_modes, plan_task
from vbp_asp.vbp.views import parse_views

# Two heaters: view 1 (no device predicates) prefers the cheap one, which can
# never be switched on -- MODIFY pins it, so view 2 has no plan: `failed`.
HEATERS = """
(define (domain heaters)
  (:requirements :typing :action-costs)
  (:types heater pot)
  (:predicates (present ?h - heater) (hot ?p - pot) (cold ?p - pot)
               (on ?h - heater) (off ?h - heater) (switchable ?h - heater))
  (:functions (heat-cost ?h - heater) (total-cost))
  (:action use_heater
    :parameters (?h - heater ?p - pot)
    :precondition (and (present ?h) (on ?h))
    :effect (and (hot ?p) (not (cold ?p)) (increase (total-cost) (heat-cost ?h))))
  (:action switch_on
    :parameters (?h - heater)
    :precondition (and (present ?h) (switchable ?h) (off ?h))
    :effect (and (on ?h) (not (off ?h)) (increase (total-cost) 1))))
"""

HEATERS_PROBLEM = """
(define (problem warm-up) (:domain heaters)
  (:objects cheap dear - heater pot - pot)
  (:init (present cheap) (present dear) (off cheap) (off dear) (switchable dear)
         (cold pot) (= (heat-cost cheap) 1) (= (heat-cost dear) 5) (= (total-cost) 0))
  (:goal (and (hot pot)))
  (:metric minimize (total-cost)))
"""

HEATER_VIEWS = """
groups:
  required: [present]
  elementary: [hot, cold]
  device: [on, off, switchable]
views:
  - [required, elementary]
  - [required, elementary, device]
"""


def heaters(goal: str = "(hot pot)"):
    task = parse_task(HEATERS, HEATERS_PROBLEM.replace("(and (hot pot))", f"(and {goal})"))
    return task, parse_views(HEATER_VIEWS, task)


def test_expand_modes() -> None:
    assert expand_modes("O", 3) == "OOO"
    assert expand_modes("oso", 3) == "OSO"
    with pytest.raises(OptionError, match="has 2 letters but there are 3 views"):
        expand_modes("OS", 3)
    with pytest.raises(OptionError, match="letters S or O"):
        expand_modes("OX", 2)


def test_single_view_finds_the_switchable_heater() -> None:
    task, _ = heaters()
    result = plan_task(task, None, PlanOptions(modes="O"))
    assert result.status is Status.SOLVED_OPTIMALLY
    assert [str(s) for s in result.plan] == ["(switch_on dear)", "(use_heater dear pot)"]
    assert result.cost == 6
    assert not result.unit_cost
    assert validate_plan(task, result.plan).valid


def test_view_one_commitment_that_cannot_be_refined_is_failed_not_unsolvable() -> None:
    task, views = heaters()
    seen = []
    result = plan_task(task, views, PlanOptions(modes="OO"), on_view=seen.append)
    assert result.status is Status.FAILED
    assert "view 2 of 2" in result.reason and "not a proof" in result.reason
    assert [r.index for r in seen] == [1, 2]
    view1, view2 = result.views
    assert [str(s) for s in view1.plan] == ["(use_heater cheap pot)"]
    assert view1.cost == 1 and view1.outcome.optimal
    assert view1.actions_removed == ("switch_on",)
    assert view2.actions_pinned == 1
    assert view2.outcome.status is Status.UNSOLVABLE


def test_contradictory_goal_is_proven_unsolvable_in_view_one() -> None:
    task, views = heaters("(hot pot) (cold pot)")
    result = plan_task(task, views, PlanOptions(modes="OO"))
    assert result.status is Status.UNSOLVABLE
    assert result.reason.startswith("view 1: ")
    assert "(hot pot)" in result.reason and "(cold pot)" in result.reason
    assert len(result.views) == 1


def test_views_plan_is_valid_on_the_full_task() -> None:
    task, views = heaters()
    # Without the cheap trap the two views refine each other.
    solvable = parse_task(HEATERS, HEATERS_PROBLEM.replace("(off cheap)", "(off cheap) (switchable cheap)"))
    views = parse_views(HEATER_VIEWS, solvable)
    for modes in ("SS", "OO", "SO", "OS"):
        result = plan_task(solvable, views, PlanOptions(modes=modes))
        assert result.status is Status.SOLVED, modes
        assert validate_plan(solvable, result.plan).valid
        assert result.views[-1].plan == result.plan
    result = plan_task(solvable, views, PlanOptions(modes="OO"))
    assert result.cost == 2
    assert [str(s) for s in result.plan] == ["(switch_on cheap)", "(use_heater cheap pot)"]


def test_pinned_alternatives_let_the_next_view_choose_the_device() -> None:
    # Both heaters cost the same in view 1: the view cannot tell that only one works.
    task = parse_task(HEATERS, HEATERS_PROBLEM.replace("(= (heat-cost dear) 5)",
                                                       "(= (heat-cost dear) 1)"))
    views = parse_views(HEATER_VIEWS, task)
    options = PlanOptions(modes="OO", solver=SolverOptions(pin_alternatives=True))
    result = plan_task(task, views, options)
    assert result.status.has_plan and result.cost == 2
    assert [str(s) for s in result.plan] == ["(switch_on dear)", "(use_heater dear pot)"]
    view1 = result.views[0]
    steps = {str(s) for s in (*view1.plan, *view1.outcome.alternatives)}
    assert steps == {"(use_heater cheap pot)", "(use_heater dear pot)"}
    assert result.views[1].actions_pinned == 2
    assert result.views[1].outcome.alternatives == ()  # the last view has no next view
