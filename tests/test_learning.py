"""Nogoods learned from a later view's proven failure (``vbp_asp/vbp/learning.py``).

The kitchen variants where view 2's plan uses a device view 3 cannot use: the
jammed microwave (broken_microwave), doors the robot cannot open
(no_door_skill). One learned nogood must hold every plan of view 2 that fails
alike, so the chain backtracks once; and it must be sound: view 3 under what
MODIFY offers for the whole nogood is still refuted, as the chain proves it.
"""

from __future__ import annotations

from pathlib import Path

from dataclasses import replace

import pytest

import vbp_asp.vbp.planner as planner
from vbp_asp.solver.options import DEFAULTS
from vbp_asp.solver.outcome import Status
from vbp_asp.solver.solve import solve
from vbp_asp.solver.union import relevant_ground
from vbp_asp.solver.prepare import unrefuted_ground
from vbp_asp.task.validate import validate_plan
from vbp_asp.vbp.catalog import load_catalog
from vbp_asp.vbp.learning import culprit_view, learned_nogood
from vbp_asp.task.model import GroundAction
from vbp_asp.vbp.modify import initial_offer, modify
from vbp_asp.vbp.options import PlanOptions
from vbp_asp.vbp.planner import plan_task
from vbp_asp.vbp.program import view_program

VARIANTS = Path(__file__).resolve().parents[1] / "domains" / "kitchen" / "variants"

#: (variant, goal): the cost the chain finds after its one backtrack (lama-first's
#: in brackets: 20, 19, 17, 25).
ONE_BACKTRACK = {("broken_microwave", "iced_mint_tea"): 18,
                 ("broken_microwave", "mint_tea+hot_milk"): 17,
                 ("no_door_skill", "iced_mint_tea"): 14,
                 ("no_door_skill", "iced_mint_tea+toast"): 22}


def planned(variant: str, goal: str, monkeypatch: pytest.MonkeyPatch):
    """The task, the chain's result and each learned nogood with what it was learned from."""
    catalog = load_catalog(VARIANTS / variant / "catalog.yaml")
    entry = next(e for e in catalog.entries if e.id == goal)
    task = catalog.task_for(entry)
    learned = []

    def recording(*args):
        nogood = learned_nogood(*args)
        learned.append((args, nogood))
        return nogood

    monkeypatch.setattr(planner, "learned_nogood", recording)
    result = plan_task(task, catalog.views, PlanOptions(timeout=60, modes="OSO"))
    return task, result, learned


@pytest.mark.parametrize("variant,goal", sorted(ONE_BACKTRACK))
def test_one_sound_learned_nogood_takes_view_two_past_the_device_view_three_cannot_use(
        variant, goal, monkeypatch) -> None:
    task, result, learned = planned(variant, goal, monkeypatch)
    assert result.status is Status.SOLVED and validate_plan(task, result.plan).valid
    assert result.cost == ONE_BACKTRACK[variant, goal]
    assert result.backtracks == 1 and len(learned) == 1
    # view 3 fails once, view 2 is solved again under the nogood, view 3 succeeds
    assert [(r.index, r.nogoods) for r in result.attempts] == [
        (1, 0), (2, 0), (3, 0), (2, 1), (3, 0)]
    assert result.attempts[2].outcome.status is Status.UNSOLVABLE
    assert not any(r.unrestricted for r in result.attempts)
    (_, offer, program, handed, _, _), nogood = learned[0]
    assert nogood > frozenset(handed)  # more than the failed plan's own actions
    # sound: view 3 under MODIFY's offer for the whole nogood is refuted
    failed = next(v for v in load_catalog(VARIANTS / variant / "catalog.yaml").views.views
                  if v.index == 3)
    whole = view_program(task, failed, modify(task, offer, program.filtered,
                                              sorted(nogood, key=str)), "O")
    assert isinstance(unrefuted_ground(whole.filtered.task, whole.pins), str)
    # and view 2's next plan, which view 3 refines, escapes it
    assert not set(result.attempts[3].plan) <= nogood


def test_the_nogood_is_the_plan_where_nothing_else_keeps_the_failure() -> None:
    """The heaters of tests/test_planner.py: view 2 under the cheap heater is refuted
    (it can never be switched on); view 1's only other action, the dear heater's use,
    would make view 2 reachable, so the nogood is the plan's own set."""
    from tests.test_planner import heaters

    task, views = heaters()
    first, second = views.views
    view1 = view_program(task, first, initial_offer(task), "O")
    plan = (GroundAction("use_heater", ("cheap", "pot")),)
    culprit = culprit_view(task, second, "O", [initial_offer(task)])
    assert culprit.index == 0 and culprit.program is not None and culprit.ground is not None
    nogood = learned_nogood(task, initial_offer(task), view1, plan, culprit.program,
                            culprit.ground)
    assert nogood == frozenset(plan)


@pytest.mark.parametrize("mode", ["S", "O"])
def test_a_nogood_holding_every_candidate_is_refuted_before_any_search(mode) -> None:
    """A learned nogood may hold every candidate of the view (IPC blocksworld with
    views: view 1 never picks a block up, so no plan of it refines); the view then
    has no plan at once instead of a search for one that escapes the nogood."""
    from tests.test_planner import heaters

    task, _ = heaters()
    every = frozenset(relevant_ground(task, None).actions)
    outcome = solve(task, mode, nogoods=(every,), options=replace(DEFAULTS, timeout=20))
    assert outcome.status is Status.UNSOLVABLE and "no plan escapes it" in outcome.reason
    some = every - {GroundAction("switch_on", ("dear",))}
    assert solve(task, mode, nogoods=(some,)).cost == 6  # the dear heater's plan escapes
