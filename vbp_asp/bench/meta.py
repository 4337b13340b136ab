"""Options of ``vbp-asp bench`` and the header facts of a run (machine, versions, command).

:func:`parse_options` turns the argument list into a frozen :class:`BenchOptions`
and raises :class:`~vbp_asp.errors.OptionError` for anything malformed (an
unknown suite or configuration, a bad number, a missing catalog or IPC folder).
"""

from __future__ import annotations

import argparse
import datetime
import hashlib
import importlib.metadata
import os
import platform
import shlex
import statistics
import subprocess
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from vbp_asp.argtypes import positive_float, whole_number
from vbp_asp.asp.encodings import encodings_dir
from vbp_asp.bench.model import FD_CONFIGS, FD_DEFAULT, VARIANTS, VBP_CONFIGS, is_fd
from vbp_asp.bench.runners import fd_version, find_fd_driver
from vbp_asp.bench.suites import IPC_SETS, check_file, default_catalog, default_ipc_dir
from vbp_asp.errors import OptionError

SUITES = ("kitchen", "ipc", "scaling")
#: Suites run only when named (``--suite all`` is the three above).
EXTRA_SUITES = ("mutations",)
SCALE_CONFIGS = ("OSO", "SSO", "S", "lama-first")
SCALE_GOALS = ("4", "1", "3", "0+2")
SCALE_TYPES = ("a_food", "a_tea_bag", "a_container")


@dataclass(frozen=True)
class BenchOptions:
    """Everything one ``vbp-asp bench`` run needs (see ``vbp-asp bench --help``)."""

    suites: frozenset[str]
    catalog: str
    configs: tuple[str, ...] = VBP_CONFIGS
    fd_configs: tuple[str, ...] = ()
    fd_wanted: bool = True
    fd_driver: str | None = None
    timeout: float = 20.0
    repeat: int = 1
    only: tuple[str, ...] = ()
    out: str = "bench-out"
    ipc_dir: str = ""
    ipc_sets: tuple[str, ...] = ("regression",)
    scale_goals: tuple[str, ...] = SCALE_GOALS
    scale_max: int = 4
    scale_types: tuple[str, ...] = SCALE_TYPES
    scale_configs: tuple[str, ...] = SCALE_CONFIGS
    mutations: int = 20
    mutation_seed: int = 0
    plan_args: tuple[str, ...] = field(default=())
    report_only: bool = False
    quiet: bool = False

    @property
    def all_configs(self) -> tuple[str, ...]:
        """Every configuration in column order: Fast Downward first, then vbp-asp."""
        names = [*self.fd_configs, *self.configs,
                 *(c for c in self.scale_configs if not is_fd(c) and "scaling" in self.suites)]
        return tuple(dict.fromkeys(names))


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # type: ignore[override]
        raise OptionError(f"{message} (see 'vbp-asp bench --help')")


def _split(text: str) -> tuple[str, ...]:
    return tuple(x.strip() for x in text.split(",") if x.strip())


