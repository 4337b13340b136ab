"""The state-space prover of mode O (vbp_asp.search.astar) on small ground tasks."""

from __future__ import annotations

import multiprocessing
import random
import time

from vbp_asp.search.alternatives import optimal_actions
from vbp_asp.search.astar import astar
from vbp_asp.search.lmcut import lmcut_of
from vbp_asp.search.problem import SearchProblem, SearchResult, SearchStatus
from vbp_asp.search.pruning import bit_set, members
from vbp_asp.search.prover import SYNC_STATES, BackgroundSearch, StateSpaceProver
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.model import Atom, GroundAction


def ground(actions: list[tuple[str, tuple[int, ...], tuple[int, ...], tuple[int, ...],
                               tuple[int, ...], int]],
           init: tuple[int, ...], goal: tuple[int, ...], ngoal: tuple[int, ...] = (),
           fluents: int = 8) -> GroundTask:
    """A ground task from (name, pre, npre, add, delete, cost) rows."""
    return GroundTask(
        fluents=tuple(Atom(f"f{i}") for i in range(fluents)),
        actions=tuple(GroundAction(row[0]) for row in actions),
        pre=tuple(row[1] for row in actions), npre=tuple(row[2] for row in actions),
        add=tuple(row[3] for row in actions), delete=tuple(row[4] for row in actions),
        cost=tuple(row[5] for row in actions), init=init, goal=goal,
        ngoal=ngoal)


# A road map: 0 -(10)-> 3 directly, or 0 -(2)-> 1 -(3)-> 2 -(1)-> 3.
ROADS = ground([("direct", (0,), (), (3,), (0,), 10), ("ab", (0,), (), (1,), (0,), 2),
                ("bc", (1,), (), (2,), (1,), 3), ("cd", (2,), (), (3,), (2,), 1)],
               init=(0,), goal=(3,))


def replay(task: GroundTask, plan: tuple[int, ...]) -> tuple[set[int], int]:
    state, cost = set(task.init), 0
    for index in plan:
        assert set(task.pre[index]) <= state and not set(task.npre[index]) & state
        state = (state - set(task.delete[index])) | set(task.add[index])
        cost += task.cost[index]
    return state, cost


def test_the_cheapest_plan_is_found_not_the_shortest() -> None:
    result = astar(SearchProblem.of(ROADS), max_states=100)
    assert result.status is SearchStatus.OPTIMAL and result.cost == 6
    assert [ROADS.actions[i].name for i in result.plan] == ["ab", "bc", "cd"]
    state, cost = replay(ROADS, result.plan)
    assert 3 in state and cost == 6


def test_zero_cost_actions_and_negative_preconditions() -> None:
    # Free "open" (f1) is needed before "enter" (f2), which needs f3 false; "lock" adds f3.
    task = ground([("lock", (), (), (3,), (), 0), ("open", (), (), (1,), (), 0),
                   ("enter", (1,), (3,), (2,), (), 5), ("unlock", (3,), (), (), (3,), 1)],
                  init=(3,), goal=(2,))
    result = astar(SearchProblem.of(task), max_states=100)
    assert result.status is SearchStatus.OPTIMAL and result.cost == 6
    state, cost = replay(task, result.plan)
    assert 2 in state and cost == 6


def test_negative_goals_are_goals() -> None:
    task = ground([("on", (), (), (1,), (), 1), ("off", (1,), (), (), (1,), 1),
                   ("mark", (1,), (), (2,), (), 1)], init=(), goal=(2,), ngoal=(1,))
    result = astar(SearchProblem.of(task), max_states=100)
    assert result.status is SearchStatus.OPTIMAL and result.cost == 3
    state, _ = replay(task, result.plan)
    assert 2 in state and 1 not in state


def test_an_exhausted_state_space_is_unsolvable() -> None:
    # The seesaw: each action makes one goal atom true and the other false.
    task = ground([("l", (), (), (0,), (1,), 1), ("r", (), (), (1,), (0,), 1)],
                  init=(), goal=(0, 1))
    result = astar(SearchProblem.of(task), max_states=100)
    assert result.status is SearchStatus.UNSOLVABLE and result.states == 3


