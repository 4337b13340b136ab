"""vbp-asp as a unified-planning engine: ``OneshotPlanner(name="vbp-asp")``.

>>> import vbp_asp.up  # registers "vbp-asp" in UP's default environment
>>> from unified_planning.shortcuts import OneshotPlanner
>>> from unified_planning.io import PDDLReader
>>> problem = PDDLReader().parse_problem("domain.pddl", "problem.pddl")  # doctest: +SKIP
>>> with OneshotPlanner(name="vbp-asp", params={"views": "auto", "modes": "OSO"}) as planner:
...     result = planner.solve(problem, timeout=20)                     # doctest: +SKIP
>>> result.status, result.plan, result.metrics["cost"]                # doctest: +SKIP

How it is found: unified-planning 1.3.0 discovers no engines through entry
points (its factory knows a fixed table of engines, the ``up.ini`` files and
``Factory.add_engine``), so importing this module registers the engine
(:func:`register`). Without the import, a ``up.ini`` or ``~/.uprc`` does it::

    [engine vbp-asp]
    module_name: vbp_asp.up
    class_name: VbpAspEngine

How it plans: UP's own :class:`~unified_planning.io.PDDLWriter` writes the
problem as PDDL text, vbp-asp's loader reads it (so the problem meets exactly
the checks a PDDL file does), :func:`vbp_asp.plan` plans it, and the writer's
name map (``get_item_named``) turns each step back into an ``ActionInstance``
of the original problem. The writer lower-cases names and replaces characters
PDDL does not allow (``Move To`` -> ``move_to``, clashes get ``_0``): a views
file names predicates as the writer writes them (hyphens are kept).

What it supports (:meth:`VbpAspEngine.supported_kind`): classical action-based
problems with flat or hierarchical typing, negative, disjunctive, existential
and universal conditions, equality, conditional and forall effects, and
``MinimizeActionCosts`` (a constant or one static fluent per action, integral
and non-negative) or ``MinimizeSequentialPlanLength``. Real cost kinds are
declared because UP's PDDL reader types every PDDL function as real: whole
reals (the writer's ``3.0``) are read as integers, a non-integral value is
reported ``UNSUPPORTED_PROBLEM``, as is a cost that sums terms. A cost fluent left undefined counts 0, as in vbp-asp.

Statuses: ``solved-optimally`` -> ``SOLVED_OPTIMALLY``, ``solved`` ->
``SOLVED_SATISFICING``, ``unsolvable`` (proven) -> ``UNSOLVABLE_PROVEN``,
``failed`` (a later view found no plan under MODIFY, not a proof) and a
horizon cap reached without a plan -> ``UNSOLVABLE_INCOMPLETELY``, the time
limit -> ``TIMEOUT``, ``unsupported`` and a problem outside the fragment ->
``UNSUPPORTED_PROBLEM``, ``error`` -> ``INTERNAL_ERROR``. The reason and every
view's proof are the result's ``log_messages``; ``metrics`` holds ``cost``
(without a quality metric: the number of steps, which mode ``O`` minimizes).
The time limit holds for solving, not for grounding one horizon, which clingo
cannot interrupt: a big task may overrun a tiny limit by the grounding's time.

Bad parameters, a views file that does not fit the problem or a modes string
of the wrong length raise :class:`~unified_planning.exceptions.UPUsageError`:
the call is wrong, not the problem.
"""

from __future__ import annotations

import os
import re
import shlex
import time
import traceback
from collections.abc import Callable, Sequence
from typing import IO, Any

import unified_planning as up
from unified_planning.engines import (
    Credits,
    Engine,
    LogLevel,
    LogMessage,
    OptimalityGuarantee,
    PlanGenerationResult,
    PlanGenerationResultStatus,
)
from unified_planning.engines.mixins import OneshotPlannerMixin
from unified_planning.environment import Environment, get_environment
from unified_planning.exceptions import UPException, UPUsageError
from unified_planning.io import PDDLWriter
from unified_planning.model import ProblemKind
from unified_planning.plans import ActionInstance, SequentialPlan

