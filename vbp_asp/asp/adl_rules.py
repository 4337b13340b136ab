"""Schema rules for conditional effects and axioms (the ADL part of the compiler).

Written for the normal form (:mod:`vbp_asp.task.normal_form`), beside the
STRIPS schema rules of :mod:`vbp_asp.asp.compiler`; ``encodings/adl.lp`` and
the ADL step encodings read them. Per conditional effect ``K`` of a schema,
with ``E = ce(act(..),K,V..)`` over the effect's forall variables::

    ceff(act("stop",F),ce(act("stop",F),0,P)) :- poss(act("stop",F)),
        type("passenger",P), static(f("destin",P,F)).     % relaxed-reachable
    ccond(E,f("boarded",P)) :- ceff(A,E).                 % fluent condition
    cadd(E,f("served",P)) :- ceff(A,E).   cdel(E,f("boarded",P)) :- ceff(A,E).

(``cncond`` for negative conditions, ``cfree(E)`` for an effect whose
condition FILTER cut). Per axiom ``K`` with rule term ``X = ax(K,V..)``::

    dax(X) :- reach(..), static(..), type(..), ..      % relaxed-reachable instance
    dhead(X,f("d",..)) :- dax(X).
    dbody(X,F) :- dax(X).   dnbody(X,F) :- dax(X).    % fluent body literals
    dbody(X,f("p",U)) :- dax(X), type("t",U).          % forall ?u: (p ?u)
    ddead(X) :- dax(X), type("t",U), not static(..).   % a static forall that fails

Static literals are decided at grounding time; a positive fluent literal of a
rule or condition is required ``reach``-able, so only the relaxed-reachable
instances are grounded (a universal literal is not: over-approximated).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence

from vbp_asp.asp.terms import arg, condition_body, fluent, term, type_atom, variable_names
from vbp_asp.task.model import Action, ConditionalEffect, Equality
from vbp_asp.task.normal_form import Axiom, NormalForm


def effect_rules(action: Action, effects: Sequence[ConditionalEffect],
                 fluents: frozenset[str]) -> list[str]:
    """The rules of ``action``'s conditional effects (normal form)."""
    rules: list[str] = []
    names = action.parameter_names
    for number, effect in enumerate(effects):
        local = tuple(v.name for v in effect.variables)
        variables = variable_names((*names, *local))
        act = term("act", action.name, names, variables)
        effect_term = "ce(" + ",".join([act, str(number), *(variables[v] for v in local)]) + ")"
        body = [f"poss({act})", *condition_body(effect.literals, fluents, variables),
                *(type_atom(v.types, variables[v.name]) for v in effect.variables),
                *_comparisons(effect.equalities, variables)]
        rules.append(f"ceff({act},{effect_term}) :- {', '.join(body)}.")
        head = f":- ceff({act},{effect_term})."
        for lit in effect.literals:
            if lit.atom.predicate in fluents:
                kind = "ccond" if lit.positive else "cncond"
                rules.append(f"{kind}({effect_term},{fluent(lit.atom, variables)}) {head}")
        rules.extend(f"cadd({effect_term},{fluent(a, variables)}) {head}"
                     for a in effect.add_effects)
        rules.extend(f"cdel({effect_term},{fluent(a, variables)}) {head}"
                     for a in effect.del_effects)
        if effect.free:
            rules.append(f"cfree({effect_term}) {head}")
    return rules


def axiom_rules(axioms: Iterable[Axiom], fluents: frozenset[str]) -> list[str]:
    """The rules of the axioms (one rule term ``ax(K,..)`` each)."""
    rules: list[str] = []
    for number, axiom in enumerate(axioms):
        names = tuple(v.name for v in axiom.variables)
        variables = variable_names(names)
        rule = "ax(" + ",".join([str(number), *(variables[v] for v in names)]) + ")"
        body = [*condition_body(axiom.literals, fluents, variables),
                *(type_atom(v.types, variables[v.name]) for v in axiom.variables),
                *_comparisons(axiom.equalities, variables)]
        rules.append(f"dax({rule}) :- {', '.join(body)}." if body else f"dax({rule}).")
        head = f":- dax({rule})."
        rules.append(f"dhead({rule},{fluent(axiom.head, variables)}) {head}")
        for lit in axiom.literals:
            if lit.atom.predicate in fluents:
                kind = "dbody" if lit.positive else "dnbody"
                rules.append(f"{kind}({rule},{fluent(lit.atom, variables)}) {head}")
        for bound, lit in axiom.universal:
            inner = variable_names((*names, *(v.name for v in bound)))
            types = [type_atom(v.types, inner[v.name]) for v in bound]
            atom = fluent(lit.atom, inner)
            if lit.atom.predicate in fluents:
                kind = "dbody" if lit.positive else "dnbody"
                rules.append(f"{kind}({rule},{atom}) :- {', '.join([f'dax({rule})', *types])}.")
            else:  # a static literal for all objects: the rule is dead where one fails
                test = f"not static({atom})" if lit.positive else f"static({atom})"
                rules.append(f"ddead({rule}) :- {', '.join([f'dax({rule})', *types, test])}.")
    return rules


def referenced_types(normal: NormalForm) -> Iterator[tuple[str, ...]]:
    """The types of every variable the rules bind (for ``either`` lists' facts)."""
    for effects in normal.effects.values():
        for effect in effects:
            yield from (v.types for v in effect.variables)
    for axiom in normal.axioms:
        yield from (v.types for v in axiom.variables)
        for bound, _ in axiom.universal:
            yield from (v.types for v in bound)


def _comparisons(equalities: Iterable[Equality], variables: dict[str, str]) -> list[str]:
    return [f"{arg(e.left, variables)} {'=' if e.positive else '!='} {arg(e.right, variables)}"
            for e in equalities]

