"""solver.outcome: TODO docstring."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum

from vbp_asp.asp.session import Model, SolveStats
from vbp_asp.task.model import GroundAction


def timed_out(best: Model | None, horizon: int, mode: str, proven: str = "") -> SolveOutcome:
    """The outcome when time runs out: the best plan so far counts as ``solved``."""
    if best is None:
        return SolveOutcome(Status.TIMEOUT,
                            reason=f"time limit reached at horizon {horizon} (mode {mode})")
    proof = f"time limit reached at horizon {horizon}: best plan so far, optimality not proven"
    return SolveOutcome(Status.SOLVED, best.plan, best.cost, optimal=False,
                        proof=f"{proof}; {proven}" if proven else proof)


class Status(str, Enum):
    """The outcome of a planning run."""

    SOLVED_OPTIMALLY = "solved-optimally"
    SOLVED = "solved"
    UNSOLVABLE = "unsolvable"
    FAILED = "failed"
    TIMEOUT = "timeout"
    UNSUPPORTED = "unsupported"
    ERROR = "error"

    def __str__(self) -> str:
        return self.value

    @property
    def has_plan(self) -> bool:
        return self in (Status.SOLVED, Status.SOLVED_OPTIMALLY)


@dataclass
class SolveOutcome:
    """Result of solving one (possibly filtered) task with one mode letter.

    ``optimal`` is True only when minimal cost is *proven* over all plans;
    ``proof`` says how (or which bound alone was proven).
    """

    status: Status
    plan: tuple[GroundAction, ...] = ()
    cost: int | None = None
    optimal: bool = False
    proof: str = ""
    reason: str = ""
    stats: SolveStats = field(default_factory=SolveStats)
    #: Steps of other plans of the same, minimal cost (``pin_alternatives``):
    #: MODIFY pins them for the next view too, so that view chooses among them.
    alternatives: tuple[GroundAction, ...] = ()
