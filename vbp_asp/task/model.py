"""The frozen, typed planning-task model every later stage works on.

The PDDL parser (:mod:`vbp_asp.pddl`) produces a :class:`Task`; FILTER, MODIFY,
the ASP compiler, the solver driver and the validator only read it.

Name mapping (done once, in the parser): PDDL names are case-insensitive and
stored in lower case; variables keep their leading ``?`` (``?x``); a *term* is
either a variable or an object/constant name. Types are stored with their
direct parents; the root type is ``object``. Costs: with
``(:metric minimize (total-cost))`` an action costs the sum of its
``(increase (total-cost) ...)`` terms (0 when it has none); without a metric
every action costs 1 (unit cost), as in Fast Downward.

The semantics are defined here once, and the validator, action elimination,
reachability and the unsolvability proofs use them: :meth:`Action.bind` grounds
a schema into an :class:`Operator`, whose :meth:`~Operator.applicable` and
:meth:`~Operator.apply` are STRIPS with negative preconditions and equality
(an atom both deleted and added holds afterwards); :meth:`Task.unmet_goal`
checks the goal and :meth:`Task.plan_cost` sums the costs of a plan.
"""

from __future__ import annotations

from collections.abc import Collection, Iterable, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import NamedTuple

from vbp_asp.errors import SourcePos
from vbp_asp.task.atoms import ROOT_TYPE, Atom, Equality, Literal, TypedName, is_variable
from vbp_asp.task.formula import Formula

__all__ = ["ROOT_TYPE", "Atom", "Equality", "Literal", "TypedName", "is_variable", "Action",
           "ConditionalEffect", "CostTerm", "DerivedPredicate", "GroundAction", "Nogoods",
           "Operator", "Pins", "Predicate", "Task", "escapes"]

@dataclass(frozen=True)
class Predicate:
    """A predicate (or static function) signature."""

    name: str
    parameters: tuple[TypedName, ...] = ()

    @property
    def arity(self) -> int:
        return len(self.parameters)


class CostTerm(NamedTuple):
    """One ``(increase (total-cost) X)``: X is a constant or a static function term."""

    constant: int = 0
    function: Atom | None = None


class ConditionalEffect(NamedTuple):
    """``(forall (variables) (when condition effects))`` of an action (ADL).

    The condition is the conjunction of ``literals``, ``equalities`` and the
    other ``formulas`` (:mod:`vbp_asp.task.formula`), evaluated in the state
    before the step like the precondition; ``variables`` (possibly none) are
    bound to every object of their types. ``free``: FILTER dropped a literal
    of the condition, so in that view the effect may or may not take place
    (a choice of the solver: the only rule that is a relaxation).
    """

    variables: tuple[TypedName, ...] = ()
    literals: tuple[Literal, ...] = ()
    equalities: tuple[Equality, ...] = ()
    formulas: tuple[Formula, ...] = ()
    add_effects: tuple[Atom, ...] = ()
    del_effects: tuple[Atom, ...] = ()
    free: bool = False

    def atoms(self) -> Iterable[Atom]:
        """The atoms of the condition's literals and of the effects."""
        yield from (lit.atom for lit in self.literals)
        yield from self.add_effects
        yield from self.del_effects


@dataclass(frozen=True)
class DerivedPredicate:
    """``(:derived (head ?x ...) body)``: ``head`` holds exactly where ``body`` does
    (least fixpoint, stratified negation). ``parameters`` type the head's variables."""

    head: Atom
    parameters: tuple[TypedName, ...]
    body: Formula
    pos: SourcePos | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Action:
    """An action schema; ``pos`` is where it was defined (not part of equality).

    The precondition is the conjunction of ``preconditions``, ``equalities`` and
    ``conditions`` (the conjuncts that are no literal: ``or``, ``forall``, ...,
    :mod:`vbp_asp.task.formula`); ``effects`` are the conditional or quantified
    ones. A STRIPS action has neither.
    """

    name: str
    parameters: tuple[TypedName, ...]
    preconditions: tuple[Literal, ...] = ()
    equalities: tuple[Equality, ...] = ()
    add_effects: tuple[Atom, ...] = ()
    del_effects: tuple[Atom, ...] = ()
    cost: tuple[CostTerm, ...] = ()
    pos: SourcePos | None = field(default=None, compare=False, repr=False)
    conditions: tuple[Formula, ...] = ()
    effects: tuple[ConditionalEffect, ...] = ()

    @property
    def parameter_names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.parameters)

    def atoms(self) -> Iterable[Atom]:
        """Every atom in preconditions and unconditional effects (not in formulas
        and conditional effects: :meth:`is_strips` says whether there are any)."""
        yield from (lit.atom for lit in self.preconditions)
        yield from self.add_effects
        yield from self.del_effects

    @property
    def is_strips(self) -> bool:
        """True without precondition formulas and conditional effects."""
        return not self.conditions and not self.effects

    def bind(self, args: tuple[str, ...]) -> Operator:
        """The ground instance with ``args`` for the parameters, in order (types unchecked)."""
        binding = dict(zip(self.parameter_names, args))
        return Operator(
            self,
            tuple(args),
            binding,
            tuple(lit.substitute(binding) for lit in self.preconditions),
            tuple(atom.substitute(binding) for atom in self.add_effects),
            tuple(atom.substitute(binding) for atom in self.del_effects),
        )


