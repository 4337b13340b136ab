"""What the benchmark judges: correctness flags (raised loudly) and the SPEC §9 targets.

Flags are bugs or broken references: an invalid plan, a single-view ``O`` cost
that differs from Fast Downward ``seq-opt-lmcut``'s or from the reference
optimum, a plan cheaper than a proven optimum, a proof of unsolvability on a
solvable instance. Targets are the issue's bars, reported (never asserted):
every solvable kitchen goal solved by the best VBP config, costs never above
``lama-first``'s, median wall time below ``lama-first``'s, the unsolvable goals
proven in under 0.5 s, ``O`` costs equal to ``seq-opt-lmcut``'s.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from vbp_asp.bench.model import RunRecord, uses_views
from vbp_asp.bench.stats import (
    Cell,
    CellKey,
    median_or_none,
    number,
    ordered,
    parse_profile,
    seconds_text,
)

LAMA, LMCUT, BLIND = "lama-first", "seq-opt-lmcut", "seq-opt-blind"
UNSOLVABLE_SECONDS = 0.5
_NONE = Cell("timeout", None, 0.0, None, 0, "", "", None)  # a run that never happened


@dataclass(frozen=True)
class Target:
    """One reported target: met (True), missed (False) or not measurable (None)."""

    name: str
    met: bool | None
    detail: str
    misses: tuple[tuple[str, str], ...] = field(default=())  # (instance, config)


def flags(records: Iterable[RunRecord], cells: dict[CellKey, Cell]) -> list[str]:
    """Every correctness problem found in the runs, one line each."""
    found = []
    for r in records:
        if r.status == "invalid":
            found.append(f"INVALID PLAN: {r.suite} {r.instance} {r.config} "
                         f"(repetition {r.repetition}): {r.note}")
        elif r.status == "error":
            found.append(f"ERROR: {r.suite} {r.instance} {r.config} "
                         f"(repetition {r.repetition}): {r.note}")
    instances = ordered((suite, inst) for suite, inst, _ in cells)
    for suite, inst in instances:
        row = {config: cell for (s, i, config), cell in cells.items() if (s, i) == (suite, inst)}
        found.extend(_instance_flags(suite, inst, row))
    return found


def _instance_flags(suite: str, inst: str, row: dict[str, Cell]) -> list[str]:
    found = []
    where = f"{suite} {inst}"
    opt_cell = row.get("O")
    optimal = next(((name, c) for name in (LMCUT, BLIND) if (c := row.get(name)) is not None
                    and c.has_plan), None)
    optimum = None if optimal is None else optimal[1].cost
    any_cell = next(iter(row.values()))
    reference = any_cell.reference_opt
    # A plan O returns when time runs out may cost more; one it proves optimal may not.
    if opt_cell is not None and opt_cell.status == "solved-optimally":
        if optimal is not None and opt_cell.cost != optimum:
            found.append(f"O COST MISMATCH: {where}: vbp-asp O cost {number(opt_cell.cost or 0)}"
                         f" but {optimal[0]} {number(optimum or 0)}")
        if reference is not None and opt_cell.cost != reference:
            found.append(f"O COST != REFERENCE: {where}: vbp-asp O cost "
                         f"{number(opt_cell.cost or 0)}, reference optimum {reference}")
    best_known = min((c for c in (optimum, reference) if c is not None), default=None)
    solved_by = [config for config, cell in row.items() if cell.has_plan]
    shortest = min((c.plan_length for c in row.values()
                    if c.has_plan and c.plan_length is not None), default=None)
    for config, cell in row.items():
        if cell.has_plan and best_known is not None and cell.cost is not None \
                and cell.cost < best_known:
            found.append(f"CHEAPER THAN OPTIMUM: {where} {config}: cost {number(cell.cost)} "
                         f"< proven optimum {number(best_known)}")
        if cell.status == "unsolvable" and (solved_by or cell.expect == "solvable"):
            found.append(f"WRONG UNSOLVABLE: {where} {config} proved unsolvable, but it is "
                         f"expected solvable" + (f" and {', '.join(solved_by)} solved it"
                                                 if solved_by else ""))
        capped = _capped_view_one(cell)
        if capped is not None and shortest is not None and shortest < capped:
            found.append(f"INCOMPLETE: {where} {config} reached its horizon cap {capped} in "
                         f"view 1 without a plan, but a plan of {shortest} steps exists (view 1 "
                         f"relaxes the task, so it must have a plan that short)")
        if cell.has_plan and cell.expect == "unsolvable":
            found.append(f"PLAN FOR UNSOLVABLE: {where} {config} found a plan for a goal the "
                         f"catalog expects to be unsolvable")
    return found


def _capped_view_one(cell: Cell) -> int | None:
    """The horizon reached when a run stopped at its cap in view 1 (or single view)."""
    views = parse_profile(cell.profile)
    if cell.status != "capped" or len(views) != 1 or not views[0].get("h", "").isdigit():
        return None
    return int(views[0]["h"])


def kitchen_targets(cells: dict[CellKey, Cell], configs: Sequence[str]) -> list[Target]:
    """The issue's targets on the kitchen suite (VBP configs = mode strings with views)."""
    kitchen = {(i, c): cell for (s, i, c), cell in cells.items() if s == "kitchen"}
    goals = ordered(i for i, _ in kitchen)
    vbp = [c for c in configs if uses_views(c) and any(k[1] == c for k in kitchen)]
    solvable = [g for g in goals if _expect(kitchen, g) == "solvable"]
    unsolvable = [g for g in goals if _expect(kitchen, g) == "unsolvable"]
    targets = [_solved_target(kitchen, vbp, solvable)]
    lama = {g: kitchen.get((g, LAMA)) for g in goals}
    if any(cell is not None for cell in lama.values()):
        targets.append(_cost_target(kitchen, vbp, solvable, lama))
        targets.append(_time_target(kitchen, vbp, solvable, lama))
    else:
        targets.append(Target("cost <= lama-first's on every goal (best VBP config)", None,
                              "lama-first not run"))
        targets.append(Target("median time < lama-first's (best VBP config)", None,
                              "lama-first not run"))
    targets.append(_unsolvable_target(kitchen, vbp, unsolvable))
    return targets


