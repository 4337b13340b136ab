"""Views derived from the domain (``--views auto``): an ordered monotonic hierarchy.

The derivation follows Knoblock's ALPINE on the lifted domain, refined by the
problem's goal, and then places view boundaries where goals enter:

0. **ADL**: a derived predicate stands, wherever it occurs, for the basic
   predicates it depends on (transitively); a precondition or goal formula
   is read as its predicates. A conditional effect *reads* the schema's
   precondition and its own condition.
1. **Relevance** (with a problem): the goal's fluent predicates are relevant,
   and so is every fluent a schema reads to change a relevant predicate. The
   other fluents are *irrelevant*: no schema that can serve the goal reads
   them. Without a problem every fluent is relevant.
2. **Constraints**: a schema that changes a relevant predicate ``e`` ties ``e``
   to each other relevant predicate it changes or reads to change ``e``,
   ``x``: ``x`` may not enter a view before ``e`` (edge ``e -> x``).
3. **Levels**: the strongly connected components of that graph, each at the
   length of the longest constraint path into it (depth 0 first; incomparable
   components share a level).
4. **Views** (with a problem): a view begins at each level that holds a goal
   predicate; a level without one joins the next level that has one, and the
   levels after the last goal level form the last view. A view that adds no
   goal would refine the plan before it blind to the goals the next view adds;
   joined, one solve sees both. (Kitchen catalog and its five variants, mode S,
   in-process: total cost 840; 871 with a view per level, 874 with such levels
   joined to the level before, 844 with the hand-written views.) Without a
   problem every level is a view.
5. **Groups**: the static predicates in the first view (they only narrow the
   bindings), one group per view, the irrelevant fluents in the last view;
   a derived predicate in the group of the first view that holds all the
   basic predicates it depends on (the static group when they are static).

What this guarantees: every schema that changes a relevant predicate changes
relevant predicates of one level only, and reads relevant predicates of that
level or of later views. So the schemas a later view adds never change a
literal of an earlier view -- that view's literals change only through the
(pinned) schemas of the plans before -- and an irrelevant fluent never blocks
a step that serves the goal (ordered monotonicity, Knoblock 1994). What it does
not guarantee: that an abstract plan has a refinement at all (its pins may bind
a device or object that no detailed plan can use, or pick one of two equally
cheap abstract plans whose refinements differ in cost); the recovering chain
(:mod:`vbp_asp.vbp.planner`) backtracks over such choices. Where all relevant
fluents fall into one level the domain has no useful hierarchy: one view, and
:attr:`Hierarchy.note` says why.
"""

from __future__ import annotations

import json
import textwrap
from collections.abc import Iterable, Mapping, Sequence
from typing import NamedTuple

from vbp_asp.task.formula import predicates
from vbp_asp.task.graph import components as strongly_connected, derived_dependencies
from vbp_asp.task.model import Action, Task
from vbp_asp.vbp.views import View, ViewSpec, single_view

#: The ``--views`` argument (and catalog ``views:`` value) that asks for derived views.
AUTO = "auto"

STATIC_GROUP = "static"
IRRELEVANT_GROUP = "irrelevant"

#: At most this many witnesses are printed per group (the rest are counted).
SHOWN_WITNESSES = 4


class Witness(NamedTuple):
    """Why ``later`` may not enter a view before ``earlier``: ``schema`` changes
    ``earlier`` and reads ``later`` (``needs``) or changes it too."""

    earlier: str
    later: str
    schema: str
    needs: bool

    def __str__(self) -> str:
        verb = "reads" if self.needs else "also changes"
        return f"{self.schema} changes {self.earlier} and {verb} {self.later}"


class Level(NamedTuple):
    """One derived group: its predicates, the goal predicates among them, and for
    each component not at depth 0 the constraint that puts it after the one before."""

    predicates: tuple[str, ...]
    goal: tuple[str, ...]
    witnesses: tuple[Witness, ...]


