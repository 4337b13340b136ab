"""Graphs over names: strongly connected components (Tarjan), and what the rules
of a derived predicate depend on.

:func:`components` cuts a dependency graph into its cycles: the stratification
of derived predicates (the parser) and the constraint graph of the derived
views. :func:`derived_dependencies` is the one closure of "a rule mentions"
that FILTER, the views, their derivation and the normal form read.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from vbp_asp.task.formula import predicates
from vbp_asp.task.model import Task


def components(nodes: Iterable[str], successors: Mapping[str, Iterable[str]]
               ) -> list[tuple[str, ...]]:
    """The strongly connected components (each sorted) in topological order: a
    component comes before every component its edges lead to. Iterative and
    deterministic (nodes and successors are visited in sorted order); a node
    without an entry in ``successors`` has no edges."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[tuple[str, ...]] = []

    def visit(node: str) -> Iterable[str]:
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        return iter(sorted(successors.get(node, ())))

    for root in sorted(nodes):
        if root in index:
            continue
        work = [(root, visit(root))]
        while work:
            node, todo = work[-1]
            for succ in todo:
                if succ not in index:
                    work.append((succ, visit(succ)))
                    break
                if succ in on_stack:
                    low[node] = min(low[node], index[succ])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    component = []
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        component.append(member)
                        if member == node:
                            break
                    found.append(tuple(sorted(component)))
    return found[::-1]  # Tarjan emits sinks first


def derived_dependencies(task: Task) -> dict[str, frozenset[str]]:
    """Each derived predicate with every predicate its rules mention, transitively
    through the rules of the derived ones among them (itself when recursive)."""
    direct: dict[str, set[str]] = {p: set() for p in task.derived_predicates}
    for rule in task.derived:
        direct[rule.head.predicate] |= predicates(rule.body)
    closure = {p: set(mentioned) for p, mentioned in direct.items()}
    grown = True
    while grown:
        grown = False
        for mentioned in closure.values():
            more = set().union(*(closure[q] for q in mentioned if q in closure)) - mentioned
            if more:
                mentioned |= more
                grown = True
    return {p: frozenset(mentioned) for p, mentioned in closure.items()}
