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

Where that finds no plan, the agenda runs once more, with a budget of its own,
guided: a goal too far for one chunk is reached through its fact landmarks
(:mod:`vbp_asp.task.landmarks`), one chunk each, then the goal's own chunk (IPC
termes, where a tower of height 3 needs height 1 and 2 at its place first;
``chunk_landmark.lp``: a session of its own); goals true when taken, without a
chunk, are *free*, and where a target (a goal or a landmark) cannot be reached
in the delete relaxation without their deleters, or its chunk finds no plan
while they are kept, they are deferred to the end of the agenda, once (termes:
every other position at height 0, while stairs are built beside the tower and
taken down after it). Guided from the start, the agenda found dearer plans
where it succeeds unguided (unseen IPC barman 1-4: 73, 60, 66, 95 steps against
63, 60, 58, 73), so the guidance is the fallback.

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

from collections.abc import Iterable, Sequence

from vbp_asp.asp.groups import ActionGroups
from vbp_asp.asp.shots import Model
from vbp_asp.search.lmcut import INFINITY, fact_levels
from vbp_asp.solver.chunks import AGENDA_CONFLICTS, Chunks, chunk_task, state_after
from vbp_asp.solver.prepare import Prepared
from vbp_asp.task.elimination import eliminate_actions
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.landmarks import Backchaining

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
    chunks = Chunks(prepared)
    ground, session = chunks.ground, chunks.session("Q")
    index = {action: i for i, action in enumerate(ground.actions)}
    mutexes = [group for group, _ in session.mutexes.groups(ground)]
    earlier = goal_orderings(ground, mutexes)
    levels = fact_levels(len(ground.fluents), ground.pre, ground.add)
    backchaining = Backchaining(ground)
    numbered = set(ground.fluents)
    static = frozenset(atom for atom in task.init if atom not in numbered)

    def run(guided: bool) -> Model | None:
        state, wanted, plan = set(ground.init), [], []
        free: list[int] = []  # wanted goals that held when taken (no chunk reached them)
        deferred: set[int] = set()  # goals released for a target that deletes them, once
        last = None  # where the last goal's chunks began

        def reach(landmark: int | None = None, avoid: Iterable[int] = ()) -> bool:
            """One chunk from ``state`` to the wanted goals (and ``landmark``, none of
            ``avoid``) appended; where it finds none, once more without the free goals."""
            nonlocal state
            long = chunks.long
            for retry in (False, True):
                if retry:
                    if not release(wanted[-1] if landmark is None else landmark, always=True):
                        return False
                    long, chunks.long = chunks.long, long  # without the free goals: another chunk
                targets = wanted if landmark is None else [*wanted, landmark]
                steps = chunks.solve(state, targets, avoid,
                                     int(max(distance[f] for f in targets)),
                                     landmark is not None)
                if steps is not None:
                    break
            else:
                chunks.long = chunks.long or long
                return False
            steps = eliminate_actions(
                chunk_task(task, ground, static, state, targets, avoid), steps)
            plan.extend(steps)
            state = state_after(ground, index, state, steps)
            return True

        def release(target: int, always: bool = False) -> bool:
            """Defer the free goals where the delete relaxation cannot keep them while
            reaching ``target``, or ``always`` (termes: every other position at
            height 0 while stairs of blocks are built beside a tower); True if any."""
            if not guided:
                return False
            releasable = [goal for goal in free if goal not in deferred and goal != target]
            if not releasable or not always and target in backchaining.closure(
                    state, set().union(*(backchaining.deleters.get(g, ()) for g in releasable))):
                return False
            for goal in releasable:
                wanted.remove(goal)
                free.remove(goal)
                deferred.add(goal)
            return True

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
                state, wanted, plan, free, deferred = (last[0], list(last[1]), plan[:last[2]],
                                                       list(last[3]), set(last[4]))
                continue
            last = (state, list(wanted), len(plan), list(free), set(deferred))
            pool = [goal for goal in ground.goal if goal not in deferred]
            goal = next_goal(pool if set(pool) - set(wanted) else ground.goal, earlier,
                             wanted, distance)
            release(goal)
            wanted.append(goal)
            avoid = ground.ngoal if len(wanted) == len(ground.goal) else ()
            if all(f in state for f in wanted) and not any(f in state for f in avoid):
                free.append(goal)
                continue
            long = chunks.long
            if reach(avoid=avoid):
                continue
            if not guided:
                return None
            # The goal is too far for one chunk: its landmarks first, one chunk each.
            landmarks = [f for f in backchaining.landmarks(state, goal) if f not in state]
            if not landmarks:
                return None
            wanted.pop()
            chunks.long = long
            for landmark in landmarks:
                if landmark in state:
                    continue
                release(landmark)
                if not reach(landmark):
                    return None
                distance = levels(state)
                if any(distance[g] == INFINITY for g in ground.goal):
                    break  # a dead end (above)
            else:
                wanted.append(goal)
                if not reach(avoid=avoid):
                    return None
        return Model(tuple(plan), (), sum(ground.cost[index[step]] for step in plan))

    for guided in (False, True):  # the goal agenda alone, then with landmarks
        if guided:
            chunks.long = chunks.too_long = False
            chunks.left = AGENDA_CONFLICTS  # a budget of its own
        found = run(guided)
        if found is None and chunks.too_long and chunks.left > 0:
            chunks.long = True  # a chunk was too long for a sequential plan: exists-step chunks
            found = run(guided)
        if found is not None:
            return found
    return None


def _exclusive(mutexes: Iterable[frozenset[int]]) -> dict[int, set[int]]:
    """Per fluent, the fluents in a mutex group with it."""
    exclusive: dict[int, set[int]] = {}
    for group in mutexes:
        for fluent in group:
            exclusive.setdefault(fluent, set()).update(group - {fluent})
    return exclusive