class Hierarchy(NamedTuple):
    """The derived views: ``levels`` in view order (view k holds levels 1..k),
    the static and the irrelevant predicates, and ``note`` when there is one view."""

    levels: tuple[Level, ...]
    static: tuple[str, ...]
    irrelevant: tuple[str, ...]
    goal_directed: bool
    note: str = ""

    @property
    def view_count(self) -> int:
        return max(len(self.levels), 1)

    def groups(self) -> tuple[tuple[str, tuple[str, ...]], ...]:
        """(group name, predicates) in file order: static, level1..N, irrelevant."""
        groups = [(STATIC_GROUP, self.static)] if self.static else []
        groups += [(f"level{i}", level.predicates) for i, level in enumerate(self.levels, 1)]
        if self.irrelevant:
            groups.append((IRRELEVANT_GROUP, self.irrelevant))
        return tuple(groups)

    def view_groups(self) -> tuple[tuple[str, ...], ...]:
        """The group names of each view, first to last."""
        names = [name for name, _ in self.groups()]
        base = [STATIC_GROUP] if self.static else []
        views = [tuple(base + [f"level{j}" for j in range(1, k + 1)])
                 for k in range(1, len(self.levels))]
        return (*views, tuple(names))

    def spec(self, task: Task) -> ViewSpec:
        """The views as :func:`~vbp_asp.vbp.viewsfile.load_views` would read them."""
        groups = self.groups()
        if not groups:
            return single_view(task)
        members = dict(groups)
        views = tuple(View(index=i, groups=names,
                           predicates=frozenset(p for g in names for p in members[g]))
                      for i, names in enumerate(self.view_groups(), 1))
        return ViewSpec(groups=groups, views=views)


def derive_views(task: Task) -> ViewSpec:
    """The views of ``task`` derived from its domain and goal (module docstring)."""
    return derive_hierarchy(task).spec(task)


def resolve_views(argument: str | None, task: Task) -> tuple[ViewSpec, Hierarchy | None]:
    """The views a ``--views`` argument names -- none: one view; ``auto``: derived
    (with the hierarchy they come from); else a views file -- for ``task``."""
    if argument is None:
        return single_view(task), None
    if argument == AUTO:
        hierarchy = derive_hierarchy(task)
        return hierarchy.spec(task), hierarchy
    from vbp_asp.vbp.viewsfile import load_views  # YAML is imported to read a file only
    return load_views(argument, task), None


def derive_hierarchy(task: Task, goal_directed: bool = True) -> Hierarchy:
    """The hierarchy of ``task``; ``goal_directed=False`` ignores the problem's goal
    (every fluent relevant, a view per level), as for a domain without a problem."""
    needs = derived_dependencies(task)
    fluents = task.fluent_predicates - task.derived_predicates

    def basic(names: Iterable[str]) -> frozenset[str]:
        names = frozenset(names)
        return names.union(*(needs[p] for p in names & needs.keys())) - needs.keys()

    named = {lit.atom.predicate for lit in task.goal}.union(
        *map(predicates, task.goal_conditions))
    goal = basic(named) & fluents
    parts = [(a.name, changes, basic(reads) & fluents, all_changes)
             for a in task.actions for changes, reads, all_changes in _parts(a)]
    relevant = _relevant(parts, goal) if goal_directed else fluents
    edges = _constraints(parts, relevant)
    components = strongly_connected(relevant, edges)
    depth, witness = _depths(components, edges)
    layers = [[i for i in sorted(depth) if depth[i] == d] for d in sorted(set(depth.values()))]
    if goal_directed:
        layers = _join_at_goals(layers, components, goal)
    groups = [list(task.static_predicates)]
    groups += [[p for i in layer for p in components[i]] for layer in layers]
    groups.append(sorted(fluents - relevant))
    group_of = {p: k for k, members in enumerate(groups) for p in members}
    for p in sorted(needs):  # the group of the first view holding its basic predicates
        groups[max((group_of[q] for q in basic([p])), default=0)].append(p)
    goal |= named & needs.keys()
    levels = tuple(Level(tuple(sorted(members)), tuple(sorted(goal.intersection(members))),
                         tuple(sorted(witness[i] for i in layer if i in witness)))
                   for layer, members in zip(layers, groups[1:-1]))
    note = _why_one_view(components, edges, goal_directed) if len(levels) <= 1 else ""
    return Hierarchy(levels=levels, static=tuple(sorted(groups[0])),
                     irrelevant=tuple(sorted(groups[-1])), goal_directed=goal_directed,
                     note=note)


