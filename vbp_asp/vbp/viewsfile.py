"""The views file (SPEC §3): predicate groups and a growing sequence of views.

A views file names groups of predicates and lists the views as lists of group
names::

    groups:                       # every basic predicate of the domain in exactly one group
      required:   [present]
      elementary: [hot, cold]
      device:     [open, on]
    views:                        # strictly growing; the last view holds every group
      - [required, elementary]
      - [required, elementary, device]

The file is read with PyYAML's safe loader at the *node* level
(``yaml.compose``), not as Python data, for two reasons: every node keeps its
position, so each error points at the offending name as ``path:line:col``;
and scalars keep their text, so a predicate called ``on`` or ``off`` (YAML
1.1 booleans) stays a name. Names are case-insensitive, as in PDDL, and are
lower-cased.

A derived predicate (``:derived``, declared in ``:predicates`` like any
other) may be listed in a group, or in none: then it is placed in the first
view that keeps every basic predicate it depends on, transitively through
other derived predicates (:func:`~vbp_asp.task.graph.derived_dependencies`),
and in every later view -- in ``View.predicates``; no group names it. (A
listed one in a view that misses one of those is dropped there by FILTER.)
A basic predicate in no group is an error. Without a views file a task
is planned with :func:`~vbp_asp.vbp.views.single_view`; ``--views auto``
derives the views instead (:mod:`vbp_asp.vbp.derive`).
"""

from __future__ import annotations

import dataclasses
import difflib
import os
from collections.abc import Iterable

import yaml

from vbp_asp.errors import SourcePos, VbpError, ViewsError
from vbp_asp.files import read_text
from vbp_asp.task.graph import derived_dependencies
from vbp_asp.task.model import Task
from vbp_asp.vbp.views import View, ViewSpec

_TOP_KEYS = ("groups", "views")


def load_views(path: str | os.PathLike[str], task: Task) -> ViewSpec:
    """Read and check the views file at ``path`` against ``task``'s predicates.

    Raises InputFileError if the file cannot be read, ViewsError if it is bad.
    """
    name = os.fspath(path)
    return parse_views(read_text(name), task, path=name)


def parse_views(text: str, task: Task, path: str = "views.yaml") -> ViewSpec:
    """Parse and check views text; ``path`` is only used in error positions."""
    return _Checker(path, task).spec(compose_yaml(text, path))


#: Deepest YAML nesting accepted; PyYAML's composer recurses, and the files here
#: are a few levels deep, so anything deeper is an error, not a RecursionError.
MAX_YAML_DEPTH = 64


class _DepthLimitedLoader(yaml.SafeLoader):
    """PyYAML's safe loader refusing nodes nested deeper than MAX_YAML_DEPTH."""

    _depth = 0

    def compose_node(self, parent: yaml.Node | None, index: object) -> yaml.Node | None:
        self._depth += 1
        try:
            if self._depth > MAX_YAML_DEPTH:
                raise yaml.composer.ComposerError(
                    None, None, f"nested deeper than {MAX_YAML_DEPTH} levels",
                    self.peek_event().start_mark)
            return super().compose_node(parent, index)  # type: ignore[no-any-return]
        finally:
            self._depth -= 1