_count = whole_number(1)


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="vbp-asp bench", description="vbp-asp and Fast Downward side by side.")
    p.add_argument("--suite", default="kitchen", choices=(*SUITES, *EXTRA_SUITES, "all"),
                   help="kitchen catalog (Table II), IPC instances, grown kitchen scenes, or all "
                        "(default kitchen)")
    p.add_argument("--catalog", default=None, help="goal catalog (default: domains/kitchen)")
    p.add_argument("--configs", default=None,
                   help="vbp-asp mode strings; one letter = single view (no VBP), one letter "
                        "per view = VBP, optionally /VARIANT for the chain, the pins, derived "
                        f"views or clingo alone ({', '.join(VARIANTS)}; e.g. SSS/strict, "
                        "OSO/clingo) "
                        f"(default {','.join(VBP_CONFIGS)})")
    p.add_argument("--fd", dest="fd", action="store_true", default=True,
                   help="also run Fast Downward (default; skipped if not installed)")
    p.add_argument("--no-fd", dest="fd", action="store_false", help="vbp-asp only")
    p.add_argument("--fd-configs", default=",".join(FD_DEFAULT),
                   help=f"Fast Downward configurations (default {','.join(FD_DEFAULT)}; "
                        f"also seq-opt-blind, for conditional effects and axioms)")
    p.add_argument("--timeout", type=positive_float, default=20.0, help="seconds per run (default 20)")
    p.add_argument("--repeat", type=_count, default=1, help="repetitions (medians reported)")
    p.add_argument("--only", default="", help="comma-separated goal ids / IPC keys or domains")
    p.add_argument("--out", default="bench-out", help="output folder (default bench-out)")
    p.add_argument("--ipc-dir", default=None, help="folder with reference.csv "
                                                   "(default ../shared/benchmarks)")
    p.add_argument("--ipc-set", default="regression", choices=(*IPC_SETS, "both"),
                   help="rows of reference.csv to run (default regression)")
    p.add_argument("--scale-goals", default=None,
                   help="catalog goals of the scaling suite (default: those of --only, "
                        f"else {','.join(SCALE_GOALS)})")
    p.add_argument("--scale-max", type=_count, default=4,
                   help="largest scene copy count k (default 4)")
    p.add_argument("--scale-types", default=",".join(SCALE_TYPES),
                   help="object types copied when the scene grows")
    p.add_argument("--scale-configs", default=None,
                   help="configurations of the scaling suite (default: those of --configs "
                        f"and lama-first, else {','.join(SCALE_CONFIGS)})")
    p.add_argument("--mutations", type=_count, default=20,
                   help="tasks of the mutations suite: catalog goals with a schema and/or "
                        "initial atoms removed (default 20)")
    p.add_argument("--mutation-seed", type=whole_number(0), default=0,
                   help="seed of the mutations suite (default 0)")
    p.add_argument("--plan-args", default="", metavar="'ARGS'",
                   help="extra options for every 'vbp-asp plan' run")
    p.add_argument("--report-only", action="store_true",
                   help="rebuild report.md and plots from OUT/runs.csv")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress lines on stderr")
    return p


def _check_vbp(configs: Sequence[str], what: str) -> None:
    for config in configs:
        if is_fd(config):
            continue
        modes, _, variant = config.partition("/")
        if not modes or any(c not in "SO" for c in modes):
            raise OptionError(f"{what}: '{config}' is neither a mode string of S and O nor "
                              f"one of {', '.join(FD_CONFIGS)}")
        if variant and variant not in VARIANTS:
            raise OptionError(f"{what}: '{config}': unknown variant '{variant}' (one of "
                              f"{', '.join(VARIANTS)})")
        if variant == "auto" and len(modes) > 1:
            raise OptionError(f"{what}: '{config}': the derived views differ per instance, "
                              f"so /auto takes one mode letter for all views (S/auto, O/auto)")


def _vbp_name(config: str) -> str:
    """A configuration as given, its mode string upper-cased (``sss/strict`` ->
    ``SSS/strict``); Fast Downward's names unchanged."""
    if is_fd(config):
        return config
    modes, slash, variant = config.partition("/")
    return modes.upper() + slash + variant.lower()


def parse_options(argv: Sequence[str]) -> BenchOptions | None:
    """The options of ``argv``; None after ``--help`` was printed."""
    try:
        args = build_parser().parse_args(list(argv))
    except SystemExit:
        return None
    suites = frozenset(SUITES if args.suite == "all" else (args.suite,))
    named = [_vbp_name(c) for c in _split(args.configs or ",".join(VBP_CONFIGS))]
    configs = tuple(c for c in named if not is_fd(c))
    # A Fast Downward name among --configs is one more FD configuration.
    fd_names = tuple(dict.fromkeys([*_split(args.fd_configs), *(c for c in named if is_fd(c))]))
    # The scaling suite follows --configs and --only unless given its own.
    scale_named = _split(args.scale_configs) if args.scale_configs is not None else (
        (*named, *(c for c in SCALE_CONFIGS if is_fd(c))) if args.configs else SCALE_CONFIGS)
    scale_configs = tuple(dict.fromkeys(_vbp_name(c) for c in scale_named))
    only = _split(args.only)
    scale_goals = _split(args.scale_goals) if args.scale_goals is not None else (
        only or SCALE_GOALS)
    _check_vbp(configs, "--configs")
    _check_vbp(scale_configs, "--scale-configs")
    unknown = [c for c in fd_names if c not in FD_CONFIGS]
    if unknown:
        raise OptionError(f"--fd-configs: unknown configuration(s) {', '.join(unknown)} "
                          f"(known: {', '.join(FD_CONFIGS)})")
    if not configs:
        raise OptionError("--configs: give at least one mode string")
    driver = find_fd_driver() if args.fd else None
    catalog = args.catalog or default_catalog()
    if suites & {"kitchen", "scaling", "mutations"}:
        if catalog is None:
            raise OptionError("no goal catalog found: give --catalog FILE")
        check_file(catalog, "--catalog")
    ipc_dir = args.ipc_dir or str(default_ipc_dir() or "")
    if "ipc" in suites and not os.path.isfile(os.path.join(ipc_dir, "reference.csv")):
        raise OptionError(f"no reference.csv in '{ipc_dir or '../shared/benchmarks'}' "
                          f"(use --ipc-dir)")
    try:
        plan_args = tuple(shlex.split(args.plan_args))
    except ValueError as exc:
        raise OptionError(f"--plan-args: {exc}") from None
    return BenchOptions(
        suites=suites, catalog=catalog or "", configs=configs,
        fd_configs=fd_names if driver else (), fd_wanted=args.fd, fd_driver=driver,
        timeout=args.timeout, repeat=args.repeat, only=only, out=args.out,
        ipc_dir=ipc_dir, ipc_sets=IPC_SETS if args.ipc_set == "both" else (args.ipc_set,),
        scale_goals=scale_goals, scale_max=args.scale_max,
        scale_types=_split(args.scale_types), scale_configs=scale_configs,
        mutations=args.mutations, mutation_seed=args.mutation_seed, plan_args=plan_args, report_only=args.report_only,
        quiet=args.quiet)


