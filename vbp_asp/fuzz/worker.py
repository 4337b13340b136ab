"""The fuzzer's worker processes: ``vbp_asp.cli.main`` run in process, output captured.

A :class:`Worker` is a spawned process that takes ``(argv, followup)``
requests over a pipe, runs :func:`run_cli` on each (the follow-up only after
an exit 0) and sends back the :class:`~vbp_asp.fuzz.verdict.Run` records.
Running the CLI in process spares an interpreter start per case; running it
in a separate process lets the runner kill a case that hangs
(:meth:`Worker.stop`) and go on with a fresh worker.
"""

from __future__ import annotations

import contextlib
import dataclasses
import io
import multiprocessing
import os
import tempfile
import time
import traceback
import typing
from collections.abc import Sequence
from multiprocessing.connection import Connection
from pathlib import Path

from vbp_asp.fuzz.cases import Case
from vbp_asp.fuzz.verdict import Run


def run_cli(argv: Sequence[str]) -> Run:
    """``vbp_asp.cli.main(argv)`` in this process with stdout and stderr captured."""
    from vbp_asp.cli.main import main

    out, err = io.StringIO(), io.StringIO()
    started = time.monotonic()
    code: int | None = None
    escaped = ""
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(list(argv))
        except BaseException:  # noqa: BLE001 - anything escaping main is a finding
            escaped = traceback.format_exc()
    return Run(code, out.getvalue(), err.getvalue(), escaped, time.monotonic() - started)


def _serve(conn: Connection) -> None:
    """Worker process: run (argv, followup) requests until the pipe closes.

    File descriptors 1 and 2 go to a scratch file, so that anything written
    around Python's ``sys.stdout``/``sys.stderr`` (by C code) is seen too.
    """
    with tempfile.TemporaryFile() as raw:
        os.dup2(raw.fileno(), 1)
        os.dup2(raw.fileno(), 2)
        while True:
            try:
                argv, followup = conn.recv()
            except EOFError:
                return
            runs = [_with_raw(run_cli(argv), raw)]
            if followup and runs[0].code == 0:
                runs.append(_with_raw(run_cli(followup), raw))
            conn.send(runs)


def _with_raw(run: Run, raw: typing.BinaryIO) -> Run:
    """``run`` with what was written to the raw descriptors appended to its stderr."""
    raw.seek(0)
    extra = raw.read().decode("utf-8", "replace")
    raw.seek(0)
    raw.truncate()
    return dataclasses.replace(run, stderr=run.stderr + extra) if extra else run


class Worker:
    """A worker process with its pipe and the case it is running."""

    def __init__(self, context: multiprocessing.context.BaseContext) -> None:
        self.conn, child = multiprocessing.Pipe()
        self.process = context.Process(target=_serve, args=(child,), daemon=True)  # type: ignore[attr-defined]
        self.process.start()
        child.close()
        self.case: Case | None = None
        self.case_dir = Path()
        self.started = 0.0

    def stop(self) -> None:
        self.conn.close()
        self.process.kill()
        self.process.join()