def optimal_cost_target(cells: dict[CellKey, Cell]) -> Target:
    """Single-view ``O`` cost equals ``seq-opt-lmcut``'s wherever both found a plan
    (``seq-opt-blind``'s where LM-cut has none: it refuses conditional effects)."""
    pairs, misses = 0, []
    for (suite, inst, config), cell in cells.items():
        if config != "O" or not cell.has_plan:
            continue
        lmcut = next((c for c in (cells.get((suite, inst, name)) for name in (LMCUT, BLIND))
                      if c is not None and c.has_plan), None)
        if lmcut is None:
            continue
        pairs += 1
        if lmcut.cost != cell.cost:
            misses.append((f"{suite}:{inst}", "O"))
    if not pairs:
        return Target("O cost == seq-opt-lmcut cost", None, "no instance where both finished")
    return Target("O cost == seq-opt-lmcut cost", not misses,
                  f"{pairs - len(misses)} of {pairs} instances where both finished agree",
                  tuple(misses))


def _expect(kitchen: dict[tuple[str, str], Cell], goal: str) -> str:
    return next(cell.expect for (g, _), cell in kitchen.items() if g == goal)


def _cost_ok(cell: Cell | None, base: Cell | None) -> bool:
    """A plan no costlier than lama-first's (true when lama-first found none)."""
    if base is None or not base.has_plan:
        return True
    return cell is not None and cell.has_plan and (cell.cost or 0) <= (base.cost or 0)


def best_vbp(kitchen: dict[tuple[str, str], Cell], vbp: Sequence[str],
             solvable: Sequence[str]) -> str | None:
    """The VBP config solving most solvable goals, then with most costs <= lama-first's,
    then with the lowest median time; every target is judged on it."""
    def score(config: str) -> tuple[int, int, float]:
        cells = [kitchen.get((g, config)) for g in solvable]
        solved = sum(1 for c in cells if c is not None and c.has_plan)
        cheap = sum(1 for g in solvable if _cost_ok(kitchen.get((g, config)),
                                                    kitchen.get((g, LAMA))))
        median = median_or_none([c.time_or_inf for c in cells if c is not None])
        return (-solved, -cheap, median if median is not None else float("inf"))
    return min(vbp, key=score) if vbp else None


