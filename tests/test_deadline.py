"""``--timeout`` and signals hold while clingo grounds (:mod:`vbp_asp.cli.deadline`).

The task below has one schema with four parameters over 30 objects and static
preconditions that hold everywhere: 810 000 reachable instances, each relevant
to the goal (the last action needs two of their effects), whose planning takes
far longer than the 2 s limit (more than 40 s on a 2-core machine, almost all of
it clingo's grounding, which cannot be interrupted). The real process must still end
soon after the limit with exit code 20, one status line and a parseable JSON
result, and no plan file; SIGTERM sent while it grounds must stop it within a
few seconds, as it does while clingo solves (tests/test_interrupt.py).
"""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from vbp_asp.cli.deadline import EXIT_SECONDS, hard_deadline, process_age, run_limit
from vbp_asp.cli import exitcodes

ROOT = Path(__file__).resolve().parents[1]
OBJECTS = 30
LIMIT = 2.0

DOMAIN = """(define (domain wide)
 (:requirements :strips :typing)
 (:types thing)
 (:predicates (p ?x - thing) (q ?a ?b ?c ?d - thing) (done))
 (:action link :parameters (?a ?b ?c ?d - thing)
  :precondition (and (p ?a) (p ?b) (p ?c) (p ?d))
  :effect (and (q ?a ?b ?c ?d)))
 (:action finish :parameters (?a ?b ?c ?d - thing)
  :precondition (and (q ?a ?b ?c ?d) (q ?d ?c ?b ?a))
  :effect (and (done))))
"""


@pytest.fixture
def wide_task(tmp_path: Path) -> tuple[Path, Path]:
    domain, problem = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    domain.write_text(DOMAIN)
    names = [f"o{i}" for i in range(OBJECTS)]
    problem.write_text(f"(define (problem w) (:domain wide) (:objects {' '.join(names)} - thing)\n"
                       f" (:init {' '.join(f'(p {n})' for n in names)}) (:goal (and (done))))\n")
    return domain, problem


def test_timeout_holds_while_grounding(wide_task: tuple[Path, Path], tmp_path: Path) -> None:
    domain, problem = wide_task
    plan_file = tmp_path / "out.plan"
    started = time.monotonic()
    proc = subprocess.run([sys.executable, "-m", "vbp_asp.cli", "plan", str(domain), str(problem),
                           "--timeout", str(LIMIT), "--json", "--plan-file", str(plan_file)],
                          cwd=ROOT, capture_output=True, text=True, timeout=120)
    wall = time.monotonic() - started
    assert proc.returncode == exitcodes.TIMEOUT, proc.stderr
    assert "Traceback" not in proc.stderr
    (line,) = proc.stderr.splitlines()
    assert line.startswith("status: timeout: the time limit of 2s ran out in view 1 while clingo")
    result = json.loads(proc.stdout)
    assert result["status"] == "timeout" and result["plan"] == [] and result["views"] == []
    # The limit bounds the whole process: the run's own clock gets what start-up left.
    assert LIMIT - 1.5 <= result["seconds"] <= LIMIT
    assert not plan_file.exists()
    # Grounding alone would take several times longer than this (the exact bar,
    # T + 10 %, is measured in BENCHMARKS.md, not in a timed test).
    assert wall < LIMIT * 1.1 + 1.0, f"took {wall:.1f}s"


def test_sigterm_stops_a_run_that_is_grounding(wide_task: tuple[Path, Path],
                                              tmp_path: Path) -> None:
    domain, problem = wide_task
    plan_file = tmp_path / "out.plan"
    proc = subprocess.Popen([sys.executable, "-m", "vbp_asp.cli", "plan", str(domain), str(problem),
                             "--timeout", "120", "--plan-file", str(plan_file)],
                            cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        time.sleep(2.0)  # imports and parsing are done, grounding has begun
        assert proc.poll() is None
        sent = time.monotonic()
        proc.send_signal(signal.SIGTERM)
        out, err = proc.communicate(timeout=60)
        stopped_after = time.monotonic() - sent
    finally:
        proc.kill()
        proc.wait()
    assert proc.returncode == exitcodes.TIMEOUT, err
    *progress, last = err.splitlines()  # progress lines while clingo grounds, then the stop
    assert last == "error: interrupted by SIGTERM"
    assert all(line.startswith("... view 1/1: ") for line in progress)
    assert out == "" and not plan_file.exists()
    assert stopped_after < 10, f"took {stopped_after:.1f}s to stop"


def test_the_watchdog_does_nothing_when_the_run_finishes() -> None:
    fired = []
    with hard_deadline(0.05, lambda: fired.append(1) or 0) as deadline:
        deadline.finish()
    time.sleep(0.1)
    assert fired == []


def test_in_process_the_watchdog_is_off() -> None:
    fired = []
    with hard_deadline(0.01, lambda: fired.append(1) or 0, enabled=False):
        time.sleep(0.05)
    assert fired == []


def test_the_limit_of_a_real_process_counts_from_its_start() -> None:
    probe = ("import time; from vbp_asp.cli.deadline import process_age, run_limit; "
             "time.sleep(0.3); print(process_age(), run_limit(5.0, True))")
    proc = subprocess.run([sys.executable, "-c", probe], cwd=ROOT, capture_output=True,
                          text=True, timeout=60, check=True)
    age, limit = map(float, proc.stdout.split())
    assert 0.3 <= age < 10.0
    assert limit == pytest.approx(5.0 - age - EXIT_SECONDS, abs=0.05)
    assert run_limit(5.0, real_process=False) == 5.0 and run_limit(None, True) is None
    assert process_age() > 0 and run_limit(0.001, True) == 0.01


def test_the_heartbeat_speaks_when_stderr_is_quiet() -> None:
    from vbp_asp.cli.heartbeat import Heartbeat
    from vbp_asp.solver.progress import SolverEvent

    lines: list[str] = []
    with Heartbeat(3, lines.append, every=0.05) as beat:
        assert beat.line().startswith("... view 1/3: no horizon yet, no plan yet (")
        beat.event(SolverEvent("horizon", 7, None, 0.1))
        beat.event(SolverEvent("plan", 7, 30, 0.2))
        beat.event(SolverEvent("horizon", 8, None, 0.3))
        deadline = time.monotonic() + 5.0
        while not lines and time.monotonic() < deadline:
            time.sleep(0.01)
        assert lines and lines[0].startswith("... view 1/3: horizon 8, best cost 30 (")
        beat.event(SolverEvent("view", 2, None, 0.4))
        assert beat.line().startswith("... view 2/3: no horizon yet, no plan yet")
        beat.event(SolverEvent("view", 1, None, 0.5))  # a backtrack: view 1 again
        assert beat.line().startswith("... view 1/3: no horizon yet")
    count = len(lines)
    time.sleep(0.2)
    assert len(lines) <= count + 1  # stopped on leaving the block


def test_plan_prints_progress_during_a_long_view(wide_task: tuple[Path, Path]) -> None:
    domain, problem = wide_task
    proc = subprocess.run([sys.executable, "-m", "vbp_asp.cli", "plan", str(domain), str(problem),
                           "--timeout", "4"], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert proc.returncode == exitcodes.TIMEOUT
    assert "... view 1/1: " in proc.stderr  # while clingo grounds: no other line for 3 s
    quiet = subprocess.run([sys.executable, "-m", "vbp_asp.cli", "plan", str(domain),
                            str(problem), "--timeout", "4", "-q"], cwd=ROOT, capture_output=True,
                           text=True, timeout=120)
    assert quiet.stderr == ""
