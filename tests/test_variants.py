"""Kitchen variants (``domains/kitchen/variants/``): where a view's plan is a bad choice.

Each variant changes the paper's kitchen the way a new user's kitchen would
(a second device that does the same job with more steps, a device that cannot
be opened, a robot that opens nothing, more containers; see the folder's
README). The recovering chain must solve every solvable goal (no ``failed``),
with a plan that is valid on the full task; the strict chain (the paper's
Algorithm 1) shows what the recovery buys.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from vbp_asp.solver.outcome import Status
from vbp_asp.task.model import Atom
from vbp_asp.task.validate import validate_plan
from vbp_asp.vbp.catalog import load_catalog
from vbp_asp.vbp.options import PlanOptions
from vbp_asp.vbp.planner import plan_task

VARIANTS = Path(__file__).resolve().parents[1] / "domains" / "kitchen" / "variants"

#: Goals the recovering chain still misses, and why (strict xfail: a fix shows).
MISSES: dict[tuple[str, str], str] = {}

#: Proven optima (seq-opt-lmcut, the folder's README) that the default chain
#: reaches where view 1 ties the toaster with the lidded grill.
GRILL_OPTIMA = {"toast": 8, "salty_toast": 15, "two_toasts": 13, "breadcrumbs": 10}
# (toast+hot_milk gets 19, idle or loaded, against the optimum 16: view 2 picks
# the grill from view 1's union, and the lid's open and close are view 3's.)


def entries(expect: str) -> list[tuple[str, str]]:
    found = []
    for catalog_file in sorted(VARIANTS.glob("*/catalog.yaml")):
        catalog = load_catalog(catalog_file)
        found += [(catalog_file.parent.name, entry.id) for entry in catalog.entries
                  if entry.expect == expect]
    return found


def run(variant: str, goal: str, **options: object):
    catalog = load_catalog(VARIANTS / variant / "catalog.yaml")
    entry = next(e for e in catalog.entries if e.id == goal)
    task = catalog.task_for(entry)
    result = plan_task(task, catalog.views, PlanOptions(timeout=30, **options))
    return task, result


@pytest.mark.parametrize("variant,goal", [
    pytest.param(v, g, marks=pytest.mark.xfail(reason=MISSES[v, g], strict=True))
    if (v, g) in MISSES else (v, g) for v, g in entries("solvable")])
def test_the_recovering_chain_solves_every_solvable_variant_goal(variant, goal) -> None:
    task, result = run(variant, goal)
    assert result.status is Status.SOLVED, result.reason
    assert validate_plan(task, result.plan).valid


@pytest.mark.parametrize("variant,goal", entries("unsolvable"))
def test_every_unsolvable_variant_goal_is_proven_unsolvable(variant, goal) -> None:
    # no_door_skill's grilled_bread: the toaster would dry the bread that must stay
    # soft, and the grill cannot be opened; proven on the full task (goal analysis).
    _, result = run(variant, goal)
    assert result.status is Status.UNSOLVABLE, result.reason


def test_kept_goal_atoms_refute_a_later_view_under_every_offer() -> None:
    # no_door_skill's iced_mint_tea with the ice bucket closed: the water must stay
    # cold (no door opens: neither fridge nor ice cubes cool again), and mint tea
    # brews in hot water. The delete relaxation reaches everything; the kept-goal
    # argument refutes view 3 under view 1's offer, so the first failure proves it.
    catalog = load_catalog(VARIANTS / "no_door_skill" / "catalog.yaml")
    entry = next(e for e in catalog.entries if e.id == "iced_mint_tea")
    task = catalog.task_for(entry)
    closed = dataclasses.replace(task, init=task.init - {Atom("open", ("ice_bucket",))})
    result = plan_task(closed, catalog.views, PlanOptions(timeout=30, modes="OSO"))
    assert result.status is Status.UNSOLVABLE
    assert result.reason.startswith("view 3 without MODIFY's restriction (a relaxation of the "
                                    "task): goal atom (mint water) is unreachable once the "
                                    "actions that delete (cold water) are dropped")
    assert [r.index for r in result.attempts] == [1, 2, 3] and result.backtracks == 0


def test_a_fridge_that_cannot_be_opened_fails_the_strict_chain_not_the_recovering_one() -> None:
    task, strict = run("no_door_skill", "cold_cola", chain="strict")
    assert strict.status is Status.FAILED
    _, widened = run("no_door_skill", "cold_cola")  # view 1's union holds the ice cubes
    assert widened.status is Status.SOLVED and widened.cost == 7
    _, recovered = run("no_door_skill", "cold_cola", pins="plan")
    assert recovered.status is Status.SOLVED and recovered.cost == 7
    assert recovered.backtracks >= 1
    # the failure in view 3 is refuted under view 2's own offer: back to view 1
    assert [r.index for r in recovered.attempts][:4] == [1, 2, 3, 1]


def test_an_alternative_of_view_one_takes_the_toaster_instead_of_the_grill() -> None:
    _, one_shot = run("grill_toasts", "toast", alternatives=0, pins="plan")
    _, with_alternative = run("grill_toasts", "toast", alternatives=1, pins="plan")
    assert one_shot.cost == 11 and with_alternative.cost == 8


@pytest.mark.parametrize("goal", sorted(GRILL_OPTIMA))
def test_pinned_unions_reach_the_optimum_where_view_one_ties_two_devices(goal) -> None:
    task, result = run("grill_toasts", goal)
    assert result.status is Status.SOLVED and validate_plan(task, result.plan).valid
    assert result.cost == GRILL_OPTIMA[goal]
    _, plan_only = run("grill_toasts", goal, pins="plan")
    assert plan_only.cost == GRILL_OPTIMA[goal] + 3  # open, close, open the grill's lid
