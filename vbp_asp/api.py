"""The Python API (SPEC §7): load a task and views, plan, inspect the views.

>>> import vbp_asp
>>> task = vbp_asp.load_task("domains/kitchen/domain.pddl", "domains/kitchen/scene.pddl")
>>> views = vbp_asp.load_views("views/kitchen.yaml", task)
>>> result = vbp_asp.plan(task, views, modes="OSO", timeout=20.0)
>>> result.status, result.cost, [str(step) for step in result.plan]   # doctest: +SKIP
"""

from __future__ import annotations

from vbp_asp.solver.options import DEFAULTS, SolverOptions
from vbp_asp.task.model import Task
from vbp_asp.vbp.options import PlanOptions
from vbp_asp.vbp.planner import ViewCallback, plan_task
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
    pin_alternatives: bool = DEFAULTS.pin_alternatives,
    chain: str = _RUN.chain,
    backtracks: int = _RUN.backtracks,
    alternatives: int = _RUN.alternatives,
    on_view: ViewCallback | None = None,
) -> PlanResult:
    """Plan ``task`` with the given views (None: one view with every predicate).

    ``modes`` has one letter per view (``S`` fast, ``O`` proven minimal cost per
    view) or one letter for all views; ``timeout`` bounds the whole run in
    seconds; ``state_limit`` bounds mode O's exhaustive state-space search
    (0: clingo's horizon proof only); with ``pin_alternatives`` MODIFY pins
    every minimal-cost plan of a view whose state space is small; ``chain``
    ``"recover"`` goes back over the views with nogoods (at most ``backtracks``
    times, then the full task) and refines ``alternatives`` more abstract plans
    of view 1 after the first complete plan, ``"strict"`` is the paper's
    one-shot Algorithm 1 (:mod:`vbp_asp.vbp.planner`); ``on_view``
    is called with each view's record as soon as that view is solved, so an
    interactive caller sees the abstract plan first.
    """
    solver = SolverOptions(max_horizon=max_horizon, seed=seed, clingo_args=tuple(clingo_args),
                           state_limit=state_limit, pin_alternatives=pin_alternatives)
    options = PlanOptions(modes=modes, timeout=timeout, solver=solver, chain=chain,
                          backtracks=backtracks, alternatives=alternatives)
    return plan_task(task, views, options, on_view=on_view)
