"""A seeded mutation fuzzer of the ``vbp-asp`` command line (SPEC §9: bad input).

Each case takes one shipped input set (:mod:`vbp_asp.fuzz.targets`), mutates
one or more of its files (:mod:`vbp_asp.fuzz.mutations`) -- tokens and
brackets deleted, duplicated or swapped, names swapped or re-cased, numbers
changed, random and invalid UTF-8 bytes inserted, deep nesting, truncation,
empty files -- writes them to a fresh directory (:mod:`vbp_asp.fuzz.cases`)
and runs :func:`vbp_asp.cli.main` on them *in process* in a worker process
(:mod:`vbp_asp.fuzz.worker`), which a watchdog here kills when a case runs
past its wall limit. Every outcome must be a plan that validates, a status,
one positioned error line, a rejected plan, or a clean exit 0
(:mod:`vbp_asp.fuzz.verdict`); anything else, and a hang, is a failure.

Run ``python -m vbp_asp.fuzz --cases N --seed S`` (``--long``: 10 000 cases);
``--case I`` replays one case and ``--keep DIR`` keeps the files of failing
cases.
"""

from __future__ import annotations

import argparse
import multiprocessing
import shutil
import sys
import tempfile
import time
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from multiprocessing.connection import wait
from pathlib import Path

from vbp_asp.fuzz.cases import Case, make_case
from vbp_asp.fuzz.targets import Target, load_targets
from vbp_asp.fuzz.verdict import Outcome, classify
from vbp_asp.fuzz.worker import Worker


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
        workers = [Worker(context) for _ in range(max(1, jobs))]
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
                            workers[i] = Worker(context)
                            continue
                        _finish(report, classify(w.case, runs, w.case_dir), w.case_dir, keep)
                        w.case = None
                        if progress is not None:
                            progress(report)
                    elif time.monotonic() - w.started > limit:
                        outcome = Outcome(w.case, "failure", f"hang: no answer after {limit:g}s")
                        _finish(report, outcome, w.case_dir, keep)
                        w.stop()
                        workers[i] = Worker(context)
                        if progress is not None:
                            progress(report)
        finally:
            for w in workers:
                w.stop()
    report.seconds = time.monotonic() - started
    return report


def _start(worker: Worker, case: Case, tmp: Path) -> None:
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