def compose_yaml(text: str, path: str, error: type[VbpError] = ViewsError,
                 prefix: str = "invalid YAML") -> yaml.Node | None:
    """The YAML node tree of ``text`` (None if it holds no document); any YAML
    error becomes ``error`` positioned in ``path``, its message after ``prefix``."""
    try:
        return yaml.compose(text, Loader=_DepthLimitedLoader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        pos = SourcePos(path, mark.line + 1, mark.column + 1) if mark else SourcePos(path, 1, 1)
        problem = exc.problem or exc.context or "malformed YAML"
        if exc.context and problem.startswith("but "):  # "expected X" "but found Y"
            problem = f"{exc.context} {problem}"
        raise error(f"{prefix}: {problem}", pos) from None
    except yaml.reader.ReaderError as exc:  # a character YAML does not allow
        before = text[: exc.position]
        pos = SourcePos(path, before.count("\n") + 1, exc.position - before.rfind("\n"))
        raise error(f"{prefix}: unacceptable character #x{exc.character:04x}: "
                    f"{exc.reason}", pos) from None


class _Checker:
    """Turns the node tree into a ViewSpec, raising at the first bad node."""

    def __init__(self, path: str, task: Task) -> None:
        self.path = path
        self.task = task

    def error(self, node: yaml.Node, message: str) -> ViewsError:
        mark = node.start_mark
        return ViewsError(message, SourcePos(self.path, mark.line + 1, mark.column + 1))

    def spec(self, root: yaml.Node | None) -> ViewSpec:
        if root is None or _is_empty(root):
            raise ViewsError("the views file holds no document: expected a mapping "
                             "with keys 'groups' and 'views'", SourcePos(self.path, 1, 1))
        if not isinstance(root, yaml.MappingNode):
            raise self.error(root, "the views file must be a mapping with keys "
                                   "'groups' and 'views'")
        entries = self.mapping(root, "top-level key")
        for key, (key_node, _) in entries.items():
            if key not in _TOP_KEYS:
                raise self.error(key_node, f"unknown top-level key '{key}' "
                                           "(expected 'groups' and 'views')")
        for key in _TOP_KEYS:
            if key not in entries:
                raise self.error(root, f"missing key '{key}'")
        groups = self.groups(*entries["groups"])
        views = self.views(*entries["views"], groups)
        return ViewSpec(groups=tuple(groups.items()), views=self.place_derived(views, groups))

    def mapping(self, node: yaml.MappingNode, what: str) -> dict[str, tuple[yaml.Node, yaml.Node]]:
        """Lower-cased key -> (key node, value node), rejecting bad and repeated keys."""
        entries: dict[str, tuple[yaml.Node, yaml.Node]] = {}
        for key_node, value_node in node.value:
            key = self.name(key_node, what)
            if key in entries:
                raise self.error(key_node, f"duplicate {what} '{key}'")
            entries[key] = (key_node, value_node)
        return entries

    def name(self, node: yaml.Node, what: str) -> str:
        """The lower-cased text of a scalar name (``on`` stays ``on``, not true)."""
        if not isinstance(node, yaml.ScalarNode):
            raise self.error(node, f"expected a {what}, got {_kind(node)}")
        if _is_empty(node):
            raise self.error(node, f"expected a {what}, got an empty value")
        return node.value.strip().lower()

    def groups(self, key: yaml.Node, node: yaml.Node) -> dict[str, tuple[str, ...]]:
        if not isinstance(node, yaml.MappingNode) or not node.value:
            raise self.error(_at(key, node), "'groups' must be a mapping from group "
                                             "names to lists of predicates")
        owner: dict[str, str] = {}
        groups: dict[str, tuple[str, ...]] = {}
        for group, (group_node, members) in self.mapping(node, "group name").items():
            if not isinstance(members, yaml.SequenceNode):
                raise self.error(_at(group_node, members),
                                 f"group '{group}' must be a list of predicate names, "
                                 f"got {_kind(members)}")
            if not members.value:
                raise self.error(members, f"group '{group}' is empty")
            names: list[str] = []
            for item in members.value:
                predicate = self.name(item, "predicate name")
                if predicate not in self.task.predicates:
                    raise self.error(item, f"unknown predicate '{predicate}' in group "
                                           f"'{group}' (not in the domain)"
                                           + _suggest(predicate, self.task.predicates))
                if predicate in owner:
                    where = ("twice in group" if owner[predicate] == group
                             else f"in group '{owner[predicate]}' and in group")
                    raise self.error(item, f"predicate '{predicate}' is {where} '{group}'")
                owner[predicate] = group
                names.append(predicate)
            groups[group] = tuple(names)
        missing = sorted(set(self.task.predicates) - set(owner) - self.task.derived_predicates)
        if missing:
            raise self.error(key, "predicates of the domain in no group: " + ", ".join(missing))
        return groups

    def views(self, key: yaml.Node, node: yaml.Node,
              groups: dict[str, tuple[str, ...]]) -> tuple[View, ...]:
        if not isinstance(node, yaml.SequenceNode):
            raise self.error(_at(key, node),
                             f"'views' must be a list of views, got {_kind(node)}")
        if not node.value:
            raise self.error(node, "'views' is empty: at least one view is needed")
        views: list[View] = []
        for index, view_node in enumerate(node.value, start=1):
            view = self.view(index, view_node, groups)
            if views and not set(view.groups) > set(views[-1].groups):
                dropped = [g for g in views[-1].groups if g not in view.groups]
                detail = (f"it drops {_names('group', dropped)}" if dropped
                          else "it adds no group")
                raise self.error(view_node, f"view {index} is not a strict superset of "
                                            f"view {index - 1}: {detail}")
            views.append(view)
        absent = [g for g in groups if g not in views[-1].groups]
        if absent:
            predicates = sorted(p for g in absent for p in groups[g])
            raise self.error(node.value[-1], f"the last view (view {len(views)}) must hold "
                                             f"every predicate; it misses "
                                             f"{_names('group', absent)} "
                                             f"({', '.join(predicates)})")
        return tuple(views)

    def place_derived(self, views: tuple[View, ...], groups: dict[str, tuple[str, ...]]
                      ) -> tuple[View, ...]:
        """``views`` with each derived predicate no group lists added from the first
        view that holds every basic predicate it depends on (the last view holds all)."""
        listed = {p for members in groups.values() for p in members}
        derived = self.task.derived_predicates
        placed = [set(view.predicates) for view in views]
        for predicate, needs in sorted(derived_dependencies(self.task).items()):
            if predicate in listed:
                continue
            first = next(i for i, view in enumerate(views) if needs - derived <= view.predicates)
            for later in placed[first:]:
                later.add(predicate)
        return tuple(dataclasses.replace(view, predicates=frozenset(more))
                     for view, more in zip(views, placed))

    def view(self, index: int, node: yaml.Node, groups: dict[str, tuple[str, ...]]) -> View:
        if not isinstance(node, yaml.SequenceNode):
            raise self.error(node, f"view {index} must be a list of group names, "
                                   f"got {_kind(node)}")
        if not node.value:
            raise self.error(node, f"view {index} is empty")
        names: list[str] = []
        for item in node.value:
            group = self.name(item, "group name")
            if group not in groups:
                raise self.error(item, f"unknown group '{group}' in view {index}"
                                       + _suggest(group, groups))
            if group in names:
                raise self.error(item, f"group '{group}' is listed twice in view {index}")
            names.append(group)
        predicates = frozenset(p for g in names for p in groups[g])
        return View(index=index, groups=tuple(names), predicates=predicates)


def _is_empty(node: yaml.Node) -> bool:
    return isinstance(node, yaml.ScalarNode) and (
        node.tag == "tag:yaml.org,2002:null" or not node.value.strip())


def _at(key: yaml.Node, value: yaml.Node) -> yaml.Node:
    """Where to point for a bad value: the key when the value is missing."""
    return key if _is_empty(value) else value


def _kind(node: yaml.Node) -> str:
    if _is_empty(node):
        return "an empty value"
    if isinstance(node, yaml.MappingNode):
        return "a mapping"
    if isinstance(node, yaml.SequenceNode):
        return "a list"
    return f"a scalar '{node.value}'"


def _names(noun: str, names: list[str]) -> str:
    quoted = ", ".join(f"'{n}'" for n in names)
    return f"{noun} {quoted}" if len(names) == 1 else f"{noun}s {quoted}"


def _suggest(name: str, known: Iterable[str]) -> str:
    close = difflib.get_close_matches(name, sorted(known), n=1)
    return f"; did you mean '{close[0]}'?" if close else ""
