"""Object focus: a refined view planned first over the objects its abstract plan names.

A view after the first is offered its earlier views' plans (MODIFY's pins),
which name the objects the task is about, but the schemas no view has seen yet
(the kitchen's ``get_out``, ``put_in``, ``pour`` in view 2) are offered over
every object of the scene. Their grounding grows with the product of the
parameter domains: in the kitchen grown four times, view 2 of goal 3 grounds
346 000 rules for a plan that touches nine objects.

:func:`focused_tasks` gives the view's task restricted to the objects of its
*focus*, smallest first, and the planner solves those first: a plan of a
focused task is a plan of the view (its actions are the view's, over fewer
objects). The focus of depth d is

- the *core*: the objects of the goal and of MODIFY's pins;
- the objects at most d links away from the core, where two objects are linked
  when an initial fact names both (the water is linked to its pitcher, the
  glass to the table it stands on);
- the domain's constants and every object that is the only one of its declared
  type (the hand, the table, each device): no other object could replace it,
  so leaving it out can only lose plans. They are kept but never followed, not
  even from the core: the kitchen's hair dryer, ``distant`` from every object,
  would otherwise pull in the whole scene.

A focus is tried only where it leaves out at least half of the objects (below
that the grounding shrinks too little to pay for a second try); the planner
moves to the next depth, and finally to the whole view, when a focused task has
no plan within its budget of work.

Only STRIPS tasks are focused: a quantified condition (``forall``, ``exists``)
or a derived predicate ranges over every object, and would mean something
else over fewer.
"""

from __future__ import annotations

import dataclasses
from collections import Counter
from collections.abc import Callable, Iterator
from dataclasses import replace

from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.outcome import SolveOutcome
from vbp_asp.solver.progress import EventCallback
from vbp_asp.solver.solve import solve
from vbp_asp.task.model import Nogoods, Pins, Task

#: Depths of the focus tried before the whole view.
MAX_DEPTH = 2
#: Conflicts a focused task may take to its first plan before the next focus is
#: tried: as many as mode S spends before it turns to the goal agenda
#: (:data:`vbp_asp.solver.satisficing.AGENDA_AFTER`); the kitchen's views settle in fewer.
FOCUS_CONFLICTS = 2_000


def solve_view_task(task: Task, mode: str, pins: Pins, nogoods: Nogoods,
                    options: SolverOptions, remaining: Callable[[], float | None],
                    on_event: EventCallback | None = None, *,
                    focus: bool) -> tuple[SolveOutcome, int | None]:
    """``task`` solved in ``mode`` within ``remaining()`` seconds; with ``focus``
    (mode S) over its focused tasks first, smallest first, each within
    FOCUS_CONFLICTS. The outcome, and the objects of the focus its plan was
    found over (None: the whole task)."""
    for focused in focused_tasks(task, pins) if focus else ():
        left = remaining()
        if left is not None and left <= 0:
            break
        outcome = solve(focused, mode, pins=pins, nogoods=nogoods, on_event=on_event,
                        options=replace(options, timeout=left,
                                        s_first_conflicts=FOCUS_CONFLICTS))
        if outcome.status.has_plan:
            return outcome, len(focused.objects)
    return solve(task, mode, pins=pins, nogoods=nogoods, on_event=on_event,
                 options=replace(options, timeout=remaining())), None


def focused_tasks(task: Task, pins: Pins) -> Iterator[Task]:
    """``task`` over its focus of depth 1, 2, ... (module docstring): each strictly
    larger than the last and holding at most half of the task's objects."""
    if not task.is_strips:
        return
    core = _core(task, pins)
    if not core:
        return
    kept = _kept(task)
    links = _links(task)
    reached = core | kept
    frontier = core - kept
    last = 0
    for _ in range(MAX_DEPTH):
        frontier = {other for obj in frontier for other in links.get(obj, ())} - reached
        reached |= frontier
        objects = frozenset(reached)
        if 2 * len(objects) > len(task.objects):
            return
        if len(objects) > last:
            last = len(objects)
            yield restricted(task, objects)
        if not frontier:
            return


def restricted(task: Task, objects: frozenset[str]) -> Task:
    """``task`` with only ``objects`` (and the constants), and the initial facts
    and function values over them."""
    keep = objects | task.constants

    def inside(args: tuple[str, ...]) -> bool:
        return all(arg in keep for arg in args)

    return dataclasses.replace(
        task, objects={o: t for o, t in task.objects.items() if o in keep},
        init=frozenset(atom for atom in task.init if inside(atom.args)),
        function_values={atom: value for atom, value in task.function_values.items()
                         if inside(atom.args)})


def _core(task: Task, pins: Pins) -> set[str]:
    """The objects of the goal and of the pins."""
    core = {arg for literal in task.goal for arg in literal.atom.args}
    core.update(obj for groundings in pins.values() for grounding in groundings
                for _, obj in grounding)
    return core & set(task.objects)


def _kept(task: Task) -> set[str]:
    """The constants and the objects alone in one of their declared types."""
    counts = Counter(t for types in task.objects.values() for t in types)
    alone = {obj for obj, types in task.objects.items() if any(counts[t] == 1 for t in types)}
    return alone | (task.constants & set(task.objects))


def _links(task: Task) -> dict[str, set[str]]:
    """Object -> the objects an initial fact names together with it."""
    objects = set(task.objects)
    links: dict[str, set[str]] = {}
    for atom in task.init:
        named = [arg for arg in atom.args if arg in objects]
        for obj in named:
            links.setdefault(obj, set()).update(other for other in named if other != obj)
    return links
