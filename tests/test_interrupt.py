"""Ctrl-C and ``kill``: an interrupted ``vbp-asp plan`` stops at once and cleanly.

The planner runs as a real process on a task it cannot finish within seconds
(kitchen goal 3+5, one view, mode O: over 20 s on the CI machine). After 1.5 s
it gets SIGTERM or SIGINT and must then, within a few seconds, exit with 20,
print exactly one line on stderr (no traceback), print nothing on stdout and
leave no ``--plan-file`` (nor a temporary file) behind.
"""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from vbp_asp.cli import exitcodes
from vbp_asp.cli.main import main

ROOT = Path(__file__).resolve().parents[1]
KITCHEN = ROOT / "domains" / "kitchen"


@pytest.fixture(scope="module")
def long_problem(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("export")
    assert main(["catalog", str(KITCHEN / "catalog.yaml"), "--export", str(out), "-q"]) == 0
    return out / "3+5.pddl"


def _default_sigint() -> None:
    # A shell starts background jobs with SIGINT ignored, and Python then keeps
    # ignoring it; a user at a terminal has the default, which this restores.
    signal.signal(signal.SIGINT, signal.SIG_DFL)


@pytest.mark.parametrize(("sig", "message"), [
    (signal.SIGTERM, "error: interrupted by SIGTERM"),
    (signal.SIGINT, "error: interrupted"),
], ids=["SIGTERM", "SIGINT"])
def test_signal_stops_plan_cleanly(long_problem: Path, tmp_path: Path, sig: signal.Signals,
                                   message: str) -> None:
    plan_file = tmp_path / "out.plan"
    command = [sys.executable, "-m", "vbp_asp.cli", "plan", str(KITCHEN / "domain.pddl"),
               str(long_problem), "--modes", "O", "--timeout", "60", "--plan-file", str(plan_file)]
    proc = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, preexec_fn=_default_sigint)
    try:
        time.sleep(1.5)
        assert proc.poll() is None, "the task finished before it could be interrupted"
        sent = time.monotonic()
        proc.send_signal(sig)
        out, err = proc.communicate(timeout=30)
        stopped_after = time.monotonic() - sent
    finally:
        proc.kill()
        proc.wait()
    assert "Traceback" not in err
    assert proc.returncode == exitcodes.TIMEOUT, err
    assert err.splitlines() == [message]
    assert out == ""
    assert list(tmp_path.iterdir()) == []  # neither the plan file nor a temporary one
    assert stopped_after < 5, f"took {stopped_after:.1f}s to stop"


# A signal that lands while clingo runs Python code of ours (here its logger, which
# sends the signal itself, so the race of the test above is certain): clingo's
# bindings abort the process if that code raises. Shielded, the handler that was in
# place runs once the call has returned, and raises there.
_SIGNAL_IN_LOGGER = """
import os, signal, sys
import clingo
from vbp_asp.asp.shield import shielded

signal.signal(signal.SIGINT, signal.default_int_handler)  # were it ignored (a background job)
signal.signal(signal.SIGTERM, lambda signum, frame: sys.exit(signum))

def logger(code, message):
    os.kill(os.getpid(), signal.Signals[sys.argv[1]])
    for _ in range(1000):  # bytecodes, at which Python runs the handler
        pass

ctl = clingo.Control(logger=logger)
ctl.add("base", [], "a :- b.")  # grounding logs: b occurs in no rule head
try:
    with shielded() if sys.argv[2] == "shielded" else open(os.devnull):
        ctl.ground([("base", [])])
except KeyboardInterrupt:
    sys.exit(3)
print("ground")
"""


@pytest.mark.parametrize(("sig", "code"), [("SIGINT", 3), ("SIGTERM", signal.SIGTERM)])
def test_signal_inside_a_clingo_callback_is_raised_after_the_call(sig: str, code: int) -> None:
    run = subprocess.run([sys.executable, "-c", _SIGNAL_IN_LOGGER, sig, "shielded"],
                         cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert (run.returncode, run.stdout, run.stderr) == (code, "", "")


def test_signal_inside_a_clingo_callback_unshielded_aborts() -> None:
    # The reason for the shield: without it the same run dies in clingo's C++.
    run = subprocess.run([sys.executable, "-c", _SIGNAL_IN_LOGGER, "SIGINT", "bare"],
                         cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert run.returncode not in (0, 3), run
    assert "KeyboardInterrupt" in run.stderr


def test_shield_keeps_the_handlers_and_nests() -> None:
    from vbp_asp.asp.shield import shielded

    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        with pytest.raises(KeyboardInterrupt):
            with shielded():
                with shielded():
                    signal.raise_signal(signal.SIGINT)
                    inner_reached = True
                outer_reached = True
        assert inner_reached and outer_reached
        assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    finally:
        signal.signal(signal.SIGINT, previous)


_SIGNAL_IN_INIT = """
import os, signal, sys
from tests.test_plan_union import RING, ring_problem, session_of
from vbp_asp.asp.goal_directed import GoalDirected
from vbp_asp.pddl.loader import parse_task

signal.signal(signal.SIGINT, signal.default_int_handler)
init = GoalDirected.init

def init_with_signal(self, control):
    os.kill(os.getpid(), signal.SIGINT)
    for _ in range(1000):
        pass
    init(self, control)

session, _ = session_of(parse_task(RING, ring_problem(4, [(0, 2)], 1)))
session.extend_to(3)
GoalDirected.init = init_with_signal
try:
    session.solve(optimize=False)
except KeyboardInterrupt:
    GoalDirected.init = init
    shot = session.solve(optimize=False)  # the interrupted search was closed
    print(shot.status.name)
"""


def test_a_signal_in_the_propagators_init_closes_the_search_it_started() -> None:
    run = subprocess.run([sys.executable, "-c", _SIGNAL_IN_INIT], cwd=ROOT,
                         capture_output=True, text=True, timeout=60)
    assert (run.returncode, run.stdout, run.stderr) == (0, "SAT\n", "")
