"""View-based planning end to end: statuses, per-view records, callbacks."""

from __future__ import annotations

import pytest

from vbp_asp.errors import OptionError
from vbp_asp.pddl.loader import parse_task
from vbp_asp.solver.outcome import Status
from vbp_asp.task.validate import validate_plan
from vbp_asp.vbp.options import PlanOptions, expand_modes
from vbp_asp.vbp.planner import plan_task
from vbp_asp.vbp.viewsfile import parse_views

# Two heaters: view 1 (no device predicates) prefers the cheap one, which can
# never be switched on -- MODIFY pins it, so view 2 has no plan: the strict chain
# reports `failed`, the recovering chain goes back to view 1 with a nogood.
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
    result = plan_task(task, views, PlanOptions(modes="OO", chain="strict"),
                       on_view=seen.append)
    assert result.status is Status.FAILED
    assert "view 2 of 2" in result.reason and "not a proof" in result.reason
    assert [r.index for r in seen] == [1, 2]
    view1, view2 = result.views
    assert [str(s) for s in view1.plan] == ["(use_heater cheap pot)"]
    assert view1.cost == 1 and view1.outcome.optimal
    assert view1.actions_removed == ("switch_on",)
    assert view2.actions_pinned == 1
    assert view2.outcome.status is Status.UNSOLVABLE


@pytest.mark.parametrize("modes", ["OO", "SS", "OS", "SO"])
def test_the_recovering_chain_backtracks_to_the_heater_that_can_be_switched_on(modes) -> None:
    task, views = heaters()
    seen, events = [], []
    result = plan_task(task, views, PlanOptions(modes=modes, alternatives=0),
                       on_view=seen.append, on_event=events.append)
    # each view is announced as it starts: view 1 again after the backtrack, and
    # the views of the proof of the optimum (mode OO)
    assert [e.horizon for e in events if e.kind == "view"] == [r.index for r in seen]
    # every view O: the chain (in mode S) gives the incumbent, then its
    # optimum is proven through the views (tests/test_optimum.py)
    proof = [r for r in seen if r.bound is not None]
    assert bool(proof) == (modes == "OO")
    seen = [r for r in seen if r.bound is None]
    assert result.status is (Status.SOLVED_OPTIMALLY if modes == "OO" else Status.SOLVED)
    assert [str(s) for s in result.plan] == ["(switch_on dear)", "(use_heater dear pot)"]
    assert result.cost == 6 and validate_plan(task, result.plan).valid
    assert result.backtracks == 1 and "after 1 backtracks" in result.reason
    # view 1, view 2 (no plan under the cheap heater's pin), view 1 again with
    # the nogood, view 2 under the dear heater's pin
    assert [(r.index, r.alternative, r.nogoods) for r in seen] == [
        (1, 1, 0), (2, 1, 0), (1, 2, 1), (2, 1, 0)]
    assert seen[1].outcome.status is Status.UNSOLVABLE
    assert [str(s) for s in seen[2].plan] == ["(use_heater dear pot)"]
    assert result.attempts == [*seen, *proof] and [r.index for r in result.views] == [1, 2]


def test_an_alternative_abstract_plan_as_dear_as_the_best_plan_is_not_refined() -> None:
    task, views = heaters()
    result = plan_task(task, views, PlanOptions(modes="OS", alternatives=3))
    assert result.cost == 6
    # view 1 again, escaping both nogoods: both heaters, abstract cost 6 = the best
    last = result.attempts[-1]
    assert (last.index, last.nogoods, last.cost) == (1, 2, 6)
    assert len(result.attempts) == 5


def test_a_chain_without_backtracks_left_solves_the_full_task_unrestricted() -> None:
    task, views = heaters()
    events = []
    result = plan_task(task, views, PlanOptions(modes="SO", backtracks=0), on_event=events.append)
    # the full task is announced as the last view (as its record says)
    assert [e.horizon for e in events if e.kind == "view"] == [1, 2, 2]
    # mode O on the full task: its optimum
    assert result.status is Status.SOLVED_OPTIMALLY and result.cost == 6
    assert "after 0 backtracks" in result.reason
    assert "plan of the full task without MODIFY's restriction" in result.reason
    last = result.attempts[-1]
    assert last.unrestricted and last.index == 2 and last.actions_pinned == 0
    assert result.views == [last]


def test_a_view_refuted_under_every_earlier_offer_proves_the_task_unsolvable() -> None:
    # Without the dear heater no heater can be switched on: view 2 has no plan
    # even in the delete relaxation under view 1's own (unrestricted) offer, so no
    # plan of view 1 can help, and view 2 is a relaxation of the task.
    task = parse_task(HEATERS, HEATERS_PROBLEM.replace("(switchable dear)", "")
                      .replace("(present dear)", ""))
    views = parse_views(HEATER_VIEWS, task)
    result = plan_task(task, views, PlanOptions(modes="OO"))
    assert result.status is Status.UNSOLVABLE
    assert result.reason.startswith("view 2 without MODIFY's restriction")
    assert [(r.index, r.nogoods) for r in result.attempts] == [(1, 0), (2, 0)]
    strict = plan_task(task, views, PlanOptions(modes="OO", chain="strict"))
    assert strict.status is Status.UNSOLVABLE and strict.reason.startswith("full task: ")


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
        assert result.status is (Status.SOLVED_OPTIMALLY if modes == "OO" else Status.SOLVED)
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
    result = plan_task(task, views, PlanOptions(modes="OO", pins="union"))
    assert result.status.has_plan and result.cost == 2
    assert [str(s) for s in result.plan] == ["(switch_on dear)", "(use_heater dear pot)"]
    view1 = result.views[0]
    steps = {str(s) for s in (*view1.plan, *view1.outcome.alternatives)}
    assert steps == {"(use_heater cheap pot)", "(use_heater dear pot)"}
    assert result.views[1].actions_pinned == 2
    assert result.views[1].outcome.alternatives == ()  # the last view has no next view
