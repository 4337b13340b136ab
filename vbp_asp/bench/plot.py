"""PNG plots of a benchmark run (matplotlib, optional: without it no plots are made).

- ``kitchen-time.png``: whole-process time per goal and configuration, log axis;
  a run without an answer is drawn at the limit with a hollow marker;
- ``scaling.png``: time (log) and cost against the scene copy count k, one
  column per goal;
- ``ipc-time.png``: time per IPC instance and configuration, log axis.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from vbp_asp.bench.stats import Cell, CellKey, ordered

log = logging.getLogger(__name__)

_MARKERS = "osD^v<>ph*Xd"


def _pyplot() -> Any:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    return plt


def matplotlib_available() -> bool:
    return _pyplot() is not None


def _columns(cells: Mapping[CellKey, Cell], suite: str, configs: Sequence[str]) -> list[str]:
    present = {c for (s, _, c) in cells if s == suite}
    return [c for c in configs if c in present]


def time_per_instance(cells: Mapping[CellKey, Cell], suite: str, configs: Sequence[str],
                      limit: float, path: Path, title: str) -> bool:
    """One marker per (instance, config) at its median wall time; False if nothing to plot."""
    plt = _pyplot()
    instances = ordered(i for (s, i, _) in cells if s == suite)
    columns = _columns(cells, suite, configs)
    if plt is None or not instances or not columns:
        return False
    fig, ax = plt.subplots(figsize=(min(16.0, max(6.0, 0.55 * len(instances) + 2)), 4.5))
    width = 0.8 / len(columns)
    for n, config in enumerate(columns):
        xs, ys, xs_missing = [], [], []
        for x, inst in enumerate(instances):
            cell = cells.get((suite, inst, config))
            if cell is None:
                continue
            offset = x - 0.4 + width * (n + 0.5)
            if cell.answered:
                xs.append(offset)
                ys.append(max(cell.wall, 1e-3))
            else:
                xs_missing.append(offset)
        marker = _MARKERS[n % len(_MARKERS)]
        line = ax.plot(xs, ys, marker, label=config, markersize=6)[0]
        if xs_missing:
            ax.plot(xs_missing, [limit] * len(xs_missing), marker, markersize=6,
                    markerfacecolor="none", color=line.get_color())
    ax.axhline(limit, color="gray", linewidth=0.8, linestyle="--")
    for x in range(1, len(instances)):
        ax.axvline(x - 0.5, color="gray", linewidth=0.4, alpha=0.4)
    ax.set_yscale("log")
    ax.set_xlim(-0.5, len(instances) - 0.5)
    ax.set_xticks(range(len(instances)))
    ax.set_xticklabels(instances, rotation=45 if len(instances) > 8 else 0, ha="right"
                       if len(instances) > 8 else "center", fontsize=8)
    ax.set_ylabel("whole-process wall time (s, log)")
    ax.set_title(title + f" (hollow at the dashed line: no answer in {limit:g} s)", fontsize=9)
    ax.legend(fontsize=8, ncol=min(4, len(columns)))
    ax.grid(True, axis="y", which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def scaling(cells: Mapping[CellKey, Cell], configs: Sequence[str], limit: float,
            path: Path) -> bool:
    """Time and cost against k, one column per goal; False if nothing to plot."""
    plt = _pyplot()
    keys = [(i, c) for (s, i, c) in cells if s == "scaling"]
    goals = ordered(i.partition("@k")[0] for i, _ in keys)
    columns = _columns(cells, "scaling", configs)
    if plt is None or not goals or not columns:
        return False
    fig, axes = plt.subplots(2, len(goals), figsize=(3.2 * len(goals) + 1, 6), squeeze=False)
    for col, goal in enumerate(goals):
        time_ax, cost_ax = axes[0][col], axes[1][col]
        for n, config in enumerate(columns):
            points = sorted((int(i.partition("@k")[2]), cells[("scaling", i, c)])
                            for i, c in keys if c == config and i.partition("@k")[0] == goal)
            marker = _MARKERS[n % len(_MARKERS)]
            time_ax.plot([k for k, _ in points],
                         [cell.wall if cell.answered else limit for _, cell in points],
                         marker + "-", label=config, markersize=5)
            solved = [(k, cell.cost) for k, cell in points if cell.has_plan]
            cost_ax.plot([k for k, _ in solved], [c for _, c in solved], marker + "-",
                         label=config, markersize=5)
        time_ax.set_yscale("log")
        time_ax.axhline(limit, color="gray", linewidth=0.8, linestyle="--")
        time_ax.set_title(f"goal {goal}", fontsize=9)
        cost_ax.set_xlabel("scene copies k")
        for ax in (time_ax, cost_ax):
            ax.grid(True, alpha=0.3)
            ax.set_xticks(sorted({int(i.partition("@k")[2]) for i, _ in keys}))
    axes[0][0].set_ylabel("wall time (s, log)")
    axes[1][0].set_ylabel("plan cost")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def make_plots(cells: Mapping[CellKey, Cell], configs: Sequence[str], limit: float,
               out_dir: Path) -> list[Path]:
    """Every plot that has data, written into ``out_dir``; [] without matplotlib."""
    if not matplotlib_available():
        log.warning("matplotlib is not installed: no plots (pip install matplotlib)")
        return []
    out_dir.mkdir(parents=True, exist_ok=True)
    made = []
    kitchen = out_dir / "kitchen-time.png"
    if time_per_instance(cells, "kitchen", configs, limit, kitchen,
                         "Kitchen catalog: time per goal"):
        made.append(kitchen)
    grown = out_dir / "scaling.png"
    if scaling(cells, configs, limit, grown):
        made.append(grown)
    ipc = out_dir / "ipc-time.png"
    if time_per_instance(cells, "ipc", configs, limit, ipc, "IPC instances: time"):
        made.append(ipc)
    return made
