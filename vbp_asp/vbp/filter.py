"""FILTER (SPEC §4, the paper's Algorithm 1): a task seen through a predicate set.

``filter_task(task, P)`` keeps only the literals whose predicate is in ``P`` --
in the initial state, the goal, and every action's preconditions and effects --
and returns the smaller task together with the map back to the original
(unified-planning's "compiler with a map back"):

- an action left without effects (plain or conditional) is removed whole
  (``removed_actions``);
- a parameter that occurred in a literal FILTER dropped and now occurs in no
  kept literal is obsolete and removed with its type and every equality on it.
  A parameter also occurs in a kept literal when it is a free variable of a
  kept precondition formula or occurs in a kept conditional effect (its
  atoms, equalities or formulas);
- costs stay. A parameter that occurs in the action's cost term (a static
  function such as ``(road-length ?a ?b)``) is *kept* even when no kept literal
  mentions it, so every ground instance of the filtered action costs what some
  instance of the original costs (in ``O`` mode the solver picks the cheapest,
  a lower bound). Such a parameter is *free*: the view's plan chose it only for
  its cost, so :meth:`FilterResult.binding` does not report it and MODIFY never
  pins it -- pinning an arbitrary choice would lock later views in;
- a parameter that occurs in no literal of the original action at all (only in
  its type, an equality or the cost) is kept too, so FILTER with every
  predicate is the identity and the last view's plan has the original's arity.
  It is free for the same reason.

ADL and derived predicates (every rule a relaxation):

- a formula (precondition ``conditions``, ``goal_conditions``, an effect's
  condition) that mentions a dropped predicate becomes
  :func:`~vbp_asp.task.formula.relax` of it -- every such literal true in
  negation normal form -- and is dropped when that is true; a formula that
  mentions none stays as written;
- a conditional effect loses its atoms of dropped predicates and is removed
  when none is left; its condition loses its literals of dropped predicates
  and its formulas are relaxed. If any part of the condition was dropped or
  relaxed, the effect becomes ``free``: in this view the solver chooses
  whether it takes place (a free effect stays free). Its ``forall``
  variables stay;
- a derived predicate is *visible* when it is kept and so is every predicate
  its rules mention, transitively through other derived predicates
  (:func:`vbp_asp.task.graph.derived_dependencies`). Visible rules stay unchanged; an invisible
  derived predicate loses its rules and its declaration, and its literals are
  those of a dropped predicate everywhere.

A STRIPS task (no formula, no conditional effect, no derived predicate) is
filtered by the first rules alone.

Kept parameters keep their original names and order, so a ground step of a
filtered schema binds parameters of the original schema (see ``binding``).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterable, Mapping
from typing import NamedTuple

from vbp_asp.task.formula import TRUE, Formula, free_variables, predicates, relax
from vbp_asp.task.graph import derived_dependencies
from vbp_asp.task.model import (
    Action,
    Atom,
    ConditionalEffect,
    GroundAction,
    Task,
    is_variable,
)


class FilterResult(NamedTuple):
    """The filtered task and the map back to the task it was filtered from.

    ``kept_parameters[s]``: the original parameter names schema ``s`` keeps, in
    order (the filtered schema's parameters); ``bound_parameters[s]``: those of
    them that occur in a kept literal, i.e. the ones a step really binds.
    Removed schemas have no entry in either mapping.
    """

    task: Task
    removed_actions: tuple[str, ...]
    kept_parameters: Mapping[str, tuple[str, ...]]
    bound_parameters: Mapping[str, tuple[str, ...]]

    def binding(self, step: GroundAction) -> frozenset[tuple[str, str]]:
        """The partial grounding of the original schema that ``step`` represents.

        ``step`` is a step of a plan for the filtered task; the result pairs each
        bound parameter with the step's object (free parameters are left out).
        ValueError if the step does not fit the filtered task (a bug upstream).
        """
        if step.name not in self.kept_parameters:
            raise ValueError(f"step {step} names no action of the filtered task")
        names = self.kept_parameters[step.name]
        if len(step.args) != len(names):
            raise ValueError(f"step {step}: the filtered schema '{step.name}' takes "
                             f"{len(names)} arguments, not {len(step.args)}")
        schema = self.task.action(step.name)
        for parameter, obj in zip(schema.parameters, step.args):
            if obj not in self.task.objects or not self.task.has_type(obj, parameter.types):
                raise ValueError(f"step {step}: '{obj}' is not an object of type "
                                 f"{' or '.join(parameter.types)} for {parameter.name}")
        return self.bind(step)

    def bind(self, step: GroundAction) -> frozenset[tuple[str, str]]:
        """:meth:`binding` of a step known to fit the filtered task, unchecked (the
        checks cost ~1 ms a step: too much for every ground action of a task)."""
        bound = self.bound_parameters[step.name]
        return frozenset((p, o) for p, o in zip(self.kept_parameters[step.name], step.args)
                         if p in bound)


def filter_task(task: Task, predicates: frozenset[str]) -> FilterResult:
    """FILTER(task, predicates): see the module docstring for the exact rules."""
    keep = frozenset(predicates)
    invisible = {p for p, needs in derived_dependencies(task).items()
                 if p not in keep or not needs <= keep}
    keep -= invisible
    actions: list[Action] = []
    removed: list[str] = []
    kept: dict[str, tuple[str, ...]] = {}
    bound: dict[str, tuple[str, ...]] = {}
    for action in task.actions:
        filtered = _filter_action(action, keep)
        if filtered is None:
            removed.append(action.name)
            continue
        actions.append(filtered)
        kept[action.name] = filtered.parameter_names
        in_literals = _occurring(filtered)
        bound[action.name] = tuple(p for p in filtered.parameter_names if p in in_literals)
    smaller = dataclasses.replace(
        task,
        predicates={n: p for n, p in task.predicates.items() if n in keep},
        actions=tuple(actions),
        init=frozenset(a for a in task.init if a.predicate in keep),
        goal=tuple(g for g in task.goal if g.atom.predicate in keep),
        goal_conditions=_relaxed(task.goal_conditions, keep),
        derived=tuple(rule for rule in task.derived if rule.head.predicate in keep),
    )
    return FilterResult(task=smaller, removed_actions=tuple(removed),
                        kept_parameters=kept, bound_parameters=bound)


def _filter_action(action: Action, keep: frozenset[str]) -> Action | None:
    """The action with only kept literals, or None when no effect is left."""
    adds = tuple(a for a in action.add_effects if a.predicate in keep)
    dels = tuple(a for a in action.del_effects if a.predicate in keep)
    effects = tuple(e for e in (_filter_effect(e, keep) for e in action.effects) if e)
    if not adds and not dels and not effects:
        return None
    pres = tuple(lit for lit in action.preconditions if lit.atom.predicate in keep)
    smaller = dataclasses.replace(action, preconditions=pres, add_effects=adds,
                                  del_effects=dels, effects=effects,
                                  conditions=_relaxed(action.conditions, keep))
    in_kept = _occurring(smaller)
    in_original = _occurring(action)
    in_cost = _variables(t.function for t in action.cost if t.function is not None)
    parameters = tuple(
        p for p in action.parameters
        if p.name in in_kept or p.name in in_cost or p.name not in in_original
    )
    names = {p.name for p in parameters}
    equalities = tuple(
        e for e in action.equalities
        if all(t in names for t in (e.left, e.right) if is_variable(t))
    )
    return dataclasses.replace(smaller, parameters=parameters, equalities=equalities)


def _filter_effect(effect: ConditionalEffect, keep: frozenset[str]) -> ConditionalEffect | None:
    """The conditional effect with only kept atoms (None when none is left), free
    when FILTER dropped or relaxed a part of its condition."""
    adds = tuple(a for a in effect.add_effects if a.predicate in keep)
    dels = tuple(a for a in effect.del_effects if a.predicate in keep)
    if not adds and not dels:
        return None
    literals = tuple(lit for lit in effect.literals if lit.atom.predicate in keep)
    formulas = _relaxed(effect.formulas, keep)
    weaker = len(literals) < len(effect.literals) or formulas != effect.formulas
    return effect._replace(literals=literals, formulas=formulas, add_effects=adds,
                           del_effects=dels, free=effect.free or weaker)


def _relaxed(formulas: tuple[Formula, ...], keep: frozenset[str]) -> tuple[Formula, ...]:
    """Each formula relaxed to the kept predicates (unchanged when it mentions only
    kept ones), the ones that became true left out."""
    keeps: Callable[[str], bool] = keep.__contains__
    relaxed = (f if predicates(f) <= keep else relax(f, keeps) for f in formulas)
    return tuple(f for f in relaxed if f != TRUE)


def _occurring(action: Action) -> frozenset[str]:
    """The variables of ``action``'s literals, of its formulas (free ones) and of its
    conditional effects (atoms, equalities, formulas)."""
    found = set(_variables(action.atoms()))
    found.update(*(free_variables(f) for f in action.conditions))
    for effect in action.effects:
        found.update(_variables(effect.atoms()))
        found.update(t for e in effect.equalities for t in (e.left, e.right) if is_variable(t))
        found.update(*(free_variables(f) for f in effect.formulas))
    return frozenset(found)


def _variables(atoms: Iterable[Atom]) -> frozenset[str]:
    return frozenset(t for atom in atoms for t in atom.args if is_variable(t))
