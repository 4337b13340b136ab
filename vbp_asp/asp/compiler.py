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

import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

from clingo import Function, Number, String, Symbol

from vbp_asp.asp.symbols import action_symbol, fluent_symbol
from vbp_asp.task.model import Action, Atom, Literal, Nogoods, Pins, Task, is_variable


@dataclass(frozen=True)
class CompiledTask:
    """A task as the ``base`` program: facts, generated schema rules, static goal check.

    ``false_static_goals`` lists goal literals on static predicates that the
    initial state falsifies: the task is unsolvable (no action changes them).
    """

    facts: tuple[Symbol, ...]
    rules: str
    false_static_goals: tuple[Literal, ...] = ()
    nogoods: Nogoods = ()






def either_type_name(types: Sequence[str]) -> str:
    """The auxiliary type of an ``either`` list (a name no PDDL type can have)."""
    return "(either " + " ".join(sorted(types)) + ")"


def compile_task(task: Task, pins: Pins | None = None, nogoods: Nogoods = ()) -> CompiledTask:
    """Compile ``task`` (restricted by ``pins``) to facts and schema rules; each
    nogood becomes ``nogood_id(N)`` and ``nogood(N,A)`` facts (``nogoods.lp``)."""
    pins = {} if pins is None else pins
    for name in pins:
        task.action(name)  # KeyError for a pin on an unknown schema: a caller bug
    fluents = task.fluent_predicates
    rules: list[str] = []
    either_lists: set[tuple[str, ...]] = set()
    for action in task.actions:
        groundings = pins.get(action.name)
        rules.extend(_schema_rules(task, action, fluents, groundings))
        either_lists.update(p.types for p in action.parameters if len(p.types) > 1)
    facts, false_goals = _facts(task, fluents, either_lists)
    for number, nogood in enumerate(nogoods, start=1):
        facts.append(Function("nogood_id", [Number(number)]))
        facts.extend(Function("nogood", [Number(number), action_symbol(step)])
                     for step in sorted(nogood))
    return CompiledTask(tuple(facts), "\n".join(rules) + "\n", tuple(false_goals),
                        tuple(nogoods))


# -- facts ----------------------------------------------------------------------


def _facts(task: Task, fluents: frozenset[str],
           either_lists: Iterable[tuple[str, ...]]) -> tuple[list[Symbol], list[Literal]]:
    facts: list[Symbol] = []
    for obj in sorted(task.objects):
        for type_name in sorted(task.types_of(obj)):
            facts.append(Function("type", [String(type_name), String(obj)]))
    for types in sorted(either_lists):
        aux = String(either_type_name(types))
        for obj in task.objects_of(types):
            facts.append(Function("type", [aux, String(obj)]))
    for atom in sorted(task.init):
        kind = "init" if atom.predicate in fluents else "static"
        facts.append(Function(kind, [fluent_symbol(atom)]))
    for atom, value in sorted(task.function_values.items()):
        if atom.predicate != "total-cost":
            facts.append(Function("fvalue", [fluent_symbol(atom), Number(value)]))
    false_goals: list[Literal] = []
    for literal in task.goal:
        if literal.atom.predicate in fluents:
            kind = "goal" if literal.positive else "ngoal"
            facts.append(Function(kind, [fluent_symbol(literal.atom)]))
        elif (literal.atom in task.init) != literal.positive:
            false_goals.append(literal)
    return facts, false_goals


# -- schema rules -----------------------------------------------------------------


