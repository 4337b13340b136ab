"""The options of one solver call, each default written once (:data:`DEFAULTS`).

The planner (:class:`vbp_asp.vbp.planner.PlanOptions` holds a
:class:`SolverOptions`), :func:`vbp_asp.plan` and the command line take their
defaults from here. The module imports nothing but the standard library, so
the command line can read the defaults without loading clingo.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class SolverOptions:
    """Options of one :func:`vbp_asp.solver.solve.solve` call.

    - ``timeout``: seconds this call may take, measured from the call (None: no
      limit). Solving is interrupted on time; grounding one horizon is not.
    - ``max_horizon``: the largest horizon (number of steps) tried.
    - ``seed``: clasp's random seed (runs are deterministic with one thread).
    - ``threads``: clasp's ``--parallel-mode``.
    - ``clingo_args``: passed to ``clingo.Control`` after the driver's own
      arguments, so they override them (e.g. ``("--configuration=handy",)``).
    - ``s_improve_conflicts``: at most this many clasp conflicts mode S spends
      minimizing cost after its first plan (it spends about the conflicts that
      first plan took, at least 500; 0: no improvement at all). Work, not
      seconds: the same plan on a slow or a loaded machine.
    - ``s_first_conflicts``: mode S gives up when its first plan would take more
      than this many clasp conflicts (0: no limit): a ``timeout`` stopped by
      ``Stop.WORK_BUDGET``. The planner's object focus sets it
      (:mod:`vbp_asp.vbp.focus`): a focused task without a quick plan makes way
      for the whole view.
    - ``o_slice_conflicts``: clasp conflicts of mode O's first shots (doubling
      while shots run out); when no plan has appeared within them, mode O asks the
      fast mode-S encoding for a first plan (an upper bound that prunes the rest of
      the search and is returned if the proof does not finish). Work, not seconds.
    - ``o_proof_budget``: seconds mode O may spend after it has a plan to prove
      that plan optimal (None: until ``timeout``); when it runs out the best
      plan is returned as ``solved`` with the bound actually proven.
    - ``o_first_plan_seconds``: mode O ends without a plan once this many seconds
      of the call have passed and no engine has found one (None: ``timeout``
      alone); with a plan it goes on to ``timeout``. The fallback to mode S sets
      it for a view no later view refines (:mod:`vbp_asp.solver.fallback`).
    - ``zero_cost_slack``: with zero-cost actions (no step bound follows from the
      costs) mode O stops after this many consecutive horizons without a
      cheaper plan, unless the LM-cut bound proves the plan optimal first.
    - ``state_limit``: most states the exhaustive state-space search of mode O
      (:mod:`vbp_asp.search.prover`) may generate, about 300 bytes each (0.9 GB
      at the default), in a child process (0: no state-space search at all, in
      mode S neither). At ~100 000 states a second here, the default is what
      the search can use in a 30 s run: IPC rovers-12, elevators-13 and
      logistics-11 are proven at 2.0-2.6 million.
    - ``pin_alternatives``: also report the actions of the other plans within
      the cost found (``SolveOutcome.alternatives``: clingo's union of plans,
      :func:`vbp_asp.solver.finish._alternatives`); the planner sets it where
      MODIFY pins unions.
    - ``refined_later``: a later view refines the plan (MODIFY pins its steps):
      where the cost found is minimal, return the plan of that cost that mentions
      the fewest objects (:mod:`vbp_asp.search.fewest_objects`).
    - ``goal_analysis``: first try the unsolvability proofs on the goal
      (:func:`vbp_asp.task.proofs.analyse_goal`: contradictory and static goals,
      goals an invariant makes mutually exclusive, the delete relaxation); on a
      task without pins they include the solver's own static-goal and
      relaxed-reachability checks, which are then skipped. The planner sets it
      on view 1, a relaxation of the task.
    - ``s_fallback``: mode O under a ``timeout`` is the strategy of
      :mod:`vbp_asp.solver.fallback`: O gets three quarters of the time and, if
      it runs out of time without a plan, mode S the rest (the planner sets it).
    """

    timeout: float | None = None
    max_horizon: int = 200
    seed: int = 0
    threads: int = 1
    clingo_args: tuple[str, ...] = ()
    s_improve_conflicts: int = 20_000
    s_first_conflicts: int = 0
    o_slice_conflicts: int = 2_500
    o_proof_budget: float | None = None
    o_first_plan_seconds: float | None = None
    zero_cost_slack: int = 10
    state_limit: int = 3_000_000
    pin_alternatives: bool = False
    refined_later: bool = False
    goal_analysis: bool = False
    s_fallback: bool = False


#: The defaults, for callers that spell options out one by one (the API, the CLI).
DEFAULTS = SolverOptions()