def _solved_target(kitchen: dict[tuple[str, str], Cell], vbp: Sequence[str],
                   solvable: Sequence[str]) -> Target:
    """Judged on the best VBP config; ``misses`` lists every config's unsolved goals."""
    name = "every solvable goal solved by the best VBP config"
    best = best_vbp(kitchen, vbp, solvable)
    if best is None:
        return Target(name, None, "no VBP config run")
    misses = tuple((g, c) for c in vbp for g in solvable
                   if (g, c) in kitchen and not kitchen[(g, c)].has_plan)
    counts = ", ".join(f"{c} {sum(1 for g in solvable if (kitchen.get((g, c)) or _NONE).has_plan)}"
                       f"/{len(solvable)}" for c in vbp)
    met = all((kitchen.get((g, best)) or _NONE).has_plan for g in solvable)
    return Target(name, met, f"best {best}; solved per config: {counts}", misses)


def _cost_target(kitchen: dict[tuple[str, str], Cell], vbp: Sequence[str],
                 solvable: Sequence[str], lama: dict[str, Cell | None]) -> Target:
    """Judged on the best VBP config; every config's violations are listed."""
    name = "cost <= lama-first's on every goal (best VBP config)"
    best = best_vbp(kitchen, vbp, solvable)
    if best is None:
        return Target(name, None, "no VBP config run")
    details: list[str] = []
    misses: list[tuple[str, str]] = []
    met = True
    for config in vbp:
        bad = [g for g in solvable
               if (g, config) in kitchen and not _cost_ok(kitchen[(g, config)], lama.get(g))]
        details.append(f"{config}: " + ("ok" if not bad else "above or unsolved on "
                                        + ", ".join(bad)))
        misses.extend((g, config) for g in bad)
        met = met and (config != best or not bad)
    return Target(name, met, f"best {best}; " + "; ".join(details), tuple(misses))


def _time_target(kitchen: dict[tuple[str, str], Cell], vbp: Sequence[str],
                 solvable: Sequence[str], lama: dict[str, Cell | None]) -> Target:
    """Judged on the best VBP config; the goals slower than lama-first are listed for
    every config whose median misses."""
    name = "median time < lama-first's (best VBP config)"
    base = median_or_none([c.time_or_inf for g in solvable if (c := lama.get(g)) is not None])
    best = best_vbp(kitchen, vbp, solvable)
    if best is None or base is None:
        return Target(name, None, "no VBP config or no lama-first run")
    details: list[str] = []
    misses: list[tuple[str, str]] = []
    met = False
    for config in vbp:
        median = median_or_none([c.time_or_inf for g in solvable
                                 if (c := kitchen.get((g, config))) is not None])
        details.append(f"{config} {seconds_text(median)} s")
        ok = median is not None and median < base
        if config == best:
            met = ok
        if not ok:
            misses.extend((g, config) for g in solvable
                          if (c := kitchen.get((g, config))) is not None
                          and (lc := lama.get(g)) is not None
                          and c.time_or_inf >= lc.time_or_inf)
    detail = (f"best {best}; median wall time over solvable goals: lama-first "
              f"{seconds_text(base)} s; " + ", ".join(details))
    return Target(name, met, detail, tuple(misses))


def _unsolvable_target(kitchen: dict[tuple[str, str], Cell], vbp: Sequence[str],
                       unsolvable: Sequence[str]) -> Target:
    name = f"unsolvable goals proven by every VBP config in < {UNSOLVABLE_SECONDS} s"
    if not unsolvable:
        return Target(name, None, "no goal expected unsolvable was run")
    misses, details = [], []
    for g in unsolvable:
        for config in vbp:
            cell = kitchen.get((g, config))
            if cell is None:
                continue
            inproc = "-" if cell.inproc is None else f"{cell.inproc:.3f}"
            details.append(f"{g} {config}: {cell.status} {cell.wall:.3f} s wall / {inproc} s "
                           f"in-process")
            if cell.status != "unsolvable" or cell.wall >= UNSOLVABLE_SECONDS:
                misses.append((g, config))
    return Target(name, not misses, "; ".join(details), tuple(misses))


