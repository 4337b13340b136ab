"""Strongly connected components of a directed graph over names (Tarjan).

Used where a dependency graph must be cut into its cycles: the stratification
of derived predicates (the parser, the normal form) and the constraint graph of
the derived views.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping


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
