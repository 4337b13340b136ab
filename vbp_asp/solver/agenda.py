"""Mode S's goal agenda: a long plan as a row of short ones, each solved by clingo.

Where the first-plan search over the whole goal stalls (generated blocksworld
tasks of 25 and more blocks: no horizon settled in 30 s, each of clasp's
conflicts costing about a millisecond on 400 000 rules), the goal is reached a
literal at a time. The order is Koehler and Hoffmann's goal agenda (JAIR
2000): g2 comes before g1 where g2 cannot be reached, delete-relaxed, from the
states in which g1 has just been made true without an action that deletes g1
(:func:`goal_orderings`; with the verified mutexes blocksworld's towers are
built from the bottom up). Of the goals free to go next, one that waited for
the last is taken (a tower is finished before the next is begun), then the
nearest from the current state (:func:`next_goal`).

Chunk k starts in the state chunks 1..k-1 reached and must reach their goal
literals and its own. All chunks of a kind run on one grounding of the task's
candidate actions (``chunk.lp``: the start state and the wanted goal literals
are externals): a state the chunks reach is reachable from the initial one, so
the candidates grounded for it cover its successors, and MODIFY's pins hold as
for the whole goal. A chunk is solved at the smallest horizon clingo finds a
plan for within the agenda's budget of conflicts, without phase saving (the
chunk before's choices misled clasp: blocksworld-30 took 20 000 conflicts
without a plan, 532 with none saved), and shortened by greedy action
elimination before the next chunk starts from its end.

The chunks are sequential first, one action per step, so each is a shortest
plan (from the wanted goals' delete-relaxed layer on, at most
:data:`SEQUENTIAL_HORIZONS` steps): an elevator serves passengers on its way
(generated miconic, 30-40 floors: 55-77 steps, 129-202 with exists-step
chunks), and a parking chunk takes 0.1-0.7 s where one exists-step of it took
15 000 conflicts. At the first chunk longer than that (blocksworld's towers)
or costlier than :data:`SEQUENTIAL_CONFLICTS`, the agenda starts over with
exists-step chunks (at most :data:`CHUNK_HORIZONS` steps), which pack long
chunks into few steps.

A state from which a goal is delete-relaxed unreachable is a dead end. The
first time a chunk ends in one, the actions that lead to one from any state
are forbidden (:func:`dead_end_actions`: parking's car parked behind itself)
and the chunk is solved again; a second dead end, or one no forbidden action
led to, ends the agenda.

The plan is the chunks' plans one after the other, no proof of anything; mode S
then shortens it as it does any plan. Generated blocksworld, 25-40 blocks
(30 s, one view): 6 of 6 solved in 1-8 s (100-180 steps), 2 before; IPC parking
1-3 (twelve to sixteen cars): 16, 33 and 29 steps in 6-13 s, none before.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Sequence

from vbp_asp.asp.encodings import encoding_files
from vbp_asp.asp.groups import ActionGroups
from vbp_asp.asp.session import HorizonSession
from vbp_asp.asp.shots import Model, ShotStatus
from vbp_asp.search.lmcut import INFINITY, fact_levels
from vbp_asp.solver.prepare import Prepared, arguments
from vbp_asp.task.elimination import eliminate_actions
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
#: The most relaxations the search for dead-end actions runs (one per distinct
#: set of fluents an action leaves false; parking: 4 332, 0.6 s).
DEAD_END_CHECKS = 10_000


def goal_orderings(ground: GroundTask, mutexes: Iterable[frozenset[int]] = ()
                   ) -> dict[int, set[int]]:
    """Per goal fluent of ``ground``, the goal fluents that must be reached before it.

    g2 must come before g1 where no action that does not delete g1 can add g2
    from the states in which g1 has just been made true, relaxed: every fluent
    is true there but those false after each achiever of g1 (it deletes them, or
    they are in one of the ``mutexes`` with a fluent it leaves true), and what
    the actions that keep g1 make of them."""
    achievers: dict[int, list[int]] = {}
    deleters: dict[int, set[int]] = {}
    for index, (adds, deletes) in enumerate(zip(ground.add, ground.delete)):
        for fluent in adds:
            achievers.setdefault(fluent, []).append(index)
        for fluent in deletes:
            deleters.setdefault(fluent, set()).add(index)
    exclusive = _exclusive(mutexes)
    earlier: dict[int, set[int]] = {}
    for goal in ground.goal:
        true, false = _after_achieving(ground, achievers.get(goal, []), exclusive)
        banned = deleters.get(goal, set())
        unreached = _unreached(ground, achievers, false, banned)
        earlier[goal] = {other for other in ground.goal if other != goal and other not in true
                         and not any(index not in banned and not unreached.intersection(
                             ground.pre[index]) for index in achievers.get(other, []))}
    return earlier


def next_goal(goals: Iterable[int], earlier: dict[int, set[int]], done: list[int],
              distance: Sequence[float]) -> int:
    """The next goal of the agenda: one whose predecessors are all ``done`` (a
    cycle of orderings is broken at its first goal); of those, one that had to
    wait for the last one done (depth first: a tower is finished before the
    next is begun), then the nearest by ``distance`` (delete-relaxed layers from
    the current state), then the first in goal order."""
    finished = set(done)
    left = [g for g in goals if g not in finished]
    ready = [g for g in left if earlier[g] <= finished] or left[:1]
    follow = [g for g in ready if done and done[-1] in earlier[g]]
    return min(follow or ready, key=distance.__getitem__)


def goal_agenda(ground: GroundTask, mutexes: Iterable[frozenset[int]] = ()) -> list[int]:
    """The goal fluents in agenda order, the distances all from the initial state
    (:func:`agenda_plan` measures them from the state each chunk starts in)."""
    earlier = goal_orderings(ground, mutexes)
    distance = fact_levels(len(ground.fluents), ground.pre, ground.add)(ground.init)
    order: list[int] = []
    while len(order) < len(ground.goal):
        order.append(next_goal(ground.goal, earlier, order, distance))
    return order


def _after_achieving(ground: GroundTask, achievers: list[int],
                     exclusive: dict[int, set[int]]) -> tuple[set[int], set[int]]:
    """The fluents true, and those false, whenever one of ``achievers`` has just
    run: true what each adds or requires and keeps; false what each deletes
    without adding, or what is exclusive with one of the true ones."""
    true: set[int] | None = None
    false: set[int] | None = None
    for index in achievers:
        adds = set(ground.add[index])
        after = adds | (set(ground.pre[index]) - set(ground.delete[index]))
        gone = set(ground.delete[index]) - adds
        true = after if true is None else true & after
        false = gone if false is None else false & gone
    true, false = true or set(), false or set()
    for fluent in true:
        false |= exclusive.get(fluent, set())
    return true, false - true


def _unreached(ground: GroundTask, achievers: dict[int, list[int]], false: set[int],
               banned: set[int]) -> set[int]:
    """Of the ``false`` fluents (all others true), those no sequence of actions
    outside ``banned`` makes true in the delete relaxation."""
    unreached = set(false)
    changed = True
    while changed:
        changed = False
        for fluent in list(unreached):
            if any(index not in banned and not unreached.intersection(ground.pre[index])
                   for index in achievers.get(fluent, [])):
                unreached.discard(fluent)
                changed = True
    return unreached


def dead_end_actions(ground: GroundTask, mutexes: Iterable[frozenset[int]],
                     groups: ActionGroups | None, checks: int = DEAD_END_CHECKS) -> set[int]:
    """The candidates of ``ground`` (representatives, where ``groups``) after which
    a goal fluent is delete-relaxed unreachable from whatever state they ran in.

    True after one are what it adds and the preconditions (its group's common
    ones) it keeps; false what it deletes without adding and what is in one of
    the ``mutexes`` (the verified ones) with a true fluent; every other fluent
    may be true. If the relaxation does not reach the goal from there, no plan
    runs the action: the pruning is sound. Parking: the 216 of 4 332 candidates
    that park a car behind itself (0.6 s). At most ``checks`` relaxations are run."""
    achievers: dict[int, list[int]] = {}
    for index, adds in enumerate(ground.add):
        for fluent in adds:
            achievers.setdefault(fluent, []).append(index)
    exclusive = _exclusive(mutexes)
    goal = set(ground.goal)
    verdicts: dict[frozenset[int], bool] = {}
    dead: set[int] = set()
    for index in sorted(set(range(len(ground.actions)) if groups is None else groups.rep)):
        kept = groups.common.get(index, ground.pre[index]) if groups is not None \
            else ground.pre[index]
        adds = set(ground.add[index])
        true = adds | (set(kept) - set(ground.delete[index]))
        false = set(ground.delete[index]) - adds
        for fluent in true:
            false |= exclusive.get(fluent, set())
        key = frozenset(false - true)
        if key not in verdicts:
            if len(verdicts) >= checks:
                break
            verdicts[key] = bool(goal & _unreached(ground, achievers, set(key), set()))
        if verdicts[key]:
            dead.add(index)
    return dead


def agenda_plan(prepared: Prepared) -> Model | None:
    """A plan of the prepared task along its goal agenda, or None where a chunk
    finds none within :data:`AGENDA_CONFLICTS` (or the time runs out). Only for a
    STRIPS goal without nogoods: the recovering planner's nogoods forbid whole
    plans, which no chunk sees.

    The chunks are sequential (each the shortest plan) until one needs more than
    :data:`SEQUENTIAL_HORIZONS` steps; the agenda then starts over with
    exists-step chunks. Where a chunk ends in a dead end (a goal fluent
    delete-relaxed unreachable), the actions that lead to one from any state are
    forbidden (:func:`dead_end_actions`, once) and the chunk is solved again if
    it ran one."""
    task = prepared.task
    if prepared.compiled.nogoods or not prepared.compiled.strips or not task.is_strips \
            or not prepared.ground.goal:
        return None
    chunks = _Chunks(prepared)
    ground, session = chunks.ground, chunks.session("Q")
    index = {action: i for i, action in enumerate(ground.actions)}
    mutexes = [group for group, _ in session.mutexes.groups(ground)]
    earlier = goal_orderings(ground, mutexes)
    levels = fact_levels(len(ground.fluents), ground.pre, ground.add)
    numbered = set(ground.fluents)
    static = frozenset(atom for atom in task.init if atom not in numbered)

    def run() -> Model | None:
        state, wanted, plan = set(ground.init), [], []
        last: tuple[set[int], list[int], int] | None = None  # where the last chunk began
        while len(wanted) < len(ground.goal):
            distance = levels(state)
            if any(distance[goal] == INFINITY for goal in ground.goal):
                # A dead end: the last chunk made a goal unreachable.
                if last is None or chunks.forbidden is not None:
                    return None
                chunks.forbid(dead_end_actions(ground, mutexes, session.base.groups))
                rep = session.base.groups.rep if session.base.groups else range(len(index))
                if not any(rep[index[step]] in chunks.forbidden for step in plan[last[2]:]):
                    return None
                state, wanted, plan = last[0], last[1], plan[:last[2]]
                continue
            last = (state, list(wanted), len(plan))
            wanted.append(next_goal(ground.goal, earlier, wanted, distance))
            avoid = ground.ngoal if len(wanted) == len(ground.goal) else ()
            if all(f in state for f in wanted) and not any(f in state for f in avoid):
                continue
            steps = chunks.solve(state, wanted, avoid, int(max(distance[f] for f in wanted)))
            if steps is None:
                return None
            steps = eliminate_actions(_chunk_task(task, ground, static, state, wanted, avoid),
                                      steps)
            plan.extend(steps)
            state = _after(ground, index, state, steps)
        return Model(tuple(plan), (), sum(ground.cost[index[step]] for step in plan))

    found = run()
    if found is None and chunks.long and chunks.left > 0:
        found = run()  # a chunk was too long for a sequential plan: exists-step chunks
    return found


class _Chunks:
    """The agenda's sessions on one task, each made when first asked for: the
    sequential one (``"Q"``) and the exists-step one (``"A"``)."""

    def __init__(self, prepared: Prepared) -> None:
        self._prepared = prepared
        self._sessions: dict[str, HorizonSession] = {}
        self.forbidden: set[int] | None = None  # the dead-end actions, once searched
        self.long = False  # a chunk had no sequential plan: exists-step chunks only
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
              shortest: int) -> tuple[GroundAction, ...] | None:
        """A plan of the chunk from ``state`` to ``wanted`` (and none of ``avoid``):
        the shortest, sequential, or once a chunk was too long for one (more than
        :data:`SEQUENTIAL_HORIZONS` steps or :data:`SEQUENTIAL_CONFLICTS`:
        ``long``) one of at most :data:`CHUNK_HORIZONS` exists-steps; None where
        the budget or the time ran out first, or the chunk is long. No sequential
        plan is shorter than ``shortest`` (the wanted goals' delete-relaxed layers)."""
        if not self.long and shortest > SEQUENTIAL_HORIZONS:
            self.long = True
            return None
        sequential = not self.long
        kind, first, last, budget = (
            ("Q", shortest, SEQUENTIAL_HORIZONS, min(self.left, SEQUENTIAL_CONFLICTS))
            if sequential else ("A", 1, CHUNK_HORIZONS, self.left))
        session = self.session(kind)
        session.restart(state, wanted, avoid)
        steps, spent, refuted = _chunk(session, self._prepared, budget, first, last)
        self.left -= spent
        if steps is None and sequential and (refuted or spent >= budget):
            self.long = True
        return steps


def _exclusive(mutexes: Iterable[frozenset[int]]) -> dict[int, set[int]]:
    """Per fluent, the fluents in a mutex group with it."""
    exclusive: dict[int, set[int]] = {}
    for group in mutexes:
        for fluent in group:
            exclusive.setdefault(fluent, set()).update(group - {fluent})
    return exclusive


def _chunk(session: HorizonSession, prepared: Prepared, budget: int, first: int,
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


def _chunk_task(task: Task, ground: GroundTask, static: frozenset[Atom], state: set[int],
                wanted: list[int], avoid: Iterable[int]) -> Task:
    """The chunk as a task of its own (for the action elimination): the ``static``
    atoms and ``state`` initially, ``wanted`` true and ``avoid`` false at the end."""
    fluents = ground.fluents
    init = static | {fluents[f] for f in state}
    goal = (*(Literal(fluents[f], True) for f in wanted),
            *(Literal(fluents[f], False) for f in avoid))
    return dataclasses.replace(task, init=frozenset(init), goal=goal)


def _after(ground: GroundTask, index: dict[GroundAction, int], state: set[int],
           steps: Iterable[GroundAction]) -> set[int]:
    """The state ``steps`` (candidates of ``ground``, a valid sequence) lead to."""
    for step in steps:
        i = index[step]
        state = (state - set(ground.delete[i])) | set(ground.add[i])
    return state
