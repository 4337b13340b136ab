"""task.ground: TODO docstring."""

from __future__ import annotations

from dataclasses import dataclass

from clingo import Symbol

from vbp_asp.search.lmcut import RelaxedAction


@dataclass(frozen=True)
class GroundTask:
    """Candidate actions (in ``aid`` order) over numbered fluents."""

    fluents: tuple[Symbol, ...]
    actions: tuple[Symbol, ...]
    pre: tuple[tuple[int, ...], ...]
    npre: tuple[tuple[int, ...], ...]
    add: tuple[tuple[int, ...], ...]
    delete: tuple[tuple[int, ...], ...]
    cost: tuple[int, ...]
    init: tuple[int, ...]
    goal: tuple[int, ...]
    ngoal: tuple[int, ...] = ()  # fluents the goal requires to be false

    def relaxed(self) -> list[RelaxedAction]:
        """The delete relaxation of the candidate actions."""
        return [RelaxedAction(p, a, c) for p, a, c in zip(self.pre, self.add, self.cost)]
