"""A hard deadline for one command-line run: the answer comes on time even while
clingo grounds.

The solver keeps ``--timeout`` by interrupting clingo's asynchronous solve calls
and by checking its clock between the grounding of two steps. One grounding
call, though, cannot be interrupted (clingo has no such API), and the ``base``
program of a big task can take longer than the whole limit. clingo releases
the GIL while it grounds, so a watchdog thread can still run: it wakes
``GRACE`` after the limit and, if the run has not finished by then, lets the
command print its timeout result and ends the process with
:func:`os._exit` (the grounding thread cannot be stopped any other way).

Only for a real process (the console script): in process, e.g. under pytest,
ending the process would kill the caller, so :func:`hard_deadline` is then a
no-op. Output files are written atomically (:mod:`vbp_asp.atomic`), so an
expiry leaves no half-written file.
"""

from __future__ import annotations

import contextlib
import os
import sys
import threading
from collections.abc import Callable, Iterator

#: The watchdog fires this fraction of the limit late (the solver's own checks
#: come first when they can; the issue's bar is 10 %).
GRACE = 0.02


class Deadline:
    """The watchdog's shared state: ``finish()`` before writing the final output."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._finished = False

    def finish(self) -> None:
        """The run is done: from now on the watchdog does nothing. If it is firing
        right now this blocks until the process ends."""
        with self._lock:
            self._finished = True

    def _expire(self, on_expire: Callable[[], int]) -> None:
        with self._lock:
            if self._finished:
                return
            try:
                code = on_expire()
            finally:
                sys.stdout.flush()
                sys.stderr.flush()
            os._exit(code)


@contextlib.contextmanager
def hard_deadline(seconds: float | None, on_expire: Callable[[], int],
                  enabled: bool = True) -> Iterator[Deadline]:
    """While inside: if ``seconds`` (plus ``GRACE``) pass, call ``on_expire`` (it
    prints the timeout result and returns the exit code) and end the process.

    ``enabled`` False (in-process callers) or ``seconds`` None: nothing is watched.
    """
    deadline = Deadline()
    if seconds is None or not enabled:
        yield deadline
        return
    stop = threading.Event()

    def watch() -> None:
        if not stop.wait(seconds * (1 + GRACE)):
            deadline._expire(on_expire)

    thread = threading.Thread(target=watch, name="vbp-asp-deadline", daemon=True)
    thread.start()
    try:
        yield deadline
    finally:
        deadline.finish()
        stop.set()
