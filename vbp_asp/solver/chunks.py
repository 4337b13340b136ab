"""The goal agenda's chunks (:mod:`vbp_asp.solver.agenda`): short plans from a
state the chunks before reached to a few wanted fluents, solved by clingo.

All chunks of a kind run on one grounding of the task's candidate actions
(``chunk.lp``: the start state and the wanted fluents are externals; with
``chunk_landmark.lp`` any fluent may be wanted, not only the goal's): a state the
chunks reach is reachable from the initial one, so the candidates grounded for it
cover its successors, and MODIFY's pins hold as for the whole goal. The kinds:
sequential (``Q``, one action per step, so each chunk plan is a shortest one) and
exists-step (``A``, for a chunk too long for that), each with its landmark twin.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable

from vbp_asp.asp.encodings import encoding_files
from vbp_asp.asp.session import HorizonSession
from vbp_asp.asp.shots import ShotStatus
from vbp_asp.solver.prepare import Prepared, arguments
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.model import Atom, GroundAction, Literal, Task

#: Conflicts of all chunks of one agenda together (each of a few hundred at most
#: where the agenda pays: its chunks need one to four steps).
AGENDA_CONFLICTS = 20_000
#: The most steps of a sequential chunk, the most exists-steps of a chunk longer
#: than that: a chunk is a short plan, and each step more is grounded for all of
#: them (refuted at once where a chunk is a dead end).
SEQUENTIAL_HORIZONS = 12
CHUNK_HORIZONS = 16
#: The most conflicts of a sequential chunk; one that needs more counts as long,
#: so that the exists-step agenda starts over with most of the budget left.
SEQUENTIAL_CONFLICTS = AGENDA_CONFLICTS // 4


class Chunks:
    """The agenda's sessions on one task, each made when first asked for: the
    sequential one (``"Q"``), the exists-step one (``"A"``) and their twins for
    chunks toward a landmark (``"QL"``, ``"AL"``)."""

    def __init__(self, prepared: Prepared) -> None:
        self._prepared = prepared
        self._sessions: dict[str, HorizonSession] = {}
        self.forbidden: set[int] | None = None  # the dead-end actions, once searched
        self.long = False  # a chunk had no sequential plan: exists-step chunks only
        self.too_long = False  # a sequential chunk had none (``long`` may be reset after)
        self.left = AGENDA_CONFLICTS  # of all chunks together
        self.ground = self.session("Q").base.task

    def session(self, kind: str) -> HorizonSession:
        """The session of ``kind``, base grounded, mutexes added (and the
        forbidden actions), without phase saving (the chunk before's choices
        misled clasp: blocksworld-30, 20 000 conflicts and no plan, 532 without)."""
        if kind not in self._sessions:
            prepared = self._prepared
            session = HorizonSession(prepared.compiled, encoding_files(kind),
                                     [*arguments(prepared.options), "--save-progress=0"],
                                     prepared.stats, size_stats=False,
                                     mutexes=prepared.session.mutexes)
            session.ground_base()
            session.add_mutexes()
            session.forbid(self.forbidden or ())
            self._sessions[kind] = session
        return self._sessions[kind]

    def forbid(self, actions: set[int]) -> None:
        """No chunk runs ``actions`` from now on."""
        self.forbidden = actions
        for session in self._sessions.values():
            session.forbid(actions)

    def solve(self, state: set[int], wanted: list[int], avoid: Iterable[int],
              shortest: int, landmark: bool = False) -> tuple[GroundAction, ...] | None:
        """A plan of the chunk from ``state`` to ``wanted`` (and none of ``avoid``):
        the shortest, sequential, or once a chunk was too long for one (more than
        :data:`SEQUENTIAL_HORIZONS` steps or :data:`SEQUENTIAL_CONFLICTS`:
        ``long``) one of at most :data:`CHUNK_HORIZONS` exists-steps; None where
        the budget or the time ran out first, or the chunk is long. No sequential
        plan is shorter than ``shortest`` (the wanted goals' delete-relaxed layers)."""
        if not self.long and shortest > SEQUENTIAL_HORIZONS:
            self.long = self.too_long = True
            return None
        sequential = not self.long
        kind, first, last, budget = (
            ("Q", shortest, SEQUENTIAL_HORIZONS, min(self.left, SEQUENTIAL_CONFLICTS))
            if sequential else ("A", 1, CHUNK_HORIZONS, self.left))
        session = self.session(kind + "L" if landmark else kind)
        session.restart(state, wanted, avoid)
        steps, spent, refuted = solve_chunk(session, self._prepared, budget, first, last)
        self.left -= spent
        if steps is None and sequential and (refuted or spent >= budget):
            self.long = self.too_long = True
        return steps


def solve_chunk(session: HorizonSession, prepared: Prepared, budget: int, first: int,
                last: int) -> tuple[tuple[GroundAction, ...] | None, int, bool]:
    """The first plan of the session's chunk at horizons ``first`` .. ``last``,
    the conflicts spent, and whether every horizon was refuted; no plan where a
    horizon is left open by the budget or the time, or none has one."""
    spent, clock = 0, prepared.clock
    for horizon in range(first, min(last, prepared.options.max_horizon) + 1):
        if not session.extend_to(horizon, clock.deadline):
            return None, spent, False
        shot = session.solve(optimize=False, time_limit=clock.remaining(),
                             conflicts=budget - spent)
        spent += shot.conflicts
        if shot.model is not None:
            return shot.model.plan, spent, False
        if shot.status is not ShotStatus.UNSAT:
            return None, spent, False
    return None, spent, True


def chunk_task(task: Task, ground: GroundTask, static: frozenset[Atom], state: set[int],
               wanted: list[int], avoid: Iterable[int]) -> Task:
    """The chunk as a task of its own (for the action elimination): the ``static``
    atoms and ``state`` initially, ``wanted`` true and ``avoid`` false at the end."""
    fluents = ground.fluents
    init = static | {fluents[f] for f in state}
    goal = (*(Literal(fluents[f], True) for f in wanted),
            *(Literal(fluents[f], False) for f in avoid))
    return dataclasses.replace(task, init=frozenset(init), goal=goal)


def state_after(ground: GroundTask, index: dict[GroundAction, int], state: set[int],
                steps: Iterable[GroundAction]) -> set[int]:
    """The state ``steps`` (candidates of ``ground``, a valid sequence) lead to."""
    for step in steps:
        i = index[step]
        state = (state - set(ground.delete[i])) | set(ground.add[i])
    return state
