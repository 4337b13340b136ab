"""A check the property tests of the solver share: both modes on a task whose
optimum breadth-first search found."""

from __future__ import annotations

from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.outcome import Status
from vbp_asp.solver.solve import solve
from vbp_asp.task.model import Task
from vbp_asp.task.validate import validate_plan


def check_both_modes(task: Task, best: int, options: SolverOptions) -> None:
    """Mode O proves ``best`` (the breadth-first optimum) with a valid plan; mode S
    finds a valid plan."""
    found = solve(task, "O", options=options)
    assert found.status is Status.SOLVED_OPTIMALLY, found.reason
    assert found.cost == best
    assert validate_plan(task, found.plan).valid
    satisficing = solve(task, "S", options=options)
    assert satisficing.status.has_plan, satisficing.reason
    report = validate_plan(task, satisficing.plan)
    assert report.valid, report.message
    assert satisficing.cost >= best
