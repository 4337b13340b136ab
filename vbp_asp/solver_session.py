"""One multi-shot clingo Control for one task, reused across horizons.

A :class:`HorizonSession` loads the encodings of a mode, adds the compiled
facts through the backend and the schema rules as the ``base`` part, grounds
``base`` once, and then extends the horizon shot by shot (``step(t)`` and
``check(t)``; only ``query(h)`` of the current horizon is true). Each
:meth:`HorizonSession.solve` runs clingo asynchronously so that a time limit
can interrupt it; the best model seen so far survives an interruption.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Sequence
from dataclasses import dataclass
from enum import Enum
from pathlib import Path

import clingo
from clingo import Function, Number

from vbp_asp.compiler import CompiledTask, fluent_symbol
from vbp_asp.result import SolveStats
from vbp_asp.task import GroundAction, Literal

log = logging.getLogger(__name__)


class ShotStatus(Enum):
    """How one solve call ended."""

    UNSAT = "unsat"            # no model (under the bound) at this horizon
    OPTIMAL = "optimal"        # best model found and the search space exhausted
    INTERRUPTED = "interrupted"  # time limit hit (a model may have been found)
    SAT = "sat"                # a model, optimization not requested


@dataclass(frozen=True)
class Model:
    """A plan read off one answer set; ``cost`` as clingo's #minimize counts it."""

    plan: tuple[GroundAction, ...]
    steps: tuple[tuple[GroundAction, ...], ...]
    cost: int


@dataclass(frozen=True)
class ShotResult:
    status: ShotStatus
    model: Model | None


@dataclass(frozen=True)
class BaseFacts:
    """What grounding ``base`` revealed about the task."""

    unreachable_goals: tuple[Literal, ...]
    action_costs: tuple[int, ...]   # cost of every reachable action instance
    reachable_actions: int


class HorizonSession:
    """A clingo Control holding base, step(1..h) and check(0..h) of one task."""

    def __init__(self, compiled: CompiledTask, encodings: Sequence[Path],
                 arguments: Sequence[str], stats: SolveStats) -> None:
        self._ctl = clingo.Control(list(arguments), logger=_log_clingo, message_limit=20)
        self._stats = stats
        self.horizon = -1
        self._costs: dict[clingo.Symbol, int] = {}
        for path in encodings:
            self._ctl.load(str(path))
        with self._ctl.backend() as backend:
            for symbol in compiled.facts:
                backend.add_rule([backend.add_atom(symbol)])
        self._ctl.add("base", [], compiled.rules)

    # -- grounding ----------------------------------------------------------------

    def ground_base(self, goal: Sequence[Literal]) -> BaseFacts:
        """Ground ``base`` and ``check(0)``; report unreachable goals and costs."""
        self._ground([("base", []), ("check", [Number(0)])])
        self.horizon = 0
        self._ctl.assign_external(Function("query", [Number(0)]), True)
        atoms = self._ctl.symbolic_atoms
        unreachable: list[Literal] = []
        for literal in goal:
            fluent = fluent_symbol(literal.atom)
            if literal.positive:
                if atoms[Function("reach", [fluent])] is None:
                    unreachable.append(literal)
            elif atoms[Function("init", [fluent])] is not None and not any(
                    True for _ in _deleters(atoms, fluent)):
                unreachable.append(literal)
        for sa in atoms.by_signature("cost", 2):
            act, value = sa.symbol.arguments
            self._costs[act] = self._costs.get(act, 0) + value.number
        actions = sorted(sa.symbol.arguments[0] for sa in atoms.by_signature("poss", 1))
        with self._ctl.backend() as backend:
            for index, act in enumerate(actions, start=1):
                fact = Function("aid", [act, Number(index)])
                backend.add_rule([backend.add_atom(fact)])
        reachable = len(actions)
        return BaseFacts(tuple(unreachable), tuple(self._costs.values()), reachable)

    def extend_to(self, horizon: int) -> None:
        """Ground the steps up to ``horizon`` and make it the queried one."""
        while self.horizon < horizon:
            t = self.horizon + 1
            self._ground([("step", [Number(t)]), ("check", [Number(t)])])
            self._ctl.assign_external(Function("query", [Number(t - 1)]), False)
            self._ctl.assign_external(Function("query", [Number(t)]), True)
            self.horizon = t
        self._stats.horizon = self.horizon

    def _ground(self, parts: list[tuple[str, list[clingo.Symbol]]]) -> None:
        started = time.monotonic()
        self._ctl.ground(parts)
        self._stats.ground_seconds += time.monotonic() - started

    # -- solving ------------------------------------------------------------------

    def solve(self, *, optimize: bool, bound: int | None = None,
              time_limit: float | None = None) -> ShotResult:
        """Solve at the current horizon.

        ``optimize``: minimize cost (else stop at the first model); ``bound``:
        only models of cost <= bound; ``time_limit``: seconds, None = no limit.
        """
        config = self._ctl.configuration.solve
        if optimize:
            config.opt_mode = "opt" if bound is None else f"opt,{bound}"
            config.models = "0"
        else:
            config.opt_mode = "ignore" if bound is None else f"enum,{bound}"
            config.models = "1"
        found: list[Model] = []

        def on_model(model: clingo.Model) -> None:
            found.append(_read_model(model, self._costs))

        started = time.monotonic()
        with self._ctl.solve(on_model=on_model, async_=True) as handle:  # type: ignore[union-attr]
            finished = handle.wait(time_limit) if time_limit is not None else handle.wait()
            if not finished:
                handle.cancel()
            result = handle.get()
        self._stats.solve_seconds += time.monotonic() - started
        self._stats.shots += 1
        self._record_size()
        model = found[-1] if found else None
        if not finished or result.interrupted:
            return ShotResult(ShotStatus.INTERRUPTED, model)
        if model is None:
            return ShotResult(ShotStatus.UNSAT, None)
        if optimize and result.exhausted:
            return ShotResult(ShotStatus.OPTIMAL, model)
        return ShotResult(ShotStatus.SAT, model)

    def _record_size(self) -> None:
        problem = self._ctl.statistics.get("problem", {})
        lp = problem.get("lp", {})
        self._stats.ground_rules = int(lp.get("rules", 0))
        self._stats.ground_atoms = int(lp.get("atoms", 0))


def _read_model(model: clingo.Model, costs: dict[clingo.Symbol, int]) -> Model:
    """The plan in a model: occurs(act(name,args..),t), ordered by t then name.

    The cost is summed from the ``cost/2`` facts, not taken from the model: with
    optimization switched off clingo reports none.
    """
    by_step: dict[int, list[GroundAction]] = {}
    cost = 0
    for symbol in model.symbols(shown=True):
        if symbol.name == "occurs" and len(symbol.arguments) == 2:
            act, t = symbol.arguments
            name, *args = (a.string for a in act.arguments)
            by_step.setdefault(t.number, []).append(GroundAction(name, tuple(args)))
            cost += costs.get(act, 0)
    steps = tuple(tuple(sorted(by_step[t])) for t in sorted(by_step))
    plan = tuple(step for group in steps for step in group)
    return Model(plan, steps, cost)


def _deleters(atoms: clingo.SymbolicAtoms, fluent: clingo.Symbol):
    for sa in atoms.by_signature("del", 2):
        if sa.symbol.arguments[1] == fluent:
            yield sa


def _log_clingo(code: clingo.MessageCode, message: str) -> None:
    log.debug("clingo %s: %s", code.name, message.strip())