def counter(bits: int) -> GroundTask:
    """A binary counter over ``bits`` fluents: 2**bits reachable states, goal all ones
    reachable only by counting up (unit costs)."""
    rows = []
    for i in range(bits):
        # increment where bit i is the lowest zero: bits below i are one.
        rows.append((f"inc{i}", tuple(range(i)), (i,), (i,), tuple(range(i)), 1))
    return ground(rows, init=(), goal=tuple(range(bits)), fluents=bits)


def test_the_state_budget_is_kept_and_said() -> None:
    result = astar(SearchProblem.of(counter(16)), max_states=1000)
    assert result.status is SearchStatus.LIMIT
    assert 1000 < result.states < 1000 + 2048 * 16
    assert astar(SearchProblem.of(counter(8)), max_states=1000).cost == 255


def test_negative_costs_are_not_searched() -> None:
    task = ground([("a", (), (), (0,), (), -1)], init=(), goal=(0,))
    assert not SearchProblem.of(task).searchable
    assert StateSpaceProver(SearchProblem.of(task), 1000, None).poll() is None


def test_the_child_process_gives_the_in_process_result() -> None:
    problem = SearchProblem.of(counter(10))
    here = astar(problem, max_states=10_000)
    child = BackgroundSearch(problem, 10_000, None)
    deadline = time.monotonic() + 30
    while child.poll() is None and time.monotonic() < deadline:
        time.sleep(0.01)
    there = child.poll()
    child.stop()
    assert there is not None and here.status is there.status is SearchStatus.OPTIMAL
    assert (here.cost, here.plan, here.states) == (there.cost, there.plan, there.states) \
        and here.cost == 1023


def test_the_prover_decides_small_tasks_in_process() -> None:
    small = StateSpaceProver(SearchProblem.of(ROADS), 1_000_000, None)
    result = small.poll()  # no child: the answer is there at once
    assert result is not None and result.cost == 6
    off = StateSpaceProver(SearchProblem.of(ROADS), 0, None)
    assert off.poll() is None


def test_the_prover_hands_larger_tasks_to_a_child_and_stops_it() -> None:
    bits = 15  # 32 768 states: more than the in-process budget
    assert 2 ** bits > SYNC_STATES
    prover = StateSpaceProver(SearchProblem.of(counter(bits)), 1_000_000, None)
    deadline = time.monotonic() + 60
    while prover.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    result = prover.poll()
    assert result is not None and result.cost == 2 ** bits - 1
    stopped = StateSpaceProver(SearchProblem.of(counter(20)), 10_000_000, None)
    stopped.stop()  # a running child ends at once
    assert stopped.poll() is None


def switches(count: int) -> GroundTask:
    """``count`` independent switches, all to be turned on: 2**count states. A
    dear action that turns all on makes the goal-count bound useless (k = count)."""
    rows = [(f"on{i}", (), (), (i,), (), 1) for i in range(count)]
    rows.append(("all", (), (), tuple(range(count)), (), 100))
    return ground(rows, init=(), goal=tuple(range(count)), fluents=count)


def test_stubborn_sets_expand_independent_actions_in_one_order() -> None:
    problem = SearchProblem.of(switches(12))
    pruned, full = astar(problem, 10**6), astar(problem, 10**6, prune=False)
    assert pruned.cost == full.cost == 12
    assert pruned.states <= 2 * 13 and full.states == 2 ** 12


def random_task(rng: random.Random, density: float, max_actions: int,
                max_cost: int) -> GroundTask:
    """A small random ground task: 2-6 fluents, negative preconditions and goals."""
    fluents = rng.randint(2, 6)

    def some() -> tuple[int, ...]:
        return tuple(f for f in range(fluents) if rng.random() < density)

    rows = []
    for i in range(rng.randint(1, max_actions)):
        pre, add = some(), some() or (rng.randrange(fluents),)
        npre = tuple(f for f in some() if f not in pre)
        rows.append((f"a{i}", pre, npre, add, some(), rng.randint(0, max_cost)))
    goal = some() or (rng.randrange(fluents),)
    ngoal = tuple(f for f in some() if f not in goal)
    return ground(rows, init=some(), goal=goal, ngoal=ngoal, fluents=fluents)


def solves(task: GroundTask, result: SearchResult) -> bool:
    """``result``'s plan reaches the goal of ``task`` at the cost it says."""
    state, cost = replay(task, result.plan)
    return set(task.goal) <= state and not set(task.ngoal) & state and cost == result.cost