@dataclass(frozen=True)
class Operator:
    """A schema with its parameters bound (by :meth:`Action.bind`): what a plan step does.

    Equal operators have the same schema and arguments; the other fields are
    derived from them.
    """

    schema: Action
    args: tuple[str, ...]
    binding: Mapping[str, str] = field(compare=False, repr=False)
    preconditions: tuple[Literal, ...] = field(compare=False, repr=False)
    add_effects: tuple[Atom, ...] = field(compare=False, repr=False)
    del_effects: tuple[Atom, ...] = field(compare=False, repr=False)

    def unmet(self, state: Collection[Atom]) -> Equality | Literal | None:
        """The first violated equality, else the first ground precondition false in
        ``state``, else None."""
        for eq in self.schema.equalities:
            if not eq.holds(self.binding):
                return eq
        for lit in self.preconditions:
            if not lit.holds(state):
                return lit
        return None

    def applicable(self, state: Collection[Atom]) -> bool:
        """True if the equalities hold and every precondition holds in ``state``."""
        return self.unmet(state) is None

    def apply(self, state: set[Atom]) -> None:
        """Turn ``state`` into the successor: delete, then add (an atom both deleted
        and added holds)."""
        state.difference_update(self.del_effects)
        state.update(self.add_effects)

    def __str__(self) -> str:
        return "(" + " ".join((self.schema.name, *self.args)) + ")"


@dataclass(frozen=True, order=True)
class GroundAction:
    """An action schema name with one object per parameter: one plan step."""

    name: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        return "(" + " ".join((self.name, *self.args)) + ")"


