"""Goal catalogs (SPEC §7): many goals over one scene, run or exported.

A catalog is a YAML file naming a domain, a scene (a PDDL problem whose goal is
replaced by each entry's), an optional views file (or ``views: auto``: the views
derived for each entry's goal, :mod:`vbp_asp.vbp.derive`), and a list of goals; an
entry either gives a PDDL goal formula or ``combine``s earlier entries (the
conjunction of their goals). Every error carries ``file:line:col`` from the
YAML node marks; a goal formula's errors point into the YAML file itself.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import yaml

from vbp_asp.errors import CatalogError, OptionError, SourcePos
from vbp_asp.files import read_text
from vbp_asp.pddl.loader import load_task, parse_goal, replace_goal
from vbp_asp.task.model import Literal, Task
from vbp_asp.vbp.derive import AUTO, derive_views
from vbp_asp.vbp.options import PlanOptions, expand_modes
from vbp_asp.vbp.planner import plan_task
from vbp_asp.vbp.result import PlanResult
from vbp_asp.vbp.views import ViewSpec
from vbp_asp.vbp.viewsfile import compose_yaml, load_views

EXPECTATIONS = ("solvable", "unsolvable")
_ENTRY_KEYS = {"id", "description", "goal", "combine", "expect"}
_TOP_KEYS = {"domain", "scene", "views", "goals"}


@dataclass(frozen=True)
class CatalogEntry:
    """One goal of the catalog; ``goal`` is already resolved for ``combine``."""

    id: str
    description: str
    goal: tuple[Literal, ...]
    expect: str
    combine: tuple[str, ...] = ()


@dataclass(frozen=True)
class Catalog:
    """A loaded catalog: the scene task, its views (None: one view; with
    ``auto_views`` derived per entry) and the entries in file order."""

    path: str
    scene: Task
    views: ViewSpec | None
    entries: tuple[CatalogEntry, ...]
    auto_views: bool = False

    def task_for(self, entry: CatalogEntry) -> Task:
        """The scene with its goal replaced by the entry's."""
        return replace_goal(self.scene, entry.goal)

    def views_for(self, entry: CatalogEntry) -> ViewSpec | None:
        """The views ``entry`` is planned with."""
        return derive_views(self.task_for(entry)) if self.auto_views else self.views

    def check_modes(self, modes: str, only: tuple[str, ...] = ()) -> None:
        """OptionError unless ``modes`` fits the views of every entry (of ``only``)."""
        for entry in self.entries:
            if only and entry.id not in only:
                continue
            views = self.views_for(entry)
            try:
                expand_modes(modes, len(views.views) if views else 1)
            except OptionError as exc:
                if not self.auto_views:
                    raise
                raise OptionError(f"goal {entry.id}: {exc.message}; 'views: auto' derives the views "
                                  "per goal, so give one letter for all views") from None


def _pos(path: str, node: yaml.Node) -> SourcePos:
    return SourcePos(path, node.start_mark.line + 1, node.start_mark.column + 1)


def _mapping(path: str, node: yaml.Node, what: str) -> dict[str, tuple[yaml.Node, yaml.Node]]:
    if not isinstance(node, yaml.MappingNode):
        raise CatalogError(f"{what} must be a mapping", _pos(path, node))
    result: dict[str, tuple[yaml.Node, yaml.Node]] = {}
    for key, value in node.value:
        name = str(key.value).lower()
        if name in result:
            raise CatalogError(f"duplicate key '{name}' in {what}", _pos(path, key))
        result[name] = (key, value)
    return result


def _scalar(path: str, node: yaml.Node, what: str) -> str:
    if not isinstance(node, yaml.ScalarNode) or node.value == "":
        raise CatalogError(f"{what} must be a non-empty string", _pos(path, node))
    return str(node.value)


def load_catalog(path: str | os.PathLike[str]) -> Catalog:
    """Load and check a catalog file and the domain, scene and views it names."""
    path = str(path)
    text = read_text(path)
    root = compose_yaml(text, path, CatalogError, "YAML syntax error")
    if root is None:
        raise CatalogError("empty catalog file", SourcePos(path, 1, 1))
    top = _mapping(path, root, "the catalog")
    for name, (key, _) in top.items():
        if name not in _TOP_KEYS:
            raise CatalogError(f"unknown key '{name}' (expected one of: "
                               f"{', '.join(sorted(_TOP_KEYS))})", _pos(path, key))
    for required in ("domain", "scene", "goals"):
        if required not in top:
            raise CatalogError(f"missing key '{required}'", _pos(path, root))
    base = Path(path).parent
    domain = base / _scalar(path, top["domain"][1], "'domain'")
    scene_file = base / _scalar(path, top["scene"][1], "'scene'")
    scene = load_task(domain, scene_file)
    views, auto = None, False
    if "views" in top:
        name = _scalar(path, top["views"][1], "'views'")
        auto = name == AUTO
        views = None if auto else load_views(base / name, scene)
    entries = tuple(_entries(path, top["goals"][1], scene))
    return Catalog(path, scene, views, entries, auto)


