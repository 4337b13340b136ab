"""The tray domain (domains/tray): views over conditional effects and a derived
predicate. What stands on the tray moves with it (a forall/when effect), the
switches toggle (conditional effects), "served" is derived."""

from __future__ import annotations

from pathlib import Path

import pytest

from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.outcome import Status
from vbp_asp.solver.solve import solve
from vbp_asp.task.validate import validate_plan
from vbp_asp.vbp.catalog import load_catalog
from vbp_asp.vbp.derive import derive_views
from vbp_asp.vbp.options import PlanOptions
from vbp_asp.vbp.planner import plan_task
from vbp_asp.vbp.viewsfile import load_views

TRAY = Path(__file__).resolve().parents[1] / "domains" / "tray"
CATALOG = load_catalog(TRAY / "catalog.yaml")
GOALS = [entry.id for entry in CATALOG.entries]
#: The optima (single-view mode O proves them; clingo alone proves the first three).
OPTIMA = {"served-cup": 12, "hot-cup": 19, "set-table": 15, "tea-for-two": 29, "breakfast": 28}
CLINGO_ALONE = ("served-cup", "hot-cup", "set-table")


def task_of(goal: str):
    return CATALOG.task_for(next(e for e in CATALOG.entries if e.id == goal))


@pytest.mark.parametrize("goal", GOALS)
def test_the_views_give_a_valid_plan_for_every_goal(goal: str) -> None:
    task = task_of(goal)
    result = plan_task(task, CATALOG.views, PlanOptions(timeout=30))
    assert result.status is Status.SOLVED, result.reason
    report = validate_plan(task, result.plan)
    assert report.valid, report.message
    assert result.cost >= OPTIMA.get(goal, 0)


@pytest.mark.parametrize("goal", sorted(OPTIMA))
def test_single_view_mode_o_proves_the_optimum(goal: str) -> None:
    found = solve(task_of(goal), "O", options=SolverOptions(timeout=30))
    assert found.status is Status.SOLVED_OPTIMALLY and found.cost == OPTIMA[goal]


@pytest.mark.parametrize("goal", sorted(OPTIMA))
def test_every_view_o_proves_the_tasks_optimum_through_the_views(goal: str) -> None:
    task = task_of(goal)
    result = plan_task(task, CATALOG.views, PlanOptions(modes="OOO", timeout=30))
    assert result.status is Status.SOLVED_OPTIMALLY and result.cost == OPTIMA[goal]
    assert validate_plan(task, result.plan).valid


@pytest.mark.parametrize("goal", CLINGO_ALONE)
def test_clingo_alone_proves_the_optimum(goal: str) -> None:
    """Without the state-space search (state limit 0) the conditional effects and
    the derived predicate are clingo's: the same optimum."""
    task = task_of(goal)
    alone = SolverOptions(timeout=30, state_limit=0)
    found = solve(task, "O", options=alone)
    assert found.status is Status.SOLVED_OPTIMALLY and found.cost == OPTIMA[goal]
    satisficing = solve(task, "S", options=alone)
    assert satisficing.status.has_plan and validate_plan(task, satisficing.plan).valid


def test_a_view_that_cuts_the_effect_condition_leaves_the_effect_free(tmp_path: Path) -> None:
    """A view with "at" but without "on-tray"/"carrying": moving may or may not take
    an item along (a free effect), a relaxation; the chain still ends valid."""
    views = tmp_path / "views.yaml"
    views.write_text("groups:\n  elementary: [clean, filled, hot]\n  place: [at, robot-at]\n"
                     "  tray: [on-tray, tray-at, carrying]\n  device: [tap-on, kettle-on]\n"
                     "views:\n  - [elementary, place]\n  - [elementary, place, tray, device]\n")
    task = task_of("set-table")
    spec = load_views(views, task)
    result = plan_task(task, spec, PlanOptions(modes="OO", timeout=30))
    assert result.status.has_plan, result.reason
    assert validate_plan(task, result.plan).valid
    first = result.views[0]
    assert first.cost is not None and first.cost <= OPTIMA["set-table"]


def test_derived_views_keep_served_with_what_it_reads() -> None:
    task = task_of("hot-cup")
    spec = derive_views(task)
    placed = [i for i, view in enumerate(spec.views) if "served" in view.predicates]
    assert placed and all("at" in spec.views[i].predicates and "clean" in spec.views[i].predicates
                          for i in placed)
    result = plan_task(task, spec, PlanOptions(timeout=30))
    assert result.status.has_plan and validate_plan(task, result.plan).valid