from vbp_asp.api import plan
from vbp_asp.asp.arguments import check_clingo_arguments
from vbp_asp.cli.report import view_progress
from vbp_asp.errors import VbpError
from vbp_asp.pddl.loader import parse_task
from vbp_asp.solver.options import DEFAULTS
from vbp_asp.solver.outcome import Status, Stop
from vbp_asp.task.model import GroundAction
from vbp_asp.vbp.derive import AUTO, resolve_views
from vbp_asp.vbp.options import PlanOptions, expand_modes
from vbp_asp.vbp.result import PlanResult, ViewResult

__all__ = ["NAME", "VbpAspEngine", "register"]

#: The engine's name in UP's factory.
NAME = "vbp-asp"

#: The parameters ``OneshotPlanner(name="vbp-asp", params=...)`` takes, with the
#: type each value is read as (UP configuration files give strings): the
#: keyword arguments of :func:`vbp_asp.plan` besides ``views``.
_NUMBERS: dict[str, Callable[[Any], Any]] = {
    "timeout": float, "state_limit": int, "max_horizon": int, "seed": int,
    "backtracks": int, "alternatives": int,
}
_TEXTS = ("modes", "chain", "pins")
PARAMS = ("views", "clingo_args", *_TEXTS, *_NUMBERS)

_UP_STATUS = {
    Status.SOLVED_OPTIMALLY: PlanGenerationResultStatus.SOLVED_OPTIMALLY,
    Status.SOLVED: PlanGenerationResultStatus.SOLVED_SATISFICING,
    Status.UNSOLVABLE: PlanGenerationResultStatus.UNSOLVABLE_PROVEN,
    Status.FAILED: PlanGenerationResultStatus.UNSOLVABLE_INCOMPLETELY,
    Status.TIMEOUT: PlanGenerationResultStatus.TIMEOUT,
    Status.UNSUPPORTED: PlanGenerationResultStatus.UNSUPPORTED_PROBLEM,
    Status.ERROR: PlanGenerationResultStatus.INTERNAL_ERROR,
}


def _kind() -> ProblemKind:
    kind = ProblemKind(version=2)
    kind.set_problem_class("ACTION_BASED")
    kind.set_typing("FLAT_TYPING")
    kind.set_typing("HIERARCHICAL_TYPING")
    kind.set_conditions_kind("NEGATIVE_CONDITIONS")
    kind.set_conditions_kind("EQUALITIES")
    kind.set_conditions_kind("DISJUNCTIVE_CONDITIONS")
    kind.set_conditions_kind("EXISTENTIAL_CONDITIONS")
    kind.set_conditions_kind("UNIVERSAL_CONDITIONS")
    kind.set_effects_kind("CONDITIONAL_EFFECTS")
    kind.set_effects_kind("FORALL_EFFECTS")
    kind.set_quality_metrics("ACTIONS_COST")
    kind.set_quality_metrics("PLAN_LENGTH")
    kind.set_actions_cost_kind("INT_NUMBERS_IN_ACTIONS_COST")
    kind.set_actions_cost_kind("STATIC_FLUENTS_IN_ACTIONS_COST")
    kind.set_actions_cost_kind("REAL_NUMBERS_IN_ACTIONS_COST")  # integral values only
    kind.set_initial_state("UNDEFINED_INITIAL_NUMERIC")  # partial static cost functions
    return kind


_SUPPORTED_KIND = _kind()


