"""The solver's entry: one task, one mode letter, one strategy (:func:`solve`).

``solve(task, "O")`` returns a plan of minimal cost with a proof that holds for
non-unit costs, ``solve(task, "S")`` a good plan fast. Each call

1. prepares the task (:mod:`vbp_asp.solver.prepare`): compiles it, loads the
   mode's encodings into one multi-shot clingo Control, grounds ``base`` once
   and runs the delete-relaxed analysis, which may prove it ``unsolvable``;
2. runs the mode's strategy, each module saying which engine runs first and
   when the other takes over: :mod:`vbp_asp.solver.satisficing` (S),
   :mod:`vbp_asp.solver.optimal` (O), and :mod:`vbp_asp.solver.fallback` (O,
   then S for the rest of the time, with ``s_fallback`` under a ``timeout``);
3. runs the post-steps (:mod:`vbp_asp.solver.finish`): the plan with the
   fewest objects, the alternatives, the check of every plan by the
   independent simulator.

No plan up to ``max_horizon`` is a ``timeout`` with reason "no plan up to
horizon H" (``stopped`` is ``Stop.HORIZON_CAP``), never ``unsolvable``.

Example::

    outcome = solve(task, "O", options=SolverOptions(timeout=10))
    outcome.status, outcome.cost, outcome.proof
"""

from __future__ import annotations

from vbp_asp.errors import OptionError
from vbp_asp.solver.fallback import solve_o_then_s
from vbp_asp.solver.finish import finish
from vbp_asp.solver.optimal import solve_o
from vbp_asp.solver.options import DEFAULTS, SolverOptions
from vbp_asp.solver.outcome import SolveOutcome
from vbp_asp.solver.prepare import prepare
from vbp_asp.solver.progress import Clock, EventCallback, SolverEvent
from vbp_asp.solver.satisficing import solve_s
from vbp_asp.task.model import Nogoods, Pins, Task

__all__ = ["SolverEvent", "SolverOptions", "solve"]


def solve(task: Task, mode: str, *, pins: Pins | None = None, nogoods: Nogoods = (),
          options: SolverOptions = DEFAULTS,
          on_event: EventCallback | None = None) -> SolveOutcome:
    """Plan ``task`` (restricted by ``pins``) in mode ``"O"`` or ``"S"``; the plan
    escapes every nogood (:data:`vbp_asp.task.model.Nogoods`)."""
    letter = mode.strip().upper()
    if letter not in ("O", "S"):
        raise OptionError(f"solver mode must be 'S' or 'O' (got '{mode}')")
    if letter == "O" and options.s_fallback and options.timeout is not None:
        return solve_o_then_s(task, pins, nogoods, options, on_event)
    prepared = prepare(task, letter, pins, nogoods, options, Clock(options.timeout), on_event)
    if isinstance(prepared, SolveOutcome):
        return prepared
    strategy = solve_o if letter == "O" else solve_s
    return finish(prepared, strategy(prepared))
