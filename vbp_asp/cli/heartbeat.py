"""The progress line of a long view: ``plan`` is never silent for more than a few seconds.

The per-view line comes when a view ends, and a view can take a while (a long
horizon, a grounding, a proof). :class:`Heartbeat` keeps what the planner and
the solver last reported (``SolverEvent``: the view the chain is in, which a
backtrack takes back to an earlier one; the horizon being solved, the view's
best cost so far) and a daemon thread prints it on stderr whenever ``PROGRESS_SECONDS``
passed without another line::

    ... view 2/3: horizon 14, best cost 30 (12.4s)

It runs while clingo grounds too (clingo releases the GIL). ``-q`` turns it off
with every other progress line.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable

from vbp_asp.solver.progress import SolverEvent

#: Longest silence on stderr during a run with progress lines (seconds).
PROGRESS_SECONDS = 3.0


class Heartbeat:
    """The run's latest state and the thread that prints it when stderr is quiet."""

    def __init__(self, view_count: int, write: Callable[[str], None],
                 every: float = PROGRESS_SECONDS) -> None:
        self.view_count = view_count
        self.view = 1
        self.horizon: int | None = None
        self.cost: int | None = None
        self._write = write
        self._every = every
        self._started = self._spoke = time.monotonic()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._beat, name="vbp-asp-progress", daemon=True)

    def __enter__(self) -> Heartbeat:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()

    def event(self, event: SolverEvent) -> None:
        """A view begins (kind "view"), or a solver event of the current view."""
        if event.kind == "view":
            self.view, self.horizon, self.cost = event.horizon, None, None
            return
        self.horizon = event.horizon
        if event.cost is not None:
            self.cost = event.cost

    def said(self) -> None:
        """Another line was printed."""
        self._spoke = time.monotonic()

    def line(self) -> str:
        horizon = "no horizon yet" if self.horizon is None else f"horizon {self.horizon}"
        cost = "no plan yet" if self.cost is None else f"best cost {self.cost}"
        return (f"... view {self.view}/{self.view_count}: {horizon}, {cost} "
                f"({time.monotonic() - self._started:.1f}s)")

    def _beat(self) -> None:
        while not self._stop.wait(min(0.5, self._every)):
            if time.monotonic() - self._spoke >= self._every:
                self._write(self.line())
                self._spoke = time.monotonic()
