"""Mode O's incumbent: the best plan so far, the bounds proven against it, the proofs.

:class:`Incumbent` keeps the cheapest plan found by any engine (clingo's
horizons, the mode-S probe, the state-space search), LM-cut's lower bound and
the proof budget; its methods decide, from the bounds alone, whether the
incumbent is proven optimal and build the outcomes with their proof texts
(the argument is in :mod:`vbp_asp.solver.optimal`).
"""

from __future__ import annotations

import time
from collections.abc import Sequence

from vbp_asp.asp.shots import Model
from vbp_asp.search.problem import SearchResult
from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.outcome import SolveOutcome, Status, Stop, timed_out
from vbp_asp.solver.progress import Emit


class Incumbent:
    """The best plan of one mode-O run and what is proven about it."""

    def __init__(self, costs: Sequence[int], lower: int, options: SolverOptions,
                 emit: Emit) -> None:
        self.costs, self.lower = costs, lower  # lower: LM-cut, raised by operator counting
        self.lmcut = lower                     # and by the state-space search
        self.counted: int | None = None        # operator counting's bound, where it raised lower
        self.options, self.emit = options, emit
        self.c_min = min(costs, default=1)
        self.c_max = max(costs, default=1)
        self.uniform = self.c_min > 0 and self.c_min == self.c_max
        self.best: Model | None = None
        self.improved_at = 0  # the horizon of the last cheaper plan
        self.proof_deadline: float | None = None

    def offer(self, model: Model, horizon: int) -> bool:
        """Take ``model`` if it is cheaper than the incumbent; the first plan
        starts the proof budget (``o_proof_budget``)."""
        if self.best is not None and model.cost >= self.best.cost:
            return False
        if self.best is None and self.options.o_proof_budget is not None:
            self.proof_deadline = time.monotonic() + self.options.o_proof_budget
        self.best, self.improved_at = model, horizon
        self.emit("plan", horizon, model.cost, model.plan)
        return True

    def raise_lower(self, counted: int) -> bool:
        """Take operator counting's bound (:mod:`vbp_asp.asp.counting`) if it is
        above the lower bound; True if it was."""
        if counted <= self.lower:
            return False
        self.lower = self.counted = counted
        return True

    def lower_text(self) -> str:
        """The lower bounds behind ``lower``, for the proofs: "LM-cut 21", or
        "LM-cut 21, operator counting 23" where counting raised it."""
        counted = "" if self.counted is None else f", operator counting {self.counted}"
        return f"LM-cut {self.lmcut}{counted}"

    def cap(self) -> int | None:
        """The cost bound of the next shot: cheaper than the incumbent."""
        return None if self.best is None else self.best.cost - 1

    def proof_time_over(self) -> bool:
        return self.proof_deadline is not None and time.monotonic() >= self.proof_deadline

    def step_limit(self, cost: int) -> int | None:
        """Most steps a plan cheaper than ``cost`` can have; None if unbounded."""
        if self.c_min < 0:
            return None
        if cost <= 0:
            return 0
        if self.c_min == 0:
            return None
        return (cost - 1) // self.c_min

    # -- outcomes -------------------------------------------------------------------

    def finished(self, h: int, found_here: bool) -> SolveOutcome | None:
        """The final outcome once horizon h is exhausted, or None to go on."""
        assert self.best is not None
        cost = self.best.cost
        proof = ""
        if cost <= self.lower:
            proof = f"optimal: cost {cost} equals the lower bound ({self.lower_text()})"
        elif self.uniform and found_here:
            start = f"lower bound {self.lower} ({self.lower_text()}), then " if self.lower else ""
            proof = (f"optimal: no plan has fewer than {h} steps ({start}each horizon "
                     f"refuted) and every action costs {self.c_min}")
        else:
            limit = self.step_limit(cost)
            if limit is not None and h >= limit:
                proof = (f"optimal: no plan with cost < {cost} within {limit} steps "
                         f"(c_min={self.c_min})")
            elif limit is None and h - self.improved_at >= self.options.zero_cost_slack:
                return self.bounded(h, "zero-cost actions: no global proof",
                                    Stop.ZERO_COST_SLACK)
        return self.optimal(proof) if proof else None

    def optimal(self, proof: str) -> SolveOutcome:
        """The incumbent, proven optimal by ``proof``."""
        assert self.best is not None
        return SolveOutcome(Status.SOLVED_OPTIMALLY, self.best.plan, self.best.cost,
                            optimal=True, proof=proof)

    def improvement_refuted(self, top: int) -> SolveOutcome:
        """The incumbent, optimal: no cheaper plan within ``top`` steps, the most one can have."""
        assert self.best is not None
        return self.optimal(f"optimal: no plan with cost < {self.best.cost} within {top} "
                            f"steps (c_min={self.c_min})")

    def zero_relaxation_refuted(self, layers: int, c_pos: int) -> SolveOutcome:
        """The incumbent, optimal: the zero-cost relaxation has no cheaper model."""
        assert self.best is not None
        cost = self.best.cost
        return self.optimal(
            f"optimal: no plan with cost < {cost}, even when every run of zero-cost "
            f"actions is relaxed (deletes and negative preconditions ignored within "
            f"it) and at most {layers} positive-cost actions are allowed "
            f"(cheapest positive cost {c_pos})")

    def searched(self, result: SearchResult) -> SolveOutcome:
        """The incumbent, optimal: its cost is the state-space search's minimum."""
        return self.optimal(
            f"optimal: cost {result.cost} is the minimum found by an exhaustive A* search "
            f"of the ground task's state space ({result.states} states, {result.guidance})")

    def bounded(self, horizon: int, why: str, stopped: Stop) -> SolveOutcome:
        """The incumbent, minimal among plans of at most ``horizon`` steps only."""
        assert self.best is not None
        return SolveOutcome(Status.SOLVED, self.best.plan, self.best.cost, optimal=False,
                            stopped=stopped,
                            proof=f"minimal cost among plans of at most {horizon} steps "
                                  f"({why}); lower bound {self.lower} ({self.lower_text()})")

    def timed_out(self, unrefuted: int) -> SolveOutcome:
        """Time is up: the incumbent (if any) with the bound proven so far."""
        return timed_out(self.best, unrefuted, "O", self.proven(unrefuted))

    def proven(self, unrefuted: int) -> str:
        """The bound proven when the search stops at horizon ``unrefuted``.

        Every horizon below it is refuted (by LM-cut or by search, under the
        incumbent's bound), so a plan cheaper than the incumbent has at least
        ``unrefuted`` steps and costs at least c_min per step.
        """
        lower = max(self.lower, self.c_min * unrefuted)
        if self.best is not None:
            lower = min(lower, self.best.cost)
        return (f"proven lower bound {lower} ({self.lower_text()}; no cheaper plan within "
                f"{max(0, unrefuted - 1)} steps)")
