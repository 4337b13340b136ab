"""The PDDL parser's entry points: domain text, problem text, goal formulas.

The work is split by what is read: :mod:`.domain` (``(define (domain ...))``),
:mod:`.problem` (``(define (problem ...))`` into a :class:`~vbp_asp.task.model.Task`)
and :mod:`.formulas` (conditions and effects). Errors are
:class:`~vbp_asp.errors.PddlSyntaxError` (malformed text),
:class:`~vbp_asp.errors.PddlSemanticError` (unknown names, arities, types,
duplicates) and :class:`~vbp_asp.errors.UnsupportedFeatureError` (outside the
fragment of SPEC §2), each at the offending token; an empty text is an
:class:`~vbp_asp.errors.InputFileError`. Requirements used but not declared are
logged as warnings, as in Fast Downward.
"""

from __future__ import annotations

from vbp_asp.pddl.domain import Domain, parse_domain
from vbp_asp.pddl.formulas import Scope, parse_condition
from vbp_asp.pddl.lexer import tokenize
from vbp_asp.pddl.problem import parse_problem
from vbp_asp.pddl.sexpr import Source, read_expression
from vbp_asp.pddl.symbols import Signature, TypeTable
from vbp_asp.task.model import Literal, Task

__all__ = ["Domain", "parse_domain", "parse_goal_formula", "parse_problem"]


def parse_goal_formula(text: str, task: Task, path: str = "<goal>", line: int = 1,
                       col: int = 1) -> tuple[Literal, ...]:
    """A goal formula (a literal or a conjunction of literals) over ``task``'s names
    (``or``, ``forall``, ... are unsupported here, at their keyword).

    ``line``/``col`` is where ``text`` starts inside ``path`` (e.g. a YAML
    scalar), so errors point into that file.
    """
    src = Source(path)
    tokens = tokenize(text, line, col)
    root = read_expression(tokens, src, end="end of goal formula")
    sig = Signature(task.predicates, task.functions, TypeTable(task.types), task.objects)
    literals, _, _ = parse_condition(Scope(src, sig), root, goal=True, literals_only=True)
    return tuple(dict.fromkeys(literals))
