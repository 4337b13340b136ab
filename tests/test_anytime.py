"""Anytime plans: the last view's plans reach ``on_plan`` as they are found.

The last view keeps every predicate, so each plan it finds is a plan of the
task (:mod:`vbp_asp.vbp.run`); it is announced at once, before the view's proof
or improvement ends, and only when it is cheaper than every plan before.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from vbp_asp.pddl.loader import load_task
from vbp_asp.solver.outcome import Status
from vbp_asp.solver.options import SolverOptions
from vbp_asp.task.validate import validate_plan
from vbp_asp.vbp.options import PlanOptions
from vbp_asp.vbp.planner import plan_task
from vbp_asp.vbp.viewsfile import load_views

from tests.task_builder import BENCHMARKS

ROOT = Path(__file__).resolve().parents[1]
LOGISTICS = Path(BENCHMARKS) / "logistics"


def _logged(task, views, options):
    """The run's result and, in order, its view records, solver events and plans."""
    log: list[tuple[str, object]] = []
    result = plan_task(task, views, options,
                       on_view=lambda record: log.append(("view", record)),
                       on_event=lambda event: log.append(("event", event)),
                       on_plan=lambda found: log.append(("plan", found)))
    return result, log


@pytest.mark.skipif(not LOGISTICS.is_dir(), reason="needs ../shared/benchmarks")
def test_mode_o_announces_its_first_plan_before_the_proof_ends() -> None:
    task = load_task(str(LOGISTICS / "domain.pddl"), str(LOGISTICS / "instance-5.pddl"))
    # clingo alone: the plan is clingo's incumbent, its proof the horizons below
    options = PlanOptions(modes="O", timeout=120, solver=SolverOptions(state_limit=0))
    result, log = _logged(task, None, options)
    assert result.status is Status.SOLVED_OPTIMALLY and result.cost == 17
    kinds = [kind for kind, _ in log]
    first = kinds.index("plan")
    assert kinds.index("view") > first  # announced while the view still runs
    after = [item.kind for kind, item in log[first:] if kind == "event"]
    assert "horizon" in after  # the proof's shots come after the announcement
    plans = [found for kind, found in log if kind == "plan"]
    assert plans[-1].cost == result.cost
    for found in plans:
        assert found.status is Status.SOLVED  # no proof yet when it is announced
        assert validate_plan(task, found.plan).valid


@pytest.mark.parametrize("modes", ["SSS", "OSO", "SSO"])
def test_only_complete_plans_are_announced_each_cheaper_than_the_last(modes) -> None:
    task = load_task(str(ROOT / "domains/kitchen/domain.pddl"),
                     str(ROOT / "domains/kitchen/scene.pddl"))
    views = load_views(str(ROOT / "views/kitchen.yaml"), task)
    result, log = _logged(task, views, PlanOptions(modes=modes, timeout=120))
    assert result.status.has_plan
    plans = [found for kind, found in log if kind == "plan"]
    assert plans, "a complete plan was found, so it was announced"
    costs = [found.cost for found in plans]
    assert costs == sorted(set(costs), reverse=True)  # strictly cheaper each time
    assert costs[-1] == result.cost
    for found in plans:
        assert validate_plan(task, found.plan).valid  # a plan of the task, not of a view
    # the first one comes while the last view still runs: before its record
    before = [item.index for kind, item in log[:[k for k, _ in log].index("plan")]
              if kind == "view"]
    assert before and len(views.views) not in before
