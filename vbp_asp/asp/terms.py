"""How task names become ASP terms in the generated rules (the compiler's vocabulary).

Objects are strings (``"o"``), fluents ``f("p","a","b")``, actions
``act("a","x","y")``; PDDL variables become distinct ASP variables
(``?from-floor`` -> ``From_floor``); an ``either`` list of types gets an
auxiliary type named ``"(either t1 t2)"``, which no PDDL name can clash with.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence

from clingo import String

from vbp_asp.task.model import Atom, Literal, is_variable


def either_type_name(types: Sequence[str]) -> str:
    """The auxiliary type of an ``either`` list (a name no PDDL type can have)."""
    return "(either " + " ".join(sorted(types)) + ")"


def type_atom(types: Sequence[str], variable: str) -> str:
    """``type("t",X)`` for a parameter of ``types`` bound to the ASP term ``variable``."""
    name = types[0] if len(types) == 1 else either_type_name(types)
    return f"type({quote(name)},{variable})"




def variable_names(parameters: Sequence[str]) -> dict[str, str]:
    """PDDL variables -> distinct ASP variables (``?from-floor`` -> ``From_floor``)."""
    result: dict[str, str] = {}
    used: set[str] = {"S"} | {f"V{i}" for i in range(64)}
    for index, parameter in enumerate(parameters):
        stem = re.sub(r"\W", "_", parameter.lstrip("?"))
        name = stem[:1].upper() + stem[1:] if stem[:1].isalpha() else f"P_{stem}"
        if name in used:
            name = f"P{index}_{stem}"
        used.add(name)
        result[parameter] = name
    return result


def quote(name: str) -> str:
    return str(String(name))


def arg(term: str, variables: Mapping[str, str]) -> str:
    return variables[term] if is_variable(term) else quote(term)


def term(functor: str, name: str, args: Sequence[str], variables: Mapping[str, str]) -> str:
    return f"{functor}({','.join([quote(name), *(arg(a, variables) for a in args)])})"


def fluent(atom: Atom, variables: Mapping[str, str]) -> str:
    return term("f", atom.predicate, atom.args, variables)


def may_unify(left: Atom, right: Atom) -> bool:
    """False only when the two atoms can never denote the same ground atom."""
    if left.predicate != right.predicate or len(left.args) != len(right.args):
        return False
    return all(is_variable(a) or is_variable(b) or a == b for a, b in zip(left.args, right.args))


def condition_body(literals: Sequence[Literal], fluents: frozenset[str],
                   variables: Mapping[str, str]) -> list[str]:
    """The delete-relaxed body of a condition: ``reach(F)`` for a positive fluent
    literal, ``static(F)`` / ``not static(F)`` for a static one (negative fluent
    literals are ignored by the relaxation)."""
    body: list[str] = []
    for lit in literals:
        name = fluent(lit.atom, variables)
        if lit.atom.predicate in fluents:
            if lit.positive:
                body.append(f"reach({name})")
        else:
            body.append(f"static({name})" if lit.positive else f"not static({name})")
    return body
