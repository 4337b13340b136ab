"""Loading a planning task: a domain and a problem file (or texts) -> Task.

>>> task = load_task("domains/kitchen/domain.pddl", "domains/kitchen/scene.pddl")
>>> goal = parse_goal("(and (mint water) (cold water))", task)
>>> task = replace_goal(task, goal)

Files are read as UTF-8 by :func:`vbp_asp.files.read_text` (a missing,
unreadable, empty or non-UTF-8 file is an :class:`~vbp_asp.errors.InputFileError`);
all parse errors carry ``path:line:col`` (see :mod:`vbp_asp.pddl.parser`).
"""

from __future__ import annotations

import dataclasses
import os

from vbp_asp.files import display_name, read_text
from vbp_asp.pddl.parser import parse_domain, parse_goal_formula, parse_problem
from vbp_asp.task.model import Literal, Task

__all__ = ["load_domain", "load_task", "parse_goal", "parse_task", "replace_goal"]


def load_task(domain_path: str | os.PathLike[str], problem_path: str | os.PathLike[str]) -> Task:
    """Read and parse a domain file and a problem file into a :class:`Task` (either
    may be ``-``, standard input)."""
    domain_text = read_text(domain_path)
    problem_text = read_text(problem_path)
    return parse_task(domain_text, problem_text, display_name(domain_path),
                      display_name(problem_path))


def load_domain(domain_path: str | os.PathLike[str]) -> Task:
    """The domain file alone as a :class:`Task` with an empty problem (the domain's
    constants as its only objects, nothing true, no goal): for what reads the
    lifted domain only, such as deriving views."""
    name = display_name(domain_path)
    domain = parse_domain(read_text(domain_path), name)
    empty = f"(define (problem none) (:domain {domain.name}) (:init) (:goal (and)))"
    return parse_problem(empty, domain, "<no problem>")


def parse_task(domain_text: str, problem_text: str, domain_path: str = "domain.pddl",
               problem_path: str = "problem.pddl") -> Task:
    """Parse domain and problem texts (the paths are used in messages and kept in the task)."""
    domain = parse_domain(domain_text, domain_path)
    return parse_problem(problem_text, domain, problem_path)


def parse_goal(text: str, task: Task, path: str = "<goal>", line: int = 1,
               col: int = 1) -> tuple[Literal, ...]:
    """A goal formula such as ``(and (mint water) (cold water))`` over ``task``.

    ``line``/``col`` is where ``text`` starts in ``path``, so that a goal inside
    a YAML catalog reports errors at its real location.
    """
    return parse_goal_formula(text, task, path, line, col)


def replace_goal(task: Task, goal: tuple[Literal, ...]) -> Task:
    """``task`` with its goal replaced by the literals ``goal`` (its goal formulas
    dropped too; everything else shared)."""
    return dataclasses.replace(task, goal=tuple(goal), goal_conditions=())
