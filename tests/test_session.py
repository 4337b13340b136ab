"""The horizon session (vbp_asp.asp.session): steps grounded in batches answer
every horizon as steps grounded one at a time do."""

from __future__ import annotations

import pytest

from tests import strips_random
from tests.test_goal_directed import corridor
from tests.test_plan_union import session_of
from vbp_asp.asp.session import HorizonSession
from vbp_asp.task.model import Task

HORIZON = 6


def answers(session: HorizonSession, horizons: range) -> list[tuple[str, int | None]]:
    """Status and optimal cost of every horizon, in order."""
    found = []
    for h in horizons:
        session.select(h)
        shot = session.solve(optimize=True)
        found.append((shot.status.name, None if shot.model is None else shot.model.cost))
    return found


def stepwise(task: Task, mode: str) -> list[tuple[str, int | None]]:
    session, _ = session_of(task, mode=mode)
    found = []
    for h in range(HORIZON + 1):
        session.extend_to(h)
        found.extend(answers(session, range(h, h + 1)))
    return found


@pytest.mark.parametrize("mode", ["S", "O"])
@pytest.mark.parametrize("seed", range(8))
def test_a_jump_to_a_horizon_grounds_the_same_program(seed: int, mode: str) -> None:
    """Grounding the steps 1..6 in one jump, then solving each smaller horizon,
    answers what grounding and solving them one by one does."""
    task = strips_random.random_task(seed)
    jumped, _ = session_of(task, mode=mode)
    assert jumped.extend_to(HORIZON)
    assert answers(jumped, range(HORIZON + 1)) == stepwise(task, mode)


def test_a_jump_takes_as_many_new_steps_per_grounder_call_as_are_grounded(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """From horizon 0 to 12: the calls ground steps 1, 2-3, 4-7 and 8-12."""
    session, _ = session_of(corridor(13))
    calls: list[list[int]] = []
    ground = session._ground

    def recording(parts):
        calls.append([args[0].number for name, args in parts if name == "step"])
        ground(parts)
    monkeypatch.setattr(session, "_ground", recording)
    assert session.extend_to(12)
    assert calls == [[1], [2, 3], [4, 5, 6, 7], [8, 9, 10, 11, 12]]
    assert session.grounded == session.horizon == 12
    shot = session.solve(optimize=True)
    assert shot.model is not None and shot.model.cost == 13  # 12 moves, 1 light


def test_a_passed_deadline_grounds_nothing() -> None:
    session, _ = session_of(corridor(4))
    assert not session.extend_to(3, deadline=0.0)
    assert session.grounded == 0
