"""The ground task in its own terms: numbered fluents and candidate actions.

After clingo has grounded a view's ``base`` program (reachability, relevance
and MODIFY's pins applied), :func:`vbp_asp.asp.grounding.read_ground_task`
reads it back into a :class:`GroundTask`: every fluent an action or the goal
mentions is numbered, every candidate action (a :class:`GroundAction`) lists
the numbers of its preconditions and effects. The state-space searches
(:mod:`vbp_asp.search`), LM-cut and the proofs work on this form only, so
they never see a clingo symbol.
"""

from __future__ import annotations

from typing import NamedTuple

from vbp_asp.task.model import Atom, GroundAction


class GroundTask(NamedTuple):
    """Candidate actions (in ``aid`` order: by relaxed layer) over numbered fluents.

    ``pre``/``npre``/``add``/``delete`` hold, per action, the numbers of the
    fluents it requires true / false, adds and deletes; ``cost`` its cost;
    ``init`` the fluents true initially, ``goal``/``ngoal`` those the goal
    requires true / false.
    """

    fluents: tuple[Atom, ...]
    actions: tuple[GroundAction, ...]
    pre: tuple[tuple[int, ...], ...]
    npre: tuple[tuple[int, ...], ...]
    add: tuple[tuple[int, ...], ...]
    delete: tuple[tuple[int, ...], ...]
    cost: tuple[int, ...]
    init: tuple[int, ...]
    goal: tuple[int, ...]
    ngoal: tuple[int, ...] = ()
    #: Conditional effects and derived atoms (empty for a STRIPS task): per action
    #: its effects as (condition, negated condition, adds, deletes); the ground
    #: rules as (head, body, negated body); the derived fluents.
    effects: tuple[tuple[tuple[tuple[int, ...], tuple[int, ...], tuple[int, ...],
                               tuple[int, ...]], ...], ...] = ()
    axioms: tuple[tuple[int, tuple[int, ...], tuple[int, ...]], ...] = ()
    derived: tuple[int, ...] = ()
    #: False where a conditional effect may or may not take place (a view's free
    #: effect, FILTER): no state-space search reads the task then.
    exact: bool = True

    @property
    def strips(self) -> bool:
        """True without conditional effects and derived atoms (LM-cut, the
        invariants and the heuristic searches read STRIPS tables only)."""
        return not self.effects and not self.axioms
