"""The work behind each ``vbp-asp`` sub-command; :mod:`vbp_asp.cli.main` parses and dispatches.

Each ``run_*`` takes the parsed arguments and returns the exit code. Results go
to stdout, progress and messages to stderr; output files are written
atomically. What only one command needs (the catalog and YAML, the explanation
of an unsolvable task, the pins file, clingo's answers) is imported by that
command, so that ``plan`` starts without it.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
import time
from dataclasses import replace
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from vbp_asp.asp.arguments import check_clingo_arguments
from vbp_asp.cli.deadline import hard_deadline, run_limit
from vbp_asp.cli.heartbeat import Heartbeat
from vbp_asp.cli import exitcodes
from vbp_asp.cli.report import clingo_stats_line, result_json, table, view_progress
from vbp_asp.errors import OptionError, SourcePos
from vbp_asp.files import display_name, read_text, write_atomic
from vbp_asp.pddl.loader import load_domain, load_task
from vbp_asp.pddl.planfile import format_plan, parse_plan_positions
from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.outcome import SolveOutcome, Status, Stop
from vbp_asp.solver.prepare import ADL_NOTE
from vbp_asp.solver.solve import solve
from vbp_asp.task.validate import validate_plan
from vbp_asp.vbp.options import PlanOptions, expand_modes
from vbp_asp.vbp.planner import plan_task
from vbp_asp.vbp.program import ViewProgram, view_program
from vbp_asp.vbp.result import PlanResult, ViewResult
from vbp_asp.vbp.derive import Hierarchy, derive_hierarchy, hierarchy_yaml, resolve_views
from vbp_asp.vbp.views import ViewSpec

if TYPE_CHECKING:
    from vbp_asp.vbp.catalog import Catalog, CatalogRun


def _plan_options(args: argparse.Namespace) -> PlanOptions:
    """The run's options from the parsed arguments (whose defaults are
    :data:`vbp_asp.solver.options.DEFAULTS`)."""
    check_clingo_arguments(args.clingo_args)
    solver = SolverOptions(max_horizon=args.max_horizon, seed=args.seed,
                           clingo_args=args.clingo_args, state_limit=args.state_limit)
    return PlanOptions(modes=args.modes, timeout=args.timeout, solver=solver, chain=args.chain,
                       backtracks=args.backtracks, alternatives=args.alternatives,
                       pins=args.pins)


def _keep_programs(keep: Path, programs: list[tuple[ViewProgram, ViewResult]],
                   result: PlanResult) -> None:
    """``--keep-programs``: ``view-N.lp`` and ``view-N.pins.json`` for each view of
    the chain that gave the result; the views the recovering chain solved besides
    (earlier alternatives) as ``attempt-I-view-N``, I their place among all attempts."""
    from vbp_asp.vbp.pinfile import offer_to_json

    final = {id(record) for record in result.views}
    for number, (program, record) in enumerate(programs, start=1):
        name = (f"view-{program.index}" if id(record) in final
                else f"attempt-{number}-view-{program.index}")
        stem = keep / name
        write_atomic(f"{stem}.pins.json",
                     json.dumps(offer_to_json(program.offer, program.nogoods), indent=2))
        write_atomic(f"{stem}.lp", program.text(program_horizon(record.outcome, record.mode)))


def _err(text: str) -> None:
    print(text, file=sys.stderr, flush=True)


def run_plan(args: argparse.Namespace) -> int:
    """``vbp-asp plan``: plan one problem, print the IPC plan (or JSON).

    In a real process the whole run, loading included, is watched by
    :func:`vbp_asp.cli.deadline.hard_deadline`, so ``--timeout`` holds even while
    clingo grounds a big program; the run is anytime, so when the watchdog
    fires after a complete plan was found, that plan is the answer (``solved``).
    """
    started = time.monotonic()
    records: list[ViewResult] = []
    best: list[PlanResult] = []  # the last complete plan announced
    loaded: dict[str, ViewSpec] = {}  # the views, once read (the watchdog may fire before)
    derived: dict[str, Any] = {}
    explanation: dict[str, Any] | None = None
    final: list[PlanResult] = []  # the run's own result, once it has one
    programs: list[tuple[ViewProgram, ViewResult]] = []  # for --keep-programs, --report
    # The view being solved (the planner's "view" events); its count once the views are read.
    heartbeat = Heartbeat(1, _err)

    def expired() -> int:
        if final:
            return _answer(args, final[0], derived, loaded.get("views"), programs=programs,
                           found=best)
        where = (f"the time limit of {args.timeout:g}s ran out in view {heartbeat.view} "
                 f"while clingo was grounding (grounding cannot be interrupted)")
        if best:
            result = replace(best[-1], status=Status.SOLVED, seconds=time.monotonic() - started,
                             reason=f"{where}; the best plan found before")
        else:
            result = PlanResult(Status.TIMEOUT, reason=where, views=list(records),
                                seconds=time.monotonic() - started, stopped=Stop.TIME_LIMIT)
        return _answer(args, result, derived, loaded.get("views"), programs=programs,
                       found=best)

    limit = run_limit(args.timeout, real_process=not args.in_process)
    with hard_deadline(limit, expired, enabled=not args.in_process) as deadline:
        task = load_task(args.domain, args.problem)
        if not task.is_strips and not args.quiet:
            _err(f"note: {ADL_NOTE}")
        derive_started = time.perf_counter()
        views, hierarchy = resolve_views(args.views, task)
        loaded["views"] = views
        derived.update(_derived_json(hierarchy, time.perf_counter() - derive_started))
        if hierarchy is not None and not args.quiet:
            _err(f"views: {derived['views']} derived in {derived['seconds'] * 1000:.1f} ms "
                 f"({' | '.join('+'.join(g) for g in derived['groups'])})"
                 + (f"; {hierarchy.note}" if hierarchy.note else ""))
        # What is left of the whole process's limit now that the task is loaded.
        options = replace(_plan_options(args), timeout=run_limit(
            args.timeout, real_process=not args.in_process))
        expand_modes(options.modes, len(views.views))
        keep = Path(args.keep_programs) if args.keep_programs else None
        if keep is not None:
            keep.mkdir(parents=True, exist_ok=True)

        heartbeat.view_count = len(views.views)

        stats = any(a == "--stats" or a.startswith("--stats=") for a in args.clingo_args)

        def on_view(record: ViewResult) -> None:
            records.append(record)
            if stats:  # asked of clingo: on stderr, so stdout stays the plan
                _err(clingo_stats_line(record))
            if not args.quiet:
                _err(view_progress(record, len(views.views)))
                heartbeat.said()

        def on_plan(found: PlanResult) -> None:
            best.append(found)
            if not args.quiet:
                _err(f"plan: cost {found.cost}, validated on the full task, "
                     f"{found.seconds:.2f}s")
                heartbeat.said()

        def on_program(program: ViewProgram, record: ViewResult) -> None:
            if keep is not None or args.report:
                programs.append((program, record))

        with contextlib.nullcontext() if args.quiet else heartbeat:
            result = plan_task(task, views, options, on_view=on_view, on_program=on_program,
                               on_plan=on_plan, on_event=heartbeat.event)
        if keep is not None:
            _keep_programs(keep, programs, result)
        if _explains(args, result):
            final.append(result)  # the answer, should the explanation overrun
            left = (run_limit(args.timeout, real_process=True) if not args.in_process
                    else None if args.timeout is None
                    else args.timeout - (time.monotonic() - started))
            from vbp_asp.cli.explain import explanation_json

            explanation = explanation_json(task, left, options.solver, views)
        deadline.finish()
    return _answer(args, result, derived, views, explanation, programs, best)


def _explains(args: argparse.Namespace, result: PlanResult) -> bool:
    """Whether ``result`` gets a minimal conflict: unsolvable, with JSON or a
    report to hold it, and ``--no-explain`` not given."""
    return result.status is Status.UNSOLVABLE and bool(args.json or args.report) \
        and not args.no_explain


def _derived_json(hierarchy: Hierarchy | None, seconds: float) -> dict[str, Any]:
    """The ``derived_views`` record of ``--json`` (empty without ``--views auto``):
    how many views, each view's new groups, the derivation's seconds, its note."""
    if hierarchy is None:
        return {}
    views, before = [], set()
    for names in hierarchy.view_groups():
        views.append([g for g in names if g not in before])
        before.update(names)
    return {"views": hierarchy.view_count, "groups": views, "seconds": round(seconds, 6),
            "note": hierarchy.note}


def _answer(args: argparse.Namespace, result: PlanResult, derived: dict[str, Any],
            views: ViewSpec | None, explanation: dict[str, Any] | None = None,
            programs: list[tuple[ViewProgram, ViewResult]] | None = None,
            found: Sequence[PlanResult] = ()) -> int:
    """Print ``result`` as ``plan`` does (JSON or the plan, the plan file, the
    status line, the ``--report`` page, with the pins of ``programs``) and return
    its exit code; ``derived``, the views' group names, an unsolvable run's
    ``explanation`` and the cost and time of each complete plan ``found`` as the
    run went (``plans_found``: the anytime trace) go into the JSON."""
    inputs = {"domain": args.domain, "problem": args.problem, "views": args.views}
    if args.report:
        from vbp_asp.cli.html_report import recorded_pins, write_report

        write_report(args.report, result, views, inputs, recorded_pins(programs or ()),
                     explanation=explanation)
    if args.json:
        record = result_json(result, views, inputs)
        if derived:
            record["derived_views"] = derived
        if explanation is not None:
            record["explanation"] = explanation
        record["plans_found"] = [{"cost": plan.cost, "seconds": round(plan.seconds, 4)}
                                 for plan in found]
        print(json.dumps(record, indent=2))
    if result.status.has_plan:
        text = format_plan(result.plan, result.cost or 0, result.unit_cost)
        if args.plan_file:
            write_atomic(args.plan_file, text)
        if not args.json:
            print(text, end="" if text.endswith("\n") else "\n")
    if not args.quiet:
        tail = f": {result.reason}" if result.reason else ""
        _err(f"status: {result.status}{tail} ({result.seconds:.2f}s)")
    return exitcodes.BY_STATUS[str(result.status)]


def run_catalog_command(args: argparse.Namespace) -> int:
    """``vbp-asp catalog``: run (or ``--export``) every goal of a catalog."""
    from vbp_asp.cli.explain import explanation_json
    from vbp_asp.vbp.catalog import export_file_name, load_catalog, run_catalog

    catalog = load_catalog(args.catalog)
    if args.export and args.report:
        raise OptionError("--report writes the reports of a run; --export does not plan")
    if args.export:
        from vbp_asp.pddl.writer import problem_to_pddl

        out = Path(args.export)
        out.mkdir(parents=True, exist_ok=True)
        for entry in catalog.entries:
            write_atomic(out / export_file_name(entry), problem_to_pddl(catalog.task_for(entry)))
        _err(f"wrote {len(catalog.entries)} problems to {out}")
        return exitcodes.SOLVED
    options = _plan_options(args)
    only = tuple(x.strip() for x in args.only.split(",") if x.strip())
    unknown = [x for x in only if x not in {e.id for e in catalog.entries}]
    if unknown:
        raise OptionError(f"--only names unknown goal ids: {', '.join(unknown)}")
    catalog.check_modes(options.modes, only)
    pages: list[dict[str, Any]] = []
    explained: dict[str, dict[str, Any]] = {}  # goal id: its explanation (unsolvable goals)

    def on_result(run: CatalogRun) -> None:
        if _explains(args, run.result):
            explained[run.entry.id] = explanation_json(
                catalog.task_for(run.entry), args.timeout, options.solver,
                catalog.views_for(run.entry))
        if args.report:
            _report_goal(Path(args.report), catalog, run, pages, args.catalog,
                         explained.get(run.entry.id))
        if not args.quiet:
            mark = "ok" if run.as_expected else "UNEXPECTED"
            cost = "-" if run.result.cost is None else run.result.cost
            _err(f"goal {run.entry.id}: {run.result.status} cost {cost} "
                 f"{run.result.seconds:.2f}s [{mark}]")

    runs = run_catalog(catalog, options, on_result=on_result, only=only)
    if args.json:
        print(json.dumps([{"id": r.entry.id, "expect": r.entry.expect,
                           "as_expected": r.as_expected,
                           **result_json(r.result, catalog.views_for(r.entry),
                                         {"catalog": args.catalog, "goal": r.entry.id}),
                           **({"explanation": explained[r.entry.id]}
                              if r.entry.id in explained else {})}
                          for r in runs], indent=2))
    else:
        rows = []
        for r in runs:
            view_costs = "/".join("-" if v.cost is None else str(v.cost) for v in r.result.views)
            rows.append([r.entry.id, r.result.status, "-" if r.result.cost is None else r.result.cost,
                         view_costs or "-", f"{r.result.seconds:.2f}",
                         r.entry.expect, "yes" if r.as_expected else "NO"])
        print(table(["goal", "status", "cost", "view costs", "seconds", "expected", "ok"], rows))
    return exitcodes.SOLVED if all(r.as_expected for r in runs) else exitcodes.FAILED


def _report_goal(out: Path, catalog: Catalog, run: CatalogRun, pages: list[dict[str, Any]],
                 catalog_path: str, explanation: dict[str, Any] | None = None) -> None:
    """``catalog --report DIR``: the goal's page, and the index of the pages so far
    (rewritten after each goal, so a stopped run leaves a working index)."""
    from vbp_asp.cli.html_report import index_html, report_file_name, write_report
    from vbp_asp.vbp.catalog import export_file_name

    entry, result = run.entry, run.result
    out.mkdir(parents=True, exist_ok=True)
    name = report_file_name(export_file_name(entry))
    write_report(out / name, result, catalog.views_for(entry),
                 {"catalog": catalog_path, "goal": entry.id, "description": entry.description},
                 title=f"vbp-asp: goal {entry.id}", explanation=explanation)
    pages.append({"id": entry.id, "description": entry.description, "status": str(result.status),
                  "cost": result.cost, "seconds": result.seconds, "expect": entry.expect,
                  "as_expected": run.as_expected, "file": name})
    write_atomic(out / "index.html", index_html(catalog_path, pages))


def program_horizon(outcome: SolveOutcome, mode: str) -> int:
    """The horizon a view's program is written at: the one the solver reached and,
    in mode O, at least the plan's length (a state-space search may settle the
    optimum before clingo grounds that far; horizon h holds every plan of at most
    h steps, so plain clingo then finds the same cost)."""
    return max(1, outcome.stats.horizon, len(outcome.plan) if mode.upper() == "O" else 0)


def run_views(args: argparse.Namespace) -> int:
    """``vbp-asp views DOMAIN [PROBLEM]``: print (or write) the derived views file."""
    if args.problem:
        task, source = load_task(args.domain, args.problem), f"{args.domain} and {args.problem}"
        hierarchy = derive_hierarchy(task)
    else:
        task, source = load_domain(args.domain), f"{args.domain} (no problem: no goal)"
        hierarchy = derive_hierarchy(task, goal_directed=False)
    text = hierarchy_yaml(hierarchy, source)
    if args.output:
        write_atomic(args.output, text)
    else:
        sys.stdout.write(text)
    if not args.quiet:
        _err(f"derived {hierarchy.view_count} view{'s' if hierarchy.view_count > 1 else ''}"
             + (f"; {hierarchy.note}" if hierarchy.note else ""))
    return exitcodes.SOLVED


def run_decode(args: argparse.Namespace) -> int:
    """``vbp-asp decode DOMAIN PROBLEM [ANSWER]``: clingo's answer of a compiled
    program (a file, or standard input) as an IPC plan."""
    from vbp_asp.pddl.answer import plan_of_answer

    task = load_task(args.domain, args.problem)
    plan = plan_of_answer(read_text(args.answer), task, display_name(args.answer))
    text = format_plan(plan, task.plan_cost(plan), task.unit_cost)
    if args.output:
        write_atomic(args.output, text)
    else:
        sys.stdout.write(text)
    return exitcodes.SOLVED


def run_compile(args: argparse.Namespace) -> int:
    """``vbp-asp compile``: one view's self-contained ASP program (clingo pipeline)."""
    from vbp_asp.vbp.pinfile import read_offer

    task = load_task(args.domain, args.problem)
    views, _ = resolve_views(args.views, task)
    mode = expand_modes(args.mode, 1)
    index = args.view or len(views.views)
    if index > len(views.views):
        raise OptionError(f"--view {index}: there are only {len(views.views)} views")
    offer, nogoods = read_offer(args.pins, task) if args.pins else (None, ())
    if offer is None and index > 1:
        raise OptionError(f"--view {index} needs --pins (written by 'vbp-asp plan "
                          f"--keep-programs DIR' as DIR/view-{index}.pins.json)")
    program = view_program(task, views.views[index - 1], offer, mode, nogoods)
    horizon = args.horizon
    if horizon is None:
        # Mode S: the first horizon with a plan (the makespan), not wherever the
        # time-bounded cost improvement stopped, so the program is reproducible.
        outcome = solve(program.filtered.task, mode, pins=program.pins,
                        options=SolverOptions(timeout=args.timeout, s_improve_conflicts=0))
        if not outcome.status.has_plan:
            _err(f"note: the view has no plan ({outcome.status}: {outcome.reason}); "
                 f"writing it at horizon {max(1, outcome.stats.horizon)}")
        horizon = program_horizon(outcome, mode)
    text = program.text(horizon)
    if args.output:
        write_atomic(args.output, text)
    else:
        sys.stdout.write(text)
    return exitcodes.SOLVED


def run_validate(args: argparse.Namespace) -> int:
    """``vbp-asp validate``: simulate a plan on the full task."""
    task = load_task(args.domain, args.problem)
    steps = parse_plan_positions(read_text(args.plan), args.plan)
    plan = [step for step, _ in steps]
    report = validate_plan(task, plan)
    if report.valid:
        kind = "unit cost" if task.unit_cost else "general cost"
        print(f"plan valid: {len(plan)} steps, cost = {report.cost} ({kind})")
        return exitcodes.SOLVED
    # The failing step's position; a missed goal points at the last step (or 1:1).
    if report.step is not None:
        where = steps[report.step - 1][1]
    else:
        where = steps[-1][1] if steps else SourcePos(args.plan, 1, 1)
    print(f"{where}: error: plan invalid: {report.message}", file=sys.stderr)
    return exitcodes.PLAN_INVALID


def run_encodings(args: argparse.Namespace) -> int:
    """``vbp-asp encodings``: the encoding files a plain clingo call needs."""
    from vbp_asp.asp.encodings import encoding_files

    mode = expand_modes(args.mode, 1)
    print(" ".join(str(p) for p in encoding_files(mode, strips=not args.adl)))
    return exitcodes.SOLVED
