"""Delete-relaxed reachability: which atoms and ground actions can ever occur.

The relaxation ignores delete effects and negative preconditions on fluent
predicates, so its fixpoint over-approximates every reachable state: an atom
it does not reach is false in every reachable state, an action it does not
reach is never applicable. Everything else is exact: parameter types,
equalities, static predicates (true exactly where ``init`` says, so negative
static preconditions are checked too) and constants.

Grounding joins each schema's positive preconditions instead of enumerating
the cross product of parameter domains, in the style of Datalog's semi-naive
evaluation and Fast Downward's relaxed exploration: atoms are processed one at
a time from a queue; a new atom ``a`` that matches precondition ``i`` of a
schema binds the variables of ``i``, and the other preconditions are joined
against the atoms processed so far through hash indexes keyed on their bound
argument positions (join orders are compiled once per schema and trigger).
Every applicable binding is found when the last of its fluent preconditions is
processed. Parameters that occur in no positive precondition range over the
objects of their type.
"""

from __future__ import annotations

from collections import defaultdict, deque
from collections.abc import Iterator
from typing import NamedTuple

from vbp_asp.task.model import Action, Atom, GroundAction, Task, is_variable

_Args = tuple[str, ...]


class _JoinStep(NamedTuple):
    """Match one precondition atom against the index on its bound positions."""

    predicate: str
    key_positions: tuple[int, ...]
    key_terms: tuple[str, ...]  # variable (bound before this step) or constant
    new_vars: tuple[tuple[int, str], ...]  # (position, variable) first bound here


class _Rule(NamedTuple):
    """One way to ground a schema: bind from a trigger atom, then join the rest."""

    schema: int
    trigger: tuple[str, ...] | None  # terms of the trigger precondition, None: no trigger
    steps: tuple[_JoinStep, ...]
    free_vars: tuple[str, ...]  # parameters bound by no precondition


