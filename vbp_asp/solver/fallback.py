"""Mode O under a time limit, with mode S as the fallback (:func:`solve_o_then_s`).

Which engine runs first: mode O (:mod:`vbp_asp.solver.optimal`), with three
quarters of the time to find a plan. Mode S (:mod:`vbp_asp.solver.satisficing`)
takes over only when O ends without a plan because its time ran out and more
than :data:`DEADLINE_SLACK` seconds are left: S gets the rest, on the same
compiled task (a Control of its own, the analysis not repeated), so that a view
whose proof is too hard still gets a plan; the outcome then says that
optimality was not proven. O stopped by the horizon cap is final: S would stop
there too. Where O has a plan and no later view needs the time (the last view,
a single view), its proof goes on to the limit: the state-space search proves
IPC rovers-12, elevators-13 and logistics-11 at 18-24 s of 30.

Not S first: that costs every O view an extra grounding and search (0.1-0.3 s
on the kitchen views), also where O finishes at once.
"""

from __future__ import annotations

from dataclasses import replace

from vbp_asp.asp.compiler import CompiledTask
from vbp_asp.solver.finish import finish
from vbp_asp.solver.optimal import solve_o
from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.outcome import SolveOutcome, Status, Stop
from vbp_asp.solver.prepare import prepare, prepare_again
from vbp_asp.solver.progress import Clock, EventCallback
from vbp_asp.solver.satisficing import solve_s
from vbp_asp.task.model import Nogoods, Pins, Task

#: Mode O's share of the time limit.
O_SHARE = 0.75
#: Seconds before the deadline at which a run counts as stopped by time: too
#: little for mode S to start.
DEADLINE_SLACK = 0.25


def solve_o_then_s(task: Task, pins: Pins | None, nogoods: Nogoods, options: SolverOptions,
                   on_event: EventCallback | None) -> SolveOutcome:
    """Mode O, then (see the module docstring) mode S; ``options.timeout`` is set."""
    clock = Clock(options.timeout)
    share = O_SHARE * (clock.remaining() or 0.0)
    # A later view needs the rest of the time; else a first plan within the share,
    # its proof to the limit.
    o_options, o_clock = (options, Clock(share)) if options.refined_later else (
        replace(options, o_first_plan_seconds=share), clock)
    outcome, compiled = _mode_o(task, pins, nogoods, o_options, o_clock, on_event)
    if compiled is None or outcome.status is not Status.TIMEOUT \
            or (clock.remaining() or 0.0) <= DEADLINE_SLACK \
            or outcome.stopped is Stop.HORIZON_CAP:
        return outcome
    second = prepare_again(task, compiled, "S", options, Clock(clock.remaining()), on_event)
    fallback = finish(second, solve_s(second))
    if not fallback.status.has_plan:
        return outcome
    return replace(fallback, proof=(f"mode O found no plan in time ({outcome.reason}); "
                                    f"plan from mode S, optimality not proven"),
                   stats=outcome.stats, stopped=outcome.stopped)


def _mode_o(task: Task, pins: Pins | None, nogoods: Nogoods, options: SolverOptions,
            clock: Clock, on_event: EventCallback | None) -> tuple[SolveOutcome, CompiledTask | None]:
    """Mode O's outcome, and the compiled task if it got that far (mode O's
    Controls are released on return)."""
    prepared = prepare(task, "O", pins, nogoods, options, clock, on_event)
    if isinstance(prepared, SolveOutcome):
        return prepared, None
    return finish(prepared, solve_o(prepared)), prepared.compiled
