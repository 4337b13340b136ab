"""Fact landmarks by backchaining (vbp_asp.task.landmarks): sound on random
tasks against the real state space, and the chain a tower of blocks needs."""

from __future__ import annotations

import random

from tests.test_state_search import ground, random_task
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.landmarks import Backchaining


def reachable_without(task: GroundTask, target: int, avoided: int) -> bool:
    """Whether some path of real states (negative preconditions and deletes
    applied) reaches ``target`` while ``avoided`` never holds."""
    start = frozenset(task.init)
    if avoided in start:
        return target in start
    seen, frontier = {start}, [start]
    while frontier:
        state = frontier.pop()
        if target in state:
            return True
        for pre, npre, add, delete in zip(task.pre, task.npre, task.add, task.delete):
            if set(pre) <= state and not set(npre) & state:
                after = (state - set(delete)) | set(add)
                if avoided not in after and after not in seen:
                    seen.add(after)
                    frontier.append(after)
    return False


def test_every_landmark_holds_on_every_path_to_its_target() -> None:
    rng = random.Random(5)
    found = 0
    for _ in range(400):
        task = random_task(rng, density=0.35, max_actions=8, max_cost=2)
        chains = Backchaining(task)
        for target in range(len(task.fluents)):
            if target in task.init:
                continue
            landmarks = chains.landmarks(set(task.init), target)
            assert target not in landmarks and not set(landmarks) & set(task.init)
            for landmark in landmarks:
                assert not reachable_without(task, target, landmark), (task, target, landmark)
                found += 1
    assert found > 100


def test_each_landmark_comes_after_those_it_needs() -> None:
    # A tower: height 1, 2, 3 at one place (fluents 1, 2, 3), each block carried
    # (fluent 4, made at fluent 0); height 2 is also reached from height 3 by
    # removing a block, which needs height 3 first, so it is no first achiever.
    tower = ground([("make", (0,), (), (4,), (), 1), ("put1", (4,), (), (1,), (4,), 1),
                    ("put2", (1, 4), (), (2,), (1, 4), 1), ("put3", (2, 4), (), (3,), (2, 4), 1),
                    ("take3", (3,), (), (2, 4), (3,), 1)],
                   init=(0,), goal=(3,), fluents=5)
    assert Backchaining(tower).landmarks({0}, 3) == [4, 1, 2]
    assert Backchaining(tower).landmarks({0, 1}, 3) == [4, 2]
    assert Backchaining(tower).landmarks({0}, 4) == []