class _Grounder:
    """The relaxed fixpoint over one task (see the module docstring)."""

    def __init__(self, task: Task) -> None:
        self.task = task
        self.static = task.static_predicates
        self.ordered = {
            a.name: {p.name: task.objects_of(p.types) for p in a.parameters} for a in task.actions
        }
        self.domains = {
            name: {var: frozenset(objs) for var, objs in params.items()}
            for name, params in self.ordered.items()
        }
        self.static_negative = [
            tuple(lit for lit in a.preconditions
                  if not lit.positive and lit.atom.predicate in self.static)
            for a in task.actions
        ]
        self.known: set[Atom] = set()
        self.index: dict[tuple[str, tuple[int, ...]], dict[_Args, list[_Args]]] = {}
        self.tables: dict[str, list[tuple[tuple[int, ...], dict[_Args, list[_Args]]]]] = {}
        self.triggers: dict[str, list[_Rule]] = defaultdict(list)
        self.start_rules: list[_Rule] = []
        self.actions: set[tuple[int, _Args]] = set()
        self.queue: deque[Atom] = deque()
        for number, action in enumerate(task.actions):
            self._compile(number, action)

    # -- compiling join orders ---------------------------------------------------

    def _compile(self, number: int, action: Action) -> None:
        positive = [lit.atom for lit in action.preconditions if lit.positive]
        fluent = [i for i, atom in enumerate(positive) if atom.predicate not in self.static]
        if not fluent:
            self.start_rules.append(self._rule(number, action, None, positive))
        for i in fluent:
            rest = positive[:i] + positive[i + 1 :]
            rule = self._rule(number, action, positive[i], rest)
            self.triggers[positive[i].predicate].append(rule)

    def _rule(self, number: int, action: Action, trigger: Atom | None, rest: list[Atom]) -> _Rule:
        bound: set[str] = {t for t in trigger.args if is_variable(t)} if trigger else set()
        steps: list[_JoinStep] = []
        todo = list(rest)
        while todo:
            def score(atom: Atom) -> tuple[int, int, int]:
                known = sum(1 for t in atom.args if not is_variable(t) or t in bound)
                return (known == len(atom.args), known, atom.predicate in self.static)

            atom = max(todo, key=score)
            todo.remove(atom)
            key_positions = tuple(
                i for i, t in enumerate(atom.args) if not is_variable(t) or t in bound
            )
            new_vars: list[tuple[int, str]] = []
            for i, t in enumerate(atom.args):
                if i not in key_positions:
                    new_vars.append((i, t))
            bound.update(t for _, t in new_vars)
            steps.append(
                _JoinStep(atom.predicate, key_positions,
                          tuple(atom.args[i] for i in key_positions), tuple(new_vars))
            )
            if (atom.predicate, key_positions) not in self.index:
                table: dict[_Args, list[_Args]] = {}
                self.index[(atom.predicate, key_positions)] = table
                self.tables.setdefault(atom.predicate, []).append((key_positions, table))
        free = tuple(p for p in action.parameter_names if p not in bound)
        return _Rule(number, tuple(trigger.args) if trigger else None, tuple(steps), free)

    # -- the fixpoint --------------------------------------------------------------

    def run(self) -> None:
        for atom in self.task.init:
            if atom.predicate in self.static:
                self._insert(atom)
        for rule in self.start_rules:
            self._fire(rule, {})
        self.queue.extend(a for a in self.task.init if a.predicate not in self.static)
        while self.queue:
            atom = self.queue.popleft()
            if atom in self.known:
                continue
            self._insert(atom)
            for rule in self.triggers.get(atom.predicate, ()):
                binding = self._unify(rule, atom.args)
                if binding is not None:
                    self._fire(rule, binding)

    def _insert(self, atom: Atom) -> None:
        self.known.add(atom)
        for positions, table in self.tables.get(atom.predicate, ()):
            key = tuple(atom.args[i] for i in positions)
            table.setdefault(key, []).append(atom.args)

    def _unify(self, rule: _Rule, args: _Args) -> dict[str, str] | None:
        assert rule.trigger is not None
        if len(args) != len(rule.trigger):
            return None
        domains = self.domains[self.task.actions[rule.schema].name]
        binding: dict[str, str] = {}
        for term, value in zip(rule.trigger, args):
            if not is_variable(term):
                if term != value:
                    return None
            elif term in binding:
                if binding[term] != value:
                    return None
            elif value in domains.get(term, ()):
                binding[term] = value
            else:
                return None
        return binding

    def _fire(self, rule: _Rule, binding: dict[str, str]) -> None:
        action = self.task.actions[rule.schema]
        for full in self._join(rule, 0, binding):
            args = tuple(full[p] for p in action.parameter_names)
            if (rule.schema, args) in self.actions or not self._final_checks(rule.schema, full):
                continue
            self.actions.add((rule.schema, args))
            for atom in action.add_effects:
                ground = atom.substitute(full)
                if ground not in self.known:
                    self.queue.append(ground)

    def _join(self, rule: _Rule, depth: int, binding: dict[str, str]) -> Iterator[dict[str, str]]:
        if depth == len(rule.steps):
            yield from self._free(rule, 0, binding)
            return
        step = rule.steps[depth]
        key = tuple(binding.get(t, t) for t in step.key_terms)
        rows = self.index[(step.predicate, step.key_positions)].get(key, ())
        domains = self.domains[self.task.actions[rule.schema].name]
        for row in rows:
            extended = dict(binding)
            for position, var in step.new_vars:
                value = row[position]
                if var in extended:
                    if extended[var] != value:
                        break
                elif value in domains.get(var, ()):
                    extended[var] = value
                else:
                    break
            else:
                yield from self._join(rule, depth + 1, extended)

    def _free(self, rule: _Rule, i: int, binding: dict[str, str]) -> Iterator[dict[str, str]]:
        if i == len(rule.free_vars):
            yield binding
            return
        var = rule.free_vars[i]
        for value in self.ordered[self.task.actions[rule.schema].name][var]:
            yield from self._free(rule, i + 1, {**binding, var: value})

    def _final_checks(self, number: int, binding: dict[str, str]) -> bool:
        """The equalities and static negative preconditions of schema ``number`` hold."""
        for eq in self.task.actions[number].equalities:
            if not eq.holds(binding):
                return False
        for lit in self.static_negative[number]:
            if not lit.substitute(binding).holds(self.task.init):
                return False
        return True


def relaxed_reachable(task: Task) -> tuple[frozenset[Atom], list[GroundAction]]:
    """Fluent atoms and ground actions reachable in the delete relaxation.

    The atoms include the fluent atoms of ``init``; the actions (sorted) are all
    ground actions whose positive preconditions, types, equalities and static
    negative preconditions can be satisfied in the relaxed fixpoint.
    """
    grounder = _Grounder(task)
    grounder.run()
    atoms = frozenset(a for a in grounder.known if a.predicate not in grounder.static)
    actions = sorted(GroundAction(task.actions[s].name, args) for s, args in grounder.actions)
    return atoms, actions
