"""The Python API (SPEC §7): load a task and views, plan, inspect the views.

>>> import vbp_asp
>>> task = vbp_asp.load_task("domains/kitchen/domain.pddl", "domains/kitchen/scene.pddl")
>>> views = vbp_asp.load_views("views/kitchen.yaml", task)
>>> result = vbp_asp.plan(task, views, modes="OSO", timeout=20.0)
>>> result.status, result.cost, [str(step) for step in result.plan]   # doctest: +SKIP
"""

from __future__ import annotations

from vbp_asp.asp.arguments import check_clingo_arguments
from vbp_asp.solver.options import DEFAULTS, SolverOptions
from vbp_asp.solver.progress import EventCallback
from vbp_asp.task.model import Task
from vbp_asp.vbp.options import PlanOptions
from vbp_asp.vbp.planner import plan_task
from vbp_asp.vbp.run import PlanCallback, ViewCallback
from vbp_asp.vbp.result import PlanResult
from vbp_asp.vbp.views import ViewSpec

_RUN = PlanOptions()  # the run's defaults (modes, timeout)


def plan(
    task: Task,
    views: ViewSpec | None = None,
    modes: str = _RUN.modes,
    timeout: float | None = _RUN.timeout,
    *,
    max_horizon: int = DEFAULTS.max_horizon,
    seed: int = DEFAULTS.seed,
    clingo_args: tuple[str, ...] = DEFAULTS.clingo_args,
    state_limit: int = DEFAULTS.state_limit,
    chain: str = _RUN.chain,
    backtracks: int = _RUN.backtracks,
    alternatives: int = _RUN.alternatives,
    pins: str = _RUN.pins,
    on_view: ViewCallback | None = None,
    on_plan: PlanCallback | None = None,
    on_event: EventCallback | None = None,
) -> PlanResult:
    """Plan ``task`` with the given views (None: one view with every predicate).

    ``modes`` has one letter per view (``S`` fast, ``O`` proven minimal cost)
    or one letter for all views; with every view ``O`` and the recovering chain
    the optimum proven is the task's (:mod:`vbp_asp.vbp.optimum`), with the
    strict chain each view's; ``timeout`` bounds the whole run in
    seconds; ``state_limit`` bounds mode O's exhaustive state-space search
    (0: clingo's horizon proof only); ``chain`` ``"recover"`` goes back over
    the views with nogoods (at most ``backtracks`` times, then the full task)
    and refines ``alternatives`` more abstract plans of view 1 after the first
    complete plan, ``"strict"`` is the paper's one-shot Algorithm 1; ``pins``
    says what MODIFY pins: ``"plan"`` a view's steps, ``"union"`` also the
    other plans of the view within its cost, ``"both"`` the steps first and
    then, where a union offered more, the unions, the cheaper plan kept
    (:mod:`vbp_asp.vbp.planner`); ``on_view``
    is called with each view's record as soon as that view is solved, so an
    interactive caller sees the abstract plan first; ``on_plan`` with each
    complete, validated plan as soon as it exists, each cheaper than the last
    (the run is anytime: a caller may stop waiting and keep the last);
    ``on_event`` with the start of each view the chain solves (kind "view")
    and the solver's progress inside it (a horizon begun, a better plan of the
    view), for a progress display.
    OptionError if clingo refuses ``clingo_args``.
    """
    check_clingo_arguments(clingo_args)
    solver = SolverOptions(max_horizon=max_horizon, seed=seed, clingo_args=tuple(clingo_args),
                           state_limit=state_limit)
    options = PlanOptions(modes=modes, timeout=timeout, solver=solver, chain=chain,
                          backtracks=backtracks, alternatives=alternatives, pins=pins)
    return plan_task(task, views, options, on_view=on_view, on_plan=on_plan, on_event=on_event)
