"""Mode O and S on the IPC regression instances against Fast Downward's optima.

``shared/benchmarks/reference.csv`` holds seq-opt-lmcut's optimal costs; mode O
must return exactly that cost, mode S a plan no cheaper than it, and every plan
is checked by the independent simulator on the full task.
"""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from vbp_asp.pddl.loader import load_task
from vbp_asp.solver.outcome import Status
from vbp_asp.solver.solve import SolverOptions, solve
from vbp_asp.task.validate import validate_plan

BENCH = Path(__file__).resolve().parents[2] / "shared" / "benchmarks"


def regression_rows() -> list[dict[str, str]]:
    if not (BENCH / "reference.csv").is_file():
        return []
    with open(BENCH / "reference.csv", newline="") as handle:
        return [row for row in csv.DictReader(handle) if row["set"] == "regression"]


ROWS = regression_rows()
pytestmark = pytest.mark.skipif(not ROWS, reason="shared benchmarks absent")

@pytest.mark.parametrize("row", ROWS, ids=[r["key"] for r in ROWS])
def test_mode_o_matches_the_reference_optimum(row: dict[str, str]) -> None:
    task = load_task(BENCH / row["domain"], BENCH / row["problem"])
    outcome = solve(task, "O", options=SolverOptions(timeout=120))
    assert outcome.status.has_plan, outcome.reason
    report = validate_plan(task, outcome.plan)
    assert report.valid, report.message
    assert outcome.cost == report.cost == int(row["opt_cost"])
    assert outcome.optimal and outcome.status is Status.SOLVED_OPTIMALLY, outcome.proof


@pytest.mark.parametrize("row", ROWS, ids=[r["key"] for r in ROWS])
def test_mode_s_gives_a_valid_plan(row: dict[str, str]) -> None:
    task = load_task(BENCH / row["domain"], BENCH / row["problem"])
    outcome = solve(task, "S", options=SolverOptions(timeout=120))
    assert outcome.status is Status.SOLVED, outcome.reason
    report = validate_plan(task, outcome.plan)
    assert report.valid, report.message
    assert report.cost == outcome.cost >= int(row["opt_cost"])
    assert not outcome.optimal
