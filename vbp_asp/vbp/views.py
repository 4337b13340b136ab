"""Views (SPEC §3): a growing sequence of views, each a set of predicate groups.

A :class:`ViewSpec` names groups of predicates and lists the views, each keeping
more groups than the one before; the last view holds every predicate. It comes
from a views file (:mod:`vbp_asp.vbp.viewsfile`, read only when one is given, so
that a run without one does not import YAML), from ``--views auto``
(:mod:`vbp_asp.vbp.derive`), or is :func:`single_view`: plain planning, no VBP.
"""

from __future__ import annotations

from dataclasses import dataclass

from vbp_asp.task.model import Task


@dataclass(frozen=True)
class View:
    """One view: its 1-based position, the groups it lists and their predicates."""

    index: int
    groups: tuple[str, ...]
    predicates: frozenset[str]


@dataclass(frozen=True)
class ViewSpec:
    """The groups (name, predicates) in file order and the views, first to last."""

    groups: tuple[tuple[str, tuple[str, ...]], ...]
    views: tuple[View, ...]


def single_view(task: Task) -> ViewSpec:
    """One view holding every predicate of ``task``: plain planning, no VBP."""
    every = tuple(sorted(task.predicates))
    return ViewSpec(groups=(("all", every),),
                    views=(View(index=1, groups=("all",), predicates=frozenset(every)),))
