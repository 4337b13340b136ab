"""Running one configuration on one instance: vbp-asp or Fast Downward, as a process.

Both planners are timed the same way (:func:`vbp_asp.bench.proc.run_timed`,
whole-process wall time) and judged by the same rule: an answer counts only if
it came within the limit; otherwise the run is a ``timeout`` (``nan``). Each
plan is checked again here with the package's validator on the full task, and
its cost is taken from that check (Fast Downward's own ``Plan cost`` is
cross-checked).

Fast Downward comes from the PyPI package ``up-fast-downward``; it is located
with :func:`importlib.util.find_spec` and its bundled ``fast-downward.py`` is
run directly (importing the package would pull in unified-planning). Its exit
codes: 0 plan found; 10/11 proven unsolvable; 12 search ended without a plan
but incomplete (no proof); 22/23/24 out of memory/time.
"""

from __future__ import annotations

import importlib.util
import json
import re
import sys
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from vbp_asp.bench.model import (
    Instance,
    RunRecord,
    is_fd,
    modes_of,
    uses_views,
    variant_args,
)
from vbp_asp.bench.proc import run_timed, tail
from vbp_asp.errors import VbpError
from vbp_asp.pddl.planfile import parse_plan
from vbp_asp.task.model import Task
from vbp_asp.task.validate import validate_plan

#: Seconds past the limit before a process is killed (lets it report its own timeout).
GRACE_SECONDS = 1.0

FD_SEARCH = {
    "lama-first": ("--alias", "lama-first"),
    "seq-opt-lmcut": ("--search", "astar(lmcut())"),
    "seq-opt-blind": ("--search", "astar(blind())"),
}
_FD_COST = re.compile(r"Plan cost: (\d+)")
_FD_STATUS = {0: "solved", 10: "unsolvable", 11: "unsolvable", 12: "failed",
              22: "error", 23: "timeout", 24: "timeout", 34: "unsupported"}

#: Gives the full task of an instance (cached by the caller) for validation.
TaskLoader = Callable[[Instance], Task]


@dataclass(frozen=True)
class RunSettings:
    """How every run is made: time limit, extra ``vbp-asp plan`` options, FD driver."""

    limit: float
    plan_args: tuple[str, ...] = ()
    fd_driver: str | None = None


def find_fd_driver() -> str | None:
    """Path of ``fast-downward.py`` inside the installed up-fast-downward, or None."""
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        return None
    for location in spec.submodule_search_locations:
        for candidate in sorted(Path(location).rglob("fast-downward.py")):
            return str(candidate)
    return None


def fd_version(driver: str) -> str:
    """Fast Downward's own version line (``Fast Downward 23.06``...), or ''."""
    proc = run_timed([sys.executable, driver, "--version"], kill_after=30.0)
    lines = [line for line in proc.stdout.splitlines() if line.strip()]
    return lines[0].strip() if lines else ""


def run_config(instance: Instance, config: str, repetition: int, settings: RunSettings,
               load: TaskLoader) -> RunRecord:
    """One timed run of ``config`` on ``instance``."""
    if is_fd(config):
        if settings.fd_driver is None:
            raise ValueError("Fast Downward is not available")
        fields = _run_fd(instance, config, settings, load)
    else:
        fields = _run_vbp(instance, config, settings, load)
    if fields["status"] != "timeout" and fields["wall_seconds"] > settings.limit:
        fields["note"] = f"answered '{fields['status']}' after the limit; " + fields["note"]
        fields.update(status="timeout", cost=None, plan_length=None)
    return RunRecord(suite=instance.suite, instance=instance.key, group=instance.group,
                     scale=instance.scale, objects=instance.objects, expect=instance.expect,
                     reference_opt=instance.reference_opt, config=config,
                     repetition=repetition, **fields)


def _check(instance: Instance, load: TaskLoader, plan_text: str) -> tuple[bool, int, int, str]:
    """Validate a plan text on the full task: (valid, cost, length, message)."""
    try:
        plan = parse_plan(plan_text, "plan")
        report = validate_plan(load(instance), plan)
    except VbpError as exc:
        return False, 0, 0, exc.render()
    return report.valid, report.cost, len(plan), report.message


