"""Reachability without the witness parameters of a schema (the compiler's grounding).

A *witness* parameter occurs in no effect, no negative fluent precondition and
no cost: like ``?p`` of the kitchen's ``pour ?l ?from ?to ?p ?h`` (where ``?to``
stands), it only has to exist. Grounding reachability over every combination
of all parameters costs the product of their domains: in the kitchen scene
grown three times, view 2 has 90 396 reachable ``pour`` instances, of which
10 044 are relevant. So for such a schema the compiler derives reachability and
relevance on the instances *without* the witnesses (``pposs``/``pcand`` of
``pact(name, kept parameters..)``), each group of witnesses that share a
precondition proven to exist on its own (``pwit``), and grounds the full
instances (``poss``, ``candidate``) of the relevant ones only. Base grounding
of that view drops from 1.06 to 0.30 s, the candidates are the same.

The reachable instances that are not relevant are asked for once, by the
union of plans (:meth:`vbp_asp.asp.session.HorizonSession.irrelevant_actions`):
they are the ``irrelevant/1`` atoms of the program part ``irrelevant``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import NamedTuple

from vbp_asp.asp.terms import arg, condition_body, quote, term, type_atom
from vbp_asp.task.graph import components
from vbp_asp.task.model import Action, Equality, Literal, is_variable


class Witnesses(NamedTuple):
    """Witness parameters that share preconditions, with those preconditions and
    the kept parameters they mention (``context``)."""

    parameters: tuple[str, ...]
    context: tuple[str, ...]
    literals: tuple[Literal, ...]
    equalities: tuple[Equality, ...]


class Projection(NamedTuple):
    """A schema's kept parameters, its preconditions without witnesses, and its
    groups of witnesses."""

    kept: tuple[str, ...]
    literals: tuple[Literal, ...]
    equalities: tuple[Equality, ...]
    groups: tuple[Witnesses, ...]


def projection(action: Action, fluents: frozenset[str]) -> Projection | None:
    """The projection of a STRIPS schema, None if it has no witness parameter."""
    names = action.parameter_names
    used = {a for atom in (*action.add_effects, *action.del_effects) for a in atom.args}
    used |= {a for lit in action.preconditions
             if not lit.positive and lit.atom.predicate in fluents for a in lit.atom.args}
    used |= {a for cost in action.cost if cost.function is not None for a in cost.function.args}
    witnesses = [n for n in names if n not in used]
    if not witnesses:
        return None
    # Witnesses are linked where they share a precondition or an equality.
    linked: dict[str, set[str]] = {w: set() for w in witnesses}
    for item in (*action.preconditions, *action.equalities):
        shared = [t for t in _terms(item) if t in linked]
        for w in shared:
            linked[w].update(shared)
    groups = []
    for part in sorted(components(witnesses, linked), key=lambda c: min(map(names.index, c))):
        literals = tuple(lit for lit in action.preconditions if set(_terms(lit)) & set(part))
        equalities = tuple(eq for eq in action.equalities if set(_terms(eq)) & set(part))
        mentioned = {t for item in (*literals, *equalities) for t in _terms(item)}
        groups.append(Witnesses(tuple(n for n in names if n in part),
                                tuple(n for n in names if n in mentioned and n not in part),
                                literals, equalities))
    grouped = {lit for g in groups for lit in g.literals}
    paired = {eq for g in groups for eq in g.equalities}
    return Projection(tuple(n for n in names if n not in witnesses),
                      tuple(lit for lit in action.preconditions if lit not in grouped),
                      tuple(eq for eq in action.equalities if eq not in paired),
                      tuple(groups))


def projected_rules(action: Action, proj: Projection, fluents: frozenset[str],
                    variables: Mapping[str, str]) -> tuple[list[str], str, str, str]:
    """The reachability rules of a projected schema: the ``pwit`` and ``pposs``
    rules, then the atom that is true for a reachable projected instance
    (``pposs(pact(..))``), the one its relevance derives (``pcand(pact(..))``)
    and the rules from relevant projected instances to full ones (``poss`` and
    ``candidate``); plus the ``irrelevant`` part's rule."""
    types = {p.name: p.types for p in action.parameters}
    name = quote(action.name)
    pact = term("pact", action.name, proj.kept, variables)
    act = term("act", action.name, action.parameter_names, variables)
    rules: list[str] = []
    joins: list[str] = []
    for number, group in enumerate(proj.groups, start=1):
        head = (f"pwit({name},{number},{_tuple(group.context, variables)},"
                f"{_tuple(group.parameters, variables)})")
        body = [*condition_body(group.literals, fluents, variables),
                *(type_atom(types[p], variables[p]) for p in (*group.parameters, *group.context)),
                *(_equality(eq, variables) for eq in group.equalities)]
        rules.append(f"{head} :- {', '.join(body)}.")
        joins.append(head)
    exists = [f"pwit({name},{n},{_tuple(g.context, variables)},_)"
              for n, g in enumerate(proj.groups, start=1)]
    body = [*condition_body(proj.literals, fluents, variables),
            *(type_atom(types[p], variables[p]) for p in proj.kept),
            *(_equality(eq, variables) for eq in proj.equalities), *exists]
    rules.append(f"pposs({pact}) :- {', '.join(body)}.")
    rules.append(f"poss({act}) :- pcand({pact}), {', '.join(joins)}.")
    rules.append(f"candidate({act}) :- poss({act}).")
    irrelevant = f"irrelevant({act}) :- pposs({pact}), not pcand({pact}), {', '.join(joins)}."
    return rules, f"pposs({pact})", f"pcand({pact})", irrelevant


def _terms(item: Literal | Equality) -> list[str]:
    args = item.atom.args if isinstance(item, Literal) else (item.left, item.right)
    return [a for a in args if is_variable(a)]


def _tuple(names: tuple[str, ...], variables: Mapping[str, str]) -> str:
    inner = ",".join(variables[n] for n in names)
    return f"({inner},)" if len(names) == 1 else f"({inner})"


def _equality(eq: Equality, variables: Mapping[str, str]) -> str:
    return f"{arg(eq.left, variables)} {'=' if eq.positive else '!='} {arg(eq.right, variables)}"
