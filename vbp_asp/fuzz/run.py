"""A seeded mutation fuzzer of the ``vbp-asp`` command line (SPEC §9: bad input).

Each case takes one shipped input set (a kitchen or IPC domain and problem, the
kitchen views file, the goal catalog, or a plan to validate), mutates one or
more of its files -- tokens and brackets deleted, duplicated or swapped, names
swapped or re-cased, numbers changed, random and invalid UTF-8 bytes inserted,
deep nesting, truncation, empty files -- writes them to a fresh directory and
runs :func:`vbp_asp.cli.main` on them *in process* in a worker process, which a
watchdog kills when a case runs past its wall limit. Every outcome must be one
of:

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
a half-written or stray output file, or a hang. Run ``python -m vbp_asp.fuzz
--cases N --seed S`` (``--long``: 10 000 cases); ``--case I`` replays one case
and ``--keep DIR`` keeps the files of failing cases.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import io
import multiprocessing
import os
import random
import re
import shutil
import sys
import tempfile
import time
import traceback
import typing
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from pathlib import Path

from vbp_asp.fuzz.mutations import mutate

ROOT = Path(__file__).resolve().parents[2]
BENCHMARKS = ROOT / ".." / "shared" / "benchmarks"

#: IPC instances small enough to plan in a fraction of a second: (domain, instance, weight).
IPC_INSTANCES = (
    ("blocksworld", 1, 3), ("blocksworld", 2, 2), ("blocksworld", 3, 2), ("blocksworld", 4, 1),
    ("blocksworld", 5, 1), ("blocksworld", 6, 1), ("miconic", 1, 3), ("miconic", 2, 2),
    ("miconic", 6, 1), ("visitall", 1, 2), ("visitall", 2, 1), ("logistics", 1, 1),
    ("logistics", 2, 1), ("rovers", 1, 1), ("rovers", 2, 1), ("elevators", 2, 0.5),
    ("childsnack", 1, 0.2),
)

#: Valid plans of some inputs, mutated for ``vbp-asp validate`` cases.
KNOWN_PLANS = {
    "kitchen": "(switch_on toaster)\n(get_out white_bread table robot_hand)\n"
               "(put_in white_bread toaster robot_hand)\n(use_toaster toaster white_bread)\n"
               "(get_out white_bread toaster robot_hand)\n(get_out plate table robot_hand)\n"
               "(put_in plate tray robot_hand)\n(put_in white_bread plate robot_hand)\n"
               "; cost = 8 (unit cost)\n",
    "blocksworld/instance-1": "(pick-up b)\n(stack b a)\n(pick-up c)\n(stack c b)\n"
                              "(pick-up d)\n(stack d c)\n; cost = 6 (unit cost)\n",
    "miconic/instance-1": "(up f0 f1)\n(board f1 p0)\n(down f1 f0)\n(depart f0 p0)\n"
                          "; cost = 4 (unit cost)\n",
}

POSITIONED_ERROR = re.compile(r"^.+:\d+:\d+: error: \S")
POSITIONED_WARNING = re.compile(r"^.+:\d+:\d+: warning: \S")
#: Errors about options rather than a file: documented without a position.
OPTION_ERRORS = (re.compile(r"^error: --only names unknown goal ids: "),
                 re.compile(r"^error: modes '\w+' has \d+ letters but there are \d+ views$"))
STATUS_CODES = {10: "unsolvable", 11: "failed", 20: "timeout"}


# -- inputs ------------------------------------------------------------------------------


@dataclass(frozen=True)
class Target:
    """One input set: ``files`` (case-relative path -> original bytes), the paths that
    may be mutated, and how to run it (``plan``, ``views``, ``catalog``, ``validate``)."""

    name: str
    command: str
    files: tuple[tuple[str, bytes], ...]
    mutable: tuple[str, ...]
    weight: float


def load_targets(root: Path = ROOT, benchmarks: Path = BENCHMARKS) -> list[Target]:
    """Every input set found under ``root`` (kitchen) and ``benchmarks`` (IPC)."""
    targets: list[Target] = []
    kitchen = root / "domains" / "kitchen"
    views = root / "views" / "kitchen.yaml"
    if (kitchen / "domain.pddl").is_file():
        dom, scene = (kitchen / "domain.pddl").read_bytes(), (kitchen / "scene.pddl").read_bytes()
        pddl = (("domain.pddl", dom), ("problem.pddl", scene))
        targets.append(Target("kitchen", "plan", pddl, ("domain.pddl", "problem.pddl"), 2))
        if views.is_file():
            targets.append(Target("kitchen views", "views", pddl + (("views.yaml", views.read_bytes()),),
                                  ("views.yaml",), 2))
            catalog = (("domains/kitchen/catalog.yaml", (kitchen / "catalog.yaml").read_bytes()),
                       ("domains/kitchen/domain.pddl", dom), ("domains/kitchen/scene.pddl", scene),
                       ("views/kitchen.yaml", views.read_bytes()))
            targets.append(Target("kitchen catalog", "catalog", catalog,
                                  ("domains/kitchen/catalog.yaml",) * 4
                                  + ("views/kitchen.yaml", "domains/kitchen/scene.pddl"), 3))
    for domain, number, weight in IPC_INSTANCES:
        folder = benchmarks / domain
        if (folder / f"instance-{number}.pddl").is_file():
            pddl = (("domain.pddl", (folder / "domain.pddl").read_bytes()),
                    ("problem.pddl", (folder / f"instance-{number}.pddl").read_bytes()))
            targets.append(Target(f"{domain}/instance-{number}", "plan", pddl,
                                  ("domain.pddl", "problem.pddl"), weight))
    for target in list(targets):
        if target.name in KNOWN_PLANS and target.command == "plan":
            files = target.files + (("plan.txt", KNOWN_PLANS[target.name].encode()),)
            targets.append(Target(f"{target.name} plan", "validate", files,
                                  ("plan.txt",) * 4 + target.mutable, 1.5))
    return targets


# -- cases -------------------------------------------------------------------------------


@dataclass(frozen=True)
class Case:
    """One fuzz case: files to write, the command line (``{dir}`` = the case
    directory), an optional follow-up (validation of the plan), and what to expect."""

    index: int
    target: str
    notes: tuple[str, ...]
    files: tuple[tuple[str, bytes], ...]
    argv: tuple[str, ...]
    followup: tuple[str, ...] = ()
    plan_file: str = ""
    may_write: tuple[str, ...] = ()


def make_case(index: int, seed: int, targets: Sequence[Target], timeout: float) -> Case:
    """Case ``index`` of run ``seed``: the same pair always gives the same case."""
    rng = random.Random(f"vbp-asp-fuzz:{seed}:{index}")
    target = rng.choices(targets, [t.weight for t in targets])[0]
    files = dict(target.files)
    notes: list[str] = []
    chosen = {rng.choice(target.mutable)}
    if rng.random() < 0.15:
        chosen.add(rng.choice(target.mutable))
    for path in sorted(chosen):
        files[path], what = mutate(rng, files[path])
        notes.extend(f"{path}: {n}" for n in what)
    d = "{dir}/"
    limits = ("--timeout", f"{timeout:g}", "--max-horizon", str(rng.choice((3, 6, 10))),
              "--modes", rng.choice("SO"))
    plan_file = f"{d}out.plan"
    if target.command in ("plan", "views"):
        argv: tuple[str, ...] = ("plan", f"{d}domain.pddl", f"{d}problem.pddl", *limits,
                                 "--plan-file", plan_file)
        if target.command == "views":
            argv += ("--views", f"{d}views.yaml")
        followup = ("validate", f"{d}domain.pddl", f"{d}problem.pddl", plan_file)
        return Case(index, target.name, tuple(notes), tuple(files.items()), argv, followup,
                    plan_file, ("out.plan",))
    if target.command == "validate":
        argv = ("validate", f"{d}domain.pddl", f"{d}problem.pddl", f"{d}plan.txt")
        return Case(index, target.name, tuple(notes), tuple(files.items()), argv)
    catalog = f"{d}domains/kitchen/catalog.yaml"
    if rng.random() < 0.75:
        argv = ("catalog", catalog, "--export", f"{d}export")
        return Case(index, target.name, tuple(notes), tuple(files.items()), argv,
                    may_write=("export",))
    argv = ("catalog", catalog, "--only", "0+1", *limits[:4])
    return Case(index, target.name, tuple(notes), tuple(files.items()), argv)


# -- running -----------------------------------------------------------------------------


@dataclass(frozen=True)
class Run:
    """What one ``main(argv)`` call did: exit code (None if it raised), output, time."""

    code: int | None
    stdout: str
    stderr: str
    escaped: str = ""
    seconds: float = 0.0


def run_cli(argv: Sequence[str]) -> Run:
    """``vbp_asp.cli.main(argv)`` in this process with stdout and stderr captured."""
    from vbp_asp.cli.main import main

    out, err = io.StringIO(), io.StringIO()
    started = time.monotonic()
    code: int | None = None
    escaped = ""
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(list(argv))
        except BaseException:  # noqa: BLE001 - anything escaping main is a finding
            escaped = traceback.format_exc()
    return Run(code, out.getvalue(), err.getvalue(), escaped, time.monotonic() - started)


def _worker(conn: Connection) -> None:
    """Worker process: run (argv, followup) requests until the pipe closes.

    File descriptors 1 and 2 go to a scratch file, so that anything written
    around Python's ``sys.stdout``/``sys.stderr`` (by C code) is seen too.
    """
    with tempfile.TemporaryFile() as raw:
        os.dup2(raw.fileno(), 1)
        os.dup2(raw.fileno(), 2)
        while True:
            try:
                argv, followup = conn.recv()
            except EOFError:
                return
            runs = [_with_raw(run_cli(argv), raw)]
            if followup and runs[0].code == 0:
                runs.append(_with_raw(run_cli(followup), raw))
            conn.send(runs)


def _with_raw(run: Run, raw: typing.BinaryIO) -> Run:
    """``run`` with what was written to the raw descriptors appended to its stderr."""
    raw.seek(0)
    extra = raw.read().decode("utf-8", "replace")
    raw.seek(0)
    raw.truncate()
    return dataclasses.replace(run, stderr=run.stderr + extra) if extra else run


@dataclass
class Outcome:
    """The verdict on one case: ``kind`` is plan, status, error, ok or failure."""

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


class _Worker:
    """A worker process with its pipe and the case it is running."""

    def __init__(self, context: multiprocessing.context.BaseContext) -> None:
        self.conn, child = multiprocessing.Pipe()
        self.process = context.Process(target=_worker, args=(child,), daemon=True)  # type: ignore[attr-defined]
        self.process.start()
        child.close()
        self.case: Case | None = None
        self.case_dir = Path()
        self.started = 0.0

    def stop(self) -> None:
        self.conn.close()
        self.process.kill()
        self.process.join()


@dataclass
class FuzzReport:
    """Counts per outcome kind (and per error message / status) and the failures."""

    counts: Counter[str] = field(default_factory=Counter)
    details: Counter[str] = field(default_factory=Counter)
    failures: list[Outcome] = field(default_factory=list)
    seconds: float = 0.0

    def summary(self) -> str:
        total = sum(self.counts.values())
        kinds = ", ".join(f"{k} {self.counts[k]}" for k in ("plan", "ok", "status", "rejected",
                                                           "error", "failure"))
        lines = [f"{total} cases in {self.seconds:.1f}s: {kinds}"]
        lines += [f"  {n:6d}  {what}" for what, n in self.details.most_common(25)]
        for f in self.failures:
            lines.append(f"FAILURE case {f.case.index} ({f.case.target}; "
                         f"{'; '.join(f.case.notes)}): {' '.join(f.case.argv)}\n{f.detail}")
        return "\n".join(lines)


def run_fuzz(cases: int | Sequence[int], seed: int = 0, timeout: float = 1.0,
             wall_limit: float | None = None, jobs: int = 1, keep: Path | None = None,
             targets: Sequence[Target] | None = None,
             progress: Callable[[FuzzReport], None] | None = None) -> FuzzReport:
    """Run ``cases`` (a count, or the indices to replay) and classify each one.

    ``wall_limit`` (default ``10 + 5 * timeout`` s) is the watchdog's limit per
    case: a worker still busy then is killed and the case counts as a hang.
    ``progress`` is called with the report so far after every finished case.
    """
    targets = list(targets if targets is not None else load_targets())
    if not targets:
        raise FileNotFoundError("no fuzz inputs found (domains/, views/, shared/benchmarks)")
    limit = wall_limit if wall_limit is not None else 10 + 5 * timeout
    todo = list(range(cases)) if isinstance(cases, int) else list(cases)
    todo.reverse()
    report = FuzzReport()
    context = multiprocessing.get_context("spawn")
    started = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="vbp-fuzz-") as tmp:
        workers = [_Worker(context) for _ in range(max(1, jobs))]
        try:
            while todo or any(w.case for w in workers):
                for w in workers:
                    if w.case is None and todo:
                        _start(w, make_case(todo.pop(), seed, targets, timeout), Path(tmp))
                busy = [w for w in workers if w.case is not None]
                ready = wait([w.conn for w in busy], timeout=0.2)
                for i, w in enumerate(workers):
                    if w.case is None:
                        continue
                    if w.conn in ready:
                        try:
                            runs = w.conn.recv()
                        except EOFError:
                            outcome = Outcome(w.case, "failure", "worker process died")
                            _finish(report, outcome, w.case_dir, keep)
                            w.stop()
                            workers[i] = _Worker(context)
                            continue
                        _finish(report, classify(w.case, runs, w.case_dir), w.case_dir, keep)
                        w.case = None
                        if progress is not None:
                            progress(report)
                    elif time.monotonic() - w.started > limit:
                        outcome = Outcome(w.case, "failure", f"hang: no answer after {limit:g}s")
                        _finish(report, outcome, w.case_dir, keep)
                        w.stop()
                        workers[i] = _Worker(context)
                        if progress is not None:
                            progress(report)
        finally:
            for w in workers:
                w.stop()
    report.seconds = time.monotonic() - started
    return report


def _start(worker: _Worker, case: Case, tmp: Path) -> None:
    case_dir = tmp / f"case-{case.index}"
    for rel, data in case.files:
        path = case_dir / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(data)
    expand = lambda args: tuple(a.replace("{dir}", str(case_dir)) for a in args)  # noqa: E731
    worker.conn.send((expand(case.argv), expand(case.followup)))
    worker.case, worker.case_dir, worker.started = case, case_dir, time.monotonic()


def _finish(report: FuzzReport, outcome: Outcome, case_dir: Path, keep: Path | None) -> None:
    report.counts[outcome.kind] += 1
    if outcome.kind == "failure":
        report.failures.append(outcome)
        if keep is not None:
            shutil.copytree(case_dir, keep / case_dir.name, dirs_exist_ok=True)
    else:
        report.details[f"{outcome.kind}: {outcome.detail}" if outcome.detail else outcome.kind] += 1
    shutil.rmtree(case_dir, ignore_errors=True)


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m vbp_asp.fuzz``: exit 0 if no case failed, 1 otherwise."""
    parser = argparse.ArgumentParser(prog="python -m vbp_asp.fuzz", description=__doc__.split("\n\n")[0])
    parser.add_argument("--cases", type=int, default=300, help="number of cases (default 300)")
    parser.add_argument("--long", action="store_true", help="at least 10 000 cases")
    parser.add_argument("--seed", type=int, default=0, help="seed of the run (default 0)")
    parser.add_argument("--timeout", type=float, default=1.0, help="--timeout of each plan (s)")
    parser.add_argument("--jobs", type=int, default=1, help="worker processes (default 1)")
    parser.add_argument("--case", type=int, action="append", default=None,
                        help="replay only this case index (repeatable)")
    parser.add_argument("--keep", type=Path, default=None, help="copy failing cases here")
    args = parser.parse_args(argv)
    count = max(args.cases, 10_000) if args.long else args.cases
    if args.keep is not None:
        args.keep.mkdir(parents=True, exist_ok=True)
    def progress(report: FuzzReport) -> None:
        done = sum(report.counts.values())
        if done % 500 == 0:
            kinds = " ".join(f"{k}={n}" for k, n in sorted(report.counts.items()))
            sys.stderr.write(f"{done}/{count} {kinds}\n")
            sys.stderr.flush()

    report = run_fuzz(args.case or count, seed=args.seed, timeout=args.timeout, jobs=args.jobs,
                      keep=args.keep, progress=progress)
    sys.stdout.write(report.summary() + "\n")
    return 1 if report.failures else 0