class VbpAspEngine(Engine, OneshotPlannerMixin):
    """The one-shot planner ``vbp-asp``: view-based planning on clingo.

    ``params``: ``views`` (a views YAML file, ``"auto"`` for derived views,
    None for one view), ``modes`` (``"S"``, ``"O"``, ``"OSO"``...; default the
    planner's, or ``"O"`` when UP asks for ``SOLVED_OPTIMALLY``), ``timeout``
    (seconds; ``solve``'s own ``timeout`` too, the smaller wins) and the other
    keyword arguments of :func:`vbp_asp.plan`: ``state_limit``, ``max_horizon``,
    ``seed``, ``chain``, ``pins``, ``backtracks``, ``alternatives``,
    ``clingo_args`` (a list or one shell-quoted string).
    """

    def __init__(self, **params: Any) -> None:
        Engine.__init__(self)
        OneshotPlannerMixin.__init__(self)
        unknown = sorted(set(params) - set(PARAMS))
        if unknown:
            raise UPUsageError(f"{NAME}: unknown parameter(s) {', '.join(map(repr, unknown))}; "
                               f"it takes {', '.join(PARAMS)}")
        self._views = _views_argument(params.get("views"))
        self._options = _plan_arguments(params)

    @property
    def name(self) -> str:
        return NAME

    @staticmethod
    def get_credits(**kwargs: Any) -> Credits | None:
        return Credits(
            NAME, "the vbp-asp authors", "", "https://potassco.org/clingo/", "MIT",
            "View-based symbolic planning (Hasler, Tanneberg, Gienger) on clingo.",
            "Splits a task into views of growing detail, solves each with clingo and "
            "lets each view's plan restrict the next one's actions; mode O proves "
            "minimal cost.")

    @staticmethod
    def supported_kind() -> ProblemKind:
        return _SUPPORTED_KIND

    @staticmethod
    def supports(problem_kind: ProblemKind) -> bool:
        return problem_kind <= _SUPPORTED_KIND

    @staticmethod
    def satisfies(optimality_guarantee: OptimalityGuarantee) -> bool:
        """Both guarantees: asked for ``SOLVED_OPTIMALLY`` (the factory then sets
        ``optimality_metric_required``), the engine runs mode ``O`` in every
        view unless ``modes`` was given, and the recovering chain proves the
        task's optimum; the status says what was proven all the same."""
        return True

    def _solve(self, problem: up.model.AbstractProblem,
               heuristic: Callable[..., Any] | None = None,
               timeout: float | None = None,
               output_stream: IO[str] | tuple[IO[str], IO[str]] | None = None,
               ) -> PlanGenerationResult:
        return self._solve_with_params(problem, heuristic, timeout, output_stream)

    def _solve_with_params(self, problem: up.model.AbstractProblem,
                           heuristic: Callable[..., Any] | None = None,
                           timeout: float | None = None,
                           output_stream: IO[str] | tuple[IO[str], IO[str]] | None = None,
                           warm_start_plan: up.plans.Plan | None = None,
                           **kwargs: Any) -> PlanGenerationResult:
        started = time.monotonic()
        log: list[LogMessage] = []
        if heuristic is not None or warm_start_plan is not None:
            log.append(LogMessage(LogLevel.WARNING, "the heuristic and the warm-start plan "
                                "are ignored"))
        if not self.skip_checks and not self.supports(problem.kind):
            outside = sorted(set(problem.kind.features) - set(_SUPPORTED_KIND.features))
            return self._unsupported(log, "features outside the fragment: "
                                     + (", ".join(outside) or str(problem.kind)))
        try:
            writer = PDDLWriter(problem)
            domain_text, problem_text = _pddl_text(writer.get_domain()), \
                _pddl_text(writer.get_problem())
        except UPException as exc:
            return self._unsupported(log, f"UP cannot write the problem as PDDL: {exc}")
        try:
            task = parse_task(domain_text, problem_text, "<up domain>", "<up problem>")
        except VbpError as exc:  # the writer's PDDL is valid: vbp-asp's fragment refuses it
            return self._unsupported(log, exc.render())
        options = dict(self._options)
        options["timeout"] = _smaller(options.get("timeout"), timeout)
        if "modes" not in options and self.optimality_metric_required:
            options["modes"] = "O"
        modes = options.get("modes", PlanOptions.modes)
        if self.optimality_metric_required and "S" in modes.upper():
            log.append(LogMessage(LogLevel.WARNING, f"optimality asked for, but modes "
                                f"{modes!r} include S"))
        try:
            views, _ = resolve_views(self._views, task)
            expand_modes(modes, len(views.views))
        except VbpError as exc:
            raise UPUsageError(f"{NAME}: {exc.render()}") from None
        try:
            result = plan(task, views, on_view=_progress(output_stream, len(views.views)),
                          **options)
            up_plan = _up_plan(result.plan, writer, problem) if result.status.has_plan else None
        except Exception as exc:  # a bug of vbp-asp: a status, as UP's engines do
            log.append(LogMessage(LogLevel.ERROR, "".join(traceback.format_exception(exc))))
            return self._result(PlanGenerationResultStatus.INTERNAL_ERROR, None, log,
                                {"engine_internal_time": str(time.monotonic() - started)})
        log.extend(_result_messages(result, len(views.views)))
        metrics = {"engine_internal_time": str(time.monotonic() - started),
                   "views": str(len(views.views)), "backtracks": str(result.backtracks)}
        if result.cost is not None and result.status.has_plan:
            metrics["cost"] = str(result.cost)
        return self._result(_status(result), up_plan, log, metrics)

    def _result(self, status: PlanGenerationResultStatus, up_plan: SequentialPlan | None,
                log: list[LogMessage], metrics: dict[str, str]) -> PlanGenerationResult:
        return PlanGenerationResult(status, up_plan, self.name, metrics=metrics,
                                    log_messages=log)

    def _unsupported(self, log: list[LogMessage], why: str) -> PlanGenerationResult:
        log.append(LogMessage(LogLevel.ERROR, f"unsupported problem: {why}"))
        return self._result(PlanGenerationResultStatus.UNSUPPORTED_PROBLEM, None, log, {})


