"""From run records to numbers: medians over repetitions, ratios, cell texts.

A :class:`Cell` is one (suite, instance, configuration) over all its
repetitions: the most frequent status (ties go to the worse one), the median
cost over the runs with a plan, the median whole-process and in-process time.
Table conventions follow the paper's Table II: ``nan`` = no answer within the
limit, ``inf`` = proven unsolvable; ``fail`` = no plan and no proof; ``cap`` =
vbp-asp reached its horizon cap without a plan.
"""

from __future__ import annotations

import math
import re
import statistics
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import TypeVar

from vbp_asp.bench.model import STATUSES, RunRecord

CellKey = tuple[str, str, str]  # suite, instance, config
T = TypeVar("T")


@dataclass(frozen=True)
class Cell:
    """All repetitions of one configuration on one instance."""

    status: str
    cost: float | None
    wall: float
    inproc: float | None
    runs: int
    profile: str
    expect: str
    reference_opt: int | None
    objects: int = 0
    plan_length: int | None = None
    derived_views: int | None = None
    derive_seconds: float | None = None

    @property
    def has_plan(self) -> bool:
        return self.status in ("solved", "solved-optimally")

    @property
    def answered(self) -> bool:
        """A plan or a proof of unsolvability within the limit."""
        return self.has_plan or self.status == "unsolvable"

    @property
    def time_or_inf(self) -> float:
        """The wall time when answered, +inf otherwise (for medians over goals)."""
        return self.wall if self.answered else math.inf


def _median(values: Sequence[float]) -> float:
    return float(statistics.median(values))


def _status(statuses: Iterable[str]) -> str:
    counts = Counter(statuses)
    top = max(counts.values())
    return max((s for s, n in counts.items() if n == top),
               key=lambda s: STATUSES.index(s) if s in STATUSES else len(STATUSES))


def aggregate(records: Iterable[RunRecord]) -> dict[CellKey, Cell]:
    """One :class:`Cell` per (suite, instance, config), in first-seen order."""
    groups: dict[CellKey, list[RunRecord]] = {}
    for record in records:
        groups.setdefault((record.suite, record.instance, record.config), []).append(record)
    cells = {}
    for key, runs in groups.items():
        costs = [r.cost for r in runs if r.has_plan and r.cost is not None]
        inproc = [r.inproc_seconds for r in runs if r.inproc_seconds is not None]
        wall = _median([r.wall_seconds for r in runs])
        typical = min(runs, key=lambda r: abs(r.wall_seconds - wall))
        cells[key] = Cell(
            status=_status(r.status for r in runs),
            cost=_median(costs) if costs else None,
            wall=wall,
            inproc=_median(inproc) if inproc else None,
            runs=len(runs),
            profile=typical.profile,
            expect=runs[0].expect,
            reference_opt=runs[0].reference_opt,
            objects=runs[0].objects,
            plan_length=min((r.plan_length for r in runs if r.has_plan and r.plan_length),
                            default=None),
            derived_views=typical.derived_views,
            derive_seconds=typical.derive_seconds,
        )
    return cells


def ordered(values: Iterable[T]) -> list[T]:
    """Distinct values in first-seen order."""
    return list(dict.fromkeys(values))


def number(value: float) -> str:
    """An integer-valued float without the ``.0``."""
    return str(int(value)) if float(value).is_integer() else f"{value:.1f}"


def cost_text(cell: Cell | None) -> str:
    """The cost column of the paper's table: cost, ``nan``, ``inf``, ``fail``, ``err``
    (``unsup``: the configuration refuses the task's features)."""
    if cell is None:
        return ""
    if cell.has_plan and cell.cost is not None:
        return number(cell.cost)
    return {"unsolvable": "inf", "timeout": "nan", "failed": "fail", "capped": "cap",
            "invalid": "INVALID", "unsupported": "unsup"}.get(cell.status, "err")


def time_text(cell: Cell | None, inproc: bool = False) -> str:
    """Seconds (3 decimals) for an answered cell, ``nan`` for a timeout, else the status."""
    if cell is None:
        return ""
    seconds = cell.inproc if inproc else cell.wall
    if cell.answered and seconds is not None:
        return f"{seconds:.3f}"
    if cell.status == "timeout":
        return "nan"
    return cost_text(cell) + ("" if seconds is None else f" ({seconds:.2f})")


def ratio(numerator: float | None, denominator: float | None) -> float | None:
    """``numerator / denominator`` when both are known and the denominator positive."""
    if numerator is None or denominator is None or denominator <= 0:
        return None
    return numerator / denominator


def time_ratio(cell: Cell | None, base: Cell | None) -> float | None:
    """Wall-time ratio where both answered (a plan or a proof)."""
    if cell is None or base is None or not (cell.answered and base.answered):
        return None
    return ratio(cell.wall, base.wall)


def cost_ratio(cell: Cell | None, base: Cell | None) -> float | None:
    """Cost ratio where both found a plan."""
    if cell is None or base is None or not (cell.has_plan and base.has_plan):
        return None
    return ratio(cell.cost, base.cost)


def median_or_none(values: Iterable[float | None]) -> float | None:
    """Median of the known values, None if there is none."""
    known = [v for v in values if v is not None]
    return _median(known) if known else None


def ratio_text(value: float | None) -> str:
    return "-" if value is None else f"{value:.2f}"


def seconds_text(value: float | None) -> str:
    if value is None:
        return "-"
    return "inf" if math.isinf(value) else f"{value:.3f}"


def parse_profile(profile: str) -> list[dict[str, str]]:
    """``v1S=g0.012,s0.340,r5123,h9;...`` as one dict per view (keys view, g, s, r, h)."""
    views = []
    for part in filter(None, profile.split(";")):
        name, _, values = part.partition("=")
        entry = {"view": name}
        for item in filter(None, values.split(",")):
            entry[item[0]] = item[1:]
        views.append(entry)
    return views


def profile_text(profile: str) -> str:
    """A profile for people: ``v1 S: ground 0.01 s, solve 0.34 s, 5123 rules, horizon 9``."""
    parts = []
    for view in parse_profile(profile):
        label = re.sub(r"^v(\d+)(\w*)$", r"v\1 \2", view["view"])
        parts.append(f"{label}: ground {view.get('g', '?')} s, "
                     f"solve {view.get('s', '?')} s, {view.get('r', '?')} rules, "
                     f"h {view.get('h', '?')}")
    return "; ".join(parts) or "-"
