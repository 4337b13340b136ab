"""Plans as text: the IPC plan format, written and read.

Written form (what ``vbp-asp plan`` prints and ``--plan-file`` stores)::

    (put_in mint_tea_bag water_pitcher robot_hand)
    (close fridge)
    ; cost = 2 (unit cost)

Read form: the same, or Fast Downward's ``sas_plan`` (which ends in
``; cost = 2 (unit cost)`` too) or VAL-style step numbers (``0: (close fridge)``).
Everything after ``;`` on a line is a comment, blank lines are skipped, names
are case-insensitive and returned in lower case. Reading checks only the
syntax; whether the steps name real actions and objects is the validator's job
(:mod:`vbp_asp.task.validate`).
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from vbp_asp.errors import PddlSyntaxError, SourcePos
from vbp_asp.task.model import GroundAction

_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_\-]*")
_STEP_NUMBER = re.compile(r"\d+(\.\d+)?\s*:\s*")


def format_plan(plan: Sequence[GroundAction], cost: int, unit_cost: bool) -> str:
    """The plan in IPC format, one step per line, then the cost comment line."""
    kind = "unit cost" if unit_cost else "general cost"
    lines = [str(step) for step in plan]
    lines.append(f"; cost = {cost} ({kind})")
    return "\n".join(lines) + "\n"


def parse_plan(text: str, path: str) -> tuple[GroundAction, ...]:
    """The steps of a plan text; ``path`` only names the file in error positions.

    Raises :class:`PddlSyntaxError` at the first malformed line, positioned at
    the offending character (1-based line and column).
    """
    return tuple(step for step, _ in parse_plan_positions(text, path))


def parse_plan_positions(text: str, path: str) -> tuple[tuple[GroundAction, SourcePos], ...]:
    """Like :func:`parse_plan`, each step with the position of its ``(``.

    The validator's verdict names a step by index; this maps it back to the
    line and column of the plan file, so ``vbp-asp validate`` can point there.
    """
    steps: list[tuple[GroundAction, SourcePos]] = []
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.split(";", 1)[0]
        if line.strip():
            start = SourcePos(path, number, 1)
            steps.append((_parse_step(line, start), SourcePos(path, number, line.index("(") + 1)))
    return tuple(steps)


def _parse_step(line: str, start: SourcePos) -> GroundAction:
    """One ``(name arg ...)`` on one line (an optional ``N:`` prefix allowed)."""

    def error(col: int, message: str) -> PddlSyntaxError:
        return PddlSyntaxError(message, SourcePos(start.path, start.line, col + 1))

    i = len(line) - len(line.lstrip())
    number = _STEP_NUMBER.match(line, i)
    if number:
        i = number.end()
    if i >= len(line) or line[i] != "(":
        raise error(i, f"expected '(' to start a plan step, got {_show(line, i)}")
    i += 1
    words: list[str] = []
    while True:
        while i < len(line) and line[i].isspace():
            i += 1
        if i >= len(line):
            raise error(i, "missing ')' at the end of the plan step")
        if line[i] == ")":
            break
        match = _NAME.match(line, i)
        if match is None:
            raise error(i, f"expected a name or ')', got {_show(line, i)}")
        words.append(match.group().lower())
        i = match.end()
        if i < len(line) and not (line[i].isspace() or line[i] == ")"):
            raise error(i, f"unexpected character {line[i]!r} in a name")
    if not words:
        raise error(i, "empty plan step '()'")
    rest = i + 1
    while rest < len(line) and line[rest].isspace():
        rest += 1
    if rest < len(line):
        raise error(rest, f"unexpected {_show(line, rest)} after the plan step (one step per line)")
    return GroundAction(words[0], tuple(words[1:]))


def _show(line: str, i: int) -> str:
    """The token at ``i`` quoted for an error message, or 'end of line'."""
    if i >= len(line):
        return "end of line"
    token = line[i:].split()[0] if not line[i].isspace() else line[i]
    return repr(token[:20])