def register(environment: Environment | None = None) -> None:
    """Add the engine to ``environment``'s factory (default: UP's global one),
    unless it is there already (a ``up.ini`` may have added it)."""
    factory = get_environment(environment).factory
    if NAME not in factory.engines:
        factory.add_engine(NAME, __name__, VbpAspEngine.__name__)


# -- parameters -----------------------------------------------------------------------


def _views_argument(value: Any) -> str | None:
    if value is None or value == AUTO:
        return value
    if not isinstance(value, (str, os.PathLike)):
        raise UPUsageError(f"{NAME}: views must be a views file, 'auto' or None "
                           f"(got {value!r})")
    if not os.path.isfile(value):
        raise UPUsageError(f"{NAME}: views file '{os.fspath(value)}' does not exist")
    return os.fspath(value)


def _plan_arguments(params: dict[str, Any]) -> dict[str, Any]:
    """The keyword arguments of :func:`vbp_asp.plan` that ``params`` gives, checked
    now (UPUsageError), so a bad value fails at ``OneshotPlanner``, not at solve."""
    out: dict[str, Any] = {}
    for key, convert in _NUMBERS.items():
        if params.get(key) is not None:
            try:
                out[key] = convert(params[key])
            except (TypeError, ValueError):
                raise UPUsageError(f"{NAME}: {key} must be a number (got {params[key]!r})") \
                    from None
    for key in _TEXTS:
        if params.get(key) is not None:
            out[key] = str(params[key])
    arguments = params.get("clingo_args")
    if arguments is not None:
        out["clingo_args"] = tuple(shlex.split(arguments) if isinstance(arguments, str)
                                   else map(str, arguments))
    if out.get("timeout") is not None and out["timeout"] <= 0:
        raise UPUsageError(f"{NAME}: timeout must be positive (got {out['timeout']})")
    if out.get("state_limit", 0) < 0 or out.get("max_horizon", 1) < 1:
        raise UPUsageError(f"{NAME}: state_limit must be >= 0 and max_horizon >= 1")
    try:
        modes = out.get("modes", PlanOptions.modes)
        expand_modes(modes, len(modes.strip()) or 1)
        PlanOptions(chain=out.get("chain", PlanOptions.chain), pins=out.get("pins"),
                    backtracks=out.get("backtracks", 0), alternatives=out.get("alternatives", 0))
        check_clingo_arguments(out.get("clingo_args", DEFAULTS.clingo_args))
    except VbpError as exc:
        raise UPUsageError(f"{NAME}: {exc.message}") from None
    return out


