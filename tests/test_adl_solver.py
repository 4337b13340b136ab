"""The solver on ADL and derived predicates: random tasks against breadth-first
search with the reference semantics, FILTER's views as relaxations, and the
IPC ADL/derived instances of ``shared/benchmarks/extended``."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from tests.adl_random import optimum, random_task
from tests.solver_checks import check_both_modes
from vbp_asp.asp.program_text import program_text
from vbp_asp.pddl.loader import load_task
from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.outcome import Status
from vbp_asp.solver.solve import solve
from vbp_asp.task.validate import validate_plan
from vbp_asp.vbp.filter import filter_task

EXTENDED = Path(__file__).resolve().parents[2] / "shared" / "benchmarks" / "extended"
OPTIONS = SolverOptions(timeout=20)


def _solvable(seeds: range) -> list[tuple[int, int]]:
    cases = []
    for seed in seeds:
        best = optimum(random_task(seed))
        if best is not None:
            cases.append((seed, best))
    return cases


CASES = _solvable(range(120))


def test_the_random_tasks_vary() -> None:
    """Enough of them need several steps, and some have none (the goal holds)."""
    lengths = [best for _, best in CASES]
    assert len(CASES) >= 40
    assert sum(1 for n in lengths if n >= 2) >= 10 and 0 in lengths


@pytest.mark.parametrize("state_limit", [OPTIONS.state_limit, 0], ids=["default", "clingo"])
@pytest.mark.parametrize("seed,best", CASES)
def test_mode_o_finds_the_optimum_and_mode_s_a_valid_plan(seed: int, best: int,
                                                           state_limit: int) -> None:
    """With the state-space search and with clingo alone (state limit 0)."""
    check_both_modes(random_task(seed), best, SolverOptions(timeout=20, state_limit=state_limit))



@pytest.mark.parametrize("seed,best", CASES[:30])
def test_a_view_is_a_relaxation(seed: int, best: int) -> None:
    """FILTER with some predicates dropped (conditions cut make their effects free):
    the view's optimum is at most the task's, and its plan checks out on the view."""
    task = random_task(seed)
    for dropped in ("q", "flag", "r"):
        keep = frozenset(task.predicates) - {dropped}
        view = filter_task(task, keep).task
        found = solve(view, "O", options=SolverOptions(timeout=20, state_limit=0))
        assert found.status is Status.SOLVED_OPTIMALLY, (dropped, found.reason)
        assert found.cost <= best
        assert validate_plan(view, found.plan).valid


def test_unsolvable_random_tasks_are_proven_unsolvable() -> None:
    """Where breadth-first search finds no plan, both modes prove that none exists
    (the exhaustive state-space search); clingo alone returns none either."""
    unsolvable = [seed for seed in range(60) if optimum(random_task(seed), 20) is None][:5]
    assert unsolvable
    alone = SolverOptions(timeout=2, max_horizon=8, state_limit=0)
    for seed in unsolvable:
        for mode in "SO":
            assert solve(random_task(seed), mode, options=OPTIONS).status is Status.UNSOLVABLE
            assert not solve(random_task(seed), mode, options=alone).status.has_plan


def test_the_clingo_program_of_an_adl_view_runs_in_plain_clingo() -> None:
    """``compile`` writes the ADL encodings unrolled; clingo finds the optimum."""
    import clingo

    seed, best = next((s, b) for s, b in CASES if b >= 2)
    task = random_task(seed)
    for mode in "OS":
        ctl = clingo.Control(["--opt-mode=optN", "0"])
        ctl.add("base", [], program_text(task, None, mode, best))
        ctl.ground([("base", [])])
        costs = []
        ctl.solve(on_model=lambda m: costs.append(m.cost) if m.optimality_proven else None)
        if mode == "O":
            assert costs and costs[0] == [best]
        else:
            assert costs


# -- the IPC instances ---------------------------------------------------------------------

def _instances() -> list[tuple[str, str, str, int | None]]:
    reference = EXTENDED / "reference.csv"
    if not reference.is_file():
        return []
    with reference.open(newline="") as handle:
        return [(row["key"], row["domain"], row["problem"], int(row["lama_cost"]))
                for row in csv.DictReader(handle)
                if row["key"].startswith(("adl-", "derived-"))]


#: Optimal costs of Fast Downward's astar(blind()) (it supports conditional effects
#: and axioms; lmcut does not), 300 s each; assembly's it did not settle.
BLIND_OPTIMUM = {
    "adl-miconic-full/instance-1": 4, "adl-miconic-full/instance-2": 3,
    "adl-miconic-full/instance-3": 4, "adl-miconic-full/instance-4": 4,
    "adl-openstacks/instance-1": 2, "adl-openstacks/instance-2": 2,
    "adl-openstacks/instance-3": 2,
    "adl-schedule/instance-1": 2, "adl-schedule/instance-2": 2, "adl-schedule/instance-3": 2,
    "derived-philosophers/instance-1": 18, "derived-philosophers/instance-2": 27,
    "derived-philosophers/instance-3": 36, "derived-psr-middle/instance-1": 4,
    "derived-psr-middle/instance-2": 3, "derived-psr-middle/instance-3": 5,
}


@pytest.mark.skipif(not _instances(), reason="needs ../shared/benchmarks/extended")
@pytest.mark.parametrize("key,domain,problem,lama", _instances())
def test_mode_s_solves_every_ipc_adl_instance(key: str, domain: str, problem: str,
                                              lama: int) -> None:
    task = load_task(EXTENDED / domain, EXTENDED / problem)
    assert not task.is_strips
    found = solve(task, "S", options=SolverOptions(timeout=30))
    assert found.status.has_plan, found.reason
    report = validate_plan(task, found.plan)
    assert report.valid, report.message
    assert found.cost == report.cost


@pytest.mark.skipif(not _instances(), reason="needs ../shared/benchmarks/extended")
@pytest.mark.parametrize("key", sorted(BLIND_OPTIMUM))
def test_mode_o_proves_fast_downwards_optimum(key: str) -> None:
    row = next(r for r in _instances() if r[0] == key)
    task = load_task(EXTENDED / row[1], EXTENDED / row[2])
    found = solve(task, "O", options=SolverOptions(timeout=30))
    assert found.status is Status.SOLVED_OPTIMALLY, found.reason
    assert found.cost == BLIND_OPTIMUM[key]
    assert validate_plan(task, found.plan).valid
