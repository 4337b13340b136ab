"""The clingo command-line pipeline: one view as a self-contained program.

``vbp-asp compile`` (and ``plan --keep-programs``) write, for one view, the
task's facts and schema rules (``compiler.compile_task``), the facts the
driver adds once ``base`` is grounded (:func:`derived_facts`: the action
order mode S's encoding reads, the verified mutex groups and, in mode O, the
LM-cut landmarks), followed by the shipped encodings unrolled to a fixed
horizon (``fixed_horizon.unroll``), so that plain clingo, without vbp-asp's
incremental driver, finds the view's plan::

    vbp-asp compile domain.pddl problem.pddl -o view.lp
    python -m clingo view.lp            # every clingo option applies

The answer shows ``occurs/2``, ``picked/3`` (the member of a group of
interchangeable actions a chosen representative stands for,
``groups_show.lp``) and, in mode ``S``, the ``aid/2`` of each action that
occurs (the order that serialises a parallel step), so that ``vbp-asp decode``
turns it back into a plan (:mod:`vbp_asp.pddl.answer`).

The horizon is a ``#const`` (``-c horizon=N`` overrides it). In mode ``O`` a
horizon of at least the one the driver's proof reached gives the driver's
optimal cost, because horizon h holds every plan of at most h steps.
"""

from __future__ import annotations

from clingo import Symbol

from vbp_asp.asp.compiler import CompiledTask, compile_task
from vbp_asp.asp.encodings import encoding_files, encoding_path
from vbp_asp.asp.fixed_horizon import unroll_files
from vbp_asp.asp.grounding import landmark_facts, order_facts
from vbp_asp.asp.session import HorizonSession
from vbp_asp.asp.shots import SolveStats
from vbp_asp.search.lmcut import lmcut_of
from vbp_asp.task.model import Nogoods, Pins, Task


def program_text(task: Task, pins: Pins | None, mode: str, horizon: int,
                 nogoods: Nogoods = ()) -> str:
    """The self-contained fixed-horizon program of ``task`` under ``pins``."""
    compiled = compile_task(task, pins, nogoods)
    letter = mode.strip().upper()
    lines = [
        f"% vbp-asp view program: domain '{task.domain_name}', problem '{task.problem_name}', "
        f"mode {letter}.",
        "% Run: python -m clingo view.lp [-c horizon=N] [clingo options]",
        "",
    ]
    if compiled.false_static_goals:
        failed = ", ".join(str(lit) for lit in compiled.false_static_goals)
        lines += [f"% goal literals on static predicates are false: {failed}", "#false."]
    lines += [f"{symbol}." for symbol in compiled.facts]
    lines += [f"{symbol}." for symbol in derived_facts(task, compiled, letter)]
    lines += ["", compiled.rules]
    files = encoding_files(letter, compiled.strips)
    if compiled.strips:  # the member each chosen representative of a group stands for
        files.append(encoding_path("groups_show.lp"))
    encodings = unroll_files(files)
    encodings = encodings.replace("#const horizon=1.", f"#const horizon={horizon}.", 1)
    if letter == "S":  # the order inside a parallel step, for `vbp-asp decode`
        encodings += "\n#show aid(A,N) : occurs(A,_), aid(A,N).\n"
    return "\n".join(lines) + "\n" + encodings


def derived_facts(task: Task, compiled: CompiledTask, letter: str) -> list[Symbol]:
    """The facts the solver adds to a session once ``base`` is grounded, as the
    driver computes them: ``aid/2``, ``first/2``, ``next/3``, ``last/2``,
    ``chained/1`` (the action order), ``mutex/2``, ``mutex_exact/1`` and, in
    mode O, ``lmcut/1``, ``lm/2``, ``lm_disjoint`` (redundant constraints)."""
    session = HorizonSession(compiled, encoding_files(letter, compiled.strips), [], SolveStats(),
                             size_stats=False)
    ground = session.ground_base()
    base = session.base
    assert base is not None
    if base.groups is not None:  # groups_show.lp names every group's member in clingo
        base = base._replace(groups=base.groups.named())
    facts = order_facts(base) + session.mutexes.facts(base)
    if letter == "O":
        facts += landmark_facts(base, lmcut_of(ground).cuts)
    return facts
