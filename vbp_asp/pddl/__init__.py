"""PDDL front end: a position-keeping lexer and a parser into vbp_asp.task.Task."""
