"""What the solver modes share: options, progress events, the clock, outcomes."""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass

from vbp_asp.result import SolveOutcome, Status
from vbp_asp.solver_session import Model

log = logging.getLogger("vbp_asp.solver")


@dataclass(frozen=True)
class SolverOptions:
    """Options of one :func:`vbp_asp.solver.solve` call.

    - ``timeout``: seconds this call may take, measured from the call (None: no
      limit). Solving is interrupted on time; grounding one horizon is not.
    - ``max_horizon``: the largest horizon (number of steps) tried.
    - ``seed``: clasp's random seed (runs are deterministic with one thread).
    - ``threads``: clasp's ``--parallel-mode``.
    - ``clingo_args``: passed to ``clingo.Control`` after the driver's own
      arguments, so they override them (e.g. ``("--configuration=handy",)``).
    - ``s_improve_budget``: at most this many seconds mode S spends minimizing
      cost after its first plan (it spends about the time that first plan
      took, at least 0.05 s).
    - ``o_incumbent_after``: seconds mode O searches its horizons before it asks
      the fast mode-S encoding for a first plan (an upper bound that prunes the
      rest of the search and is returned if the proof does not finish).
    - ``o_proof_budget``: seconds mode O may spend after it has a plan to prove
      that plan optimal (None: until ``timeout``); when it runs out the best
      plan is returned as ``solved`` with the bound actually proven.
    - ``o_state_limit``: most states mode O's exhaustive state-space search
      (:mod:`vbp_asp.state_prover`) may generate, about 350 bytes each, in a
      child process (0: no state-space search at all, in mode S neither).
    - ``pin_alternatives``: when the cost found is minimal and the state space
      small, also report the actions of every other plan of that cost
      (``SolveOutcome.alternatives``, :func:`vbp_asp.state_search.optimal_actions`).
    - ``refined_later``: a later view refines the plan (MODIFY pins its steps):
      where the cost found is minimal, return the plan of that cost that mentions
      the fewest objects (:mod:`vbp_asp.plan_choice`).
    - ``zero_cost_slack``: with zero-cost actions (no step bound follows from the
      costs) mode O stops after this many consecutive horizons without a
      cheaper plan, unless the LM-cut bound proves the plan optimal first.
    """

    timeout: float | None = None
    max_horizon: int = 200
    seed: int = 0
    threads: int = 1
    clingo_args: tuple[str, ...] = ()
    s_improve_budget: float = 2.0
    o_incumbent_after: float = 0.25
    o_proof_budget: float | None = None
    zero_cost_slack: int = 10
    o_state_limit: int = 1_500_000
    pin_alternatives: bool = False
    refined_later: bool = False


@dataclass(frozen=True)
class SolverEvent:
    """Progress: ``kind`` is "horizon" (about to solve it), "plan" (a better plan),
    "probe" (mode O asks mode S for a first plan), "state-search" (mode O's
    state-space search found the minimal cost, ``horizon`` = the steps of a plan
    of that cost) or "zero-relaxation" (mode O's proof attempt with zero-cost
    actions, ``horizon`` = positive-cost steps);
    ``seconds`` since the call."""

    kind: str
    horizon: int
    cost: int | None
    seconds: float


EventCallback = Callable[[SolverEvent], None]
Emit = Callable[[str, int, "int | None"], None]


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
    """An ``emit(kind, horizon, cost)`` that reports to ``on_event`` and the log."""
    def emit(kind: str, horizon: int, cost: int | None) -> None:
        if on_event is not None:
            on_event(SolverEvent(kind, horizon, cost, clock.elapsed()))
        log.debug("%s: horizon %d, cost %s, %.2fs", kind, horizon, cost, clock.elapsed())
    return emit


def timed_out(best: Model | None, horizon: int, mode: str, proven: str = "") -> SolveOutcome:
    """The outcome when time runs out: the best plan so far counts as ``solved``."""
    if best is None:
        return SolveOutcome(Status.TIMEOUT,
                            reason=f"time limit reached at horizon {horizon} (mode {mode})")
    proof = f"time limit reached at horizon {horizon}: best plan so far, optimality not proven"
    return SolveOutcome(Status.SOLVED, best.plan, best.cost, optimal=False,
                        proof=f"{proof}; {proven}" if proven else proof)
