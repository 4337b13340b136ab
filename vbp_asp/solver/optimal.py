"""Mode O: a plan of minimal cost, with a proof that holds for non-unit costs (:func:`solve_o`).

Which engine runs first: the exhaustive state-space search (A* guided by
LM-cut's landmarks, :mod:`vbp_asp.search.prover`) starts first, in process
up to ``SYNC_STATES`` states; a small task is settled there before clingo
grounds a single step. Otherwise it goes on in a child process up to
``state_limit`` states while clingo's horizon proof runs here; whichever
finishes first decides, and the search's result interrupts clingo's running
shot. When no plan has appeared within ``o_slice_conflicts`` conflicts, mode S
(a separate Control, its goal agenda included) is asked for one: its cost
bounds the rest.

clingo's proof. An optimum at one fixed horizon proves nothing by itself
(Spies et al. 2019). The argument used here: the sequential encoding lets
empty steps come only at the end, so horizon h covers every plan of at most h
steps; solving horizon h under the bound ``cost <= U-1`` (clingo's
``--opt-mode=opt,U-1``) and finding nothing shows that no plan of at most h
steps is cheaper than the incumbent U.

1. LM-cut on the grounded delete relaxation gives a lower bound L on every
   plan's cost; its cuts become landmark constraints (``landmarks.lp``) and the
   verified mutex groups redundant constraints (``mutex.lp``). Operator
   counting (:mod:`vbp_asp.asp.counting`, a small clingo program of its own)
   raises L before the first shot and again for every incumbent dearer than L.
   No plan has fewer than ceil(L / c_max) steps: the horizon starts there.
2. The smallest unrefuted horizon ``low`` is solved, one horizon at a time
   (optimizing where a plan exists), until there is an incumbent (a plan from
   clingo, the mode-S probe or the state-space search).
3. With an incumbent U, rounds alternate between an *improvement* shot at the
   largest horizon that can hold a cheaper plan, floor((U-1)/c_min), and a
   *refutation* shot at ``low``, each within a slice of conflicts that doubles when
   both stay unfinished. The first time a refutation shot runs out of its slice,
   the ordering symmetry of independent neighbours is broken
   (``sequential_order.lp``); from then on (positive costs only) rounds
   alternate between two Controls with different clasp configurations
   (:mod:`vbp_asp.solver.portfolio`).
4. U is proven optimal (:mod:`vbp_asp.solver.incumbent`) when
   - U <= L (LM-cut's or operator counting's bound; checked whenever U falls), or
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

The state-space search's result: an incumbent of its cost C* is proven
optimal, otherwise its plan becomes the incumbent (a sequence of the session's
own candidate actions; every plan is validated at the end); an exhausted state
space without a goal state proves the task unsolvable. It settles the small,
long-plan tasks (pinned last views) whose refutation takes clingo minutes; on
large ones it runs out of states and clingo's proof is the only one.

When time (or ``o_proof_budget``) runs out the best plan is returned as
``solved`` together with the lower bound that was proven. The slices are clasp
conflicts, so the shots run the same on a slow or loaded machine; which engine
answers first, the child process or clingo, still depends on the machine (both
give the optimum's cost, not always the same plan).
"""

from __future__ import annotations

import time
from collections.abc import Sequence

from vbp_asp.asp.counting import OperatorCounting
from vbp_asp.asp.session import HorizonSession
from vbp_asp.asp.shots import Model, ShotStatus
from vbp_asp.search.problem import SearchStatus, unsolvable_reason
from vbp_asp.search.prover import StateSpaceProver
from vbp_asp.solver.agenda import agenda_plan
from vbp_asp.solver.incumbent import Incumbent
from vbp_asp.solver.outcome import SolveOutcome, Status, Stop, Verdict, capped
from vbp_asp.solver.portfolio import PORTFOLIO_ARGUMENTS, Portfolio
from vbp_asp.solver.prepare import Prepared
from vbp_asp.solver.progress import Clock
from vbp_asp.solver.satisficing import polished, solve_satisficing
from vbp_asp.task.ground import GroundTask

#: Improvement budget of the mode-S probe that gives mode O its first plan.
PROBE_IMPROVE_CONFLICTS = 5_000
#: Up to this many candidate actions, sequential_order.lp uses one constraint per
#: pair of actions (stronger propagation) rather than one sum per step.
ORDER_PAIRS_MAX = 64


