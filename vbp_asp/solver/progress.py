"""Progress and time of one solver call: events for the caller, the clock.

:class:`SolverEvent` is what ``solve(on_event=...)`` receives (also logged at
debug level); :class:`Clock` is the call's deadline, from which every shot and
search takes its time limit.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from typing import NamedTuple, Protocol

from vbp_asp.task.model import GroundAction

log = logging.getLogger("vbp_asp.solver.solve")


class SolverEvent(NamedTuple):
    """Progress: ``kind`` is "view" (the view-based planner starts a view of its
    chain or of its proof of the optimum, ``horizon`` = its number, see
    :func:`view_begins`), "horizon" (about to solve it), "plan" (a better plan),
    "probe" (mode O asks mode S for a first plan), "state-search" (mode O's
    state-space search found the minimal cost, ``horizon`` = the steps of a plan
    of that cost) or "zero-relaxation" (mode O's proof attempt with zero-cost
    actions, ``horizon`` = positive-cost steps);
    ``seconds`` since the call; ``plan``: a "plan" event's plan where the solver
    has it in final form (the view-based planner announces the last view's
    plans as they come)."""

    kind: str
    horizon: int
    cost: int | None
    seconds: float
    plan: tuple[GroundAction, ...] = ()


EventCallback = Callable[[SolverEvent], None]


class Emit(Protocol):
    """How the solver reports an event: :func:`emitter`'s ``emit``."""

    def __call__(self, kind: str, horizon: int, cost: int | None,
                 plan: tuple[GroundAction, ...] = ()) -> None: ...


def view_begins(on_event: EventCallback | None, index: int, started: float) -> float:
    """Now (``time.monotonic()``), announced to ``on_event`` as view ``index``
    beginning, ``started`` being when the planner's run began."""
    began = time.monotonic()
    if on_event is not None:
        on_event(SolverEvent("view", index, None, began - started))
    return began


class Clock:
    """A deadline (None: unlimited) measured with the monotonic clock."""

    def __init__(self, timeout: float | None) -> None:
        self.started = time.monotonic()
        self.deadline = None if timeout is None else self.started + max(0.0, timeout)

    def remaining(self) -> float | None:
        return None if self.deadline is None else max(0.0, self.deadline - time.monotonic())

    def expired(self) -> bool:
        return self.deadline is not None and time.monotonic() >= self.deadline

    def elapsed(self) -> float:
        return time.monotonic() - self.started

    def limit(self, seconds: float | None) -> float | None:
        """``seconds`` capped by what is left (None: no cap at all)."""
        remaining = self.remaining()
        if seconds is None:
            return remaining
        return seconds if remaining is None else min(seconds, remaining)


def emitter(on_event: EventCallback | None, clock: Clock) -> Emit:
    """An ``emit(kind, horizon, cost, plan)`` that reports to ``on_event`` and the log."""
    def emit(kind: str, horizon: int, cost: int | None,
             plan: tuple[GroundAction, ...] = ()) -> None:
        if on_event is not None:
            on_event(SolverEvent(kind, horizon, cost, clock.elapsed(), plan))
        log.debug("%s: horizon %d, cost %s, %.2fs", kind, horizon, cost, clock.elapsed())
    return emit
