"""PDDL in and out: text with positions to the task model, and back.

Takes: PDDL domain and problem files (or texts) in the fragment of SPEC §2, goal
formulas, plan files (IPC format, Fast Downward's ``sas_plan``, VAL step numbers).
Gives: a frozen :class:`vbp_asp.task.model.Task`, goal literals, plans as
:class:`~vbp_asp.task.model.GroundAction` sequences; every error with
``path:line:col``. Writes a task's problem back as PDDL (catalog export).

- ``lexer``: tokens with their positions; ``sexpr``: s-expressions over them.
- ``symbols``: requirements, types, predicates, objects; ``formulas``: conditions
  (literals and ADL formula trees); ``adl``: effects (``forall``/``when``) and
  ``:derived`` rules with their stratification (anything outside the fragment:
  unsupported, with a position).
- ``domain``, ``problem``, ``parser``: the two files to a Task.
- ``loader``: files to a Task (``load_task``, the public entry), goals, goal replacement.
- ``planfile``: plans as text, written and read.
- ``writer``: a Task's problem as PDDL text.
"""

from vbp_asp.pddl.domain import Domain
from vbp_asp.pddl.lexer import Token, tokenize
from vbp_asp.pddl.parser import parse_domain, parse_goal_formula, parse_problem
from vbp_asp.pddl.writer import problem_to_pddl

__all__ = [
    "Domain",
    "Token",
    "parse_domain",
    "parse_goal_formula",
    "parse_problem",
    "problem_to_pddl",
    "tokenize",
]
