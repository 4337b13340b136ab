"""``vbp-asp bench``: vbp-asp and Fast Downward side by side on the same machine (SPEC §8).

::

    vbp-asp bench [--suite kitchen|ipc|scaling|mutations|all] [--catalog FILE]
                  [--configs S,O,SSS,OOO,OSO,SSO] [--fd/--no-fd] [--timeout 20]
                  [--repeat N] [--only ids] [--out DIR] [--report-only] ...
    python -m vbp_asp.bench ...                      # the same

Every run is a fresh process (``python -m vbp_asp.cli plan ... --json`` or Fast
Downward's ``fast-downward.py``), timed whole (start-up included, as in the
paper), one at a time. Runs alternate configurations: per instance all
configurations run back to back, in an order rotated each repetition, so machine
drift hits all alike. Each plan is validated again on the full task.

Output in ``--out`` (default ``bench-out/``): ``runs.csv`` (every run, written as
it happens), ``meta.json`` (machine, versions, command), ``report.md`` (the
paper's Table II layout, ratios, targets, profiles, IPC, scaling and mutation tables),
``plots/*.png`` (when matplotlib is installed) and ``problems/`` (the exported
PDDL problems, so any planner can rerun them). ``--report-only`` rebuilds the
report and plots from an existing ``runs.csv``.

:func:`main` returns 0, or 1 when a correctness flag was raised (an invalid
plan, an ``O`` cost that differs from a proven optimum, a wrong proof of
unsolvability), and raises :class:`~vbp_asp.errors.OptionError` for a bad
option; :func:`command`, behind both ``vbp-asp bench`` and ``python -m
vbp_asp.bench``, prints an input error as its one line and returns 30
(:data:`~vbp_asp.errors.INPUT_ERROR_EXIT`).
"""

from __future__ import annotations

import json
import shlex
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from vbp_asp.bench.meta import BenchOptions, load_average, machine_meta, parse_options
from vbp_asp.bench.model import (
    CsvLog,
    Instance,
    RunRecord,
    is_fd,
    modes_of,
    read_records,
    uses_views,
)
from vbp_asp.bench.plot import make_plots
from vbp_asp.bench.report import render
from vbp_asp.bench.runners import RunSettings, run_config
from vbp_asp.bench.stats import aggregate, ordered
from vbp_asp.bench.mutate import mutation_instances
from vbp_asp.bench.suites import (catalog_views_path, ipc_instances, kitchen_instances,
                                 scaling_instances)
from vbp_asp.errors import INPUT_ERROR_EXIT, OptionError, SourcePos, VbpError
from vbp_asp.pddl.loader import load_task
from vbp_asp.task.model import Task
from vbp_asp.vbp.catalog import load_catalog

Progress = Callable[[str], None]


def _stderr(text: str) -> None:
    print(text, file=sys.stderr, flush=True)


def plan_runs(suites: Sequence[tuple[list[Instance], list[str]]],
              repeat: int) -> list[tuple[Instance, str, int]]:
    """The run order: repetitions outermost, then instances, then configs rotated by repetition."""
    order: list[tuple[Instance, str, int]] = []
    for rep in range(1, repeat + 1):
        for instances, configs in suites:
            if not configs:
                continue
            shift = (rep - 1) % len(configs)
            rotated = configs[shift:] + configs[:shift]
            for instance in instances:
                order.extend((instance, config, rep) for config in rotated)
    return order


def build_suites(options: BenchOptions) -> list[tuple[list[Instance], list[str]]]:
    """The instances of each selected suite with the configurations run on them."""
    out = Path(options.out) / "problems"
    suites: list[tuple[list[Instance], list[str]]] = []
    fd = list(options.fd_configs)
    catalog = None
    if options.suites & {"kitchen", "scaling", "mutations"}:
        catalog = load_catalog(options.catalog)
        for config in (*options.configs, *options.scale_configs):
            if uses_views(config):
                catalog.check_modes(modes_of(config))
    matched: set[str] = set()
    if "kitchen" in options.suites and catalog is not None:
        ids = [x for x in options.only if x in {e.id for e in catalog.entries}]
        matched.update(ids)
        if not options.only or ids:
            suites.append((kitchen_instances(options.catalog, out / "kitchen", ids, catalog),
                           [*fd, *options.configs]))
    if "ipc" in options.suites:
        single = [c for c in options.configs if not uses_views(c)]
        instances = ipc_instances(Path(options.ipc_dir), options.ipc_sets, options.only)
        matched.update(x for x in options.only
                       if any(x in (i.key, i.group) for i in instances))
        if instances and single:
            suites.append((instances, [*fd, *single]))
    unknown = [x for x in options.only if x not in matched]
    if unknown and options.suites & {"kitchen", "ipc"}:
        raise OptionError(f"--only names no kitchen goal or IPC instance/domain: "
                          f"{', '.join(unknown)}")
    if "scaling" in options.suites and catalog is not None:
        scale_fd = [c for c in options.scale_configs if is_fd(c) and c in fd]
        scale_vbp = [c for c in options.scale_configs if not is_fd(c)]
        goals = options.scale_goals
        if options.only:  # --only narrows the scaling goals to the catalog's goals it names
            goals = tuple(g for g in goals if g in {e.id for e in catalog.entries})
        if goals:
            suites.append((scaling_instances(options.catalog, out / "scaling", goals,
                                             options.scale_max, options.scale_types, catalog),
                           [*scale_fd, *scale_vbp]))
    if "mutations" in options.suites and catalog is not None:
        suites.append((mutation_instances(catalog, catalog_views_path(options.catalog),
                                          out / "mutations", options.mutations,
                                          options.mutation_seed),
                       [*fd, *options.configs]))
    return suites