@dataclass(frozen=True, eq=False)
class Task:
    """A typed STRIPS planning task with action costs (domain + problem)."""

    domain_name: str
    problem_name: str
    types: Mapping[str, tuple[str, ...]]
    objects: Mapping[str, tuple[str, ...]]
    predicates: Mapping[str, Predicate]
    functions: Mapping[str, Predicate]
    actions: tuple[Action, ...]
    init: frozenset[Atom]
    function_values: Mapping[Atom, int]
    goal: tuple[Literal, ...]
    metric: bool = False
    constants: frozenset[str] = frozenset()
    domain_path: str = ""
    problem_path: str = ""
    goal_conditions: tuple[Formula, ...] = ()
    derived: tuple[DerivedPredicate, ...] = ()

    @property
    def is_strips(self) -> bool:
        """True for a STRIPS task: no formula beyond literals, no conditional effect,
        no derived predicate (the state-space searches, LM-cut and the invariants
        handle these tasks only)."""
        return not self.goal_conditions and not self.derived and \
            all(action.is_strips for action in self.actions)

    # -- types -----------------------------------------------------------------

    def supertypes(self, type_name: str) -> frozenset[str]:
        """The type itself and all its ancestors (always including ``object``)."""
        seen: set[str] = set()
        todo = [type_name]
        while todo:
            t = todo.pop()
            if t not in seen:
                seen.add(t)
                todo.extend(self.types.get(t, ()))
        seen.add(ROOT_TYPE)
        return frozenset(seen)

    @cached_property
    def _object_types(self) -> dict[str, frozenset[str]]:
        closure: dict[str, frozenset[str]] = {}
        for obj, declared in self.objects.items():
            closure[obj] = frozenset().union(*(self.supertypes(t) for t in declared))
        return closure

    def types_of(self, obj: str) -> frozenset[str]:
        """All types an object belongs to (declared types and their ancestors)."""
        return self._object_types[obj]

    def has_type(self, obj: str, types: tuple[str, ...]) -> bool:
        """True if ``obj`` belongs to one of ``types`` (an ``either`` list)."""
        return any(t in self._object_types[obj] for t in types)

    def objects_of(self, types: tuple[str, ...]) -> tuple[str, ...]:
        """All objects (sorted) of one of the given types, computed once per ``types``
        (the invariant check asks for each term of each action it examines)."""
        found = self._objects_by_types.get(types)
        if found is None:
            found = tuple(sorted(o for o in self.objects if self.has_type(o, types)))
            self._objects_by_types[types] = found
        return found

    @cached_property
    def _objects_by_types(self) -> dict[tuple[str, ...], tuple[str, ...]]:
        return {}

    # -- predicates --------------------------------------------------------------

    @cached_property
    def fluent_predicates(self) -> frozenset[str]:
        """Predicates that some action adds or deletes, and the derived predicates."""
        changed = {atom.predicate for action in self.actions
                   for atom in (*action.add_effects, *action.del_effects)}
        changed.update(atom.predicate for action in self.actions for effect in action.effects
                       for atom in (*effect.add_effects, *effect.del_effects))
        return frozenset(changed) | self.derived_predicates

    @cached_property
    def derived_predicates(self) -> frozenset[str]:
        """Predicates defined by ``:derived`` rules."""
        return frozenset(d.head.predicate for d in self.derived)

    @cached_property
    def static_predicates(self) -> frozenset[str]:
        """Predicates that no action changes: their truth is fixed by ``init``."""
        return frozenset(self.predicates) - self.fluent_predicates

    @cached_property
    def _schemas(self) -> dict[str, Action]:
        schemas: dict[str, Action] = {}
        for action in self.actions:
            schemas.setdefault(action.name, action)
        return schemas

    def action(self, name: str) -> Action:
        """The schema called ``name`` (KeyError if there is none)."""
        return self._schemas[name]

    def unmet_goal(self, state: Collection[Atom]) -> Literal | None:
        """The first goal literal that does not hold in ``state``, None when the goal
        literals hold (the validator checks ``goal_conditions`` and derived atoms)."""
        for lit in self.goal:
            if not lit.holds(state):
                return lit
        return None

    # -- costs -------------------------------------------------------------------

    @property
    def unit_cost(self) -> bool:
        """True when every action costs 1 (no metric in the problem)."""
        return not self.metric

    def ground_cost(self, action: Action, args: tuple[str, ...]) -> int:
        """Cost of one instance of ``action`` (function values default to 0)."""
        if not self.metric:
            return 1
        binding = dict(zip(action.parameter_names, args))
        total = 0
        for term in action.cost:
            if term.function is None:
                total += term.constant
            else:
                total += self.function_values.get(term.function.substitute(binding), 0)
        return total

    def plan_cost(self, plan: Iterable[GroundAction]) -> int:
        """The sum of :meth:`ground_cost` over the steps (KeyError for an unknown schema)."""
        return sum(self.ground_cost(self.action(step.name), step.args) for step in plan)


#: MODIFY's restriction of the actions offered to a view, as the ASP compiler
#: consumes it: schema name -> the set of partial groundings allowed for it, each
#: a frozenset of (parameter name, object) pairs. A schema absent from the mapping
#: is offered unrestricted; a schema mapped to an empty set is not offered at all.
#: An empty partial grounding (``frozenset()``) also means "unrestricted".
Pins = Mapping[str, frozenset[frozenset[tuple[str, str]]]]

#: Abstract plans a view may not repeat (the recovering planner's nogoods): each
#: is the set of the view's ground actions that one earlier plan had pinned. A
#: plan *escapes* a nogood when one of its steps lies outside it; a plan that
#: does not would give the next view the same pins or fewer (:func:`escapes`).
Nogoods = tuple[frozenset["GroundAction"], ...]


def escapes(plan: Iterable[GroundAction], nogoods: Nogoods) -> bool:
    """True if ``plan`` has, for every nogood, a step outside it."""
    steps = set(plan)
    return all(steps - nogood for nogood in nogoods)
