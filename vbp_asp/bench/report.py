"""The benchmark report in Markdown: header, flags, the paper's Table II, ratios, targets.

Pure functions from aggregated cells (:mod:`vbp_asp.bench.stats`) and the run's
metadata to text. Layout of the kitchen table follows Table II of the paper:
goal, Fast Downward ``S`` (lama-first) and ``O`` (seq-opt-lmcut) cost, then one
cost column per vbp-asp configuration; times (whole process, median over the
repetitions) follow in a second table of the same shape.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from statistics import median
from typing import Any

from vbp_asp.bench.checks import (
    BLIND,
    LAMA,
    LMCUT,
    Target,
    flags,
    kitchen_targets,
    optimal_cost_target,
)
from vbp_asp.bench.model import RunRecord, is_fd
from vbp_asp.bench.stats import (
    Cell,
    CellKey,
    aggregate,
    cost_ratio,
    cost_text,
    median_or_none,
    ordered,
    parse_profile,
    profile_text,
    ratio_text,
    seconds_text,
    time_ratio,
    time_text,
)

_FD_LABEL = {LAMA: "FD S (lama-first)", LMCUT: "FD O (seq-opt-lmcut)",
             BLIND: "FD O (astar(blind()))"}


def md_table(headers: Sequence[str], rows: Sequence[Sequence[object]]) -> str:
    """A GitHub Markdown table."""
    lines = ["| " + " | ".join(headers) + " |", "|" + "|".join("---" for _ in headers) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def label(config: str) -> str:
    return _FD_LABEL.get(config, config)


def header_md(meta: Mapping[str, Any]) -> str:
    """Date, exact command, machine, versions, limit and repetitions."""
    machine, versions = meta.get("machine", {}), meta.get("versions", {})
    lines = [
        f"- date: {meta.get('date', '?')}",
        f"- command: `{meta.get('command', '?')}`",
        f"- machine: {machine.get('cpus', '?')} CPUs ({machine.get('cpu_model', '?')}), "
        f"{machine.get('ram', '?')} RAM, {machine.get('system', '?')}; load average "
        f"(1/5/15 min) {meta.get('load_before', '?')} before, {meta.get('load_after', '?')} after",
        "- versions: " + ", ".join(f"{k} {v}" for k, v in versions.items()),
        f"- time limit {meta.get('limit', '?')} s per run (whole-process wall time, "
        f"start-up included), {meta.get('repeat', '?')} repetition(s), medians reported; "
        "runs alternate configurations (round robin per instance, start rotated each "
        "repetition), one planner at a time",
        "- cells: cost of the validated plan; `nan` = no answer within the limit; "
        "`inf` = proven unsolvable; `fail` = no plan and no proof (VBP: a later view found "
        "no plan under MODIFY's restriction; FD: incomplete search ended); `cap` = vbp-asp "
        "reached its horizon cap (`--max-horizon`) without a plan, before the limit (not a "
        "proof); `err` = error; `unsup` = the configuration refuses the task's features "
        "(Fast Downward's exit 34); times of runs without an answer are given in parentheses",
    ]
    return "\n".join(lines)


def _rows(cells: Mapping[CellKey, Cell], suite: str) -> dict[str, dict[str, Cell]]:
    rows: dict[str, dict[str, Cell]] = {}
    for (s, inst, config), cell in cells.items():
        if s == suite:
            rows.setdefault(inst, {})[config] = cell
    return rows


def _columns(configs: Sequence[str], rows: Mapping[str, Mapping[str, Cell]]) -> list[str]:
    present = {c for row in rows.values() for c in row}
    fd = [c for c in (LAMA, LMCUT, BLIND) if c in present]
    return fd + [c for c in configs if not is_fd(c) and c in present]


def kitchen_md(cells: Mapping[CellKey, Cell], configs: Sequence[str],
               suite: str = "kitchen") -> str:
    """Table II (costs), then whole-process and in-process times, then ratios."""
    rows = _rows(cells, suite)
    if not rows:
        return ""
    columns = _columns(configs, rows)
    vbp = [c for c in columns if not is_fd(c)]
    heads = ["goal", *[label(c) for c in columns]]
    out = ["### Cost (Table II layout)", "",
           md_table(heads, [[g, *[cost_text(r.get(c)) for c in columns]] for g, r in rows.items()]),
           "", "### Whole-process wall time (s)", "",
           md_table(heads, [[g, *[time_text(r.get(c)) for c in columns]] for g, r in rows.items()])]
    if vbp:
        out += ["", "### vbp-asp in-process time (s, from its JSON)", "",
                md_table(["goal", *vbp],
                         [[g, *[time_text(r.get(c), inproc=True) for c in vbp]]
                          for g, r in rows.items()])]
    out += ["", summary_md(rows, columns)]
    for base in (LAMA, LMCUT):
        if base in columns and vbp:
            out += ["", ratios_md(rows, vbp, base)]
    return "\n".join(out)


def _solvable(row: Mapping[str, Cell]) -> bool:
    expect = next(iter(row.values())).expect
    return expect == "solvable" or (not expect and any(c.has_plan for c in row.values()))


def summary_md(rows: Mapping[str, Mapping[str, Cell]], columns: Sequence[str]) -> str:
    """Per configuration: goals answered as expected, costs vs lama-first, median times.

    Median wall time is over the goals expected solvable, a goal without a plan
    counting as infinitely slow (so a median of ``inf`` means half were not solved).
    A goal without an expectation (a mutated task) counts as solvable when some
    configuration has a plan for it.
    """
    body = []
    solvable = [g for g, r in rows.items() if _solvable(r)]
    unsolvable = [g for g in rows if g not in solvable]
    for config in columns:
        cells = {g: r.get(config) for g, r in rows.items()}
        solved = sum(1 for g in solvable if (c := cells[g]) is not None and c.has_plan)
        proven = sum(1 for g in unsolvable if (c := cells[g]) is not None
                     and c.status == "unsolvable")
        cheaper = [cost_ratio(cells[g], rows[g].get(LAMA)) for g in solvable]
        at_most = sum(1 for k in cheaper if k is not None and k <= 1.0)
        known = sum(1 for k in cheaper if k is not None)
        wall = median_or_none([c.time_or_inf for g in solvable if (c := cells[g]) is not None])
        inproc = median_or_none([c.inproc for g in solvable if (c := cells[g]) is not None
                                 and c.has_plan])
        body.append([label(config), f"{solved}/{len(solvable)}",
                     f"{proven}/{len(unsolvable)}" if unsolvable else "-",
                     f"{at_most}/{known}" if LAMA in columns else "-",
                     seconds_text(wall), seconds_text(inproc)])
    return "\n".join(["### Summary per configuration", "",
                      md_table(["config", "solved", "proven unsolvable",
                                "cost <= lama-first (where both solved)",
                                "median wall s (unsolved = inf)",
                                "median in-process s (solved goals)"], body)])


def ratios_md(rows: Mapping[str, Mapping[str, Cell]], vbp: Sequence[str], base: str) -> str:
    """Per goal ``time ratio / cost ratio`` of each config against ``base``; median row."""
    body = []
    per_config: dict[str, tuple[list[float | None], list[float | None]]] = {
        c: ([], []) for c in vbp}
    for goal, row in rows.items():
        cells = []
        for config in vbp:
            t = time_ratio(row.get(config), row.get(base))
            k = cost_ratio(row.get(config), row.get(base))
            per_config[config][0].append(t)
            per_config[config][1].append(k)
            cells.append(f"{ratio_text(t)} / {ratio_text(k)}")
        body.append([goal, *cells])
    body.append(["**median**", *[f"**{ratio_text(median_or_none(per_config[c][0]))} / "
                                 f"{ratio_text(median_or_none(per_config[c][1]))}**" for c in vbp]])
    where = " (where both finished)" if base == LMCUT else " (where both answered)"
    return "\n".join([f"### Ratios against {base}: time / cost{where}", "",
                      md_table(["goal", *vbp], body)])


def cost_time_text(cell: Cell | None) -> str:
    """``cost (seconds)`` for an answered cell, the bare status text otherwise."""
    if cell is None:
        return ""
    return f"{cost_text(cell)} ({cell.wall:.2f})" if cell.answered else cost_text(cell)


def targets_md(targets: Sequence[Target]) -> str:
    """The targets as a list: MET / MISSED / n.a. with the numbers behind them."""
    lines = []
    for t in targets:
        mark = {True: "MET", False: "MISSED", None: "n/a"}[t.met]
        lines.append(f"- **{mark}** — {t.name}: {t.detail}")
    return "\n".join(lines)


def profile_md(cells: Mapping[CellKey, Cell], targets: Sequence[Target],
               suite: str = "kitchen") -> str:
    """Grounding vs solving per view for every (goal, config) behind a missed target,
    grouped by configuration."""
    pairs = ordered(m for t in targets if t.met is not True for m in t.misses)
    configs = ordered(config for _, config in pairs)
    rows = []
    for config in configs:
        for goal, _ in (p for p in pairs if p[1] == config):
            cell = cells.get((suite, goal, config))
            if cell is None or not cell.profile:
                continue
            inproc = "-" if cell.inproc is None else f"{cell.inproc:.3f}"
            rows.append([goal, config, cell.status, f"{cell.wall:.3f}", inproc,
                         profile_text(cell.profile)])
    if not rows:
        return ""
    return "\n".join(["### Profile of the runs behind missed targets", "",
                      "Per view: grounding and solving seconds, ground rules, last horizon "
                      "(`h`). A run stopped by the limit shows where the time went.", "",
                      md_table(["goal", "config", "status", "wall s", "in-process s",
                                "per view"], rows)])


def stages_md(records: Sequence[RunRecord], meta: Mapping[str, Any], suite: str = "kitchen") -> str:
    """Where a goal's whole-process time goes, per vbp-asp configuration: medians
    over the suite's answered runs of the wall time, its parts outside the planner
    (Python's start and the imports from ``meta["startup"]``, the rest: parsing,
    the views, the output), and the planner's in-process time split into clingo's
    grounding and solving (summed over the views) and the rest (FILTER/MODIFY,
    the analyses, the state-space searches), and when the first complete plan
    was announced (in process). Medians of parts do not add up to the median of
    the whole."""
    startup = meta.get("startup") or {}
    python, imports = startup.get("python"), startup.get("imports")
    by_config: dict[str, list[RunRecord]] = {}
    for r in records:
        if r.suite == suite and not is_fd(r.config) and r.inproc_seconds is not None \
                and r.status in ("solved", "solved-optimally", "unsolvable"):
            by_config.setdefault(r.config, []).append(r)
    if not by_config:
        return ""
    rows = []
    for config, runs in by_config.items():
        views = [parse_profile(r.profile) for r in runs]
        ground = [sum(float(v.get("g", 0)) for v in p) for p in views]
        solve = [sum(float(v.get("s", 0)) for v in p) for p in views]
        inproc = [r.inproc_seconds for r in runs if r.inproc_seconds is not None]
        outside = [r.wall_seconds - t for r, t in zip(runs, inproc)]
        rest_out = None if python is None or imports is None else median(
            [o - python - imports for o in outside])
        rest_in = [t - g - s for t, g, s in zip(inproc, ground, solve)]
        first = [r.first_plan_seconds for r in runs if r.first_plan_seconds is not None]
        rows.append([label(config), len(runs), f"{median([r.wall_seconds for r in runs]):.3f}",
                     seconds_text(python), seconds_text(imports), seconds_text(rest_out),
                     f"{median(inproc):.3f}",
                     f"{median(ground):.3f}", f"{median(solve):.3f}", f"{median(rest_in):.3f}",
                     seconds_text(median(first) if first else None)])
    return "\n".join([
        "### Where the time goes (medians, s)", "",
        "Outside the planner: Python's start and the package's imports (each measured "
        "alone before the runs), then parsing, the views and the output; inside: "
        "clingo's grounding and solving summed over the views, and the rest; the "
        "first complete plan's time in process (the anytime trace).", "",
        md_table(["config", "runs", "whole process", "Python start", "imports",
                  "parse, views, output", "in-process", "grounding", "solving",
                  "rest in-process", "first plan"], rows)])


def ipc_md(cells: Mapping[CellKey, Cell], configs: Sequence[str]) -> str:
    """Per IPC instance: reference optimum, then ``cost (time)`` per configuration."""
    rows = _rows(cells, "ipc")
    if not rows:
        return ""
    columns = _columns(configs, rows)
    body = []
    for inst, row in rows.items():
        ref = next(iter(row.values())).reference_opt
        ref_text = "-" if ref is None else str(ref)
        blind = row.get(BLIND)
        if ref is None and blind is not None and blind.has_plan:
            ref, ref_text = blind.cost, f"{cost_text(blind)} (blind)"
        opt = row.get("O")
        check = ""
        if opt is not None and opt.has_plan and ref is not None:
            proven = opt.status == "solved-optimally"
            check = ("ok" if proven else "equal, not proven") if opt.cost == ref else (
                "**MISMATCH**" if proven else "not proven")
        body.append([inst, ref_text,
                     *[cost_time_text(row.get(c)) for c in columns],
                     check])
    summary = []
    for config in columns:
        solved = sum(1 for row in rows.values() if (c := row.get(config)) and c.has_plan)
        t = median_or_none([time_ratio(row.get(config), row.get(LAMA)) for row in rows.values()])
        summary.append([label(config), f"{solved}/{len(rows)}",
                        ratio_text(t) if config != LAMA else "1.00"])
    return "\n".join([md_table(["instance", "ref opt", *[label(c) for c in columns],
                                "O = ref"], body), "",
                      md_table(["config", "solved", "median time / lama-first"], summary)])


def scaling_md(cells: Mapping[CellKey, Cell], configs: Sequence[str]) -> str:
    """Per goal and k: ``cost (time)`` per configuration."""
    rows = _rows(cells, "scaling")
    if not rows:
        return ""
    columns = _columns(configs, rows)
    body = []
    for inst, row in rows.items():
        goal, _, k = inst.partition("@k")
        body.append([goal, k, next(iter(row.values())).objects, *[cost_time_text(row.get(c)) for c in columns]])
    return md_table(["goal", "k", "objects", *[label(c) for c in columns]], body)


#: The issue's bar: deriving the views takes at most this share of the run's time.
DERIVE_SHARE = 0.05


def derived_md(cells: Mapping[CellKey, Cell]) -> str:
    """The runs with derived views (``/auto``): how many views, and the derivation's
    share of the whole process (the bar: at most DERIVE_SHARE)."""
    rows, shares = [], []
    for (suite, inst, config), cell in cells.items():
        if cell.derive_seconds is None:
            continue
        share = cell.derive_seconds / cell.wall if cell.wall > 0 else 0.0
        shares.append(share)
        rows.append([suite, inst, config, cell.derived_views, cell.status,
                     f"{cell.derive_seconds * 1000:.1f}", f"{cell.wall:.2f}", f"{share:.2%}"])
    if not rows:
        return ""
    worst = max(shares)
    verdict = "met" if worst <= DERIVE_SHARE else "**missed**"
    return "\n".join([
        f"Derivation time / whole-process time: median {median_or_none(shares):.2%}, "
        f"max {worst:.2%} (bar: at most {DERIVE_SHARE:.0%} -- {verdict}).", "",
        md_table(["suite", "instance", "config", "views", "status", "derive ms", "wall s",
                  "share"], rows)])


def render(records: Sequence[RunRecord], meta: Mapping[str, Any],
           plots: Sequence[str] = ()) -> tuple[str, list[str]]:
    """The whole report and the list of flags raised."""
    cells = aggregate(records)
    configs = list(meta.get("configs") or ordered(r.config for r in records))
    found = flags(records, cells)
    out = ["# vbp-asp benchmark", "", header_md(meta), ""]
    out += ["## Correctness flags", ""]
    out += [f"- **{f}**" for f in found] if found else ["- none: every plan valid, O costs "
                                                        "agree with every optimum measured"]
    kitchen = kitchen_md(cells, configs)
    if kitchen:
        targets = kitchen_targets(cells, configs)
        targets.append(optimal_cost_target(cells))
        out += ["", "## Kitchen catalog", "", kitchen, "", "### Targets", "", targets_md(targets)]
        out += ["", stages_md(records, meta)]
        profile = profile_md(cells, targets)
        if profile:
            out += ["", profile]
    ipc = ipc_md(cells, configs)
    if ipc:
        out += ["", "## IPC instances (single view S and O against Fast Downward)", "", ipc]
    scaling = scaling_md(cells, configs)
    if scaling:
        out += ["", "## Scaling (kitchen scene grown k times; cost (wall s))", "", scaling]
    mutations = kitchen_md(cells, configs, suite="mutations")
    if mutations:
        out += ["", "## Mutated catalog goals (a schema and/or initial atoms removed; "
                "the first line of each problem says which)", "", mutations]
    derived = derived_md(cells)
    if derived:
        out += ["", "## Derived views (--views auto)", "", derived]
    if plots:
        out += ["", "## Plots", ""] + [f"![{p}]({p})" for p in plots]
    return "\n".join(out) + "\n", found