#: A part of a schema: (its name, what the part changes, what it reads, all the schema changes)
Part = tuple[str, frozenset[str], frozenset[str], frozenset[str]]


def _parts(action: Action) -> list[tuple[frozenset[str], frozenset[str], frozenset[str]]]:
    """(changes, reads, every change of the schema): the plain effects with the
    precondition, then each conditional effect with the precondition and its condition."""
    reads = frozenset(lit.atom.predicate for lit in action.preconditions).union(
        *map(predicates, action.conditions))
    plain = frozenset(a.predicate for a in (*action.add_effects, *action.del_effects))
    conditional = [(frozenset(a.predicate for a in (*e.add_effects, *e.del_effects)),
                    reads.union((lit.atom.predicate for lit in e.literals),
                                *map(predicates, e.formulas)))
                   for e in action.effects]
    every = plain.union(*(changes for changes, _ in conditional))
    return [(changes, needs, every) for changes, needs in [(plain, reads), *conditional]]


def _relevant(parts: Sequence[Part], goal: frozenset[str]) -> frozenset[str]:
    """The goal's fluents and, transitively, what schemas read to change them."""
    relevant = set(goal)
    grown = True
    while grown:
        grown = False
        for _, changes, reads, _ in parts:
            if changes & relevant and not reads <= relevant:
                relevant |= reads
                grown = True
    return frozenset(relevant)


def _constraints(parts: Sequence[Part], relevant: frozenset[str]
                 ) -> dict[str, dict[str, Witness]]:
    """earlier -> later -> the schema that ties them (one that reads ``later`` if
    any, the first by name: independent of the order of the domain's schemas)."""
    edges: dict[str, dict[str, Witness]] = {p: {} for p in relevant}
    for name, changes, reads, every in parts:
        for earlier in changes & relevant:
            for later in ((every | reads) & relevant) - {earlier}:
                why = Witness(earlier, later, name, later in reads)
                known = edges[earlier].get(later)
                if known is None or (not why.needs, why.schema) < (not known.needs, known.schema):
                    edges[earlier][later] = why
    return edges


def _depths(components: list[tuple[str, ...]], edges: Mapping[str, Mapping[str, Witness]]
            ) -> tuple[dict[int, int], dict[int, Witness]]:
    """Each component's longest constraint path from a source, and the constraint
    from a component one level up that puts it there (none at depth 0)."""
    owner = {p: i for i, component in enumerate(components) for p in component}
    depth: dict[int, int] = {}
    witness: dict[int, Witness] = {}
    for i in range(len(components)):
        depth.setdefault(i, 0)
        for earlier in components[i]:
            for later, why in sorted(edges[earlier].items()):
                j = owner[later]
                if j != i and depth[i] + 1 > depth.get(j, 0):
                    depth[j] = depth[i] + 1
                    witness[j] = why
    return depth, witness


def _join_at_goals(layers: list[list[int]], components: list[tuple[str, ...]],
                   goal: frozenset[str]) -> list[list[int]]:
    """Layers merged so that a view begins at each layer with a goal predicate
    (module docstring, step 4)."""
    has_goal = [any(set(components[i]) & goal for i in layer) for layer in layers]
    joined: list[list[int]] = []
    pending: list[int] = []
    for k, layer in enumerate(layers):
        pending += layer
        if has_goal[k] or k == len(layers) - 1:
            joined.append(pending)  # the levels after the last goal level: one view
            pending = []
    return joined


def _why_one_view(components: list[tuple[str, ...]], edges: Mapping[str, Mapping[str, Witness]],
                  goal_directed: bool) -> str:
    """The note of a hierarchy with one view: which fluents tie everything together."""
    if not components:
        what = "the goal names no fluent" if goal_directed else "no action changes a predicate"
        return f"no useful hierarchy: {what}; one view"
    if len(components) > 1:
        return (f"no useful hierarchy: the relevant fluents form {len(components)} "
                "components that do not constrain each other, so none comes first; one view")
    if len(components[0]) == 1:
        return f"no useful hierarchy: one relevant fluent ({components[0][0]}); one view"
    cycle = "; ".join(map(str, _cycle(components[0], edges)))
    return (f"no useful hierarchy: all {len(components[0])} relevant fluents constrain "
            f"each other (e.g. {cycle}), so none can come first; one view")