def _entries(path: str, node: yaml.Node, scene: Task) -> Iterator[CatalogEntry]:
    if not isinstance(node, yaml.SequenceNode) or not node.value:
        raise CatalogError("'goals' must be a non-empty list of entries", _pos(path, node))
    known: dict[str, CatalogEntry] = {}
    for item in node.value:
        fields = _mapping(path, item, "a catalog entry")
        for name, (key, _) in fields.items():
            if name not in _ENTRY_KEYS:
                raise CatalogError(f"unknown key '{name}' in a catalog entry (expected one of: "
                                   f"{', '.join(sorted(_ENTRY_KEYS))})", _pos(path, key))
        if "id" not in fields:
            raise CatalogError("catalog entry without 'id'", _pos(path, item))
        entry_id = _scalar(path, fields["id"][1], "'id'")
        if entry_id in known:
            raise CatalogError(f"duplicate goal id '{entry_id}'", _pos(path, fields["id"][1]))
        _check_file_name(path, fields["id"][1], entry_id, known)
        if ("goal" in fields) == ("combine" in fields):
            raise CatalogError(f"entry '{entry_id}' needs exactly one of 'goal' and 'combine'",
                               _pos(path, item))
        expect = "solvable"
        if "expect" in fields:
            expect = _scalar(path, fields["expect"][1], "'expect'").lower()
            if expect not in EXPECTATIONS:
                raise CatalogError(f"'expect' must be one of {', '.join(EXPECTATIONS)} "
                                   f"(got '{expect}')", _pos(path, fields["expect"][1]))
        description = ""
        if "description" in fields:
            description = str(fields["description"][1].value)
        if "goal" in fields:
            goal_node = fields["goal"][1]
            text = _scalar(path, goal_node, "'goal'")
            mark = goal_node.start_mark
            goal = parse_goal(text, scene, path, mark.line + 1, mark.column + 1)
            combine: tuple[str, ...] = ()
        else:
            combine, goal = _combine(path, fields["combine"][1], known)
        entry = CatalogEntry(entry_id, description, goal, expect, combine)
        known[entry_id] = entry
        yield entry


def _combine(path: str, node: yaml.Node,
             known: dict[str, CatalogEntry]) -> tuple[tuple[str, ...], tuple[Literal, ...]]:
    if not isinstance(node, yaml.SequenceNode) or len(node.value) < 2:
        raise CatalogError("'combine' must be a list of at least two goal ids", _pos(path, node))
    ids: list[str] = []
    goal: list[Literal] = []
    for item in node.value:
        ref = _scalar(path, item, "a goal id")
        if ref not in known:
            raise CatalogError(f"unknown goal id '{ref}' (ids must be defined before they are "
                               f"combined)", _pos(path, item))
        ids.append(ref)
        goal.extend(lit for lit in known[ref].goal if lit not in goal)
    return tuple(ids), tuple(goal)


@dataclass(frozen=True)
class CatalogRun:
    """One entry's result and whether it met the entry's expectation."""

    entry: CatalogEntry
    result: PlanResult

    @property
    def as_expected(self) -> bool:
        if self.entry.expect == "unsolvable":
            return self.result.status.value == "unsolvable"
        return self.result.status.has_plan


def run_catalog(catalog: Catalog, options: PlanOptions,
                on_result: Callable[[CatalogRun], None] | None = None,
                only: tuple[str, ...] = ()) -> list[CatalogRun]:
    """Plan every entry (or only the ids in ``only``) with the catalog's views."""
    runs = []
    for entry in catalog.entries:
        if only and entry.id not in only:
            continue
        run = CatalogRun(entry, plan_task(catalog.task_for(entry), catalog.views_for(entry),
                                          options))
        runs.append(run)
        if on_result is not None:
            on_result(run)
    return runs


def export_file_name(entry: CatalogEntry) -> str:
    """File name of an exported entry: ``<id>.pddl`` (``+`` kept)."""
    return _file_name(entry.id)


#: Longest goal id: its export file name must fit every file system (255 bytes).
MAX_ID_LENGTH = 200


def _file_name(entry_id: str) -> str:
    safe = "".join(c if c.isascii() and (c.isalnum() or c in "+-_.") else "_" for c in entry_id)
    return f"{safe}.pddl"


def _check_file_name(path: str, node: yaml.Node, entry_id: str,
                     known: dict[str, CatalogEntry]) -> None:
    """Every id must give its own, writable export file name (checked before anything
    is written, so ``--export`` never stops half-way on a bad id)."""
    if len(entry_id) > MAX_ID_LENGTH:
        raise CatalogError(f"a goal id must have at most {MAX_ID_LENGTH} characters "
                           f"(this one has {len(entry_id)})", _pos(path, node))
    name = _file_name(entry_id)
    for other in known:
        if _file_name(other) == name:
            raise CatalogError(f"goal ids '{other}' and '{entry_id}' would both be exported "
                               f"as '{name}'", _pos(path, node))