def run_all(options: BenchOptions, suites: Sequence[tuple[list[Instance], list[str]]],
            progress: Progress = _stderr) -> list[RunRecord]:
    """Run every planned run, appending each record to ``runs.csv`` as it ends."""
    order = plan_runs(suites, options.repeat)
    log = CsvLog(Path(options.out) / "runs.csv")
    settings = RunSettings(options.timeout, options.plan_args, options.fd_driver)
    tasks: dict[tuple[str, str], Task] = {}

    def load(instance: Instance) -> Task:
        key = (instance.domain, instance.problem)
        if key not in tasks:
            tasks[key] = load_task(*key)
        return tasks[key]

    records = []
    for n, (instance, config, rep) in enumerate(order, start=1):
        record = run_config(instance, config, rep, settings, load)
        log.append(record)
        records.append(record)
        cost = "-" if record.cost is None else record.cost
        progress(f"[{n}/{len(order)}] {instance.suite} {instance.key} {config} (rep {rep}): "
                 f"{record.status} cost {cost} {record.wall_seconds:.2f}s")
    return records


def write_report(options: BenchOptions, records: list[RunRecord], meta: dict[str, Any],
                 progress: Progress = _stderr) -> list[str]:
    """``report.md`` and the plots in ``--out``; returns the flags raised."""
    out = Path(options.out)
    configs = list(meta.get("configs") or ordered(r.config for r in records))
    plots = make_plots(aggregate(records), configs, float(meta.get("limit") or options.timeout),
                       out / "plots")
    text, found = render(records, meta, [str(p.relative_to(out)) for p in plots])
    (out / "report.md").write_text(text, encoding="utf-8")
    progress(f"wrote {out / 'report.md'} ({len(records)} runs, {len(plots)} plots)")
    return found


def main(argv: Sequence[str]) -> int:
    """Entry point of ``vbp-asp bench ARGS``; returns 0, or 1 if a correctness flag was raised."""
    args = list(argv)
    if args[:1] == ["--"]:
        args = args[1:]
    options = parse_options(args)
    if options is None:  # --help
        return 0
    out = Path(options.out)
    progress: Progress = (lambda text: None) if options.quiet else _stderr
    if options.report_only:
        csv_path, meta_path = out / "runs.csv", out / "meta.json"
        if not csv_path.is_file() or not meta_path.is_file():
            raise OptionError(f"--report-only needs {csv_path} and {meta_path} from an earlier run",
                              SourcePos(str(csv_path), 1, 1))
        records = read_records(csv_path)
        meta = json.loads(meta_path.read_text(encoding="utf-8"))
    else:
        if not options.fd_configs and options.fd_wanted:
            _stderr("note: Fast Downward (up-fast-downward) is not installed: FD runs skipped")
        out.mkdir(parents=True, exist_ok=True)
        suites = build_suites(options)
        meta = machine_meta(options, "vbp-asp bench " + shlex.join(args))
        (out / "meta.json").write_text(json.dumps(meta, indent=2), encoding="utf-8")
        run_all(options, suites, progress)
        # The report reads what runs.csv holds (times rounded there), so that
        # --report-only rebuilds it byte for byte.
        records = read_records(out / "runs.csv")
        meta["load_after"] = load_average()
        (out / "meta.json").write_text(json.dumps(meta, indent=2), encoding="utf-8")
    found = write_report(options, records, meta, progress)
    for flag in found:
        _stderr(f"FLAG: {flag}")
    return 1 if found else 0


def command(argv: Sequence[str]) -> int:
    """``vbp-asp bench ARGS`` and ``python -m vbp_asp.bench ARGS``: the exit code of
    :func:`main`, or 30 after printing an input error's one line on stderr."""
    try:
        return main(argv)
    except VbpError as exc:
        print(exc.render(), file=sys.stderr)
        return INPUT_ERROR_EXIT
