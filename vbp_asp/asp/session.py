"""One multi-shot clingo Control for one task, reused across horizons.

A :class:`HorizonSession` loads the encodings of a mode, adds the compiled
facts through the backend and the schema rules as the ``base`` part, grounds
``base`` once (reading the ground task back, :mod:`vbp_asp.asp.grounding`), and
then extends the horizon shot by shot (``step(t)`` and ``check(t)``). Only
``query(h)`` of the horizon being solved is true and the steps after it are
switched off, so any grounded horizon can be solved (again) at any time. Each
:meth:`HorizonSession.solve` runs clingo asynchronously so that a time limit
can interrupt it; the best model seen so far survives an interruption.

Small named methods add what the solver derives once ``base`` is grounded
(mutex groups, landmarks, the ordering switches of ``sequential_order.lp``),
so that nothing above ``asp/`` handles a clingo symbol. A session of mode S
or O groups interchangeable candidates (:mod:`vbp_asp.asp.groups`) and reads
each model's representatives back as the members they stand for.
"""

from __future__ import annotations

import contextlib
import logging
import time
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path

import clingo
from clingo import Function, Number

from vbp_asp.asp.compiler import CompiledTask
from vbp_asp.asp.encodings import (
    CHOOSING_REPRESENTATIVES,
    DECIDING_GOAL_DIRECTED,
    READING_AIDS,
    encoding_path,
)
from vbp_asp.asp.goal_directed import GoalDirected
from vbp_asp.asp.groups import action_groups, pick_members
from vbp_asp.asp.shield import shielded
from vbp_asp.asp.shots import Model, PlanUnion, ShotResult, ShotStatus, SolveStats
from vbp_asp.asp.grounding import Grounded, Mutexes, landmark_facts, order_facts, read_ground_task
from vbp_asp.asp.symbols import action_symbol, fluent_symbol, ground_action
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.model import GroundAction, Literal

log = logging.getLogger(__name__)

#: Seconds per wait on a running solve (bounds the delay of a signal).
_WAIT_SLICE = 0.1