def _run_fd(instance: Instance, config: str, settings: RunSettings,
            load: TaskLoader) -> dict[str, Any]:
    assert settings.fd_driver is not None
    domain, problem = str(Path(instance.domain).resolve()), str(Path(instance.problem).resolve())
    if config == "lama-first":
        command = [sys.executable, settings.fd_driver, *FD_SEARCH[config], domain, problem]
    else:
        command = [sys.executable, settings.fd_driver, domain, problem, *FD_SEARCH[config]]
    with tempfile.TemporaryDirectory(prefix="vbp-bench-fd-") as work:
        proc = run_timed(command, settings.limit + GRACE_SECONDS, cwd=work)
        plan_file = Path(work) / "sas_plan"
        plan_text = plan_file.read_text(encoding="utf-8") if plan_file.exists() else ""
    fields: dict[str, Any] = dict(wall_seconds=proc.seconds, inproc_seconds=None, cost=None,
                                  plan_length=None, valid=None, exit_code=proc.returncode,
                                  profile="", note="")
    if proc.killed:
        fields.update(status="timeout", note=f"killed after {settings.limit:g}s")
        return fields
    status = _FD_STATUS.get(proc.returncode, "error")
    if status == "solved" and config == "seq-opt-lmcut":
        status = "solved-optimally"
    if status == "solved" or status == "solved-optimally":
        if not plan_text:
            fields.update(status="error", note="exit 0 without sas_plan")
            return fields
        valid, cost, length, message = _check(instance, load, plan_text)
        fields.update(valid=valid, cost=cost, plan_length=length)
        reported = _FD_COST.findall(proc.stdout)
        if not valid:
            status = "invalid"
            fields["note"] = f"validator: {message}"
        elif reported and int(reported[-1]) != cost:
            fields["note"] = f"FD reported cost {reported[-1]}, validator {cost}"
    elif status in ("error", "unsupported"):
        fields["note"] = f"exit {proc.returncode}: {tail(proc.stderr or proc.stdout)}"
    fields["status"] = status
    return fields


def vbp_command(instance: Instance, config: str, settings: RunSettings) -> list[str]:
    """The ``vbp-asp plan ... --json`` command of one run (as a fresh Python process;
    ``--no-explain``: planning is timed, as Fast Downward's, without an explanation)."""
    command = [sys.executable, "-m", "vbp_asp.cli", "plan", instance.domain, instance.problem,
               "--modes", modes_of(config), *variant_args(config),
               "--timeout", f"{settings.limit:g}", "--json", "-q", "--no-explain"]
    if uses_views(config):
        if instance.views is None:
            raise ValueError(f"config {config} needs a views file; {instance.key} has none")
        command += ["--views", instance.views]
    return command + list(settings.plan_args)


def _run_vbp(instance: Instance, config: str, settings: RunSettings,
             load: TaskLoader) -> dict[str, Any]:
    proc = run_timed(vbp_command(instance, config, settings), settings.limit + GRACE_SECONDS)
    fields: dict[str, Any] = dict(wall_seconds=proc.seconds, inproc_seconds=None, cost=None,
                                  plan_length=None, valid=None, exit_code=proc.returncode,
                                  profile="", note="")
    if proc.killed:
        fields.update(status="timeout", note=f"killed after {settings.limit + GRACE_SECONDS:g}s")
        return fields
    try:
        result = json.loads(proc.stdout)
    except json.JSONDecodeError:
        fields.update(status="error", note=f"exit {proc.returncode}: {tail(proc.stderr)}")
        return fields
    status = str(result.get("status", "error"))
    fields["inproc_seconds"] = float(result.get("seconds", 0.0))
    fields["profile"] = view_profile(result.get("views", []))
    found = result.get("plans_found") or []
    if found:
        fields["first_plan_seconds"] = float(found[0]["seconds"])
    derived = result.get("derived_views") or {}
    if derived:
        fields.update(derived_views=int(derived["views"]),
                      derive_seconds=float(derived["seconds"]))
    fields["note"] = str(result.get("reason", ""))[:200]
    if status in ("solved", "solved-optimally"):
        valid, cost, length, message = _check(instance, load, "\n".join(result.get("plan", [])))
        fields.update(valid=valid, cost=cost, plan_length=length)
        if not valid:
            status = "invalid"
            fields["note"] = f"validator: {message}"
        elif result.get("cost") != cost:
            status = "invalid"
            fields["note"] = f"vbp-asp reported cost {result.get('cost')}, validator {cost}"
    elif status == "timeout" and result.get("stopped") == "horizon-cap":
        status = "capped"
    elif status in ("unsupported", "error"):
        fields["note"] = f"{status}: {fields['note'] or tail(proc.stderr)}"
        status = "error"
    fields["status"] = status
    return fields


def view_profile(views: list[dict[str, Any]]) -> str:
    """``v1S=g0.012,s0.340,r5123,h9;v2O=...``: grounding/solving seconds, rules, horizon."""
    parts = []
    for view in views:
        parts.append(f"v{view.get('index')}{view.get('mode', '')}="
                     f"g{float(view.get('ground_seconds', 0.0)):.3f},"
                     f"s{float(view.get('solve_seconds', 0.0)):.3f},"
                     f"r{int(view.get('ground_rules', 0))},h{int(view.get('horizon', 0))}")
    return ";".join(parts)
