"""The one best-first search (vbp_asp.search.best_first) under its four searches,
checked against brute force on random tasks small enough to enumerate, and
against the exact results of the hand-written loops it replaced."""

from __future__ import annotations

import hashlib
import heapq
import random
from collections.abc import Iterator

import pytest

from tests.test_state_search import (
    counter,
    ground,
    random_task,
    replay,
    solves,
    with_landmarks,
)
from vbp_asp.search.alternatives import optimal_actions
from vbp_asp.search.astar import astar
from vbp_asp.search.best_first import Halt, best_first
from vbp_asp.search.fewest_objects import fewest_objects
from vbp_asp.search import improve as improve_module
from vbp_asp.search.improve import improve
from vbp_asp.search.lmcut import lmcut_of
from vbp_asp.search.problem import SearchProblem, SearchStatus
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.model import Atom, GroundAction

State = frozenset[int]


def step(task: GroundTask, state: State, index: int) -> State | None:
    if not set(task.pre[index]) <= state or set(task.npre[index]) & state:
        return None
    return (state - set(task.delete[index])) | set(task.add[index])


def is_goal(task: GroundTask, state: State) -> bool:
    return set(task.goal) <= state and not set(task.ngoal) & state


def dijkstra(task: GroundTask) -> dict[State, int]:
    """Exact cheapest cost of every reachable state (over sets, not bit masks)."""
    start = frozenset(task.init)
    best = {start: 0}
    queue = [(0, sorted(start))]
    while queue:
        g, listed = heapq.heappop(queue)
        state = frozenset(listed)
        if g > best[state]:
            continue
        for index in range(len(task.actions)):
            successor = step(task, state, index)
            if successor is not None and g + task.cost[index] < best.get(successor, g + 10**9):
                best[successor] = g + task.cost[index]
                heapq.heappush(queue, (best[successor], sorted(successor)))
    return best


def optimum(task: GroundTask) -> int | None:
    costs = [g for state, g in dijkstra(task).items() if is_goal(task, state)]
    return min(costs, default=None)


def cheapest_plans(task: GroundTask, cost: int, budget: int = 20_000) -> Iterator[tuple[int, ...]]:
    """Every plan of cost ``cost`` that reaches the goal only at its end, of up to
    2n - 1 steps (n reachable states): enough for each action of such a plan
    to occur in one. Raises OverflowError past ``budget`` search nodes."""
    reachable = dijkstra(task)
    to_goal = {state: 0 for state in reachable if is_goal(task, state)}
    for _ in reachable:  # Bellman-Ford backwards, through non-goal states only
        for state in reachable:
            if is_goal(task, state):
                continue
            for index in range(len(task.actions)):
                successor = step(task, state, index)
                if successor in to_goal:
                    value = task.cost[index] + to_goal[successor]
                    if value < to_goal.get(state, value + 1):
                        to_goal[state] = value
    depth, nodes = 2 * len(reachable) - 1, [0]

    def extend(state: State, g: int, plan: tuple[int, ...]) -> Iterator[tuple[int, ...]]:
        nodes[0] += 1
        if nodes[0] > budget:
            raise OverflowError
        if is_goal(task, state):
            if g == cost:
                yield plan
            return
        if len(plan) == depth:
            return
        for index in range(len(task.actions)):
            successor = step(task, state, index)
            if successor in to_goal and g + task.cost[index] + to_goal[successor] <= cost:
                yield from extend(successor, g + task.cost[index], (*plan, index))
    yield from extend(frozenset(task.init), 0, ())


def tiny_task(rng: random.Random, max_actions: int = 6) -> GroundTask:
    """A random task of 2-4 fluents and 1-``max_actions`` actions, some of them
    twice with other objects (of a-d) as arguments: a choice of devices."""
    base = random_task(rng, density=0.3, max_actions=max_actions, max_cost=2)
    fluents = min(len(base.fluents), 4)

    def clip(atoms: tuple[int, ...]) -> tuple[int, ...]:
        return tuple(f for f in atoms if f < fluents)
    rows = [(f"{base.actions[i].name}-{copy}", tuple(rng.sample("abcd", rng.randint(0, 2))), i)
            for i in range(len(base.actions)) for copy in range(rng.randint(1, 2))]
    goal = clip(base.goal) or (fluents - 1,)
    return GroundTask(
        fluents=base.fluents[:fluents], actions=tuple(GroundAction(n, a) for n, a, _ in rows),
        pre=tuple(clip(base.pre[i]) for *_, i in rows),
        npre=tuple(clip(base.npre[i]) for *_, i in rows),
        add=tuple(clip(base.add[i]) or (0,) for *_, i in rows),
        delete=tuple(clip(base.delete[i]) for *_, i in rows),
        cost=tuple(base.cost[i] for *_, i in rows), init=clip(base.init), goal=goal,
        ngoal=tuple(f for f in clip(base.ngoal) if f not in goal))


