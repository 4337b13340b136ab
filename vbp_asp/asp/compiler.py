"""The ASP compiler: a :class:`~vbp_asp.task.model.Task` as facts plus schema rules.

The compiled program is the ``base`` part of the incremental encodings in
``encodings/`` (see :func:`vbp_asp.asp.encodings.encoding_files`). Names map to ASP terms as

- object ``o``            -> the string ``"o"``,
- fluent ``(p a b)``      -> ``f("p","a","b")``,
- action ``(a x y)``      -> ``act("a","x","y")``.

Facts (built as :class:`clingo.Symbol` objects, added through the backend by the
solver): ``type(T,O)`` for every object and each of its types (with the
supertypes; an ``either`` list gets an auxiliary type named ``"(either t1 t2)"``,
which no PDDL name can clash with), ``init(F)`` for fluents true initially,
``static(F)`` for true static atoms, ``fvalue(F,V)`` for function values and
``goal(F)`` / ``ngoal(F)`` for the goal literals on fluents.

Per action schema, generated rules compute the delete-relaxed reachable
instances at grounding time, so gringo grounds reachable actions only, e.g.::

    poss(act("stack",X,Y)) :- reach(f("holding",X)), reach(f("clear",Y)),
                              type("block",X), type("block",Y), X != Y.
    pre(act("stack",X,Y),f("holding",X)) :- candidate(act("stack",X,Y)).
    add(act("stack",X,Y),f("on",X,Y)) :- poss(act("stack",X,Y)).
    del(act("stack",X,Y),f("clear",Y)) :- poss(act("stack",X,Y)).
    cost(act("stack",X,Y),1) :- candidate(act("stack",X,Y)).

(``candidate/1``, from ``relevance.lp``, marks the reachable instances that are
also relevant; only they need preconditions and costs.)

Static preconditions become ``static(..)`` / ``not static(..)``, positive fluent
preconditions ``reach(..)``; negative fluent preconditions are ignored by the
relaxation (they only give ``npre`` rules). ``del`` is the *effective* delete:
``not add(..)`` drops a delete the same instance also adds (PDDL: add wins).

Pins (MODIFY's restriction, :data:`vbp_asp.task.model.Pins`): a pinned schema gets one
``poss`` rule per partial grounding with the bound parameters replaced by
constants, so the restriction prunes grounding; a schema pinned to the empty set
gets no ``poss`` rule at all.

The solver driver adds more facts once ``base`` is grounded (action order,
mutex groups, landmarks: :mod:`vbp_asp.asp.grounding`);
:func:`vbp_asp.asp.program_text.program_text` writes one view as a program for
plain clingo.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Mapping
from typing import NamedTuple

from clingo import Function, Number, Symbol

from vbp_asp.asp.adl_rules import axiom_rules, effect_rules, referenced_types
from vbp_asp.asp.projection import projected_rules, projection
from vbp_asp.asp.symbols import action_symbol, fluent_fact, fluent_symbol, type_fact
from vbp_asp.asp.terms import (
    arg, condition_body, either_type_name, fluent, may_unify, quote, term, type_atom,
    variable_names)
from vbp_asp.task.model import Action, Literal, Nogoods, Pins, Task
from vbp_asp.task.normal_form import normal_form


class CompiledTask(NamedTuple):
    """A task as the ``base`` program: facts, generated schema rules, static goal check.

    ``false_static_goals`` lists goal literals on static predicates that the
    initial state falsifies: the task is unsolvable (no action changes them).
    """

    facts: tuple[Symbol, ...]
    rules: str
    #: The task compiled (its schemas instantiate the candidates read back).
    task: Task
    false_static_goals: tuple[Literal, ...] = ()
    nogoods: Nogoods = ()
    #: False when the task has conditional effects or derived predicates (the
    #: rules of :mod:`vbp_asp.asp.adl_rules`; the ADL encodings are loaded).
    strips: bool = True
    #: The program part ``irrelevant``: the reachable instances of projected
    #: schemas that are not candidates (:mod:`vbp_asp.asp.projection`).
    irrelevant_rules: str = ""


def compile_task(task: Task, pins: Pins | None = None, nogoods: Nogoods = ()) -> CompiledTask:
    """Compile ``task`` (restricted by ``pins``) to facts and schema rules; each
    nogood becomes ``nogood_id(N)`` and ``nogood(N,A)`` facts (``nogoods.lp``)."""
    pins = {} if pins is None else pins
    for name in pins:
        task.action(name)  # KeyError for a pin on an unknown schema: a caller bug
    normal = None if task.is_strips else normal_form(task)
    fluents = task.fluent_predicates
    if normal is not None:
        fluents |= normal.derived_predicates
    rules: list[str] = []
    irrelevant: list[str] = []
    either_lists: set[tuple[str, ...]] = set()
    for action in task.actions:
        groundings = pins.get(action.name)
        if normal is None or action.is_strips:
            rules.extend(_schema_rules(task, action, fluents, groundings, irrelevant,
                                      project=normal is None))
        else:
            extended = dataclasses.replace(
                action, conditions=(),
                preconditions=(*action.preconditions, *normal.preconditions.get(action.name, ())))
            rules.extend(_schema_rules(task, extended, fluents, groundings, irrelevant,
                                      project=False))
            if groundings is None or groundings:
                rules.extend(effect_rules(extended, normal.effects.get(action.name, ()),
                                          fluents))
        either_lists.update(p.types for p in action.parameters if len(p.types) > 1)
    if normal is not None:
        rules.extend(axiom_rules(normal.axioms, fluents))
        either_lists.update(types for types in referenced_types(normal) if len(types) > 1)
        task = dataclasses.replace(task, goal=(*task.goal, *normal.goal))
    facts, false_goals = _facts(task, fluents, either_lists)
    for number, nogood in enumerate(nogoods, start=1):
        facts.append(Function("nogood_id", [Number(number)]))
        facts.extend(Function("nogood", [Number(number), action_symbol(step)])
                     for step in sorted(nogood))
    return CompiledTask(tuple(facts), "\n".join(rules) + "\n", task, tuple(false_goals),
                        tuple(nogoods), strips=normal is None,
                        irrelevant_rules="\n".join(irrelevant) + "\n" if irrelevant else "")


# -- facts ----------------------------------------------------------------------


def _facts(task: Task, fluents: frozenset[str],
           either_lists: Iterable[tuple[str, ...]]) -> tuple[list[Symbol], list[Literal]]:
    facts: list[Symbol] = []
    for obj in sorted(task.objects):
        for type_name in sorted(task.types_of(obj)):
            facts.append(type_fact(type_name, obj))
    for types in sorted(either_lists):
        aux = either_type_name(types)
        for obj in task.objects_of(types):
            facts.append(type_fact(aux, obj))
    for atom in sorted(task.init):
        facts.append(fluent_fact("init" if atom.predicate in fluents else "static", atom))
    for atom, value in sorted(task.function_values.items()):
        if atom.predicate != "total-cost":
            facts.append(Function("fvalue", [fluent_symbol(atom), Number(value)]))
    false_goals: list[Literal] = []
    for literal in task.goal:
        if literal.atom.predicate in fluents:
            facts.append(fluent_fact("goal" if literal.positive else "ngoal", literal.atom))
        elif (literal.atom in task.init) != literal.positive:
            false_goals.append(literal)
    return facts, false_goals


# -- schema rules -----------------------------------------------------------------


def _schema_rules(task: Task, action: Action, fluents: frozenset[str],
                  groundings: frozenset[frozenset[tuple[str, str]]] | None,
                  irrelevant_rules: list[str], project: bool) -> list[str]:
    """All rules of one schema; ``groundings`` is its pin set (None: unrestricted);
    ``project``: reachability without witness parameters where it is unrestricted
    (a STRIPS task), the rule of its ``irrelevant`` part going to
    ``irrelevant_rules`` (:mod:`vbp_asp.asp.projection`)."""
    names = action.parameter_names
    variables = variable_names(names)
    if groundings is not None:
        for grounding in groundings:
            for parameter, _ in grounding:
                if parameter not in variables:
                    raise ValueError(f"pin binds '{parameter}', which is no parameter "
                                     f"of schema '{action.name}'")
    if groundings is not None and not groundings:
        return []
    signature = " ".join(f"{p.name} - {' '.join(p.types)}" for p in action.parameters)
    rules = [f"% {action.name}({signature})"]
    act = term("act", action.name, names, variables)
    unrestricted = groundings is None or frozenset() in groundings
    proj = projection(action, fluents) if unrestricted and project else None
    if proj is not None:  # reachability and relevance without the witnesses
        projected, reached, relevant, irrelevant = projected_rules(action, proj, fluents,
                                                                   variables)
        rules.extend(projected)
        irrelevant_rules.append(irrelevant)
    else:
        reached, relevant = f"poss({act})", f"candidate({act})"
        if unrestricted:
            rules.append(_poss_rule(action, fluents, variables))
        else:
            for grounding in sorted(groundings, key=sorted):
                bound = {**variables, **{p: quote(o) for p, o in grounding}}
                rules.append(_poss_rule(action, fluents, bound))
    # Preconditions and costs matter for candidates only (relevance reads the
    # preconditions of candidates, the step programs choose among candidates):
    # grounding them for the other reachable instances only costs reading time.
    for lit in action.preconditions:
        if lit.atom.predicate in fluents:
            kind = "pre" if lit.positive else "npre"
            rules.append(f"{kind}({act},{fluent(lit.atom, variables)}) :- candidate({act}).")
    # Reachability and relevance read the effects of every reachable instance
    # straight from the schema; add/2 and del/2 (what the driver reads back and
    # the steps use) only hold the candidates'.
    candidate = f":- candidate({act})"
    for atom in action.add_effects:
        added = fluent(atom, variables)
        rules.append(f"reach({added}) :- {reached}.")
        rules.append(f"{relevant} :- {reached}, relpos({added}).")
        rules.append(f"add({act},{added}) {candidate}.")
    for atom in action.del_effects:
        deleted = fluent(atom, variables)
        # The effective delete: not where the same instance adds it (PDDL: add wins).
        kept = "".join(f", {deleted} != {fluent(added, variables)}"
                       for added in action.add_effects if may_unify(atom, added))
        rules.append(f"{relevant} :- {reached}, relneg({deleted}){kept}.")
        rules.append(f"del({act},{deleted}) {candidate}{kept}.")
    rules.append(_cost_rule(task, action, act, variables))
    return rules


def _poss_rule(action: Action, fluents: frozenset[str], variables: Mapping[str, str]) -> str:
    """The relaxed-reachability rule (a pinned parameter maps to its quoted object)."""
    body: list[str] = []
    body.extend(condition_body(action.preconditions, fluents, variables))
    for parameter in action.parameters:
        body.append(type_atom(parameter.types, variables[parameter.name]))
    for eq in action.equalities:
        op = "=" if eq.positive else "!="
        body.append(f"{arg(eq.left, variables)} {op} {arg(eq.right, variables)}")
    act = term("act", action.name, action.parameter_names, variables)
    return f"poss({act}) :- {', '.join(body)}." if body else f"poss({act})."


def _cost_rule(task: Task, action: Action, act: str, variables: Mapping[str, str]) -> str:
    if task.unit_cost:
        return f"cost({act},1) :- candidate({act})."
    constant = sum(term.constant for term in action.cost if term.function is None)
    functions = [term.function for term in action.cost if term.function is not None]
    if not functions:
        return f"cost({act},{constant}) :- candidate({act})."
    # A missing function value counts 0 (as Task.ground_cost): a #sum does exactly that.
    elements = " ; ".join(f"V{i},{i} : fvalue({fluent(f, variables)},V{i})"
                          for i, f in enumerate(functions))
    total = "S" if constant == 0 else f"S+{constant}"
    return f"cost({act},{total}) :- candidate({act}), S = #sum {{ {elements} }}."
