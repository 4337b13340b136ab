"""PDDL front end: a position-keeping lexer and a parser into vbp_asp.task.model.Task."""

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
