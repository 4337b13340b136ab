"""clingo's answer back to a plan: the other end of the clingo pipeline.

``vbp-asp compile`` writes a program, plain clingo solves it, and
:func:`plan_of_answer` reads clingo's text output: the last model (clingo
prints each better one; the last is the best), its ``occurs(act("name",
"arg", ...), t)`` atoms ordered by step ``t`` and, inside a parallel step of
mode S, by the ``aid(act(...), n)`` the program shows; where it shows
``picked(act(...), act(...), t)``, the second action (a member of the first's
group of interchangeable actions) takes the first's place at step ``t``::

    vbp-asp compile D P --mode S -o view.lp
    python -m clingo view.lp | vbp-asp decode D P - > view.plan
    vbp-asp validate D P view.plan

Every step must be an action of the task (a known schema with its arity, objects
of the right types); otherwise, or when the output holds no model, the error
points at the line of clingo's output it is about.
"""

from __future__ import annotations

import re

from vbp_asp.errors import InputFileError, SourcePos
from vbp_asp.task.model import GroundAction, Task

_ATOM = re.compile(r'(occurs|aid)\(act\(((?:"[^"]*",?)+)\),(-?\d+)\)')
_PICKED = re.compile(r'picked\(act\(((?:"[^"]*",?)+)\),act\(((?:"[^"]*",?)+)\),(-?\d+)\)')


def _action(arguments: str) -> GroundAction:
    name, *args = re.findall(r'"([^"]*)"', arguments)
    return GroundAction(name, tuple(args))


def plan_of_answer(text: str, task: Task, path: str = "<answer>") -> tuple[GroundAction, ...]:
    """The plan in clingo's output ``text`` (see the module docstring)."""
    lines = text.splitlines()
    answers = [i for i, line in enumerate(lines) if line.startswith("Answer:")]
    if not answers or answers[-1] + 1 >= len(lines):
        verdict = next((line.strip() for line in lines
                        if line.strip() in ("UNSATISFIABLE", "UNKNOWN")), "")
        raise InputFileError("clingo's output holds no model" +
                            (f" ({verdict}: the program has no plan)" if verdict else
                             " (expected a line 'Answer: N' and the model after it)"),
                            SourcePos(path, 1, 1))
    number = answers[-1] + 2  # the model's line, 1-based
    occurs: list[tuple[int, GroundAction]] = []  # an action may occur at several steps
    order: dict[GroundAction, int] = {}
    model = lines[number - 1]
    picked = {(_action(rep), int(t)): _action(member)
              for rep, member, t in _PICKED.findall(model)}
    for match in _ATOM.finditer(model):
        kind, arguments, value = match.groups()
        action = _action(arguments)
        if kind == "occurs":
            occurs.append((int(value), action))
        else:
            order[action] = int(value)
    if not occurs and lines[number - 1].strip():
        raise InputFileError("the model shows no occurs(act(...),T) atom: is this the output "
                            "of a program from 'vbp-asp compile'?", SourcePos(path, number, 1))
    occurs.sort(key=lambda o: (o[0], order.get(o[1], 0), str(o[1])))
    plan = tuple(picked.get((action, t), action) for t, action in occurs)
    for action in plan:
        why = _unfit(task, action)
        if why:
            column = lines[number - 1].find(f'act("{action.name}"') + 1
            raise InputFileError(f"step {action}: {why}", SourcePos(path, number, max(column, 1)))
    return plan


def _unfit(task: Task, action: GroundAction) -> str:
    """Why ``action`` is not an action of ``task`` ("" if it is)."""
    schemas = {a.name: a for a in task.actions}
    schema = schemas.get(action.name)
    if schema is None:
        return f"no action schema '{action.name}' in the domain"
    if len(schema.parameters) != len(action.args):
        return (f"'{action.name}' takes {len(schema.parameters)} arguments, not "
                f"{len(action.args)} (a program of an earlier view: its steps lack "
                "the parameters that view's FILTER dropped)")
    for parameter, obj in zip(schema.parameters, action.args):
        if obj not in task.objects or not task.has_type(obj, parameter.types):
            return f"'{obj}' is not an object of type {' or '.join(parameter.types)}"
    return ""