def test_stubborn_sets_keep_the_optimum_on_random_tasks() -> None:
    rng = random.Random(7)
    for _ in range(400):
        task = random_task(rng, density=0.25, max_actions=8, max_cost=3)
        problem = SearchProblem.of(task)
        pruned, full = astar(problem, 10**5), astar(problem, 10**5, prune=False)
        assert (pruned.status, pruned.cost) == (full.status, full.cost), task
        if pruned.status is SearchStatus.OPTIMAL:
            assert solves(task, pruned)


def with_landmarks(task: GroundTask) -> SearchProblem:
    """The task's search problem with LM-cut's landmarks, as mode O builds it."""
    bound = lmcut_of(task)
    return SearchProblem.of(task).with_landmarks(bound.cuts, bound.costs)


def test_landmarks_prune_where_the_goal_count_bound_is_useless() -> None:
    task = switches(12)  # LM-cut: one cut {on_i, all} per switch, 12 in all = the optimum
    guided = astar(with_landmarks(task), 10**6, prune=False)
    blind = astar(SearchProblem.of(task), 10**6, prune=False)
    assert guided.cost == blind.cost == 12
    assert guided.states <= 12 * 13 and blind.states == 2 ** 12
    # The proof text of mode O names the bound that guided the search.
    assert "landmarks" in guided.guidance and blind.guidance == "consistent goal-count bound"


def test_landmarks_keep_the_optimum_on_random_tasks() -> None:
    # Paths with different hit sets meet in one state; the bound must stay admissible.
    rng = random.Random(11)
    for _ in range(400):
        task = random_task(rng, density=0.3, max_actions=9, max_cost=4)
        if lmcut_of(task).value is None:
            continue  # relaxed-unreachable: mode O never searches it
        full = astar(SearchProblem.of(task), 10**5, prune=False)
        for prune in (False, True):
            guided = astar(with_landmarks(task), 10**5, prune=prune)
            assert (guided.status, guided.cost) == (full.status, full.cost), task
            if guided.status is SearchStatus.OPTIMAL:
                assert solves(task, guided)


def test_optimal_actions_are_the_union_of_all_cheapest_plans() -> None:
    # Two routes of cost 3 from 0 to 3 (via 1 or via 2), one of cost 10, one of cost 4.
    task = ground([("a1", (0,), (), (1,), (0,), 1), ("b1", (1,), (), (3,), (1,), 2),
                   ("a2", (0,), (), (2,), (0,), 2), ("b2", (2,), (), (3,), (2,), 1),
                   ("direct", (0,), (), (3,), (0,), 10), ("a4", (0,), (), (4,), (0,), 2),
                   ("b4", (4,), (), (3,), (4,), 2)], init=(0,), goal=(3,))
    found = optimal_actions(SearchProblem.of(task), 3, 1000)
    assert found is not None and {task.actions[i].name for i in found} == {"a1", "b1", "a2", "b2"}
    assert optimal_actions(SearchProblem.of(counter(12)), 2 ** 12 - 1, 100) is None


def _cost_in_a_worker(bits: int) -> int | None:
    prover = StateSpaceProver(SearchProblem.of(counter(bits)), 1_000_000, None)
    deadline = time.monotonic() + 60
    while prover.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    result = prover.poll()
    prover.stop()
    return None if result is None else result.cost


def test_the_prover_works_inside_a_daemonic_pool_worker() -> None:
    # multiprocessing forbids daemonic processes to have children; the prover forks directly.
    context = multiprocessing.get_context("fork" if "fork" in
                                          multiprocessing.get_all_start_methods() else "spawn")
    with context.Pool(1) as pool:
        assert pool.apply(_cost_in_a_worker, (15,)) == 2 ** 15 - 1


def test_members_and_bit_set_are_inverse_on_sparse_and_dense_masks() -> None:
    rng = random.Random(5)
    for _ in range(300):
        width = rng.randrange(1, 3000)
        share = rng.choice((0.001, 0.05, 0.5, 0.95))  # both of members' readings
        indices = sorted(i for i in range(width) if rng.random() < share)
        mask = bit_set(indices)
        assert members(mask) == indices
        assert mask == sum(1 << i for i in indices)
    assert members(0) == [] and members(1) == [0] and members(1 << 4000) == [4000]

