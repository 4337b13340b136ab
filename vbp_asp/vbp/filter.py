"""FILTER (SPEC §4, the paper's Algorithm 1): a task seen through a predicate set.

``filter_task(task, P)`` keeps only the literals whose predicate is in ``P`` --
in the initial state, the goal, and every action's preconditions and effects --
and returns the smaller task together with the map back to the original
(unified-planning's "compiler with a map back"):

- an action left without effects is removed whole (``removed_actions``);
- a parameter that occurred in a literal FILTER dropped and now occurs in no
  kept literal is obsolete and removed with its type and every equality on it;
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

Kept parameters keep their original names and order, so a ground step of a
filtered schema binds parameters of the original schema (see ``binding``).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from vbp_asp.task.model import Action, Atom, GroundAction, Task, is_variable


@dataclass(frozen=True)
class FilterResult:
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
        in_literals = _variables(filtered.atoms())
        bound[action.name] = tuple(p for p in filtered.parameter_names if p in in_literals)
    smaller = dataclasses.replace(
        task,
        predicates={n: p for n, p in task.predicates.items() if n in keep},
        actions=tuple(actions),
        init=frozenset(a for a in task.init if a.predicate in keep),
        goal=tuple(g for g in task.goal if g.atom.predicate in keep),
    )
    return FilterResult(task=smaller, removed_actions=tuple(removed),
                        kept_parameters=kept, bound_parameters=bound)


def _filter_action(action: Action, keep: frozenset[str]) -> Action | None:
    """The action with only kept literals, or None when no effect is left."""
    adds = tuple(a for a in action.add_effects if a.predicate in keep)
    dels = tuple(a for a in action.del_effects if a.predicate in keep)
    if not adds and not dels:
        return None
    pres = tuple(lit for lit in action.preconditions if lit.atom.predicate in keep)
    in_kept = _variables((*(lit.atom for lit in pres), *adds, *dels))
    in_original = _variables(action.atoms())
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
    return dataclasses.replace(action, parameters=parameters, preconditions=pres,
                               equalities=equalities, add_effects=adds, del_effects=dels)


def _variables(atoms: Iterable[Atom]) -> frozenset[str]:
    return frozenset(t for atom in atoms for t in atom.args if is_variable(t))