def wide_task(rng: random.Random) -> GroundTask:
    """A random task of 5-8 fluents, unit and zero costs, and many plans of one
    cost: which of them a search returns, and after how many states, depends on
    its tie-breaks."""
    fluents = rng.randint(5, 8)

    def some(density: float) -> tuple[int, ...]:
        return tuple(f for f in range(fluents) if rng.random() < density)
    rows = []
    for i in range(rng.randint(4, 14)):
        pre, add = some(0.2), some(0.25) or (rng.randrange(fluents),)
        npre = tuple(f for f in some(0.1) if f not in pre)
        args = tuple(rng.sample("abcd", rng.randint(0, 2)))
        rows.append((f"a{i}", args, pre, npre, add, some(0.2), rng.choice((0, 1, 1, 1, 2))))
    goal = some(0.4) or (rng.randrange(fluents),)
    return GroundTask(
        fluents=tuple(Atom(f"f{i}") for i in range(fluents)),
        actions=tuple(GroundAction(row[0], row[1]) for row in rows),
        pre=tuple(row[2] for row in rows), npre=tuple(row[3] for row in rows),
        add=tuple(row[4] for row in rows), delete=tuple(row[5] for row in rows),
        cost=tuple(row[6] for row in rows), init=some(0.3), goal=goal,
        ngoal=tuple(f for f in some(0.1) if f not in goal))


def test_astar_finds_the_brute_force_optimum_on_random_tasks() -> None:
    rng = random.Random(3)
    for _ in range(300):
        task = random_task(rng, density=0.3, max_actions=9, max_cost=3)
        best = optimum(task)
        problems = [SearchProblem.of(task)]
        if lmcut_of(task).value is not None:
            problems.append(with_landmarks(task))
        for problem in problems:
            for prune in (True, False):
                result = astar(problem, 10**5, prune=prune)
                if best is None:
                    assert result.status is SearchStatus.UNSOLVABLE, task
                else:
                    assert result.status is SearchStatus.OPTIMAL and result.cost == best, task
                    assert solves(task, result)
        if best is None and problems[0].goal_count()[1] > 0:
            # No state is a dead end by the bound: an exhausted search generated all.
            assert astar(problems[0], 10**5, prune=False).states == len(dijkstra(task))


def enumerated_tasks(seed: int, count: int
                     ) -> Iterator[tuple[GroundTask, int, list[tuple[int, ...]]]]:
    """``count`` solvable tiny tasks with their optimum and every cheapest plan
    (tasks with too many cheapest plans to enumerate are skipped)."""
    rng, found = random.Random(seed), 0
    while found < count:
        task = tiny_task(rng)
        best = optimum(task)
        if best is None:
            continue
        try:
            plans = list(cheapest_plans(task, best))
        except OverflowError:
            continue
        yield task, best, plans
        found += 1


def test_optimal_actions_are_the_union_of_the_enumerated_cheapest_plans() -> None:
    for task, best, plans in enumerated_tasks(5, 150):
        union = {index for plan in plans for index in plan}
        assert optimal_actions(SearchProblem.of(task), best, 10**5) == union, task


def objects_of(task: GroundTask, plan: tuple[int, ...]) -> int:
    return len({arg for index in plan for arg in task.actions[index].args})


def test_fewest_objects_is_minimal_among_the_cheapest_plans() -> None:
    improved = 0
    for task, best, plans in enumerated_tasks(9, 150):
        fewest = min(objects_of(task, plan) for plan in plans)
        plan = astar(SearchProblem.of(task), 10**5).plan
        chosen = fewest_objects(task, SearchProblem.of(task), best, plan)
        if chosen is None:
            assert fewest >= objects_of(task, plan), task
        else:
            state, cost = replay(task, chosen)
            assert is_goal(task, frozenset(state)) and cost == best, task
            assert objects_of(task, chosen) == fewest < objects_of(task, plan), task
            improved += 1
    assert improved > 5


def test_improve_finds_only_cheaper_real_plans_on_random_tasks() -> None:
    rng = random.Random(13)
    for _ in range(300):
        task = random_task(rng, density=0.3, max_actions=9, max_cost=3)
        best = optimum(task)
        for bound in (1, 3, 6, 20):
            found = improve(SearchProblem.of(task), range(len(task.actions)), bound, None)
            if found is not None:
                state, cost = replay(task, found[1])
                assert is_goal(task, frozenset(state)) and cost == found[0] < bound
                assert best is not None and best <= cost