def _cycle(component: tuple[str, ...], edges: Mapping[str, Mapping[str, Witness]]
           ) -> list[Witness]:
    """A shortest constraint cycle through the component's first predicate."""
    start = component[0]
    members = set(component)
    previous: dict[str, Witness] = {}
    frontier = [start]
    while frontier:
        following = []
        for node in frontier:
            for succ, why in sorted(edges[node].items()):
                if succ == start:
                    path = [why]
                    while path[0].earlier != start:
                        path.insert(0, previous[path[0].earlier])
                    return path
                if succ in members and succ not in previous:
                    previous[succ] = why
                    following.append(succ)
        frontier = following
    return []


#: Lines of the printed views file are wrapped at this width where a list allows it.
WIDTH = 88


def hierarchy_yaml(hierarchy: Hierarchy, source: str) -> str:
    """The views file of ``hierarchy`` (the format of ``views/kitchen.yaml``), with a
    comment per group saying why it is where it is; ``source`` names the input."""
    lines = textwrap.wrap(
        f"Views derived by 'vbp-asp views' from {source}: an ordered monotonic hierarchy "
        "(vbp_asp/vbp/derive.py), where a schema a later view adds never changes a literal "
        "of an earlier view. Edit freely.", WIDTH, initial_indent="# ", subsequent_indent="# ",
        break_on_hyphens=False, break_long_words=False)
    if hierarchy.note:
        lines += textwrap.wrap(f"{hierarchy.note}.", WIDTH, initial_indent="# ",
                               subsequent_indent="# ")
    lines.append("groups:")
    reasons = dict(_reasons(hierarchy))
    for name, members in hierarchy.groups():
        lines += textwrap.wrap(f"{name}: {reasons[name]}", WIDTH, initial_indent="  # ",
                               subsequent_indent="  #   ")
        lines += _flow(f"  {name}: ", members)
    lines.append("views:")
    for names in hierarchy.view_groups():
        lines += _flow("  - ", names)
    return "\n".join(lines) + "\n"


def _reasons(hierarchy: Hierarchy) -> Iterable[tuple[str, str]]:
    yield STATIC_GROUP, "no action changes them: in view 1, where they narrow bindings"
    for i, level in enumerate(hierarchy.levels, 1):
        parts = []
        if hierarchy.goal_directed:
            parts.append(f"goal {', '.join(level.goal)}" if level.goal else "no goal")
        if level.witnesses:
            shown = "; ".join(map(str, level.witnesses[:SHOWN_WITNESSES]))
            more = len(level.witnesses) - SHOWN_WITNESSES
            parts.append(f"not earlier, since {shown}" + (f"; {more} more" if more > 0 else ""))
        else:
            parts.append("no constraint puts it later")
        yield f"level{i}", "; ".join(parts)
    yield IRRELEVANT_GROUP, "no action that can serve the goal reads them: in the last view"


def _flow(prefix: str, names: Iterable[str]) -> list[str]:
    """``prefix[a, b, ...]`` wrapped at WIDTH, continuation lines under the first name."""
    lines, line = [], prefix + "["
    indent = " " * len(line)
    items = [_scalar(n) for n in names]
    for k, item in enumerate(items):
        text = item + ("," if k < len(items) - 1 else "]")
        if len(line) + len(text) + 1 > WIDTH and not line.endswith("["):
            lines.append(line.rstrip())
            line = indent
        line += text + (" " if k < len(items) - 1 else "")
    return [*lines, line]


def _scalar(name: str) -> str:
    """``name`` as a YAML scalar that reads back as that string (``on`` is quoted)."""
    import yaml  # writing a views file; planning without one does not import YAML

    plain = name and not name[0] in "!&*-?:,[]{}#|>@`\"'%" and not any(
        c in name for c in ",[]{}#: ")
    return name if plain and yaml.safe_load(name) == name else json.dumps(name)
