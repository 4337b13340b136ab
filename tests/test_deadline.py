"""``--timeout`` and signals hold while clingo grounds (:mod:`vbp_asp.cli.deadline`).

The task below has one schema with four parameters over 30 objects and static
preconditions that hold everywhere: 810 000 reachable instances, whose
planning takes far longer than the 2 s limit (26 s on a 2-core machine, almost
all of it grounding, which cannot be interrupted). The real process must still end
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

from vbp_asp.cli.deadline import hard_deadline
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
 (:action finish :parameters (?a - thing)
  :precondition (and (q ?a ?a ?a ?a))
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
    assert LIMIT <= result["seconds"] <= LIMIT * 1.1
    assert not plan_file.exists()
    # Interpreter start-up and imports come on top of the limit; grounding alone
    # would take several times longer than this.
    assert wall < LIMIT * 1.1 + 3.0, f"took {wall:.1f}s"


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
    assert err.splitlines() == ["error: interrupted by SIGTERM"]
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