def test_improve_evaluates_fewer_states_where_the_allowed_actions_are_many(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """The search's work is evaluations times allowed actions (MAX_WORK): with
    room for one evaluation per allowed action set, only the initial state is
    evaluated, and a plan that needs more is not found."""
    rng = random.Random(13)
    checked = 0
    for _ in range(300):
        task = random_task(rng, density=0.3, max_actions=9, max_cost=3)
        problem, allowed = SearchProblem.of(task), range(len(task.actions))
        found = improve(problem, allowed, 20, None)
        if found is None or not found[1]:
            continue
        with monkeypatch.context() as patched:
            patched.setattr(improve_module, "MAX_WORK", len(allowed))
            assert improve(problem, allowed, 20, None) is None
            patched.setattr(improve_module, "MAX_WORK", 2 * len(allowed) * improve_module.MAX_EVALUATIONS)
            assert improve(problem, allowed, 20, None) == found
        checked += 1
    assert checked > 20


def recorded_results() -> list[str]:
    """Digests of the plans (tie-breaks included), costs, statuses and state
    counts of the four searches on 200 random tasks."""
    rng = random.Random(17)
    searched, alternatives, improved, chosen = [], [], [], []
    for _ in range(200):
        task = (tiny_task, wide_task)[rng.random() < 0.5](rng)
        problem = SearchProblem.of(task)
        guided = with_landmarks(task) if lmcut_of(task).value is not None else problem
        for candidate in (problem, guided):
            for limit, prune in ((3, True), (10**5, True), (10**5, False)):
                result = astar(candidate, limit, prune=prune)
                searched.append((result.status.value, result.cost, result.plan, result.states))
        full = astar(problem, 10**5)
        if full.cost is not None:
            for cost in (full.cost, full.cost + 1):
                alternatives.append(sorted(optimal_actions(problem, cost, 10**5) or ()))
            chosen.append(fewest_objects(task, problem, full.cost, full.plan))
        for bound in (2, 5, 20):
            improved.append(improve(problem, range(0, len(task.actions), 2), bound, None))
    return [hashlib.sha256(repr(rows).encode()).hexdigest()[:16]
            for rows in (searched, alternatives, improved, chosen)]


def test_the_searches_give_the_results_of_the_hand_written_loops() -> None:
    """The digests were recorded from the four loops that the engine replaced
    (issue 13). A change here changes which plan a run takes: say so."""
    assert recorded_results() == [
        "8d9b1fdf72e97992", "572b835ede255899", "06247bd2161e6315", "5ac81c5a8fc8029a"]


def test_the_engine_checks_the_stop_request_every_n_expansions() -> None:
    calls: list[int] = []

    def stop() -> bool:
        calls.append(1)
        return len(calls) == 3
    result = astar(SearchProblem.of(counter(12)), 10**6, should_stop=stop)
    assert result.status is SearchStatus.STOPPED and len(calls) == 3
    assert 3 * 256 <= result.states <= 3 * 256 + 12


@pytest.mark.parametrize("eager", [False, True])
def test_the_node_limit_is_checked_before_an_expansion_or_as_nodes_are_added(eager: bool) -> None:
    problem = SearchProblem.of(counter(6))
    actions = problem.stepping()
    every = [(index, action) for index, action in enumerate(actions)]

    def priority(state: int, g: int, _label: int) -> tuple[int, int, int]:
        return (g, -g, state)
    found = best_first(problem.init, problem.goal, problem.ngoal, (0, 0, problem.init),
                       lambda _: every, priority, max_nodes=5, eager_limit=eager)
    assert found.status is SearchStatus.LIMIT and found.goal is None
    assert len(found.nodes) == 6  # the counter has one successor per state


def test_a_hook_halts_the_search() -> None:
    problem = SearchProblem.of(counter(6))
    every = list(enumerate(problem.stepping()))

    def priority(state: int, g: int, _label: int) -> tuple[int, int, int]:
        if g == 4:
            raise Halt
        return (g, -g, state)
    found = best_first(problem.init, problem.goal, problem.ngoal, (0, 0, problem.init),
                       lambda _: every, priority)
    assert found.status is SearchStatus.STOPPED and len(found.nodes) == 4


def test_a_label_is_intersected_over_the_paths_found() -> None:
    # A diamond: init -a-> s1 -c-> t and init -b-> s2 -d-> t, all of cost 1;
    # a marks landmark 0, b landmark 1: no landmark is hit on every path to t.
    rows = [("a", (0,), (), (1,), (0,), 1), ("b", (0,), (), (2,), (0,), 1),
            ("c", (1,), (), (3,), (1,), 1), ("d", (2,), (), (3,), (2,), 1)]
    problem = SearchProblem.of(ground(rows, init=(0,), goal=(3,), fluents=4))
    every = list(enumerate(problem.stepping()))

    def priority(state: int, g: int, _label: int) -> tuple[int, int, int]:
        return (g, -g, state)
    found = best_first(problem.init, problem.goal, problem.ngoal, (0, 0, problem.init),
                       lambda _: every, priority, marks=[0b01, 0b10, 0, 0])
    assert found.goal == 0b1000 and found.cost == 2
    assert found.nodes[0b0010][3] == 0b01 and found.nodes[0b0100][3] == 0b10
    assert found.nodes[0b1000][3] == 0


def test_of_equal_cost_and_objects_the_smaller_state_is_taken() -> None:
    # x (object a) and y (object b) reach the goal f0 at cost 1 with one object
    # each; x also makes f1 true. z uses both objects.
    task = GroundTask(
        fluents=(Atom("f0"), Atom("f1")),
        actions=(GroundAction("x", ("a",)), GroundAction("y", ("b",)),
                 GroundAction("z", ("a", "b"))),
        pre=((), (), ()), npre=((), (), ()), add=((0, 1), (0,), (0,)),
        delete=((), (), ()), cost=(1, 1, 1), init=(), goal=(0,))
    assert fewest_objects(task, SearchProblem.of(task), 1, [2]) == (1,)