def _cpu_model() -> str:
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as handle:
            for line in handle:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def _ram() -> str:
    try:
        with open("/proc/meminfo", encoding="utf-8") as handle:
            for line in handle:
                if line.startswith("MemTotal:"):
                    return f"{int(line.split()[1]) / 1024 / 1024:.1f} GiB"
    except OSError:
        pass
    return "unknown"


def _version(package: str) -> str:
    try:
        return importlib.metadata.version(package)
    except importlib.metadata.PackageNotFoundError:
        return "not installed"


def source_fingerprint() -> str:
    """SHA-256 (12 hex digits) of the planner's sources and encodings, benchmark excluded.

    Ties a report to the exact code it measured even in an uncommitted tree.
    """
    package = Path(__file__).resolve().parents[1]
    files = sorted(p for p in package.rglob("*.py") if p.parent.name not in ("bench", "fuzz"))
    files += sorted(encodings_dir().glob("*.lp"))
    digest = hashlib.sha256()
    for path in files:
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:12]


def load_average() -> str:
    """The 1/5/15-minute load averages (other work on the machine skews the times)."""
    try:
        return " / ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:
        return "unknown"


#: Runs behind each start-up median (:func:`startup_seconds`).
STARTUP_RUNS = 7


def startup_seconds() -> dict[str, float]:
    """Median wall seconds of a bare Python process (``python``) and of the
    package's command line imported in one beyond that (``imports``), so that the
    stages table splits the time outside the planner (the planner runs are
    ``python -m vbp_asp.cli plan ...``)."""

    def median(code: str) -> float:
        times = []
        for _ in range(STARTUP_RUNS):
            began = time.perf_counter()
            subprocess.run([sys.executable, "-c", code], check=True)
            times.append(time.perf_counter() - began)
        return statistics.median(times)

    python = median("pass")
    return {"python": round(python, 4),
            "imports": round(max(0.0, median("import vbp_asp.cli.commands") - python), 4)}


def machine_meta(options: BenchOptions, command: str) -> dict[str, object]:
    """The header facts of a run (stored as ``meta.json`` next to ``runs.csv``)."""
    import clingo

    import vbp_asp

    versions = {"python": platform.python_version(), "clingo": clingo.__version__,
                "vbp-asp": f"{vbp_asp.__version__} (sources {source_fingerprint()})",
                "up-fast-downward": _version("up-fast-downward")}
    if options.fd_driver:
        versions["Fast Downward"] = fd_version(options.fd_driver).removeprefix("Fast Downward ")
    return {
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "command": command,
        "machine": {"cpus": os.cpu_count(), "cpu_model": _cpu_model(), "ram": _ram(),
                    "system": platform.platform()},
        "versions": versions,
        "load_before": load_average(),
        "startup": startup_seconds(),
        "limit": options.timeout,
        "repeat": options.repeat,
        "suites": sorted(options.suites),
        "configs": list(options.all_configs),
    }
