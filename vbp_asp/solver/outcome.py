"""What one solver call returns: its status, plan, proof or reason, and why it stopped.

:class:`Status` is the status vocabulary of SPEC §5, shared with the planner's
:class:`vbp_asp.vbp.result.PlanResult`. A :class:`SolveOutcome` is a frozen
value, built where the run ends; the post-steps of
:mod:`vbp_asp.solver.finish` make the final one with :func:`dataclasses.replace`.
``reason`` and ``proof`` are texts for people; programs read ``status``,
``optimal`` and ``stopped``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from typing import NamedTuple

from vbp_asp.asp.shots import Model, SolveStats
from vbp_asp.task.model import GroundAction
from vbp_asp.task.proofs import UnsolvabilityProof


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


class Stop(str, Enum):
    """Which limit ended a run before it had a proven answer (``SolveOutcome.stopped``)."""

    TIME_LIMIT = "time-limit"            # the call's timeout (or mode O's o_proof_budget)
    HORIZON_CAP = "horizon-cap"          # max_horizon: a longer plan was not looked for
    ZERO_COST_SLACK = "zero-cost-slack"  # mode O, zero-cost actions: no cheaper plan came
    WORK_BUDGET = "work-budget"          # mode S: no first plan within s_first_conflicts

    def __str__(self) -> str:
        return self.value


@dataclass(frozen=True)
class SolveOutcome:
    """Result of solving one (possibly filtered) task with one mode letter.

    ``optimal`` is True only when minimal cost is *proven* over all plans;
    ``proof`` says how (or which bound alone was proven). ``stopped`` names the
    limit that ended the run (None: it ended with its answer); ``goal_proof`` is
    the proof of an ``unsolvable`` found by the goal analysis
    (``SolverOptions.goal_analysis``).
    """

    status: Status
    plan: tuple[GroundAction, ...] = ()
    cost: int | None = None
    optimal: bool = False
    proof: str = ""
    reason: str = ""
    stats: SolveStats = field(default_factory=SolveStats)
    #: Steps of other plans within the plan's cost (``pin_alternatives``):
    #: MODIFY pins them for the next view too, so that view chooses among them.
    alternatives: tuple[GroundAction, ...] = ()
    stopped: Stop | None = None
    goal_proof: UnsolvabilityProof | None = None


class Verdict(NamedTuple):
    """What a mode's strategy hands to the post-steps: its outcome, and whether the
    plan's cost is the minimum (proven by mode O, or found by mode S's exhaustive
    search of a small task, which claims no optimality all the same)."""

    outcome: SolveOutcome
    minimal: bool


def timed_out(best: Model | None, horizon: int, mode: str, proven: str = "") -> SolveOutcome:
    """The outcome when time runs out: the best plan so far counts as ``solved``."""
    if best is None:
        return SolveOutcome(Status.TIMEOUT, stopped=Stop.TIME_LIMIT,
                            reason=f"time limit reached at horizon {horizon} (mode {mode})")
    proof = f"time limit reached at horizon {horizon}: best plan so far, optimality not proven"
    return SolveOutcome(Status.SOLVED, best.plan, best.cost, optimal=False,
                        stopped=Stop.TIME_LIMIT,
                        proof=f"{proof}; {proven}" if proven else proof)


def capped(horizon: int) -> SolveOutcome:
    """No plan within ``max_horizon`` steps: a ``timeout``, never a proof of unsolvability."""
    return SolveOutcome(Status.TIMEOUT, stopped=Stop.HORIZON_CAP,
                        reason=f"no plan up to horizon {horizon}")
