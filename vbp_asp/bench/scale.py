"""Growing a scene for the scaling benchmark: k copies of its movable things.

``grow_scene(task, k, types)`` copies every object of the given types (in the
kitchen: foods, tea bags and containers: more cups, glasses, liquids, a second
tray) ``k - 1`` times with the suffixes ``_2``, ``_3``, ... and copies each
initial fact and function value that mentions such an object, renaming all
copied objects in it at once. So ``(inside water water_pitcher)`` gives
``(inside water_2 water_pitcher_2)``, ``(inside glass table)`` gives
``(inside glass_2 table)``. Objects of other types (devices, the hand, the
table) and domain constants stay single; the goal stays as it is, so the planner
must cope with the extra objects without needing them.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable

from vbp_asp.errors import OptionError
from vbp_asp.pddl.writer import schema_constants
from vbp_asp.task.model import Atom, Task


def copied_objects(task: Task, types: Iterable[str]) -> tuple[str, ...]:
    """The objects ``grow_scene`` copies: those of one of ``types`` that are not constants.

    Raises OptionError for a type the task does not declare.
    """
    wanted = tuple(types)
    known = set(task.types) | {t for ts in task.objects.values() for t in ts}
    unknown = [t for t in wanted if t not in known]
    if unknown:
        raise OptionError(f"--scale-types: unknown type(s) {', '.join(unknown)} "
                          f"(the task has: {', '.join(sorted(known))})")
    constants = schema_constants(task)
    return tuple(o for o in sorted(task.objects)
                 if o not in constants and task.has_type(o, wanted))


def grow_scene(task: Task, copies: int, types: Iterable[str]) -> Task:
    """``task`` with ``copies - 1`` extra copies of each object of ``types`` (see module doc)."""
    if copies < 1:
        raise OptionError(f"the number of scene copies must be >= 1 (got {copies})")
    order = copied_objects(task, types)
    movable = frozenset(order)
    if copies == 1 or not movable:
        return task
    objects = dict(task.objects)
    init = set(task.init)
    values = dict(task.function_values)
    for index in range(2, copies + 1):
        rename = {name: f"{name}_{index}" for name in order}
        for name, new in rename.items():
            if new in objects:
                raise OptionError(f"cannot copy '{name}': an object '{new}' already exists")
            objects[new] = task.objects[name]
        init.update(_renamed(atom, rename) for atom in task.init if _mentions(atom, movable))
        for atom, value in task.function_values.items():
            if _mentions(atom, movable):
                values[_renamed(atom, rename)] = value
    return dataclasses.replace(task, objects=objects, init=frozenset(init),
                               function_values=values,
                               problem_name=f"{task.problem_name}-x{copies}")


def _mentions(atom: Atom, names: frozenset[str]) -> bool:
    return any(arg in names for arg in atom.args)


def _renamed(atom: Atom, rename: dict[str, str]) -> Atom:
    return Atom(atom.predicate, tuple(rename.get(arg, arg) for arg in atom.args))
