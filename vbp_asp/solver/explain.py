"""Why a goal is unsolvable: a minimal subset of its literals that is already unsolvable.

:func:`explain` looks for a *minimal conflict*: goal literals that no plan reaches
together, while every proper subset is reachable. It is deletion-based (the
classic way to shrink an infeasible set to an irreducible one):

1. the first conflict is what the goal analysis proves
   (:func:`vbp_asp.task.proofs.analyse_goal`: two literals a verified invariant
   makes mutually exclusive, one unreachable literal, ...), or else the whole
   goal, proven unsolvable by mode S (goal analysis, relaxed reachability, an
   exhausted search);
2. each literal in turn is left out: if the rest is still proven unsolvable it
   is dropped (and the rest's own proof may drop more at once); if a plan
   reaches the rest, the literal is part of the conflict and that plan is the
   witness; if neither is settled in its share of the time, the literal stays
   and the conflict is reported as not proven minimal.

Every "unsolvable" that is used is a proof of mode S's solver, so the conflict is
always unsolvable; "minimal" is claimed only where every literal has a witness
plan. The kitchen's 0+1: the mutex invariant gives (hot cola) and (cold cola)
0.24 s after the process starts, and one plan for each alone proves the pair
minimal by 1.0 s.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from vbp_asp.solver.options import DEFAULTS, SolverOptions
from vbp_asp.solver.outcome import SolveOutcome, Status
from vbp_asp.solver.solve import solve
from vbp_asp.task.model import GroundAction, Literal, Task
from vbp_asp.task.proofs import UnsolvabilityProof, analyse_goal


@dataclass(frozen=True)
class Witness:
    """A goal literal of the conflict and a plan that reaches the conflict without it."""

    literal: Literal
    plan: tuple[GroundAction, ...]


@dataclass(frozen=True)
class Explanation:
    """What :func:`explain` found.

    ``status`` is ``unsolvable`` (``conflict`` is proven unsolvable by
    ``proof``), ``solved`` (a plan reaches the whole goal: ``plan``), or the
    status of a first check that settled nothing (``timeout``, ...).
    ``minimal`` is True when every literal of the conflict has a witness;
    ``unsettled`` lists the literals whose removal was not decided in time.
    """

    status: Status
    conflict: tuple[Literal, ...] = ()
    proof: str = ""
    minimal: bool = False
    witnesses: tuple[Witness, ...] = ()
    unsettled: tuple[Literal, ...] = ()
    plan: tuple[GroundAction, ...] = ()
    seconds: float = 0.0

    def lines(self) -> list[str]:
        """The explanation for people, one line each (what ``vbp-asp explain`` prints)."""
        if self.status is not Status.UNSOLVABLE:
            if self.status.has_plan:
                return [f"solvable: a plan of {len(self.plan)} steps reaches the whole goal; "
                        "nothing to explain"]
            return [f"{self.status}: unsolvability not proven, nothing to explain"]
        return conflict_lines(self.conflict, self.proof) + [self.minimality()]

    def minimality(self) -> str:
        """Whether the conflict is proven minimal, and by which plans."""
        size = len(self.conflict)
        if self.minimal:
            if size == 1:
                return "minimal: a single literal"
            return ("minimal: without any one of them a plan exists ("
                    + "; ".join(f"without {w.literal}: {len(w.plan)} steps" for w in self.witnesses)
                    + ")")
        return ("not proven minimal: leaving out " + ", ".join(map(str, self.unsettled))
                + " was not settled in time")

    def as_json(self) -> dict[str, object]:
        """The explanation as JSON (``explain --json`` and the JSON of an unsolvable run)."""
        return {
            "status": str(self.status),
            "conflict": [str(lit) for lit in self.conflict],
            "proof": self.proof,
            "minimal": self.minimal,
            "witnesses": {str(w.literal): [str(step) for step in w.plan] for w in self.witnesses},
            "unsettled": [str(lit) for lit in self.unsettled],
            "seconds": round(self.seconds, 3),
        }


def conflict_lines(conflict: tuple[Literal, ...], proof: str) -> list[str]:
    """``unsolvable: A and B cannot both hold`` and its proof, for people."""
    size = len(conflict)
    verb = "cannot hold" if size == 1 else "cannot both hold" if size == 2 else "cannot all hold"
    return [f"unsolvable: {' and '.join(map(str, conflict))} {verb}", f"proof: {proof}"]


ConflictCallback = Callable[[tuple[Literal, ...], str], None]


#: Share of the time for the proof that the whole goal is unsolvable, where the
#: goal analysis has none; the rest shrinks the conflict and finds the witnesses.
FIRST_SHARE = 0.75

#: A relaxation of the task: its name for people (``view 1 (required, elementary)``)
#: and the map from a task to its relaxed task (FILTER with the view's predicates).
Relaxation = tuple[str, Callable[[Task], Task]]


def explain(task: Task, timeout: float = 10.0, options: SolverOptions = DEFAULTS,
            on_conflict: ConflictCallback | None = None,
            relaxations: Sequence[Relaxation] = ()) -> Explanation:
    """A minimal unsolvable subset of ``task``'s goal literals, within ``timeout`` seconds.

    ``on_conflict`` is called with each conflict proven on the way (literals,
    proof), the first as soon as it is known, so a caller can show it before
    minimality is settled. ``relaxations`` (most abstract first: the views
    before the last, FILTERed) can prove a goal unsolvable where the task is too
    big to: a relaxation without a plan is a proof for the task (a view of
    three states without a plan, where the task's horizons reach 196 in 20 s).
    Witness plans always come from the task itself."""
    start = time.monotonic()
    announce = on_conflict or (lambda conflict, proof: None)

    def left() -> float:
        return timeout - (time.monotonic() - start)

    check = _Checker(task, dataclasses.replace(  # any plan is a witness
        options, s_improve_conflicts=0, goal_analysis=True, s_fallback=False), relaxations)
    proof = analyse_goal(task)
    if proof is not None:
        conflict, reason = _in_goal_order(task, proof.literals), proof.reason
    else:
        first = check(task.goal, left() * FIRST_SHARE, expect_unsolvable=True)
        if first.status is not Status.UNSOLVABLE:
            return Explanation(first.status, plan=first.plan, seconds=time.monotonic() - start)
        conflict, reason = _shrunk(task, task.goal, first)
    announce(conflict, reason)
    witnesses: dict[Literal, Witness] = {}
    unsettled: list[Literal] = []
    pending = list(conflict)
    while pending:
        literal = pending.pop(0)
        rest = tuple(lit for lit in conflict if lit != literal)
        outcome = (check(rest, max(left(), 0.0) / (len(pending) + 1))
                   if rest else SolveOutcome(Status.SOLVED))
        if outcome.status is Status.UNSOLVABLE:
            # A smaller conflict; a plan that reached old-minus-l reaches new-minus-l too.
            conflict, reason = _shrunk(task, rest, outcome)
            announce(conflict, reason)
            witnesses = {lit: w for lit, w in witnesses.items() if lit in conflict}
            pending, unsettled = [lit for lit in conflict if lit not in witnesses], []
        elif outcome.status.has_plan:
            witnesses[literal] = Witness(literal, outcome.plan)
        else:
            unsettled.append(literal)
    return Explanation(Status.UNSOLVABLE, conflict, reason, minimal=not unsettled,
                       witnesses=tuple(witnesses[lit] for lit in conflict if lit in witnesses),
                       unsettled=tuple(unsettled), seconds=time.monotonic() - start)


@dataclass(frozen=True)
class _Checker:
    """Is the task with only some of its goal literals solvable? Mode S (with its
    goal analysis) on the task, and on its relaxations for a proof that it is not."""

    task: Task
    options: SolverOptions
    relaxations: Sequence[Relaxation]

    def __call__(self, goal: tuple[Literal, ...], seconds: float,
                 expect_unsolvable: bool = False) -> SolveOutcome:
        """A plan of the task for ``goal``, a proof that none exists, or neither.

        The relaxations go first where unsolvability is expected (the whole goal),
        else after the task; with relaxations each side gets half the time."""
        if seconds <= 0:
            return SolveOutcome(Status.TIMEOUT)
        sub = dataclasses.replace(self.task, goal=goal)
        share = seconds / 2 if self.relaxations else seconds
        if expect_unsolvable:
            relaxed = self._relaxed(sub, share)
            if relaxed is not None:
                return relaxed
        outcome = self._solve(sub, share)
        if outcome.status is Status.UNSOLVABLE or outcome.status.has_plan or expect_unsolvable:
            return outcome
        return self._relaxed(sub, share) or outcome

    def _solve(self, task: Task, seconds: float) -> SolveOutcome:
        return solve(task, "S", options=dataclasses.replace(self.options, timeout=seconds))

    def _relaxed(self, task: Task, seconds: float) -> SolveOutcome | None:
        """The first relaxation's proof that ``task`` has no plan, or None."""
        ends = time.monotonic() + seconds
        for number, (name, relax) in enumerate(self.relaxations):
            relaxed = relax(task)
            left = (ends - time.monotonic()) / (len(self.relaxations) - number)
            if not relaxed.goal or left <= 0:
                continue
            outcome = self._solve(relaxed, left)
            if outcome.status is Status.UNSOLVABLE:
                reason = f"{name}, a relaxation of the task, has no plan: {outcome.reason}"
                proof = outcome.goal_proof
                return SolveOutcome(Status.UNSOLVABLE, reason=reason, goal_proof=None if proof is None
                                    else UnsolvabilityProof(f"{name}, a relaxation of the task: "
                                                            f"{proof.reason}", proof.literals))
        return None


def _shrunk(task: Task, goal: tuple[Literal, ...],
            outcome: SolveOutcome) -> tuple[tuple[Literal, ...], str]:
    """The conflict an unsolvable ``outcome`` for ``goal`` proves: its goal
    proof's literals where it has one (often fewer), else all of ``goal``."""
    if outcome.goal_proof is not None and outcome.goal_proof.literals:
        return _in_goal_order(task, outcome.goal_proof.literals), outcome.goal_proof.reason
    return goal, outcome.reason or outcome.proof or "no plan exists (solver)"


def _in_goal_order(task: Task, literals: tuple[Literal, ...]) -> tuple[Literal, ...]:
    """``literals`` in the order of the goal, each once (a proof may list one twice)."""
    wanted = set(literals)
    ordered = tuple(dict.fromkeys(lit for lit in task.goal if lit in wanted))
    return ordered or tuple(dict.fromkeys(literals))