def _schema_rules(task: Task, action: Action, fluents: frozenset[str],
                  groundings: frozenset[frozenset[tuple[str, str]]] | None) -> list[str]:
    """All rules of one schema; ``groundings`` is its pin set (None: unrestricted)."""
    names = action.parameter_names
    variables = _variable_names(names)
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
    if groundings is None or frozenset() in groundings:
        rules.append(_poss_rule(action, fluents, variables))
    else:
        for grounding in sorted(groundings, key=sorted):
            bound = {**variables, **{p: _quote(o) for p, o in grounding}}
            rules.append(_poss_rule(action, fluents, bound))
    act = _term("act", action.name, names, variables)
    head_body = f":- poss({act})."
    # Preconditions and costs matter for candidates only (relevance reads the
    # preconditions of candidates, the step programs choose among candidates):
    # grounding them for the other reachable instances only costs reading time.
    for lit in action.preconditions:
        if lit.atom.predicate in fluents:
            kind = "pre" if lit.positive else "npre"
            rules.append(f"{kind}({act},{_fluent(lit.atom, variables)}) :- candidate({act}).")
    for atom in action.add_effects:
        rules.append(f"add({act},{_fluent(atom, variables)}) {head_body}")
    for atom in action.del_effects:
        fluent = _fluent(atom, variables)
        if any(_may_unify(atom, added) for added in action.add_effects):
            rules.append(f"del({act},{fluent}) :- poss({act}), not add({act},{fluent}).")
        else:
            rules.append(f"del({act},{fluent}) {head_body}")
    rules.append(_cost_rule(task, action, act, variables))
    return rules


def _poss_rule(action: Action, fluents: frozenset[str], variables: Mapping[str, str]) -> str:
    """The relaxed-reachability rule (a pinned parameter maps to its quoted object)."""
    body: list[str] = []
    for lit in action.preconditions:
        fluent = _fluent(lit.atom, variables)
        if lit.atom.predicate in fluents:
            if lit.positive:
                body.append(f"reach({fluent})")
        else:
            body.append(f"static({fluent})" if lit.positive else f"not static({fluent})")
    for parameter in action.parameters:
        types = parameter.types
        name = types[0] if len(types) == 1 else either_type_name(types)
        body.append(f"type({_quote(name)},{variables[parameter.name]})")
    for eq in action.equalities:
        op = "=" if eq.positive else "!="
        body.append(f"{_arg(eq.left, variables)} {op} {_arg(eq.right, variables)}")
    act = _term("act", action.name, action.parameter_names, variables)
    return f"poss({act}) :- {', '.join(body)}." if body else f"poss({act})."


def _cost_rule(task: Task, action: Action, act: str, variables: Mapping[str, str]) -> str:
    if task.unit_cost:
        return f"cost({act},1) :- candidate({act})."
    constant = sum(term.constant for term in action.cost if term.function is None)
    functions = [term.function for term in action.cost if term.function is not None]
    if not functions:
        return f"cost({act},{constant}) :- candidate({act})."
    # A missing function value counts 0 (as Task.ground_cost): a #sum does exactly that.
    elements = " ; ".join(f"V{i},{i} : fvalue({_fluent(f, variables)},V{i})"
                          for i, f in enumerate(functions))
    total = "S" if constant == 0 else f"S+{constant}"
    return f"cost({act},{total}) :- candidate({act}), S = #sum {{ {elements} }}."


# -- terms -----------------------------------------------------------------------


def _variable_names(parameters: Sequence[str]) -> dict[str, str]:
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


def _quote(name: str) -> str:
    return str(String(name))


def _arg(term: str, variables: Mapping[str, str]) -> str:
    return variables[term] if is_variable(term) else _quote(term)


def _term(functor: str, name: str, args: Sequence[str], variables: Mapping[str, str]) -> str:
    return f"{functor}({','.join([_quote(name), *(_arg(a, variables) for a in args)])})"


def _fluent(atom: Atom, variables: Mapping[str, str]) -> str:
    return _term("f", atom.predicate, atom.args, variables)


def _may_unify(left: Atom, right: Atom) -> bool:
    """False only when the two atoms can never denote the same ground atom."""
    if left.predicate != right.predicate or len(left.args) != len(right.args):
        return False
    return all(is_variable(a) or is_variable(b) or a == b for a, b in zip(left.args, right.args))
