"""Mode O under a time limit (:mod:`vbp_asp.solver.fallback`): the time to find
a plan and the time to prove it.

Three quarters of the limit are mode O's to find a first plan (mode S gets the
rest where it finds none); where no later view needs the time, a plan found
within them is proven up to the whole limit (``o_first_plan_seconds``).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from vbp_asp.pddl.loader import load_task
from vbp_asp.solver import fallback
from vbp_asp.solver.outcome import SolveOutcome, Status
from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.solve import solve

from tests.task_builder import BENCHMARKS

LOGISTICS = Path(BENCHMARKS) / "logistics"


@pytest.mark.parametrize("refined_later, first_plan_seconds, o_seconds", [
    (False, 6.0, 8.0),  # the last view: a plan within 6 s, its proof up to 8 s
    (True, None, 6.0),  # a later view refines it: 6 s in all, the rest is theirs
])
def test_mode_o_gets_three_quarters_to_find_a_plan_and_the_last_view_the_rest_to_prove_it(
        monkeypatch, refined_later, first_plan_seconds, o_seconds) -> None:
    seen = {}

    def mode_o(task, pins, nogoods, options, clock, on_event):
        seen["first"], seen["left"] = options.o_first_plan_seconds, clock.remaining()
        return SolveOutcome(Status.SOLVED_OPTIMALLY, (), 0, optimal=True), None

    monkeypatch.setattr(fallback, "_mode_o", mode_o)
    options = SolverOptions(timeout=8.0, s_fallback=True, refined_later=refined_later)
    fallback.solve_o_then_s(None, None, (), options, None)  # type: ignore[arg-type]
    if first_plan_seconds is None:
        assert seen["first"] is None
    else:
        assert seen["first"] == pytest.approx(first_plan_seconds, abs=0.1)
    assert seen["left"] == pytest.approx(o_seconds, abs=0.1)


@pytest.mark.skipif(not LOGISTICS.is_dir(), reason="needs ../shared/benchmarks")
def test_mode_o_without_a_plan_in_its_first_plan_time_ends_there_not_at_the_limit() -> None:
    task = load_task(str(LOGISTICS / "domain.pddl"), str(LOGISTICS / "instance-5.pddl"))
    alone = SolverOptions(timeout=120, state_limit=0)  # clingo alone: no plan at once
    assert solve(task, "O", options=alone).cost == 17
    outcome = solve(task, "O", options=replace(alone, o_first_plan_seconds=0.0))
    assert outcome.status is Status.TIMEOUT and not outcome.plan