class HorizonSession:
    """A clingo Control holding base, step(1..h) and check(0..h) of one task."""

    def __init__(self, compiled: CompiledTask, encodings: Sequence[Path],
                 arguments: Sequence[str], stats: SolveStats, size_stats: bool = True,
                 mutexes: Mutexes | None = None) -> None:
        """``stats`` collects times and shots; with ``size_stats`` also the horizon
        and the ground program size (off for side sessions sharing ``stats``);
        ``mutexes``: the task's, shared with its other sessions (default: its own).
        With ``chunk.lp`` (the goal agenda's chunks want goals of their own) clasp
        decides alone."""
        self._ctl = clingo.Control(list(arguments), logger=_log_clingo, message_limit=20)
        self._stats = stats
        self._size_stats = size_stats
        self.horizon = -1   # the horizon being solved
        self.grounded = -1  # the largest grounded horizon
        self.base: Grounded | None = None  # the ground task of base (ground_base)
        self._actions: tuple[GroundAction, ...] = ()  # the candidates in aid order
        self._costs: tuple[int, ...] = ()
        self._aid: dict[clingo.Symbol, int] = {}  # candidate symbol -> its aid index
        self._compiled = compiled
        self.mutexes = Mutexes(compiled.task) if mutexes is None else mutexes
        self._irrelevant_rules = compiled.irrelevant_rules  # grounded when first asked
        self._goal_directed: GoalDirected | None = None  # registered in ground_base
        names = {path.name for path in encodings}
        self._deciding = bool(names & DECIDING_GOAL_DIRECTED) and "chunk.lp" not in names
        self._grouping = any(path.name in CHOOSING_REPRESENTATIVES for path in encodings)
        self._numbered = any(path.name in READING_AIDS for path in encodings)
        self._switched: dict[str, set[int]] = {}  # restart's externals that are true
        #: Asked while a shot runs; True interrupts it (mode O: another prover finished).
        self.stop_when: Callable[[], bool] | None = None
        with shielded():
            for path in encodings:
                self._ctl.load(str(path))
        self.add_facts(compiled.facts)
        self._add("base", compiled.rules)

    @property
    def stats(self) -> SolveStats:
        """The statistics this session adds to (shared with its side sessions)."""
        return self._stats

    def add_facts(self, facts: Iterable[clingo.Symbol]) -> None:
        """Add facts through the backend (visible to every later grounding)."""
        with self._ctl.backend() as backend:
            for symbol in facts:
                backend.add_rule([backend.add_atom(symbol)])

    def add_mutexes(self) -> None:
        """Add the verified mutex groups (``mutex.lp`` reads them as redundant
        constraints); after :meth:`ground_base`."""
        assert self.base is not None, "ground_base first"
        self.add_facts(self.mutexes.facts(self.base))

    def add_landmarks(self, cuts: Iterable[Sequence[int]]) -> None:
        """Add LM-cut's cuts (indices into the ground task's actions) as landmarks
        (``landmarks.lp``); after :meth:`ground_base`."""
        assert self.base is not None, "ground_base first"
        self.add_facts(landmark_facts(self.base, cuts))

    def forbid(self, actions: Iterable[int]) -> None:
        """From the next solve on no plan uses these candidates (ground task indices:
        ``chunk.lp`` reads them for later steps, each grounded step gets constraints)."""
        assert self.base is not None, "ground_base first"
        symbols = [self.base.actions[i] for i in actions]
        self.add_facts(Function("forbidden", [symbol]) for symbol in symbols)
        atoms = [self._ctl.symbolic_atoms[Function("occurs", [symbol, Number(t)])]
                 for t in range(1, self.grounded + 1) for symbol in symbols]
        with self._ctl.backend() as backend:
            for atom in atoms:
                if atom is not None:
                    backend.add_rule([], [atom.literal])

    def use_pairwise_ordering(self) -> None:
        """``sequential_order.lp`` with one constraint per pair of actions (``order_pairs``)."""
        self.add_facts([Function("order_pairs")])

    def decide_goal_directed(self, on: bool) -> None:
        """From the next solve on, let clasp decide as a planner (``on``) or alone
        (:mod:`vbp_asp.asp.goal_directed`; mode S sessions only)."""
        if self._goal_directed is not None:
            self._goal_directed.active = on

    def restart(self, state: Iterable[int], goal: Iterable[int], ngoal: Iterable[int]) -> None:
        """From the next solve on, start in ``state`` and reach ``goal``, avoid
        ``ngoal`` (fluent numbers of the ground task; ``chunk.lp`` sessions only)."""
        assert self.base is not None, "ground_base first"
        fluents = self.base.fluents
        for name, chosen in (("start", set(state)), ("wanted", set(goal)),
                             ("unwanted", set(ngoal))):
            before = self._switched.get(name, set())
            for f in chosen ^ before:  # externals are false until switched on
                self._ctl.assign_external(Function(name, [fluents[f]]), f in chosen)
            self._switched[name] = chosen

    def switch_ordering_on(self) -> None:
        """Break the ordering symmetry of independent neighbours (``order_on``)."""
        self._ctl.assign_external(Function("order_on"), True)

    # -- grounding ----------------------------------------------------------------

    def ground_base(self) -> GroundTask:
        """Ground ``base`` and ``check(0)``, add the action order; return the ground task."""
        self._ground([("base", []), ("check", [Number(0)])])
        self.grounded = 0
        self.select(0)
        base = read_ground_task(self._ctl.symbolic_atoms, self._compiled.task)
        task = base.task
        if base.adl is None and self._grouping:
            groups = action_groups(task, self._compiled.nogoods).with_invariants(task, lambda: (
                members for members, exact in self.mutexes.groups(task) if exact))
            base = base._replace(groups=groups)
        self.base = base
        self._actions, self._costs = task.actions, task.cost
        self._aid = {act: i for i, act in enumerate(base.actions)}
        self.add_facts(order_facts(self.base, numbered=self._numbered))
        if self._deciding:  # before the first solve, or clasp never asks it
            self._goal_directed = GoalDirected(base)
            self._ctl.register_propagator(self._goal_directed)  # type: ignore[arg-type]
        return task

    def unreachable_goals(self, goal: Sequence[Literal]) -> list[Literal]:
        """Goal literals the delete relaxation proves unreachable (after ground_base).

        A positive goal atom without ``reach/1``; a negative goal whose atom is
        true initially and deleted by no reachable action.
        """
        atoms = self._ctl.symbolic_atoms
        deleted = ({sa.symbol.arguments[1] for name in ("del", "cdel")  # cdel: conditional
                    for sa in atoms.by_signature(name, 2)}
                   if any(not literal.positive for literal in goal) else set())
        missing: list[Literal] = []
        for literal in goal:
            fluent = fluent_symbol(literal.atom)
            if literal.positive:  # a static atom true initially is no fluent: no reach/1
                if not any(atoms[Function(p, [fluent])] for p in ("reach", "static")):
                    missing.append(literal)
            elif atoms[Function("init", [fluent])] is not None and fluent not in deleted:
                missing.append(literal)
        return missing

    def extend_to(self, horizon: int, deadline: float | None = None) -> bool:
        """Ground the steps up to ``horizon`` and select it (see :meth:`select`).

        Each grounder call takes as many new steps as are grounded, plus one: a
        call's cost grows with the program before it (generated blocksworld-25,
        40 exists-step steps: 10.8 s one per call, 3.1 s so). With a ``deadline``
        (``time.monotonic()``) grounding stops between calls once it has passed;
        then nothing is selected and False is returned."""
        while self.grounded < horizon:
            if deadline is not None and time.monotonic() >= deadline:
                return False
            top = min(horizon, 2 * self.grounded + 1)
            self._ground([part for t in range(self.grounded + 1, top + 1)
                          for part in (("step", [Number(t)]), ("check", [Number(t)]))])
            self.grounded = top
        self.select(horizon)
        return True

    def select(self, horizon: int) -> None:
        """Solve at ``horizon`` (<= grounded) from now on: only ``query(horizon)`` is
        true, and the steps beyond it are switched off (``inactive(t)``)."""
        if horizon > self.grounded:
            self.extend_to(horizon)
            return
        for t in range(self.grounded + 1):
            self._ctl.assign_external(Function("query", [Number(t)]), t == horizon)
            if t > 0:
                self._ctl.assign_external(Function("inactive", [Number(t)]), t > horizon)
        self.horizon = horizon
        if self._goal_directed is not None:
            self._goal_directed.horizon, self._goal_directed.grounded = horizon, self.grounded
        if self._size_stats:
            self._stats.horizon = max(self._stats.horizon, horizon)

    def _add(self, part: str, rules: str) -> None:
        with shielded():  # clingo's parser logs through _log_clingo
            self._ctl.add(part, [], rules)

    def _ground(self, parts: list[tuple[str, list[clingo.Symbol]]]) -> None:
        started = time.monotonic()
        with shielded():
            self._ctl.ground(parts)
        self._stats.ground_seconds += time.monotonic() - started

    # -- solving ------------------------------------------------------------------

    def solve(self, *, optimize: bool, bound: int | None = None,
              time_limit: float | None = None, conflicts: int | None = None) -> ShotResult:
        """Solve at the current horizon.

        ``optimize``: minimize cost (else stop at the first model); ``bound``:
        only models of cost <= bound; ``time_limit``: seconds, None = no limit;
        ``conflicts``: a budget of work (clasp's solve limit: the same answer on
        a slow or a loaded machine), None = none. Out of either: ``INTERRUPTED``.
        """
        if (time_limit is not None and time_limit <= 0) or (conflicts is not None and conflicts <= 0):
            return ShotResult(ShotStatus.INTERRUPTED, None)
        config = self._ctl.configuration.solve
        if conflicts is not None:
            config.solve_limit = str(conflicts)
        try:
            return self._solve(optimize, bound, time_limit)
        finally:
            if conflicts is not None:
                config.solve_limit = "umax,umax"

    def _solve(self, optimize: bool, bound: int | None, time_limit: float | None) -> ShotResult:
        config = self._ctl.configuration.solve
        unbounded, bounded = ("opt", "opt") if optimize else ("ignore", "enum")
        config.opt_mode = unbounded if bound is None else f"{bounded},{bound}"
        config.models = "0" if optimize else "1"
        found: list[Model] = []

        def on_model(model: clingo.Model) -> None:
            found.append(self._read_model(model))

        started = time.monotonic()
        deadline = None if time_limit is None else started + time_limit
        with contextlib.ExitStack() as closing:
            with shielded():  # the propagator's init runs inside; a deferred signal
                # raised on the way out still closes (cancels) the search it started
                handle = closing.enter_context(
                    self._ctl.solve(on_model=on_model, async_=True))  # type: ignore[arg-type]
            # Wait in short slices: Python handles signals (Ctrl-C, SIGTERM) only
            # between calls, so one long wait would delay an interruption.
            finished = False
            try:
                while not finished:
                    left = _WAIT_SLICE if deadline is None else min(_WAIT_SLICE, deadline - time.monotonic())
                    if left <= 0 or (self.stop_when is not None and self.stop_when()):
                        break
                    finished = handle.wait(left)
            finally:
                if not finished:
                    handle.cancel()
            result = handle.get()
        self._stats.solve_seconds += time.monotonic() - started
        self._stats.shots += 1
        statistics = self._ctl.statistics  # one read: clingo builds the whole tree each time
        solvers = statistics.get("solving", {}).get("solvers", {})
        conflicts = int(solvers.get("conflicts", 0))
        self._stats.choices += int(solvers.get("choices", 0))
        self._stats.conflicts += conflicts
        self._record_size(statistics)
        model = found[-1] if found else None
        # The solve limit ends a search without a model as unknown, but one that
        # has a model as satisfiable: an optimization that is not exhausted was
        # stopped (the budget ran out after a model), its model is no optimum.
        if not finished or result.interrupted or result.unknown \
                or (optimize and model is not None and not result.exhausted):
            return ShotResult(ShotStatus.INTERRUPTED, model, conflicts)
        if model is None:
            return ShotResult(ShotStatus.UNSAT, None, conflicts)
        if optimize:
            return ShotResult(ShotStatus.OPTIMAL, model, conflicts)
        return ShotResult(ShotStatus.SAT, model, conflicts)

    def plan_union(self, bound: int, max_horizon: int, conflicts: int | None,
                   deadline: float | None = None, extra_steps: int = 1) -> PlanUnion:
        """Every candidate action that occurs in some plan of cost <= ``bound`` within
        ``extra_steps`` more steps than the smallest horizon <= ``max_horizon``
        that has such a plan (``extra_steps >= max_horizon``: every plan of at
        most ``max_horizon`` steps).

        For a session of mode S (``exists_step.lp``); it adds and grounds the
        ``union`` part of ``plan_union.lp`` after the steps, so it is asked
        once per session. Each shot after the first must find a plan with an
        action no earlier plan had.
        ``conflicts`` bounds all shots together (a count of work, not seconds;
        None: no bound), and so does the ``deadline`` (``time.monotonic()``); a
        shot stopped by either ends the union early, incomplete."""
        seen: set[GroundAction] = set()
        left = conflicts
        for horizon in range(1, max_horizon + 1):
            if (left is not None and left <= 0) or not self.extend_to(horizon, deadline):
                return PlanUnion(frozenset(), complete=False, exists=False)
            shot, left = self._limited_shot(bound, left, deadline)
            if shot.model is not None:
                break
            if shot.status is not ShotStatus.UNSAT:
                return PlanUnion(frozenset(), complete=False, exists=False)
        else:
            return PlanUnion(frozenset(), complete=True, exists=False)
        if not self.extend_to(min(horizon + extra_steps, max_horizon), deadline):
            return PlanUnion(frozenset(shot.model.plan), complete=False, exists=True)
        self._add("base", encoding_path("plan_union.lp").read_text(encoding="utf-8"))
        self._ground([("union", [])])
        while shot.model is not None:
            for action in shot.model.union - seen:
                seen.add(action)
                self._ctl.assign_external(Function("seen", [action_symbol(action)]), True)
            if left is not None and left <= 0:
                return PlanUnion(frozenset(seen), complete=False, exists=True)
            shot, left = self._limited_shot(bound, left, deadline)
        return PlanUnion(frozenset(seen), complete=shot.status is ShotStatus.UNSAT,
                         exists=True)

    def _limited_shot(self, bound: int, conflicts: int | None,
                      deadline: float | None) -> tuple[ShotResult, int | None]:
        """One shot for a model of cost <= ``bound`` within ``conflicts`` (None: no
        bound); the result and the conflicts left."""
        limit = None if deadline is None else deadline - time.monotonic()
        shot = self.solve(optimize=False, bound=bound, time_limit=limit, conflicts=conflicts)
        return shot, None if conflicts is None else conflicts - shot.conflicts

    def irrelevant_actions(self) -> frozenset[GroundAction]:
        """The reachable actions that backward relevance dropped (``poss`` but not
        ``candidate``, and of projected schemas the ``irrelevant`` part, grounded
        here): no plan needs them, but a plan may contain them."""
        if self._irrelevant_rules:
            self._add("irrelevant", self._irrelevant_rules)
            self._ground([("irrelevant", [])])
            self._irrelevant_rules = ""
        atoms = self._ctl.symbolic_atoms
        candidates = {sa.symbol.arguments[0] for sa in atoms.by_signature("candidate", 1)}
        dropped = [sa.symbol.arguments[0] for sa in atoms.by_signature("poss", 1)]
        dropped += [sa.symbol.arguments[0] for sa in atoms.by_signature("irrelevant", 1)]
        return frozenset(ground_action(act) for act in dropped if act not in candidates)

    def plan_model(self, plan: Sequence[int]) -> Model:
        """The model of a plan found outside clingo (indices into the candidates,
        one per step), without solving: the planner validates every plan, so
        clingo need not confirm it (grounding its horizon: 0.05-0.1 s a kitchen
        view). Its horizon and the size of ``base`` are recorded as if solved."""
        if self._size_stats:
            self._stats.horizon = max(self._stats.horizon, len(plan))
            if not self._stats.ground_rules:
                step = self._ctl.statistics.get("problem", {}).get("lpStep", {})
                self._stats.ground_rules = int(step.get("rules", 0))
                self._stats.ground_atoms = len(self._ctl.symbolic_atoms)
        steps = tuple((self._actions[index],) for index in plan)
        return Model(tuple(step[0] for step in steps), steps,
                     sum(self._costs[index] for index in plan))

    def _record_size(self, statistics: dict) -> None:
        if not self._size_stats:
            return
        lp = statistics.get("problem", {}).get("lp", {})
        self._stats.ground_rules = int(lp.get("rules", 0))
        self._stats.ground_atoms = int(lp.get("atoms", 0))

    def _read_model(self, model: clingo.Model) -> Model:
        """The plan in a model: occurs(act(name,args..),t) by t, then by aid.

        The cost is summed from the ``cost/2`` facts, not taken from the model:
        with optimization switched off clingo reports none.
        """
        by_step: dict[int, list[int]] = {}
        union: set[GroundAction] = set()
        groups = self.base.groups if self.base is not None else None
        for symbol in model.symbols(shown=True):
            if symbol.name == "occurs" and len(symbol.arguments) == 2:
                act, t = symbol.arguments
                by_step.setdefault(t.number, []).append(self._aid[act])
            elif symbol.name == "in_plan" and len(symbol.arguments) == 1:
                i = self._aid[symbol.arguments[0]]  # an implied group: all its members
                union.update(self._actions[m] for m in (groups.members[i] if groups and i
                                                        in groups.implied else (i,)))
        indices = [sorted(by_step[t]) for t in sorted(by_step)]
        if groups is not None and groups.members:
            indices = pick_members(groups, self.base.task, indices, self._switched.get("start"))
        steps = tuple(tuple(self._actions[i] for i in step) for step in indices)
        cost = sum(self._costs[i] for step in indices for i in step)
        return Model(tuple(a for step in steps for a in step), steps, cost, frozenset(union))


def _log_clingo(code: clingo.MessageCode, message: str) -> None:
    log.debug("clingo %s: %s", code.name, message.strip())
