"""Writing a task's problem back as standalone PDDL (``catalog --export``).

The output re-parses, with the same domain file, to the same objects, initial
state, function values, goal and metric, so any other planner can run exactly
the goal vbp-asp ran (its literals and its ``goal_conditions``, the formulas
written with :func:`~vbp_asp.task.formula.to_pddl`). Objects that are domain
constants must not be declared again (Fast Downward rejects duplicates): pass
the domain's ``constants`` when known; without them, the names used as
constants in the action schemas (formulas and conditional effects included)
and the derived rules are left out (a constant that none mentions would then
be repeated).
"""

from __future__ import annotations

import textwrap
from collections.abc import Collection, Iterable

from vbp_asp.task.formula import Formula, terms, to_pddl
from vbp_asp.task.model import ROOT_TYPE, Literal, Task, is_variable


def schema_constants(task: Task) -> frozenset[str]:
    """Object names that the action schemas (their formulas and conditional effects
    too) and the derived rules mention (they are domain constants)."""
    names: set[str] = set()
    for action in task.actions:
        for atom in action.atoms():
            names.update(atom.args)
        for eq in action.equalities:
            names.update((eq.left, eq.right))
        for term in action.cost:
            if term.function is not None:
                names.update(term.function.args)
        for formula in action.conditions:
            names.update(terms(formula))
        for effect in action.effects:
            for atom in effect.atoms():
                names.update(atom.args)
            for eq in effect.equalities:
                names.update((eq.left, eq.right))
            for formula in effect.formulas:
                names.update(terms(formula))
    for rule in task.derived:
        names.update(rule.head.args)
        names.update(terms(rule.body))
    return frozenset(n for n in names if not is_variable(n))


def _type_suffix(types: tuple[str, ...]) -> str:
    if types == (ROOT_TYPE,):
        return ""
    if len(types) == 1:
        return f" - {types[0]}"
    return " - (either " + " ".join(types) + ")"


def _objects(task: Task, skip: Collection[str]) -> Iterable[str]:
    groups: dict[tuple[str, ...], list[str]] = {}
    for name, types in task.objects.items():
        if name not in skip:
            groups.setdefault(types, []).append(name)
    for types, names in groups.items():
        lines = textwrap.wrap(" ".join(names), width=72, break_on_hyphens=False,
                              break_long_words=False)
        lines[-1] += _type_suffix(types)
        yield from ("    " + line for line in lines)


def problem_to_pddl(task: Task, goal: tuple[Literal, ...] | None = None,
                    constants: Collection[str] | None = None,
                    goal_conditions: tuple[Formula, ...] | None = None) -> str:
    """The problem of ``task`` as PDDL text, with ``goal`` instead of ``task.goal`` if given.

    The goal conditions written are ``goal_conditions`` if given, else those of the
    task when its goal is written, else none (a ``goal`` replaces the whole goal).
    """
    if goal_conditions is None:
        goal_conditions = task.goal_conditions if goal is None else ()
    goal = task.goal if goal is None else goal
    skip = (task.constants or schema_constants(task)) if constants is None else constants
    lines = [f"(define (problem {task.problem_name})", f"  (:domain {task.domain_name})"]
    objects = list(_objects(task, skip))
    if objects:
        lines += ["  (:objects", *objects, "  )"]
    lines.append("  (:init")
    lines += [f"    {atom}" for atom in sorted(task.init)]
    lines += [f"    (= {atom} {value})" for atom, value in sorted(task.function_values.items())]
    if task.metric and "total-cost" in task.functions:
        lines.append("    (= (total-cost) 0)")
    lines.append("  )")
    lines.append("  (:goal (and")
    lines += [f"    {literal}" for literal in goal]
    lines += [f"    {to_pddl(formula)}" for formula in goal_conditions]
    lines.append("  ))")
    if task.metric:
        lines.append("  (:metric minimize (total-cost))")
    lines.append(")")
    return "\n".join(lines) + "\n"
