"""The verdict on one fuzz case: what its runs did, judged against the SPEC §9 contract.

:func:`classify` takes the :class:`Run` of each command of a :class:`Case`
and the files left in the case directory, and gives an :class:`Outcome` of
one of these kinds:

* ``plan`` -- exit 0, the plan file equals stdout and ``vbp-asp validate``
  accepts the plan on the same (mutated) files;
* ``status`` -- exit 10, 11 or 20 with a ``status:`` line and nothing written;
* ``error`` -- exit 30 or 31, nothing on stdout, nothing written, and besides
  positioned warnings exactly one line ``path:line:col: error: ...`` (or a
  documented option error such as ``error: --only names unknown goal ids``);
* ``rejected`` -- ``validate`` exit 1 (plan invalid) with one positioned line;
* ``ok`` -- exit 0 of a command that plans nothing (``catalog --export``,
  ``validate``).

Anything else is a ``failure``: a traceback, exit 40, an exception escaping
``main``, an unpositioned message about a file, a plan that does not validate,
a half-written or stray output file. (A hang is judged by the runner's
watchdog, :mod:`vbp_asp.fuzz.run`.)
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from vbp_asp.fuzz.cases import Case

POSITIONED_ERROR = re.compile(r"^.+:\d+:\d+: error: \S")
POSITIONED_WARNING = re.compile(r"^.+:\d+:\d+: warning: \S")
#: Errors about options rather than a file: documented without a position.
OPTION_ERRORS = (re.compile(r"^error: --only names unknown goal ids: "),
                 re.compile(r"^error: modes '\w+' has \d+ letters but there are \d+ views$"))
STATUS_CODES = {10: "unsolvable", 11: "failed", 20: "timeout"}


@dataclass(frozen=True)
class Run:
    """What one ``main(argv)`` call did: exit code (None if it raised), output, time."""

    code: int | None
    stdout: str
    stderr: str
    escaped: str = ""
    seconds: float = 0.0


@dataclass
class Outcome:
    """The verdict on one case: ``kind`` is plan, status, error, rejected, ok or failure."""

    case: Case
    kind: str
    detail: str = ""
    seconds: float = 0.0


def _error_lines(stderr: str) -> list[str]:
    return [line for line in stderr.splitlines()
            if line.strip() and not POSITIONED_WARNING.match(line)]


def classify(case: Case, runs: Sequence[Run], case_dir: Path) -> Outcome:
    """The outcome of ``case`` from its runs and the files left in ``case_dir``."""
    first = runs[0]
    seconds = sum(r.seconds for r in runs)

    def fail(why: str) -> Outcome:
        return Outcome(case, "failure", f"{why}\n--- stderr ---\n{first.stderr[-3000:]}"
                                        f"{first.escaped}", seconds)

    if first.escaped:
        return fail("exception escaped main")
    if "Traceback" in first.stderr or "internal error" in first.stderr:
        return fail(f"traceback or internal error (exit {first.code})")
    expected = {rel.split("/")[0] for rel, _ in case.files} | set(case.may_write)
    stray = sorted(p.name for p in case_dir.iterdir() if p.name not in expected)
    temp = sorted(str(p) for p in case_dir.rglob(".*.tmp"))
    if stray or temp:
        return fail(f"stray or half-written files: {stray + temp}")
    plan_path = Path(case.plan_file.replace("{dir}", str(case_dir))) if case.plan_file else None
    if first.code == 0:
        if case.argv[0] != "plan":
            return Outcome(case, "ok", seconds=seconds)
        assert plan_path is not None
        if not plan_path.is_file() or plan_path.read_text() != first.stdout:
            return fail("exit 0 but the plan file is missing or differs from stdout")
        if len(runs) < 2 or runs[1].code != 0:
            why = runs[1].stderr.strip() if len(runs) > 1 else "not run"
            return fail(f"plan does not validate on the same files: {why}")
        return Outcome(case, "plan", seconds=seconds)
    written = [w for w in case.may_write if (case_dir / w).exists()]
    if written:
        return fail(f"exit {first.code} but {written} was written")
    if first.code in STATUS_CODES:
        lines = first.stderr.strip().splitlines()
        if case.argv[0] == "plan" and not (lines and lines[-1].startswith("status: ")):
            return fail(f"exit {first.code} without a 'status:' line")
        return Outcome(case, "status", STATUS_CODES[first.code], seconds)
    if first.code in (30, 31) or (first.code == 1 and case.argv[0] == "validate"):
        lines = _error_lines(first.stderr)
        if first.stdout:
            return fail(f"exit {first.code} with output on stdout")
        if len(lines) != 1:
            return fail(f"exit {first.code} with {len(lines)} message lines, not one")
        if not (POSITIONED_ERROR.match(lines[0]) or any(p.match(lines[0]) for p in OPTION_ERRORS)):
            return fail(f"exit {first.code} with a message without position: {lines[0]}")
        kind = "rejected" if first.code == 1 else "error"
        return Outcome(case, kind, lines[0].split(": error: ", 1)[-1][:60], seconds)
    return fail(f"unexpected exit code {first.code}")
