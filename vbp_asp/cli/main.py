"""The ``vbp-asp`` command line (SPEC §6): plan, catalog, views, compile, decode, explain,
validate, encodings, bench.

Every input error is printed as one ``path:line:col: error: ...`` line on stderr
and mapped to the exit codes of :mod:`vbp_asp.cli.exitcodes`; no traceback reaches
the user except for internal errors, which exit with 40.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import logging
import os
import shlex
import signal
import sys
import threading
import traceback
from collections.abc import Iterator, Sequence
from types import FrameType

from vbp_asp.argtypes import positive_float, whole_number
from vbp_asp.cli import exitcodes
from vbp_asp.cli.deadline import interrupted_message, signal_escalation
from vbp_asp.errors import OptionError, UnsupportedFeatureError, VbpError
from vbp_asp.solver.options import DEFAULTS
from vbp_asp.vbp.options import CHAINS, PINS, PlanOptions

log = logging.getLogger("vbp_asp")


class _Parser(argparse.ArgumentParser):
    """argparse that raises OptionError instead of exiting with code 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        raise OptionError(f"{message} (see 'vbp-asp {self.prog.split()[-1]} --help')"
                          if " " in self.prog else message)


_positive_int = whole_number(1)
_non_negative_int = whole_number(0)


def _add_solver_options(cmd: argparse.ArgumentParser, default_modes: str) -> None:
    cmd.add_argument("--modes", default=default_modes,
                     help="one letter per view, S (fast) or O (proven minimal cost); "
                          f"one letter for all views (default {default_modes}); every "
                          "view O proves the task's optimum through the views")
    cmd.add_argument("--timeout", type=positive_float, default=None,
                     help="time limit in seconds for the whole run (per goal for catalog)")
    cmd.add_argument("--max-horizon", type=_positive_int, default=DEFAULTS.max_horizon,
                     help="largest horizon (steps) tried per view "
                          f"(default {DEFAULTS.max_horizon})")
    cmd.add_argument("--seed", type=int, default=DEFAULTS.seed,
                     help=f"clingo's random seed (default {DEFAULTS.seed})")
    cmd.add_argument("--state-limit", type=_non_negative_int, default=DEFAULTS.state_limit,
                     help="states mode O's exhaustive search may visit, ~300 bytes each "
                          f"(default {DEFAULTS.state_limit}; 0: clingo's horizon proof only)")
    cmd.add_argument("--pins", choices=PINS, default=PlanOptions.pins,
                     help="what MODIFY pins of a view's plan: its steps (plan, Algorithm 1), "
                          "its steps and the other plans of the view within its cost "
                          "(union), or the steps first and then, where a union offered "
                          "more, the unions too, the cheaper plan kept (both); default: "
                          "union with --chain recover, plan with --chain strict")
    cmd.add_argument("--chain", choices=CHAINS, default=PlanOptions.chain,
                     help="recover: a view without a plan sends the chain back to the view "
                          "before, with a nogood on its plan, and the full task is the last "
                          "resort; strict: the paper's one-shot Algorithm 1 "
                          f"(default {PlanOptions.chain})")
    cmd.add_argument("--backtracks", type=_non_negative_int, default=PlanOptions.backtracks,
                     help="most backtracks over the views before the full task is solved "
                          f"without MODIFY's restriction (default {PlanOptions.backtracks})")
    cmd.add_argument("--alternatives", type=_non_negative_int,
                     default=PlanOptions.alternatives,
                     help="abstract plans of view 1 refined after the first complete plan, "
                          f"the cheapest result kept (default {PlanOptions.alternatives})")
    cmd.add_argument("--clingo", default="", metavar="'ARGS'",
                     help="options passed to clingo, e.g. --clingo='--opt-strategy=usc'")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of every sub-command."""
    parser = _Parser(prog="vbp-asp", description="View-based planning on answer set programming.")
    parser.add_argument("--version", action="version", version="vbp-asp 0.1.0")
    common = _Parser(add_help=False)
    common.add_argument("-q", "--quiet", action="store_true", help="no progress on stderr")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    cmd = sub.add_parser("plan", parents=[common], help="plan one problem (the main job)")
    cmd.add_argument("domain")
    cmd.add_argument("problem")
    cmd.add_argument("--views", default=None,
                     help="views file (YAML), or 'auto': views derived from the domain and "
                          "the goal (see 'vbp-asp views'; a file named auto: ./auto); "
                          "without it: one view")
    _add_solver_options(cmd, "S")
    cmd.add_argument("--plan-file", default=None, help="also write the plan to this file")
    cmd.add_argument("--json", action="store_true", help="print the result as JSON")
    cmd.add_argument("--no-explain", action="store_true",
                     help="leave the minimal conflict out of the JSON of an unsolvable run "
                          "(see 'vbp-asp explain'; the benchmarks time planning alone)")
    cmd.add_argument("--keep-programs", default=None, metavar="DIR",
                     help="write each view's ASP program and pins to DIR")
    cmd.add_argument("--report", default=None, metavar="OUT.html",
                     help="also write a self-contained HTML report of the run")

    cmd = sub.add_parser("catalog", parents=[common], help="run every goal of a goal catalog")
    cmd.add_argument("catalog")
    _add_solver_options(cmd, "S")
    cmd.add_argument("--only", default="", help="comma-separated goal ids to run")
    cmd.add_argument("--json", action="store_true", help="print the results as JSON")
    cmd.add_argument("--no-explain", action="store_true",
                     help="leave the minimal conflicts of unsolvable goals out of the JSON "
                          "and the report (see 'vbp-asp explain')")
    cmd.add_argument("--export", default=None, metavar="DIR",
                     help="write each entry as a standalone PDDL problem instead of planning")
    cmd.add_argument("--report", default=None, metavar="DIR",
                     help="also write an HTML report per goal and an index.html to DIR")

    cmd = sub.add_parser("views", parents=[common],
                         help="derive views from a domain (and a problem's goal): a views file")
    cmd.add_argument("domain")
    cmd.add_argument("problem", nargs="?", default=None,
                     help="refines the views by its goal (without it: every fluent counts)")
    cmd.add_argument("-o", "--output", default=None, help="output file (default: stdout)")

    cmd = sub.add_parser("compile", parents=[common], help="write one view's self-contained ASP program")
    cmd.add_argument("domain")
    cmd.add_argument("problem")
    cmd.add_argument("--views", default=None, help="views file (YAML) or 'auto'")
    cmd.add_argument("--view", type=_positive_int, default=None, help="view number (1-based)")
    cmd.add_argument("--pins", default=None, help="pins file of the view (from --keep-programs)")
    cmd.add_argument("--mode", default="O", help="O (sequential) or S (parallel)")
    cmd.add_argument("--horizon", type=_positive_int, default=None,
                     help="horizon of the program (default: the one vbp-asp's solver reaches)")
    cmd.add_argument("--timeout", type=positive_float, default=None,
                     help="time limit for finding the default horizon")
    cmd.add_argument("-o", "--output", default=None, help="output file (default: stdout)")

    cmd = sub.add_parser("decode", parents=[common],
                         help="clingo's answer of a compiled program as an IPC plan")
    cmd.add_argument("domain")
    cmd.add_argument("problem")
    cmd.add_argument("answer", nargs="?", default="-",
                     help="clingo's text output (default: standard input)")
    cmd.add_argument("-o", "--output", default=None, help="plan file (default: stdout)")

    cmd = sub.add_parser("explain", parents=[common],
                         help="why a goal is unsolvable: a minimal conflict of goal literals")
    cmd.add_argument("domain")
    cmd.add_argument("problem")
    cmd.add_argument("--views", default="auto",
                     help="views whose earlier views serve as relaxations that can prove "
                          "a goal unsolvable (a views file; default auto: derived; none)")
    cmd.add_argument("--timeout", type=positive_float, default=None,
                     help="time limit in seconds (default 10)")
    cmd.add_argument("--seed", type=int, default=DEFAULTS.seed,
                     help=f"clingo's random seed (default {DEFAULTS.seed})")
    cmd.add_argument("--clingo", default="", metavar="'ARGS'", help="options passed to clingo")
    cmd.add_argument("--json", action="store_true", help="print the explanation as JSON")

    cmd = sub.add_parser("validate", parents=[common], help="check a plan against a task")
    cmd.add_argument("domain")
    cmd.add_argument("problem")
    cmd.add_argument("plan")

    cmd = sub.add_parser("encodings", parents=[common], help="print the encoding files (for plain clingo)")
    cmd.add_argument("--mode", default="O", help="O (sequential) or S (parallel)")
    cmd.add_argument("--adl", action="store_true",
                     help="those of a task with conditional effects or derived predicates")

    # Listed for --help only: _main hands "bench ARGS" to the benchmark's own parser.
    cmd = sub.add_parser("bench", parents=[common], help="benchmarks side by side with Fast Downward")
    cmd.add_argument("args", nargs=argparse.REMAINDER)
    return parser


#: The module and function behind each command.
_HANDLERS = {
    "plan": ("vbp_asp.cli.commands", "run_plan"),
    "catalog": ("vbp_asp.cli.commands", "run_catalog_command"),
    "views": ("vbp_asp.cli.commands", "run_views"),
    "compile": ("vbp_asp.cli.commands", "run_compile"),
    "decode": ("vbp_asp.cli.commands", "run_decode"),
    "explain": ("vbp_asp.cli.explain", "run_explain"),
    "validate": ("vbp_asp.cli.commands", "run_validate"),
    "encodings": ("vbp_asp.cli.commands", "run_encodings"),
}


def _configure_logging(quiet: bool) -> None:
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("%(message)s"))
    root = logging.getLogger("vbp_asp")
    root.handlers[:] = [handler]
    root.setLevel(logging.ERROR if quiet else logging.WARNING)
    root.propagate = False


def _raise_interrupt(signum: int, frame: FrameType | None) -> None:
    raise KeyboardInterrupt(signal.Signals(signum).name)


@contextlib.contextmanager
def _sigterm_interrupts() -> Iterator[None]:
    """While inside: SIGTERM raises KeyboardInterrupt in the main thread, like Ctrl-C,
    so that ``kill`` stops a run as cleanly as Ctrl-C does (atomic output files are
    not left half-written). The previous handler is restored on the way out. Off the
    main thread (where Python cannot install handlers) nothing changes."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGTERM, _raise_interrupt)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the console script; returns the exit code.

    ``argv`` None means the real command line (console script, ``python -m``):
    the process then ends at once, its output flushed, without the
    interpreter's teardown -- which frees every object and module one by one
    (~30 ms after a kitchen goal) and, after an interruption (exit code 20),
    would abort while a clingo search thread still runs. Every file the
    command writes is closed by then; a forked prover is reaped where it ends.
    """
    code = _main(argv)
    code = exitcodes.TIMEOUT if code == _INTERRUPTED else code
    if argv is None:
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()
            except (OSError, ValueError):  # a closed pipe or stream: nothing to flush to
                pass
        os._exit(code)
    return code


def _bench(argv: list[str]) -> int:
    """``vbp-asp bench ARGS``: the benchmark has its own option parser and error handling
    (:func:`vbp_asp.bench.run.command`, also behind ``python -m vbp_asp.bench``)."""
    from vbp_asp.bench.run import command

    return command(argv)


#: Internal marker returned by :func:`_main` for an interrupted run.
_INTERRUPTED = -1


def _main(argv: Sequence[str] | None) -> int:
    args_list = list(sys.argv[1:] if argv is None else argv)
    if args_list[:1] == ["bench"]:
        return _bench(args_list[1:])
    try:
        args = build_parser().parse_args(args_list)
    except OptionError as exc:
        print(exc.render(), file=sys.stderr)
        return exitcodes.INPUT_ERROR
    except SystemExit as exc:  # --help / --version
        return int(exc.code or 0)
    _configure_logging(args.quiet)
    # In process (tests, embedding) nothing may end the process: see vbp_asp.cli.deadline.
    args.in_process = argv is not None
    # Each command imports its module only when it runs: keeps --help fast and
    # ``plan`` free of what only ``explain`` needs.
    module, function = _HANDLERS[args.command]
    handler = getattr(importlib.import_module(module), function)
    try:
        args.clingo_args = _clingo_args(getattr(args, "clingo", ""))
        with _sigterm_interrupts(), signal_escalation(enabled=not args.in_process):
            return handler(args)
    except UnsupportedFeatureError as exc:
        print(exc.render(), file=sys.stderr)
        return exitcodes.UNSUPPORTED
    except VbpError as exc:
        print(exc.render(), file=sys.stderr)
        return exitcodes.INPUT_ERROR
    except KeyboardInterrupt as exc:
        print(interrupted_message(exc.args[0] if exc.args else None), file=sys.stderr)
        return _INTERRUPTED
    except Exception as exc:  # a bug: say so, with the traceback to report
        return _internal_error(exc)


def _clingo_args(text: str) -> tuple[str, ...]:
    """``--clingo='ARGS'`` split like a shell would; a bad quote is an option error."""
    try:
        return tuple(shlex.split(text)) if text else ()
    except ValueError as exc:
        raise OptionError(f"--clingo: {exc}") from None


def _internal_error(exc: BaseException) -> int:
    traceback.print_exception(exc, file=sys.stderr)
    print(f"error: internal error: {type(exc).__name__}: {exc} (a bug; please report it)",
          file=sys.stderr)
    return exitcodes.INTERNAL_ERROR
