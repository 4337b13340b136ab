"""The Python API (SPEC §7): load a task and views, plan, inspect the views.

>>> import vbp_asp
>>> task = vbp_asp.load_task("domains/kitchen/domain.pddl", "domains/kitchen/scene.pddl")
>>> views = vbp_asp.load_views("views/kitchen.yaml", task)
>>> result = vbp_asp.plan(task, views, modes="OSO", timeout=20.0)
>>> result.status, result.cost, [str(step) for step in result.plan]   # doctest: +SKIP
"""

from __future__ import annotations

from vbp_asp.task.model import Task
from vbp_asp.vbp.planner import PlanOptions, ViewCallback, plan_task
from vbp_asp.vbp.result import PlanResult
from vbp_asp.vbp.views import ViewSpec


def plan(
    task: Task,
    views: ViewSpec | None = None,
    modes: str = "S",
    timeout: float | None = None,
    *,
    max_horizon: int = 200,
    seed: int = 0,
    clingo_args: tuple[str, ...] = (),
    state_limit: int = 1_500_000,
    pin_alternatives: bool = False,
    on_view: ViewCallback | None = None,
) -> PlanResult:
    """Plan ``task`` with the given views (None: one view with every predicate).

    ``modes`` has one letter per view (``S`` fast, ``O`` proven minimal cost per
    view) or one letter for all views; ``timeout`` bounds the whole run in
    seconds; ``state_limit`` bounds mode O's exhaustive state-space search
    (0: clingo's horizon proof only); with ``pin_alternatives`` MODIFY pins
    every minimal-cost plan of a view whose state space is small; ``on_view``
    is called with each view's record as soon as that view is solved, so an
    interactive caller sees the abstract plan first.
    """
    options = PlanOptions(modes=modes, timeout=timeout, max_horizon=max_horizon,
                          seed=seed, clingo_args=tuple(clingo_args), state_limit=state_limit,
                          pin_alternatives=pin_alternatives)
    return plan_task(task, views, options, on_view=on_view)
