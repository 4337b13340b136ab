"""Regression tests over the kitchen goal catalog (the paper's Table II).

Every entry must meet its expectation, every plan must be valid on the full,
unfiltered task (checked by the independent simulator), and the paper's
qualitative behaviour must show: 0+1 refuted in view 1 with the conflicting
literals named, goal 3's abstract plan heating, flavouring and cooling the
water, goal 2's single-view optimum using the hair dryer.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import pytest

from vbp_asp.pddl.loader import load_task
from vbp_asp.pddl.writer import problem_to_pddl
from vbp_asp.solver.outcome import Status
from vbp_asp.task.validate import validate_plan
from vbp_asp.vbp.catalog import Catalog, load_catalog
from vbp_asp.vbp.filter import filter_task
from vbp_asp.vbp.options import PlanOptions
from vbp_asp.vbp.planner import plan_task

ROOT = Path(__file__).resolve().parents[1]
CATALOG = ROOT / "domains" / "kitchen" / "catalog.yaml"
PAPER_IDS = ["4", "1", "2", "0", "5", "3", "1+5", "0+2", "1+2", "2+5", "0+5", "1+3", "2+3",
             "0+3", "3+5", "0+1"]
TIMEOUT = 30.0


@cache
def catalog() -> Catalog:
    return load_catalog(CATALOG)


def entry(goal_id: str):
    return next(e for e in catalog().entries if e.id == goal_id)


def test_catalog_holds_the_papers_goals_in_order() -> None:
    cat = catalog()
    assert [e.id for e in cat.entries] == PAPER_IDS
    assert [e.expect for e in cat.entries].count("unsolvable") == 1
    assert entry("0+1").combine == ("0", "1")
    assert set(entry("0+1").goal) == set(entry("0").goal) | set(entry("1").goal)
    assert [len(v.predicates) for v in cat.views.views] == sorted(len(v.predicates) for v in cat.views.views)
    assert cat.views.views[-1].predicates == frozenset(cat.scene.predicates)


@pytest.mark.parametrize("modes", ["S", "OSO"])  # the default modes and the paper's best
@pytest.mark.parametrize("goal_id", PAPER_IDS)
def test_every_goal_meets_its_expectation(goal_id: str, modes: str) -> None:
    cat = catalog()
    task = cat.task_for(entry(goal_id))
    result = plan_task(task, cat.views, PlanOptions(modes=modes, timeout=TIMEOUT))
    if entry(goal_id).expect == "unsolvable":
        assert result.status is Status.UNSOLVABLE
        assert result.reason.startswith("view 1: ")
        assert "(hot cola)" in result.reason and "(cold cola)" in result.reason
        assert len(result.views) == 1
        return
    assert result.status is Status.SOLVED, result.reason
    report = validate_plan(task, result.plan)
    assert report.valid, report.message
    assert report.cost == result.cost == len(result.plan)
    assert len(result.views) == 3
    assert result.views[-1].plan == result.plan


def test_goal_3_view_1_heats_flavours_and_cools_the_water() -> None:
    cat = catalog()
    result = plan_task(cat.task_for(entry("3")), cat.views, PlanOptions(modes="O", timeout=TIMEOUT))
    view1 = [str(step) for step in result.views[0].plan]
    assert "(use_microwave microwave water)" in view1
    assert "(transfer_mint mint_tea_bag water)" in view1
    assert "(use_fridge fridge water)" in view1
    assert view1.index("(use_microwave microwave water)") < view1.index("(transfer_mint mint_tea_bag water)")
    assert view1.index("(transfer_mint mint_tea_bag water)") < view1.index("(use_fridge fridge water)")


@pytest.mark.parametrize("modes", ["SSO", "OSO"])
def test_goal_0_3_reuses_the_microwave_and_reaches_lama_firsts_cost(modes: str) -> None:
    # View 1 ties (cost 4): the cola heated by the hair dryer or by the microwave that
    # heats the water anyway; the one with fewer objects is refined. View 2 then heats
    # both liquids in the glass (16), found by the object-restricted search.
    cat = catalog()
    task = cat.task_for(entry("0+3"))
    result = plan_task(task, cat.views, PlanOptions(modes=modes, timeout=TIMEOUT))
    assert result.status is Status.SOLVED
    view1 = [str(step) for step in result.views[0].plan]
    assert "(use_microwave microwave cola)" in view1 and result.views[0].cost == 4
    assert not any("hair_dryer" in step for step in view1)
    assert result.views[1].cost == 16
    assert validate_plan(task, result.plan).cost == result.cost == 24  # SPEC §9: <= lama-first


def test_goal_3_view_1_filters_table_III_actions() -> None:
    cat = catalog()
    view1 = filter_task(cat.task_for(entry("3")), cat.views.views[0].predicates)
    assert view1.task.action("use_microwave").parameter_names == ("?m", "?o")
    assert view1.task.action("transfer_mint").parameter_names == ("?o1", "?o2")
    assert "put_in" in view1.removed_actions


def test_goal_2_single_view_optimum_uses_the_hair_dryer() -> None:
    task = catalog().task_for(entry("2"))
    result = plan_task(task, None, PlanOptions(modes="O", timeout=TIMEOUT))
    assert result.status is Status.SOLVED_OPTIMALLY
    assert result.cost == 8
    assert any(step.name == "use_hair_dryer" for step in result.plan)
    assert not any(step.name == "use_microwave" for step in result.plan)


def test_exported_problems_reparse_to_the_same_goals(tmp_path: Path) -> None:
    cat = catalog()
    domain = ROOT / "domains" / "kitchen" / "domain.pddl"
    for e in cat.entries:
        path = tmp_path / f"{e.id}.pddl"
        path.write_text(problem_to_pddl(cat.task_for(e)))
        again = load_task(domain, path)
        assert set(again.goal) == set(e.goal)
        assert again.init == cat.scene.init