#: A whole number the writer writes as a real (``Real(3)`` -> ``3.0``): numbers are
#: the only tokens that start with a digit (the writer prefixes such names).
_WHOLE_REAL = re.compile(r"(?<=[\s(])(\d+)\.0+(?=[\s)])")


def _pddl_text(text: str) -> str:
    """The writer's PDDL as vbp-asp reads it without a word: whole reals as
    integers, and ``:action-costs`` declared where the writer declares functions
    without it (the static cost fluents of a problem without a cost metric)."""
    text = _WHOLE_REAL.sub(r"\1", text)
    if "(:functions" in text and ":action-costs" not in text:
        text = text.replace("(:requirements", "(:requirements :action-costs", 1)
    return text


def _smaller(first: float | None, second: float | None) -> float | None:
    given = [t for t in (first, second) if t is not None]
    return min(given) if given else None


# -- results --------------------------------------------------------------------------


def _status(result: PlanResult) -> PlanGenerationResultStatus:
    """UP's status of ``result``; a ``timeout`` that a horizon cap (not the clock)
    ended found no plan without proving there is none: ``UNSOLVABLE_INCOMPLETELY``."""
    if result.status is Status.TIMEOUT and result.stopped not in (None, Stop.TIME_LIMIT):
        return PlanGenerationResultStatus.UNSOLVABLE_INCOMPLETELY
    return _UP_STATUS[result.status]


def _up_plan(steps: Sequence[GroundAction], writer: PDDLWriter,
             problem: up.model.AbstractProblem) -> SequentialPlan:
    """The steps as ``ActionInstance``\\ s of ``problem``, through the writer's names."""
    actions = [ActionInstance(writer.get_item_named(step.name),
                              [writer.get_item_named(arg) for arg in step.args])
               for step in steps]
    return SequentialPlan(actions, problem.environment)


def _result_messages(result: PlanResult, view_count: int) -> list[LogMessage]:
    """What vbp-asp says about its run: the status, the reason (or proof) and a
    line per view of the chain that gave the answer."""
    cost = f", cost {result.cost}" if result.cost is not None else ""
    messages = [LogMessage(LogLevel.INFO, f"{NAME}: {result.status}{cost} in "
                         f"{result.seconds:.2f}s, {result.backtracks} backtrack(s)")]
    if result.reason:
        messages.append(LogMessage(LogLevel.INFO, result.reason))
    messages.extend(LogMessage(LogLevel.INFO, _view_line(view, view_count))
                    for view in result.views)
    return messages


def _view_line(view: ViewResult, view_count: int) -> str:
    """The command line's progress line of the view, with its proof or reason."""
    outcome = view.outcome
    what = "; ".join(text for text in (outcome.proof, outcome.reason) if text)
    return view_progress(view, view_count) + (f": {what}" if what else "")


def _progress(output: IO[str] | tuple[IO[str], IO[str]] | None, view_count: int
              ) -> Callable[[ViewResult], None] | None:
    """``on_view`` writing a line per view solved to UP's ``output_stream`` (of a
    pair ``(stdout, stderr)``, the first)."""
    if output is None:
        return None
    stream = output[0] if isinstance(output, tuple) else output

    def on_view(view: ViewResult) -> None:
        stream.write(_view_line(view, view_count) + "\n")

    return on_view


register()
