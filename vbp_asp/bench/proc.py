"""Timed subprocesses for the benchmark: whole-process wall time, hard kill on a limit.

Every planner run of ``vbp-asp bench`` (vbp-asp itself and Fast Downward) is a
fresh process, as in the paper, so start-up, parsing and translation are part of
the time. The process is started in its own session, so on the wall-clock limit
the whole group (Fast Downward's driver, translator and search) is killed.
"""

from __future__ import annotations

import os
import signal
import subprocess
import time
from collections.abc import Sequence
from dataclasses import dataclass


@dataclass(frozen=True)
class ProcessRun:
    """What one finished (or killed) process left: exit code, output, wall seconds."""

    returncode: int
    stdout: str
    stderr: str
    seconds: float
    killed: bool


def run_timed(command: Sequence[str], kill_after: float, cwd: str | None = None) -> ProcessRun:
    """Run ``command``; kill its process group after ``kill_after`` wall seconds."""
    started = time.perf_counter()
    proc = subprocess.Popen(list(command), cwd=cwd, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)
    killed = False
    try:
        out, err = proc.communicate(timeout=kill_after)
    except subprocess.TimeoutExpired:
        killed = True
        _kill_group(proc)
        out, err = proc.communicate()
    seconds = time.perf_counter() - started
    return ProcessRun(proc.returncode, out or "", err or "", seconds, killed)


def _kill_group(proc: subprocess.Popen[str]) -> None:
    """SIGKILL the session started for ``proc`` (it and every child it spawned)."""
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


def tail(text: str, lines: int = 3) -> str:
    """The last non-empty lines of ``text`` joined by `` | `` (for CSV notes)."""
    kept = [line.strip() for line in text.splitlines() if line.strip()]
    return " | ".join(kept[-lines:])
