"""Rendering results for people and programs: progress lines, tables, JSON.

Pure functions from result values to text or JSON-ready dicts; the CLI decides
where the text goes.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from vbp_asp import __version__
from vbp_asp.task.model import GroundAction
from vbp_asp.vbp.result import PlanResult, ViewResult
from vbp_asp.vbp.views import ViewSpec


def view_progress(record: ViewResult, view_count: int) -> str:
    """One progress line for a solved (or failed) view, as printed on stderr; a
    view solved again under nogoods (a backtrack), the full task solved without
    MODIFY's restriction, or a view of the proof of the task's optimum says so."""
    out = record.outcome
    cost = "-" if out.cost is None else str(out.cost)
    proven = " (proven)" if out.optimal else ""
    again = (f" proof (plans of cost <= {record.bound})" if record.bound is not None else
             " unrestricted (full task, no MODIFY)" if record.unrestricted else
             f" alternative {record.alternative} ({record.nogoods} nogoods)"
             if record.nogoods else " widened (unions pinned)" if record.widened else "")
    if record.focus is not None:
        again += f" focused ({record.focus} objects)"
    return (f"view {record.index}/{view_count}{again} [{record.mode}] {out.status}: "
            f"{len(record.predicates)} predicates, {record.actions_offered} actions "
            f"({len(record.actions_removed)} removed, {record.actions_pinned} pinned), "
            f"horizon {out.stats.horizon}, cost {cost}{proven}, {record.seconds:.2f}s")


def clingo_stats_line(record: ViewResult) -> str:
    """clingo's statistics of one view, for ``--clingo=--stats`` (on stderr)."""
    stats = record.outcome.stats
    return (f"clingo statistics, view {record.index} [{record.mode}]: {stats.shots} shots, "
            f"{stats.choices} choices, {stats.conflicts} conflicts, {stats.ground_rules} rules, "
            f"{stats.ground_atoms} atoms, grounding {stats.ground_seconds:.3f}s, "
            f"solving {stats.solve_seconds:.3f}s, horizon {stats.horizon}")


def steps_json(plan: Sequence[GroundAction]) -> list[dict[str, Any]]:
    """Plan steps as structured records: ``{"name": "pick-up", "args": ["b"]}``."""
    return [{"name": step.name, "args": list(step.args)} for step in plan]


def view_json(record: ViewResult, groups: Sequence[str] = ()) -> dict[str, Any]:
    """The per-view record of ``--json`` (SPEC §6); ``groups``: the view's group names."""
    out = record.outcome
    return {
        "index": record.index,
        "mode": record.mode,
        "status": str(out.status),
        "groups": list(groups),
        "predicates": list(record.predicates),
        "actions_offered": record.actions_offered,
        "actions_removed": list(record.actions_removed),
        "actions_pinned": record.actions_pinned,
        "ground_rules": out.stats.ground_rules,
        "ground_atoms": out.stats.ground_atoms,
        "horizon": out.stats.horizon,
        "plan": [str(step) for step in out.plan],
        "plan_steps": steps_json(out.plan),
        "cost": out.cost,
        "optimality_proven": out.optimal,
        "proof": out.proof,
        "reason": out.reason,
        "ground_seconds": round(out.stats.ground_seconds, 4),
        "solve_seconds": round(out.stats.solve_seconds, 4),
        "shots": out.stats.shots,
        "choices": out.stats.choices,
        "conflicts": out.stats.conflicts,
        "searched_states": out.stats.searched_states,
        "alternatives": [str(step) for step in out.alternatives],
        "alternative": record.alternative,
        "nogoods": record.nogoods,
        "unrestricted": record.unrestricted,
        "widened": record.widened,
        "focus": record.focus,
        "proof_bound": record.bound,
        "started": round(record.started, 4),
        "seconds": round(record.seconds, 4),
    }


def result_json(result: PlanResult, spec: ViewSpec | None = None,
                inputs: Mapping[str, str | None] | None = None) -> dict[str, Any]:
    """The whole result of ``--json``: the tool and its version, the input paths
    (``inputs``), the result, each view with its group names (from ``spec``)."""
    def groups(record: ViewResult) -> Sequence[str]:
        if spec is None or not 0 < record.index <= len(spec.views):
            return ()
        return spec.views[record.index - 1].groups

    return {
        "tool": "vbp-asp",
        "version": __version__,
        "inputs": dict(inputs or {}),
        "status": str(result.status),
        "cost": result.cost,
        "cost_kind": "unit cost" if result.unit_cost else "general cost",
        "plan": [str(step) for step in result.plan],
        "plan_steps": steps_json(result.plan),
        "reason": result.reason,
        "stopped": None if result.stopped is None else str(result.stopped),
        "seconds": round(result.seconds, 4),
        "views": [view_json(record, groups(record)) for record in result.views],
        "backtracks": result.backtracks,
        "attempts": [{"view": r.index, "alternative": r.alternative, "nogoods": r.nogoods,
                      "unrestricted": r.unrestricted, "widened": r.widened,
                      "proof_bound": r.bound, "status": str(r.outcome.status),
                      "cost": r.cost, "seconds": round(r.seconds, 4)}
                     for r in result.attempts],
    }


def table(headers: Sequence[str], rows: Sequence[Sequence[object]]) -> str:
    """A plain aligned text table."""
    cells = [[str(h) for h in headers]] + [[str(c) for c in row] for row in rows]
    widths = [max(len(row[i]) for row in cells) for i in range(len(headers))]
    lines = ["  ".join(c.ljust(w) for c, w in zip(row, widths)).rstrip() for row in cells]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)
