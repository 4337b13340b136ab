"""The post-steps of every strategy, in one place: fewest objects, alternatives, validation.

Where the strategy's plan has minimal cost (``Verdict.minimal``), a plan that
a later view refines is replaced by the one of that cost that mentions the
fewest objects (``refined_later``; the state-space search of the prepared
ground task). With ``pin_alternatives`` the actions of the other plans within
the plan's cost are listed, from clingo (:func:`_alternatives`). Last, every plan is checked by the independent
simulator (:mod:`vbp_asp.task.validate`); a plan that fails the check is an
internal ``error``. The final outcome is built here, once, with the call's
statistics.
"""

from __future__ import annotations

from dataclasses import replace

from vbp_asp.search.fewest_objects import fewest_objects
from vbp_asp.solver.outcome import SolveOutcome, Status, Verdict
from vbp_asp.solver.prepare import Prepared
from vbp_asp.solver.progress import log
from vbp_asp.task.model import GroundAction, Nogoods, Task, escapes
from vbp_asp.task.validate import ValidationReport, validate_plan

#: Conflicts for all shots of one union of plans (:func:`_alternatives`): a
#: kitchen view's union takes ~0.05 s with it; six times as many made the
#: kitchen's median 70% slower for two cheaper variant goals.
UNION_CONFLICTS = 500


def finish(prepared: Prepared, verdict: Verdict) -> SolveOutcome:
    """The call's outcome from its strategy's verdict (see the module docstring)."""
    outcome, options = verdict.outcome, prepared.options
    plan, alternatives = outcome.plan, ()
    if verdict.minimal and outcome.status.has_plan and options.refined_later:
        assert outcome.cost is not None
        plan = _fewest_objects(prepared, outcome.cost, plan)
    if options.pin_alternatives and outcome.status.has_plan:
        assert outcome.cost is not None
        alternatives = _alternatives(prepared, outcome.cost, plan)
    return _checked(prepared.task, replace(outcome, plan=plan, alternatives=alternatives,
                                           stats=prepared.stats), prepared.compiled.nogoods)


def _fewest_objects(prepared: Prepared, cost: int,
                    plan: tuple[GroundAction, ...]) -> tuple[GroundAction, ...]:
    """The plan of cost ``cost`` (the minimum) that mentions the fewest objects
    (:func:`vbp_asp.search.fewest_objects.fewest_objects`)."""
    index = {action: i for i, action in enumerate(prepared.ground.actions)}
    steps = [index.get(step) for step in plan]
    if None in steps:
        return plan  # not a sequence of this session's candidates: nothing to compare
    chosen = fewest_objects(prepared.ground, prepared.problem, cost,
                            [i for i in steps if i is not None])
    if chosen is None:
        return plan
    return prepared.session.plan_model(chosen).plan


def _alternatives(prepared: Prepared, cost: int,
                  plan: tuple[GroundAction, ...]) -> tuple[GroundAction, ...]:
    """The actions of the other plans of cost <= ``cost`` that ``plan`` lacks.

    clingo's union of the plans within the bound
    (:meth:`vbp_asp.asp.session.HorizonSession.plan_union`) over the ∃-step
    encoding, one step beyond the smallest makespan that has such a plan (at
    most ``len(plan)``: a sequential plan is an ∃-step plan of that makespan):
    at the smallest makespan alone, two actions that must follow each other
    (toast, then crumble) hide a tie of the first one. Where the union is not
    complete within its budget, the part found is kept: every action in it is
    on a real plan within the bound.
    """
    session = prepared.session if prepared.mode == "S" else prepared.side_session("S")[0]
    union = session.plan_union(cost, len(plan), UNION_CONFLICTS, prepared.clock.deadline)
    log.info("union of the plans of cost <= %d: %d actions%s", cost, len(union.actions),
             "" if union.complete else " (budget reached)")
    return tuple(sorted(union.actions - set(plan), key=str))


def _rejection(report: ValidationReport, outcome: SolveOutcome, nogoods: Nogoods) -> str:
    """Why the plan is rejected, or "" if it is not."""
    if not report.valid:
        return report.message
    if report.cost != outcome.cost:
        return f"simulated cost {report.cost} differs from the solver's {outcome.cost}"
    if not escapes(outcome.plan, nogoods):
        return "it repeats an abstract plan a nogood forbids"
    return ""


def _checked(task: Task, outcome: SolveOutcome, nogoods: Nogoods) -> SolveOutcome:
    """Validate the outcome's plan with the simulator and against the nogoods; an
    invalid plan is a bug."""
    if not outcome.status.has_plan:
        return outcome
    why = _rejection(validate_plan(task, outcome.plan), outcome, nogoods)
    if why:
        log.error("internal error: solver plan rejected: %s", why)
        return SolveOutcome(Status.ERROR, reason=f"internal error: the solver's plan is "
                                                 f"invalid: {why}", stats=outcome.stats)
    return outcome
