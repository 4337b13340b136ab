"""A shot stopped by its budget of conflicts claims nothing.

clasp ends a search that runs out of its solve limit as *unknown* when it has no
model, but as *satisfiable* when it has one: an optimization stopped after its
first models looks finished unless the session asks whether the search space
was exhausted. Mode O once took such a shot for a proof (IPC visitall-14:
"optimal" 53, where the optimum is 43). These tests give budgets from one
conflict up (doubling), on a task whose first models at a generous horizon are dear.
"""

from __future__ import annotations

import pytest

from tests.test_plan_union import RING, ring_problem, session_of
from tests.test_search_engine import optimum
from vbp_asp.asp.shots import ShotStatus
from vbp_asp.pddl.loader import parse_task
from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.outcome import Status
from vbp_asp.solver.solve import solve
from vbp_asp.task.model import Task
from vbp_asp.task.validate import validate_plan

#: Two parcels on a ring of six rooms: 13 steps at the optimum.
PARCELS = [(0, 3), (4, 1)]


def _task() -> Task:
    return parse_task(RING, ring_problem(6, PARCELS, 2))


@pytest.mark.parametrize("mode", ["O", "S"])
def test_an_optimization_out_of_conflicts_is_interrupted_not_finished(mode: str) -> None:
    task = _task()
    session, _ = session_of(task, mode=mode)
    session.extend_to(18 if mode == "O" else 10)
    best = session.solve(optimize=True)
    assert best.status is ShotStatus.OPTIMAL and best.model is not None
    statuses, conflicts = set(), 1
    while conflicts < 4 * max(1, best.conflicts):
        shot = session.solve(optimize=True, conflicts=conflicts)
        statuses.add((shot.status, shot.model is not None))
        assert shot.status is not ShotStatus.SAT  # SAT: a model, optimization not asked
        if shot.status is ShotStatus.OPTIMAL:
            assert shot.model is not None and shot.model.cost == best.model.cost
        if shot.model is not None:
            assert validate_plan(task, shot.model.plan).valid
        conflicts *= 2
    # The budgets reach both ends: stopped after a model, and the proven optimum.
    assert (ShotStatus.INTERRUPTED, True) in statuses and (ShotStatus.OPTIMAL, True) in statuses


def test_a_first_model_is_sat_whatever_the_budget() -> None:
    # A budget well above the ~1 000 conflicts the first model takes: a shot
    # with a budget that finds a model is SAT, not stopped.
    session, _ = session_of(_task(), mode="O")
    session.extend_to(18)
    shot = session.solve(optimize=False, conflicts=10_000)
    assert shot.status is ShotStatus.SAT and shot.model is not None


@pytest.mark.parametrize("slice_", [1, 3, 8])
def test_mode_o_with_tiny_slices_proves_only_the_optimum(slice_: int) -> None:
    # Slices of a few conflicts: the mode-S probe gives the first incumbent and
    # the improvement shots run out of conflicts right after cheaper models.
    task = _task()
    found = solve(task, "O", options=SolverOptions(timeout=60, state_limit=0,
                                                    o_slice_conflicts=slice_))
    assert found.status is Status.SOLVED_OPTIMALLY, found.reason
    _, ground = session_of(task, mode="O")
    assert found.cost == optimum(ground) == 13
    assert validate_plan(task, found.plan).valid
