"""The mutation fuzzer (vbp_asp.fuzz): its verdicts, and a CI-sized run with no failure.

The CI run takes 1200 seeded cases (about 15 s on an idle two-core machine); the long
run is ``python -m vbp_asp.fuzz --long``.
"""

from __future__ import annotations

import random
from pathlib import Path

import pytest

from vbp_asp.cli.main import main
from vbp_asp.fuzz.cases import Case, make_case
from vbp_asp.fuzz.mutations import mutate
from vbp_asp.fuzz.run import run_fuzz
from vbp_asp.fuzz.targets import Target, load_targets
from vbp_asp.fuzz.verdict import Run, classify

CI_CASES = 1200
KITCHEN = Path(__file__).resolve().parents[1] / "domains" / "kitchen"


def test_mutations_are_seeded() -> None:
    data = b"(define (domain d) (:predicates (p ?x)))\n"
    first = [mutate(random.Random(f"s{i}"), data) for i in range(50)]
    again = [mutate(random.Random(f"s{i}"), data) for i in range(50)]
    assert first == again
    assert len({m for m, _ in first}) > 40  # and they differ from each other


def test_cases_are_reproducible_from_seed_and_index() -> None:
    targets = load_targets()
    assert {t.command for t in targets} >= {"plan", "views", "catalog"}
    assert make_case(17, 3, targets, 1.0) == make_case(17, 3, targets, 1.0)
    assert make_case(17, 3, targets, 1.0) != make_case(18, 3, targets, 1.0)


def test_known_plans_are_valid_before_mutation(tmp_path: Path,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    targets = [t for t in load_targets() if t.command == "validate"]
    assert targets
    for target in targets:
        for rel, data in target.files:
            (tmp_path / rel).write_bytes(data)
        argv = ["validate", *(str(tmp_path / f) for f in ("domain.pddl", "problem.pddl", "plan.txt"))]
        assert main(argv) == 0, target.name
    assert capsys.readouterr().out.count("plan valid") == len(targets)


PLAN_CASE = Case(0, "t", (), (("domain.pddl", b""), ("problem.pddl", b"")),
                 ("plan", "{dir}/domain.pddl", "{dir}/problem.pddl", "--plan-file",
                  "{dir}/out.plan"), ("validate",), "{dir}/out.plan", ("out.plan",))


@pytest.fixture
def case_dir(tmp_path: Path) -> Path:
    (tmp_path / "domain.pddl").write_text("")
    (tmp_path / "problem.pddl").write_text("")
    return tmp_path


@pytest.mark.parametrize(("runs", "kind"), [
    ([Run(30, "", "d.pddl:3:4: error: unknown predicate 'p'\n")], "error"),
    ([Run(31, "", "d.pddl:1:2: warning: requirement ':typing' used but not declared\n"
                  "d.pddl:3:4: error: unsupported PDDL feature 'when'\n")], "error"),
    ([Run(20, "", "view 1/1 [O] timeout ...\nstatus: timeout: time limit reached\n")], "status"),
    ([Run(30, "", "error: no position for a file\n")], "failure"),
    ([Run(30, "", "d.pddl:3:4: error: one\nd.pddl:5:4: error: two\n")], "failure"),
    ([Run(30, "(a)\n", "d.pddl:3:4: error: unknown predicate 'p'\n")], "failure"),
    ([Run(40, "", "Traceback (most recent call last):\n  ...\nKeyError: 'x'\n")], "failure"),
    ([Run(None, "", "", escaped="Traceback ...")], "failure"),
    ([Run(20, "", "no status line\n")], "failure"),
    ([Run(0, "(a)\n", "status: solved\n")], "failure"),  # exit 0 without a plan file
    ([Run(1, "", "")], "failure"),
])
def test_classify(case_dir: Path, runs: list[Run], kind: str) -> None:
    assert classify(PLAN_CASE, runs, case_dir).kind == kind


def test_classify_checks_the_plan_file_and_the_validation(case_dir: Path) -> None:
    (case_dir / "out.plan").write_text("(a)\n; cost = 1 (unit cost)\n")
    plan = Run(0, "(a)\n; cost = 1 (unit cost)\n", "status: solved\n")
    assert classify(PLAN_CASE, [plan, Run(0, "plan valid", "")], case_dir).kind == "plan"
    assert classify(PLAN_CASE, [plan, Run(1, "", "plan invalid")], case_dir).kind == "failure"
    (case_dir / ".out.plan.x.tmp").write_text("(a")
    assert classify(PLAN_CASE, [plan, Run(0, "plan valid", "")], case_dir).kind == "failure"


def test_a_status_run_must_not_leave_a_plan_file(case_dir: Path) -> None:
    (case_dir / "out.plan").write_text("(a)\n")
    run = Run(10, "", "status: unsolvable: ...\n")
    assert classify(PLAN_CASE, [run], case_dir).kind == "failure"


def test_the_watchdog_kills_a_case_past_its_wall_limit_and_goes_on(tmp_path: Path) -> None:
    # Kitchen goal 3+5 takes seconds; only an unused file is mutated, so every
    # case plans it and is killed at the 0.5 s wall limit; a fresh worker takes over.
    assert main(["catalog", str(KITCHEN / "catalog.yaml"), "--export", str(tmp_path), "-q"]) == 0
    files = (("domain.pddl", (KITCHEN / "domain.pddl").read_bytes()),
             ("problem.pddl", (tmp_path / "3+5.pddl").read_bytes()), ("unused.txt", b"x"))
    slow = Target("kitchen 3+5", "plan", files, ("unused.txt",), 1)
    report = run_fuzz(2, seed=0, timeout=30, wall_limit=0.5, targets=[slow])
    assert report.counts == {"failure": 2}
    assert all(f.detail == "hang: no answer after 0.5s" for f in report.failures)


def test_ci_fuzz_run_has_no_failure() -> None:
    report = run_fuzz(CI_CASES, seed=0, timeout=0.5, jobs=2)
    assert not report.failures, report.summary()
    assert sum(report.counts.values()) == CI_CASES
    # the mix reaches every stage: plans, statuses, errors and exports
    assert min(report.counts[k] for k in ("plan", "status", "error", "ok")) > 0, report.counts
