"""Mode O: a plan of minimal cost, with a proof that holds for non-unit costs.

An optimum at one fixed horizon proves nothing by itself (Spies et al. 2019).
The argument used here: the sequential encoding lets empty steps come only at
the end, so horizon h covers every plan of at most h steps; solving horizon h
under the bound ``cost <= U-1`` (clingo's ``--opt-mode=opt,U-1``) and finding
nothing shows that no plan of at most h steps is cheaper than the incumbent U.

1. LM-cut on the grounded delete relaxation gives a lower bound L on every
   plan's cost; its cuts become landmark constraints (``landmarks.lp``) and the
   verified mutex groups redundant constraints (``mutex.lp``). No plan has
   fewer than ceil(L / c_max) steps: the horizon starts there.
2. The smallest unrefuted horizon ``low`` is solved, one horizon at a time
   (optimizing where a plan exists). If no plan has appeared within
   ``o_incumbent_after`` seconds, mode S (exists-step, a separate Control) is
   asked for one: its cost U bounds all further search.
3. With an incumbent U, rounds alternate between an *improvement* shot at the
   largest horizon that can hold a cheaper plan, floor((U-1)/c_min), and a
   *refutation* shot at ``low``, each within a time slice that doubles when
   both stay unfinished. The first time a refutation shot runs out of time,
   the ordering symmetry of independent neighbours is broken
   (``sequential_order.lp``); from then on (positive costs only) rounds
   alternate between two Controls with different clasp configurations, a
   portfolio in time (:meth:`_Search._take_turns`).
4. U is proven optimal when
   - U <= L (the LM-cut bound), or
   - all actions cost the same c > 0 and a plan was found at horizon ``low``
     (every smaller horizon is refuted, so U = c * low), or
   - the improvement shot at floor((U-1)/c_min) finishes, or the refutation
     reaches that horizon (c_min > 0: a cheaper plan cannot have more steps).
5. With zero-cost actions (c_min = 0) no step bound exists. The proof then
   uses the relaxation of ``zero_relaxed.lp``: its horizon counts positive-cost
   actions only (at most floor((U-1)/c+) with c+ the cheapest positive cost)
   and each run of zero-cost actions is relaxed, so "no relaxed model cheaper
   than U" is a global proof. If the relaxation has cheaper models, refutation
   goes on until ``zero_cost_slack`` horizons brought nothing cheaper and the
   result says "minimal cost among plans of at most H steps".

6. Next to all this, an exhaustive A* search of the ground task's state space
   (:mod:`vbp_asp.search.prover`; first in process up to ``SYNC_STATES``
   states, then in a child process up to ``o_state_limit``), guided by the
   same LM-cut landmarks (:class:`vbp_asp.search.astar.LandmarkBound`), computes the
   minimal cost C* and a plan of that cost. When it finishes first, the
   running shot is interrupted; an incumbent of cost C* is proven optimal,
   otherwise the search's plan becomes the incumbent (it is a sequence of
   the session's own candidate actions; every plan is validated on the task
   at the end). An exhausted state space without a goal state proves the
   task unsolvable. This settles the small, long-plan tasks (pinned last views)
   whose refutation takes clingo minutes; on large ones the search runs out of
   states and clingo's proof is the only one.

When time (or ``o_proof_budget``) runs out the best plan is returned as
``solved`` together with the lower bound that was proven.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence

from clingo import Function

from vbp_asp.asp.grounding import landmark_facts
from vbp_asp.asp.session import HorizonSession, Model, ShotStatus
from vbp_asp.search.lmcut import LmCut
from vbp_asp.search.problem import (
    SearchProblem,
    SearchResult,
    SearchStatus,
    unsolvable_reason,
)
from vbp_asp.search.prover import StateSpaceProver
from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.outcome import SolveOutcome, Status, timed_out
from vbp_asp.solver.progress import Clock, Emit
from vbp_asp.solver.satisficing import polished, solve_satisficing
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.model import Task

#: Opens another Control on the same task with the encodings of a mode
#: ("S": the probe, "Z": the zero-cost relaxation), base grounded; optional
#: extra clingo arguments.
OpenSession = Callable[..., "tuple[HorizonSession, GroundTask]"]

#: Improvement budget of the mode-S probe that gives mode O its first plan.
PROBE_IMPROVE_SECONDS = 0.5
#: Up to this many candidate actions, sequential_order.lp uses one constraint per
#: pair of actions (stronger propagation) instead of one sum per step.
ORDER_PAIRS_MAX = 64
#: The second member of mode O's portfolio in time (see _Search._take_turns).
PORTFOLIO_ARGUMENTS = ("--configuration=frumpy",)


def solve_optimal(task: Task, session: HorizonSession, ground: GroundTask, bound: LmCut,
                  clock: Clock, options: SolverOptions, emit: Emit, open_session: OpenSession,
                  prover: StateSpaceProver) -> SolveOutcome:
    """Mode O on a session whose ``base`` is grounded (see the module docstring);
    ``bound`` is LM-cut of its ground task (a finite value); ``prover`` is the
    state-space search of the same ground task, started; it is stopped on every
    way out."""
    try:
        assert bound.value is not None
        _add_derived_facts(session, ground, bound.cuts)

        def open_member() -> HorizonSession:
            member, _ = open_session("O", PORTFOLIO_ARGUMENTS)
            _add_derived_facts(member, ground, bound.cuts)
            return member

        search = _Search(task, session, ground, bound.value, clock, options, emit,
                         open_session, open_member, prover)
        return search.run()
    finally:
        prover.stop()
        session.stop_when = None


def _add_derived_facts(session: HorizonSession, ground: GroundTask,
                       cuts: Sequence[tuple[int, ...]]) -> None:
    """The facts a mode-O session needs once base is grounded: landmarks, and the
    switch to pairwise ordering constraints for small tasks."""
    session.add_facts(landmark_facts(ground, cuts))
    if len(ground.actions) <= ORDER_PAIRS_MAX:
        session.add_facts([Function("order_pairs")])


class _Search:
    """The state of one mode-O run: incumbent, bounds, the horizon loop."""

    def __init__(self, task: Task, session: HorizonSession, ground: GroundTask, lower: int,
                 clock: Clock, options: SolverOptions, emit: Emit,
                 open_session: OpenSession, open_member: Callable[[], HorizonSession],
                 prover: StateSpaceProver) -> None:
        self.task, self.session, self.ground = task, session, ground
        self.prover = prover
        self.space_taken = False  # the prover's result has been acted on
        session.stop_when = self._space_news
        self.costs, self.lower = ground.cost, lower
        self.clock, self.options, self.emit = clock, options, emit
        self.open_session = open_session
        self.open_member = open_member
        self.members = [session]  # the portfolio; self.session is the one on turn
        self.side: HorizonSession | None = None   # the mode-S probe, kept for improving
        self.zero: HorizonSession | None = None   # the zero-cost relaxation, when needed
        self.zero_tried: int | None = None        # incumbent cost it last failed to prove
        self.c_min = min(self.costs, default=1)
        self.c_max = max(self.costs, default=1)
        self.uniform = self.c_min > 0 and self.c_min == self.c_max
        # The portfolio of _take_turns: positive costs, no configuration chosen by the caller.
        self.portfolio = self.c_min > 0 and not any(
            arg.startswith("--configuration") for arg in options.clingo_args)
        self.best: Model | None = None
        self.improved_at = 0
        self.probed = False
        self.interrupted = False
        self.ordered = False
        self.proof_deadline: float | None = None

    def run(self) -> SolveOutcome:
        first = -(-self.lower // self.c_max) if self.c_max > 0 else 0
        self.low = min(first, self.options.max_horizon)  # smallest horizon not refuted
        self.slice = self.options.o_incumbent_after
        while True:
            outcome = self._space_outcome()
            if outcome is not None:
                return outcome
            if self.best is not None:
                outcome = self._improve()
                if outcome is not None:
                    return outcome
            self.interrupted = False
            outcome = self._refute()
            if outcome is not None:
                return outcome
            if self.interrupted:
                self.slice *= 2  # both ends were too hard for the slice: give more
                self._take_turns()

    def _take_turns(self) -> None:
        """Hand the next round to the other member of a two-Control portfolio.

        No clasp configuration is best at both halves of the search. Measured
        with each alone: on IPC miconic-31 the default needs 13 s to find the
        plan at the LM-cut horizon, ``frumpy`` 3 s; on IPC elevators-1
        ``frumpy`` misses the optimum the default proves. So once a round has
        run out of its slice, rounds alternate between the two Controls (the
        second is created then, on the same ground task); each keeps what it
        learned. Only with positive action costs: with zero-cost actions the
        proof comes from the zero-cost relaxation's own Control, and on IPC
        elevators a second member only took time from it. Not done when the
        caller chose a configuration (``--clingo``).
        """
        if not self.portfolio:
            return
        if len(self.members) == 1:
            member = self.open_member()
            member.stop_when = self._space_news
            if self.ordered:
                member.set_external(Function("order_on"), True)
            self.members.append(member)
        self.session = self.members[1] if self.session is self.members[0] else self.members[0]

    def _refute(self) -> SolveOutcome | None:
        """One shot at the smallest unrefuted horizon; an outcome if the run ends."""
        h = self.low
        if not self.session.extend_to(h, self.clock.deadline):
            return self._timed_out()
        self.emit("horizon", h, None if self.best is None else self.best.cost)
        shot = self.session.solve(optimize=not self.uniform, bound=self._cap(),
                                  time_limit=self._time_limit(self.slice))
        found_here = shot.model is not None and self._offer(shot.model, h)
        if shot.status is ShotStatus.INTERRUPTED:
            if self._space_news():
                return None  # the state-space search has the answer
            if self._may_probe():
                self._run_probe(h)
                return None
            if self._out_of_time():
                return self._timed_out()
            self.interrupted = True
            if not self.ordered:  # refuting is hard: break the ordering symmetry
                self.ordered = True
                for member in self.members:
                    member.set_external(Function("order_on"), True)
            return None
        # Horizon h is exhausted: no plan within h steps is cheaper than best.
        self.low = h + 1
        if self.best is not None:
            outcome = self._finished(h, found_here)
            if outcome is not None:
                return outcome
        if h >= self.options.max_horizon:
            if self.best is None:
                return SolveOutcome(Status.TIMEOUT, reason=f"no plan up to horizon {h}")
            return self._bounded(h, f"stopped at max_horizon {h}")
        if self._out_of_time():
            return self._timed_out()
        return None

    def _improve(self) -> SolveOutcome | None:
        """One shot for a cheaper plan at the largest horizon that can hold one.

        Finishing it proves the incumbent (or the plan it finds) optimal.
        """
        assert self.best is not None
        top = self._step_limit(self.best.cost)
        if top is None:
            self._side_improve()
            return self._zero_proof()
        if top <= self.low:
            return None
        h = min(top, self.options.max_horizon)
        if not self.session.extend_to(h, self.clock.deadline):
            return self._timed_out()
        self.emit("horizon", h, self.best.cost)
        shot = self.session.solve(optimize=True, bound=self._cap(),
                                  time_limit=self._time_limit(self.slice / 2))
        if shot.model is not None:
            self._offer(shot.model, h)
        if shot.status is ShotStatus.INTERRUPTED:
            if self._out_of_time():
                return self._timed_out()
            return None
        if h < top:
            return self._bounded(h, f"stopped at max_horizon {h}")
        return SolveOutcome(Status.SOLVED_OPTIMALLY, self.best.plan, self.best.cost, optimal=True,
                            proof=f"optimal: no plan with cost < {self.best.cost} within {top} "
                                  f"steps (c_min={self.c_min})")

    def _zero_proof(self) -> SolveOutcome | None:
        """With zero-cost actions: refute "cost < U" in the zero-cost relaxation
        (``zero_relaxed.lp``), whose horizon counts positive-cost actions only."""
        assert self.best is not None
        cost = self.best.cost
        positive = [c for c in self.costs if c > 0]
        if self.c_min < 0 or not positive or self.zero_tried == cost:
            return None
        c_pos = min(positive)
        layers = (cost - 1) // c_pos
        if layers > self.options.max_horizon:
            return None
        if self.zero is None:
            self.zero, _ = self.open_session("Z")
            self.zero.stop_when = self._space_news
        if not self.zero.extend_to(layers, self.clock.deadline):
            return self._timed_out()
        self.emit("zero-relaxation", layers, cost)
        shot = self.zero.solve(optimize=False, bound=cost - 1,
                               time_limit=self._time_limit(self.slice))
        if shot.status is ShotStatus.INTERRUPTED:
            return self._timed_out() if self._out_of_time() else None
        if shot.status is not ShotStatus.UNSAT:
            self.zero_tried = cost  # the relaxation has a cheaper model: no proof for U
            return None
        return SolveOutcome(
            Status.SOLVED_OPTIMALLY, self.best.plan, cost, optimal=True,
            proof=f"optimal: no plan with cost < {cost}, even when every run of zero-cost "
                  f"actions is relaxed (deletes and negative preconditions ignored within "
                  f"it) and at most {layers} positive-cost actions are allowed "
                  f"(cheapest positive cost {c_pos})")

    def _space_news(self) -> bool:
        """True once the state-space search has a result not yet acted on
        (the sessions' ``stop_when``: it interrupts the running shot)."""
        return not self.space_taken and self.prover.poll() is not None

    def _space_outcome(self) -> SolveOutcome | None:
        """Act on the state-space search's result once it is there."""
        if not self._space_news():
            return None
        self.space_taken = True
        result = self.prover.poll()
        assert result is not None
        self.session.stats.searched_states = result.states
        if result.status is SearchStatus.UNSOLVABLE:
            return SolveOutcome(Status.UNSOLVABLE, reason=unsolvable_reason(result))
        assert result.cost is not None
        self.emit("state-search", len(result.plan), result.cost)
        self.lower = max(self.lower, result.cost)
        if self.best is None or self.best.cost > result.cost:
            if len(result.plan) > self.options.max_horizon:
                # The cheapest plan is longer than allowed: the horizon loop decides.
                return None if self.best is None else self._bounded(
                    self.options.max_horizon, f"a plan of cost {result.cost} needs "
                                              f"{len(result.plan)} steps")
            self._take_search_plan(result)
        assert self.best is not None
        return SolveOutcome(Status.SOLVED_OPTIMALLY, self.best.plan, self.best.cost,
                            optimal=True, proof=_space_proof(result))

    def _take_search_plan(self, result: SearchResult) -> None:
        """Take the search's plan of cost C* (no cheaper incumbent) as the incumbent.

        Finding a plan at exactly the optimal horizon is what clingo is slowest
        at (every step must be filled, under the bound), so the search's plan is
        taken as it is (:meth:`HorizonSession.plan_model`; the planner validates
        it on the task).
        """
        assert result.cost is not None
        self._offer(self.session.plan_model(result.plan),
                    len(result.plan))

    def _timed_out(self) -> SolveOutcome:
        """Time is up: the incumbent (if any) with the bound proven so far (every
        horizon below ``low`` is refuted)."""
        return timed_out(self.best, self.low, "O", self._proven(self.low))

    def _out_of_time(self) -> bool:
        return self.clock.expired() or self._proof_time_over()

    # -- incumbent ------------------------------------------------------------------

    def _offer(self, model: Model, horizon: int) -> bool:
        """Take ``model`` if it is cheaper than the incumbent."""
        if self.best is not None and model.cost >= self.best.cost:
            return False
        if self.best is None and self.options.o_proof_budget is not None:
            self.proof_deadline = time.monotonic() + self.options.o_proof_budget
        self.best, self.improved_at = model, horizon
        self.emit("plan", horizon, model.cost)
        return True

    def _cap(self) -> int | None:
        return None if self.best is None else self.best.cost - 1

    def _time_limit(self, slice_: float) -> float | None:
        """Seconds for the next shot: a slice while there is something else to try
        (the probe, or the other end of the horizon range), else all that is left."""
        limit = self.clock.remaining()
        if self.best is not None or not self.probed:
            limit = self.clock.limit(slice_)
        if self.proof_deadline is not None:
            left = max(0.0, self.proof_deadline - time.monotonic())
            limit = left if limit is None else min(limit, left)
        return limit

    def _proof_time_over(self) -> bool:
        return self.proof_deadline is not None and time.monotonic() >= self.proof_deadline

    def _may_probe(self) -> bool:
        return self.best is None and not self.probed and not self.clock.expired()

    def _run_probe(self, horizon: int) -> None:
        """A first plan from mode S (exists-step, its own Control), improved by
        mode S's object-restricted search too: a cheaper incumbent is what mode O
        returns when its proof does not finish (kitchen 0+3, view 2 of OOO: 18 -> 16)."""
        self.probed = True
        self.emit("probe", horizon, None)
        self.side, side_ground = self.open_session("S")
        outcome = solve_satisficing(self.task, self.side, Clock(self.clock.remaining()),
                                    self.options.max_horizon,
                                    min(PROBE_IMPROVE_SECONDS, self.options.s_improve_budget),
                                    lambda kind, h, cost: None,
                                    (side_ground, SearchProblem.of(side_ground)))
        # Only now: an interrupted shot would send mode S's loop to the next horizon.
        self.side.stop_when = self._space_news
        if outcome.status.has_plan and outcome.cost is not None:
            self._offer(Model(outcome.plan, (), outcome.cost), horizon)

    def _side_improve(self) -> None:
        """One improvement shot on the probe's exists-step Control, one horizon up
        when it is exhausted (used when no step bound exists)."""
        if self.side is None or self.best is None or self.best.cost <= 0:
            return
        if self.side.horizon >= self.options.max_horizon:
            return
        shot = self.side.solve(optimize=True, bound=self.best.cost - 1,
                               time_limit=self._time_limit(self.slice))
        if shot.model is not None:
            plan = polished(self.task, shot.model)
            self._offer(plan, self.low)
        if shot.status is not ShotStatus.INTERRUPTED:
            self.side.extend_to(self.side.horizon + 1, self.clock.deadline)

    # -- proofs ---------------------------------------------------------------------

    def _finished(self, h: int, found_here: bool) -> SolveOutcome | None:
        """The final outcome once horizon h is exhausted, or None to go on."""
        assert self.best is not None
        cost = self.best.cost
        proof = ""
        if cost <= self.lower:
            proof = f"optimal: cost {cost} equals the LM-cut lower bound"
        elif self.uniform and found_here:
            proof = (f"optimal: no plan has fewer than {h} steps (LM-cut bound {self.lower}, "
                     f"then each horizon refuted) and every action costs {self.c_min}")
        else:
            limit = self._step_limit(cost)
            if limit is not None and h >= limit:
                proof = (f"optimal: no plan with cost < {cost} within {limit} steps "
                         f"(c_min={self.c_min})")
            elif limit is None and h - self.improved_at >= self.options.zero_cost_slack:
                return self._bounded(h, "zero-cost actions: no global proof")
        if not proof:
            return None
        return SolveOutcome(Status.SOLVED_OPTIMALLY, self.best.plan, cost, optimal=True,
                            proof=proof)

    def _step_limit(self, cost: int) -> int | None:
        """Most steps a plan cheaper than ``cost`` can have; None if unbounded."""
        if self.c_min < 0:
            return None
        if cost <= 0:
            return 0
        if self.c_min == 0:
            return None
        return (cost - 1) // self.c_min

    def _proven(self, unrefuted: int) -> str:
        """The bound proven when the search stops at horizon ``unrefuted``.

        Every horizon below it is refuted (by LM-cut or by search, under the
        incumbent's bound), so a plan cheaper than the incumbent has at least
        ``unrefuted`` steps and costs at least c_min per step.
        """
        lower = max(self.lower, self.c_min * unrefuted)
        if self.best is not None:
            lower = min(lower, self.best.cost)
        return (f"proven lower bound {lower} (LM-cut {self.lower}; no cheaper plan within "
                f"{max(0, unrefuted - 1)} steps)")

    def _bounded(self, horizon: int, why: str) -> SolveOutcome:
        assert self.best is not None
        return SolveOutcome(Status.SOLVED, self.best.plan, self.best.cost, optimal=False,
                            proof=f"minimal cost among plans of at most {horizon} steps "
                                  f"({why}); LM-cut lower bound {self.lower}")


def _space_proof(result: SearchResult) -> str:
    return (f"optimal: cost {result.cost} is the minimum found by an exhaustive A* search of "
            f"the ground task's state space ({result.states} states, {result.guidance})")