def solve_o(prepared: Prepared) -> Verdict:
    """Mode O on a prepared task (the module docstring); ``prepared.bound`` is
    LM-cut of its ground task (finite). The state-space search is stopped on
    every way out."""
    bound = prepared.bound
    assert bound is not None and bound.value is not None
    session = prepared.session
    prover = StateSpaceProver(prepared.problem.with_landmarks(bound.cuts, bound.costs),
                              prepared.options.state_limit, prepared.clock.deadline)
    try:
        if prover.poll() is None:  # not settled in process: clingo needs the mutexes
            session.add_mutexes()
        _add_derived_facts(session, prepared.ground, bound.cuts)
        outcome = _Search(prepared, bound.value, prover).run()
    finally:
        prover.stop()
        session.stop_when = None
    return Verdict(outcome, minimal=outcome.optimal)


def _add_derived_facts(session: HorizonSession, ground: GroundTask,
                       cuts: Sequence[tuple[int, ...]]) -> None:
    """The facts a mode-O session needs once base is grounded: landmarks, and the
    switch to pairwise ordering constraints for small tasks."""
    session.add_landmarks(cuts)
    if len(ground.actions) <= ORDER_PAIRS_MAX:
        session.use_pairwise_ordering()


class _Search:
    """The state of one mode-O run: the engines, the incumbent, the horizon loop."""

    def __init__(self, prepared: Prepared, lower: int, prover: StateSpaceProver) -> None:
        self.prepared = prepared
        self.task, self.ground = prepared.task, prepared.ground
        self.options, self.emit = prepared.options, prepared.emit
        # Until the first plan, the time to find one (o_first_plan_seconds); then the call's.
        first = self.options.o_first_plan_seconds
        self.clock = prepared.clock if first is None else Clock(
            max(0.0, first - prepared.clock.elapsed()))
        self.prover = prover
        self.space_taken = False  # the prover's result has been acted on
        prepared.session.stop_when = self._space_news
        self.incumbent = Incumbent(self.ground.cost, lower, self.options, self.emit)
        # The portfolio in time: positive costs, no configuration chosen by the caller.
        self.portfolio = Portfolio(prepared.session, self._open_member, enabled=(
            self.incumbent.c_min > 0 and not any(
                arg.startswith("--configuration") for arg in self.options.clingo_args)))
        self.side: HorizonSession | None = None   # the mode-S probe, kept for improving
        self.zero: HorizonSession | None = None   # the zero-cost relaxation, when needed
        self.zero_tried: int | None = None        # incumbent cost it last failed to prove
        self.probed = False
        self.interrupted = False
        self.counting: OperatorCounting | None = None  # built when first asked

    @property
    def best(self) -> Model | None:
        return self.incumbent.best

    def run(self) -> SolveOutcome:
        c_max = self.incumbent.c_max
        first = -(-self.incumbent.lower // c_max) if c_max > 0 else 0
        self.low = min(first, self.options.max_horizon)  # smallest horizon not refuted
        self.slice = self.options.o_slice_conflicts
        while True:
            if self.best is not None:
                self.clock = self.prepared.clock
            outcome = self._space_outcome()
            if outcome is not None:
                return outcome
            outcome = self._counted()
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
                self.portfolio.take_turns()

    def _open_member(self) -> HorizonSession:
        """The portfolio's second member: another mode-O Control on the same task."""
        bound = self.prepared.bound
        assert bound is not None
        member, _ = self.prepared.side_session("O", PORTFOLIO_ARGUMENTS)
        _add_derived_facts(member, self.ground, bound.cuts)
        member.stop_when = self._space_news
        return member

    def _refute(self) -> SolveOutcome | None:
        """One shot at the smallest unrefuted horizon; an outcome if the run ends."""
        h, session = self.low, self.portfolio.session
        if not session.extend_to(h, self.clock.deadline):
            return self._timed_out()
        self.emit("horizon", h, None if self.best is None else self.best.cost)
        shot = session.solve(optimize=not self.incumbent.uniform, bound=self.incumbent.cap(),
                             **self._limits(self.slice))
        found_here = shot.model is not None and self.incumbent.offer(shot.model, h)
        if shot.status is ShotStatus.INTERRUPTED:
            if self._space_news():
                return None  # the state-space search has the answer
            if self._may_probe():
                self._run_probe(h)
                return None
            if self._out_of_time():
                return self._timed_out()
            self.interrupted = True
            self.portfolio.break_symmetry()
            return None
        # Horizon h is exhausted: no plan within h steps is cheaper than best.
        self.low = h + 1
        if self.best is not None:
            outcome = self.incumbent.finished(h, found_here)
            if outcome is not None:
                return outcome
        if h >= self.options.max_horizon:
            if self.best is None:
                return capped(h)
            return self.incumbent.bounded(h, f"stopped at max_horizon {h}", Stop.HORIZON_CAP)
        if self._out_of_time():
            return self._timed_out()
        return None

    def _counted(self) -> SolveOutcome | None:
        """Operator counting's lower bound (:mod:`vbp_asp.asp.counting`), asked for
        before the first shot (budget: twice the lower bound plus c_max) and for
        every plan dearer than the lower bound (budget: its cost - 1); a plan as
        cheap as the lower bound (from LM-cut or counting) is optimal at once. No
        plan has fewer than bound / c_max steps: the smallest unrefuted horizon rises.

        Asked before the first shot rather than when the horizon loop stalls: on
        the kitchen's pinned last views (OSO, clingo alone) the same plans with
        fewer conflicts on every goal (0+5: 260 instead of 4 805, 5: 27 instead
        of 4 326) for one 5-40 ms call."""
        incumbent = self.incumbent
        if incumbent.c_min > 0 and (self.best is None or self.best.cost > incumbent.lower):
            self._raise_lower()
        if self.best is not None and incumbent.c_min >= 0 and self.best.cost <= incumbent.lower:
            return incumbent.optimal(f"optimal: cost {self.best.cost} equals the lower bound "
                                     f"({incumbent.lower_text()})")
        return None

    def _raise_lower(self) -> None:
        """The counting bound under the budget of :meth:`_counted`, taken where it is higher."""
        incumbent = self.incumbent
        if self.counting is None:
            lmcut = self.prepared.bound
            assert lmcut is not None  # solve_o's LM-cut
            groups = self.prepared.session.mutexes.groups(self.ground)
            self.counting = OperatorCounting(self.ground, [members for members, _ in groups],
                                             lmcut.cuts)
        budget = (2 * incumbent.lower + incumbent.c_max if self.best is None
                  else self.best.cost - 1)
        bound = self.counting.bound(budget, self.clock.deadline)
        if bound is not None and incumbent.raise_lower(bound):
            self.low = max(self.low, min(-(-bound // incumbent.c_max), self.options.max_horizon))

    def _improve(self) -> SolveOutcome | None:
        """One shot for a cheaper plan at the largest horizon that can hold one.

        Finishing it proves the incumbent (or the plan it finds) optimal.
        """
        assert self.best is not None
        top = self.incumbent.step_limit(self.best.cost)
        if top is None:
            self._side_improve()
            return self._zero_proof()
        if top <= self.low:
            return None
        h, session = min(top, self.options.max_horizon), self.portfolio.session
        if not session.extend_to(h, self.clock.deadline):
            return self._timed_out()
        self.emit("horizon", h, self.best.cost)
        shot = session.solve(optimize=True, bound=self.incumbent.cap(),
                             **self._limits(self.slice // 2))
        if shot.model is not None:
            self.incumbent.offer(shot.model, h)
        if shot.status is ShotStatus.INTERRUPTED:
            if self._out_of_time():
                return self._timed_out()
            return None
        if h < top:
            return self.incumbent.bounded(h, f"stopped at max_horizon {h}", Stop.HORIZON_CAP)
        return self.incumbent.improvement_refuted(top)

    def _zero_proof(self) -> SolveOutcome | None:
        """With zero-cost actions: refute "cost < U" in the zero-cost relaxation
        (``zero_relaxed.lp``), whose horizon counts positive-cost actions only."""
        assert self.best is not None
        cost = self.best.cost
        positive = [c for c in self.ground.cost if c > 0]
        if self.incumbent.c_min < 0 or not positive or self.zero_tried == cost \
                or not self.prepared.compiled.strips:  # no zero-cost relaxation for ADL
            return None
        c_pos = min(positive)
        layers = (cost - 1) // c_pos
        if layers > self.options.max_horizon:
            return None
        if self.zero is None:
            self.zero, _ = self.prepared.side_session("Z")
            self.zero.stop_when = self._space_news
        if not self.zero.extend_to(layers, self.clock.deadline):
            return self._timed_out()
        self.emit("zero-relaxation", layers, cost)
        shot = self.zero.solve(optimize=False, bound=cost - 1,
                               **self._limits(self.slice))
        if shot.status is ShotStatus.INTERRUPTED:
            return self._timed_out() if self._out_of_time() else None
        if shot.status is not ShotStatus.UNSAT:
            self.zero_tried = cost  # the relaxation has a cheaper model: no proof for U
            return None
        return self.incumbent.zero_relaxation_refuted(layers, c_pos)

    # -- the state-space search -------------------------------------------------------

    def _space_news(self) -> bool:
        """True once the state-space search has a result not yet acted on
        (the sessions' ``stop_when``: it interrupts the running shot)."""
        return not self.space_taken and self.prover.poll() is not None

    def _space_outcome(self) -> SolveOutcome | None:
        """Act on the state-space search's result once it is there.

        Its plan is taken as it is (:meth:`HorizonSession.plan_model`): finding a
        plan at exactly the optimal horizon is what clingo is slowest at (every
        step must be filled, under the bound).
        """
        if not self._space_news():
            return None
        self.space_taken = True
        result = self.prover.poll()
        assert result is not None
        self.prepared.stats.searched_states = result.states
        if result.status is SearchStatus.UNSOLVABLE:
            return SolveOutcome(Status.UNSOLVABLE, reason=unsolvable_reason(result))
        assert result.cost is not None
        self.emit("state-search", len(result.plan), result.cost)
        incumbent = self.incumbent
        incumbent.lower = max(incumbent.lower, result.cost)
        if self.best is None or self.best.cost > result.cost:
            if len(result.plan) > self.options.max_horizon:
                # The cheapest plan is longer than allowed: the horizon loop decides.
                return None if self.best is None else incumbent.bounded(
                    self.options.max_horizon, f"a plan of cost {result.cost} needs "
                                              f"{len(result.plan)} steps", Stop.HORIZON_CAP)
            incumbent.offer(self.portfolio.session.plan_model(result.plan), len(result.plan))
        return incumbent.searched(result)

    # -- time -----------------------------------------------------------------------

    def _timed_out(self) -> SolveOutcome:
        """Time is up: every horizon below ``low`` is refuted."""
        return self.incumbent.timed_out(self.low)

    def _out_of_time(self) -> bool:
        return self.clock.expired() or self.incumbent.proof_time_over()

    def _limits(self, slice_: int) -> dict[str, float | int | None]:
        """The next shot's limits: a slice of ``slice_`` conflicts while there is
        something else to try (the probe, or the other end of the horizon range),
        else none; in seconds only the time left (and the proof budget's)."""
        conflicts = max(1, slice_) if self.best is not None or not self.probed else None
        limit = self.clock.remaining()
        deadline = self.incumbent.proof_deadline
        if deadline is not None:
            left = max(0.0, deadline - time.monotonic())
            limit = left if limit is None else min(limit, left)
        return {"time_limit": limit, "conflicts": conflicts}

    # -- the mode-S probe -----------------------------------------------------------

    def _may_probe(self) -> bool:
        return self.best is None and not self.probed and not self.clock.expired()

    def _run_probe(self, horizon: int) -> None:
        """A first plan from mode S (exists-step, its own Control; the goal agenda
        where the whole goal stalls), improved by mode S's object-restricted
        search too: a cheaper incumbent is what mode O returns when its proof
        does not finish (kitchen 0+3, view 2 of OOO: 18 -> 16; IPC miconic-101:
        no plan in 20 s without the agenda, 81 steps with it)."""
        self.probed = True
        self.emit("probe", horizon, None)
        self.side, side_ground = self.prepared.side_session("S")
        outcome = solve_satisficing(self.task, self.side, Clock(self.clock.remaining()),
                                    self.options.max_horizon,
                                    min(PROBE_IMPROVE_CONFLICTS, self.options.s_improve_conflicts),
                                    lambda kind, h, cost, plan=(): None,
                                    (side_ground, self.prepared.problem),
                                    self.prepared.compiled.nogoods,
                                    lambda: agenda_plan(self.prepared))
        # Only now: an interrupted shot would send mode S's loop to the next horizon.
        self.side.stop_when = self._space_news
        if outcome.status.has_plan and outcome.cost is not None:
            self.incumbent.offer(Model(outcome.plan, (), outcome.cost), horizon)

    def _side_improve(self) -> None:
        """One improvement shot on the probe's exists-step Control, one horizon up
        when it is exhausted (used when no step bound exists)."""
        if self.side is None or self.best is None or self.best.cost <= 0:
            return
        if self.side.horizon >= self.options.max_horizon:
            return
        shot = self.side.solve(optimize=True, bound=self.best.cost - 1,
                               **self._limits(self.slice))
        if shot.model is not None:
            self.incumbent.offer(polished(self.task, shot.model,
                                          self.prepared.compiled.nogoods), self.low)
        if shot.status is not ShotStatus.INTERRUPTED:
            self.side.extend_to(self.side.horizon + 1, self.clock.deadline)
