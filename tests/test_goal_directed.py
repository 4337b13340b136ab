"""Goal-directed decisions (vbp_asp.asp.goal_directed): they steer clasp toward
the goal's supports, and never change what a horizon answers."""

from __future__ import annotations

import pytest

from tests import adl_random, strips_random
from tests.test_plan_union import session_of
from vbp_asp.asp.session import HorizonSession
from vbp_asp.asp.shots import ShotStatus
from vbp_asp.pddl.loader import parse_task
from vbp_asp.solver import satisficing
from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.solve import solve
from vbp_asp.task.model import Task
from vbp_asp.task.validate import validate_plan

CORRIDOR = """(define (domain corridor)
  (:requirements :strips :typing)
  (:types room)
  (:predicates (at ?r - room) (door ?a ?b - room) (lamp ?r - room))
  (:action move :parameters (?a ?b - room)
    :precondition (and (at ?a) (door ?a ?b)) :effect (and (at ?b) (not (at ?a))))
  (:action light :parameters (?r - room)
    :precondition (at ?r) :effect (lamp ?r)))"""


def corridor(rooms: int) -> Task:
    """A line of rooms r0..r(n-1), the robot in r0; the goal: the last room lit."""
    names = " ".join(f"r{i}" for i in range(rooms))
    doors = " ".join(f"(door r{i} r{i + 1}) (door r{i + 1} r{i})" for i in range(rooms - 1))
    problem = (f"(define (problem line) (:domain corridor) (:objects {names} - room)"
               f" (:init (at r0) {doors}) (:goal (lamp r{rooms - 1})))")
    return parse_task(CORRIDOR, problem)


def _session(task: Task, arguments: tuple[str, ...] = ()) -> HorizonSession:
    return session_of(task, arguments=arguments)[0]


class Recorder:
    """Wraps a session's propagator: the literals its decide chose itself."""

    def __init__(self, session: HorizonSession) -> None:
        self.propagator = session._goal_directed
        assert self.propagator is not None
        self.chosen: list[int] = []
        decide = self.propagator.decide

        def recording(thread_id, assignment, fallback):
            literal = decide(thread_id, assignment, fallback)
            if literal != fallback:
                self.chosen.append(literal)
            return literal
        self.propagator.decide = recording  # type: ignore[method-assign]

    def action_of(self, literal: int) -> tuple[str, int]:
        """The action (as text) and step whose occurs/2 literal this is."""
        base = self.propagator._base
        for step, row in enumerate(self.propagator._occurs):
            if literal in row:
                return str(base.actions[row.index(literal)]), step
        raise AssertionError(f"literal {literal} is no action's")


def test_the_first_decision_makes_the_goal_true_at_the_latest_false_time() -> None:
    """The goal's fluent holds at no time yet and is false initially: the first
    decision is its adder at step 1 (light r5), then the preconditions' adders
    in the same step (an exists-step step may chain them), and the plan walks
    the corridor."""
    task = corridor(6)
    session = _session(task)
    recorder = Recorder(session)
    session.extend_to(3)
    session.decide_goal_directed(True)
    shot = session.solve(optimize=False)
    assert shot.status is ShotStatus.SAT and shot.model is not None
    assert recorder.chosen, "the goal-directed heuristic decided nothing"
    assert recorder.action_of(recorder.chosen[0]) == ('act("light","r5")', 1)
    assert validate_plan(task, shot.model.plan).valid


def test_switched_off_it_leaves_every_decision_to_clasp() -> None:
    session = _session(corridor(6))
    recorder = Recorder(session)
    session.extend_to(3)
    assert session.solve(optimize=False).status is ShotStatus.SAT
    assert recorder.chosen == []


def test_each_solver_thread_walks_on_its_own() -> None:
    session = _session(corridor(9), ("--parallel-mode=2",))
    recorder = Recorder(session)
    session.extend_to(4)
    session.decide_goal_directed(True)
    shot = session.solve(optimize=False)
    assert shot.status is ShotStatus.SAT and shot.model is not None
    assert recorder.chosen
    assert validate_plan(corridor(9), shot.model.plan).valid


def _answers(task: Task, horizons: int, goal_directed: bool) -> list[ShotStatus]:
    """SAT or UNSAT per horizon 0..horizons-1; every plan valid on the task."""
    session = _session(task)
    session.decide_goal_directed(goal_directed)
    answers = []
    for horizon in range(horizons):
        session.extend_to(horizon)
        shot = session.solve(optimize=False)
        answers.append(shot.status)
        if shot.model is not None:
            report = validate_plan(task, shot.model.plan)
            assert report.valid, report.message
    return answers


@pytest.mark.parametrize("seed", (7, 9, 34, 42, 53, 89, 106, 117, 132, 154, 158, 177))
def test_random_strips_tasks_answer_the_same_at_every_horizon(seed: int) -> None:
    """Deciding differently never changes satisfiability: the same SAT/UNSAT at
    each horizon with and without it (the random tasks' groups included)."""
    task = strips_random.random_task(seed)
    with_it = _answers(task, 5, True)
    assert with_it == _answers(task, 5, False)
    assert ShotStatus.SAT in with_it


@pytest.mark.parametrize("seed", range(0, 40, 3))
def test_random_adl_tasks_answer_the_same_at_every_horizon(seed: int) -> None:
    """The same for conditional effects and derived predicates (exists_step_adl.lp)."""
    task = adl_random.random_task(seed)
    assert _answers(task, 4, True) == _answers(task, 4, False)


def test_mode_s_hands_stalled_rounds_to_the_goal_directed_decisions(monkeypatch) -> None:
    """With a first slice of one conflict the first rounds stall, so rounds take
    turns: a round of goal-directed decisions comes (and decides, on some of the
    tasks), and cost improvement runs with clasp's own again. Plans are valid."""
    switched: list[bool] = []
    recorders: list[Recorder] = []
    switch, original = HorizonSession.decide_goal_directed, satisficing.solve_satisficing

    def recording_switch(session: HorizonSession, on: bool) -> None:
        switched.append(on)
        switch(session, on)

    def recording(task, session, *args, **kwargs):
        recorders.append(Recorder(session))
        return original(task, session, *args, **kwargs)
    monkeypatch.setattr(satisficing, "FIRST_SLICE", 1)
    monkeypatch.setattr(satisficing, "solve_satisficing", recording)
    monkeypatch.setattr(HorizonSession, "decide_goal_directed", recording_switch)
    for seed in (9, 53, 106, 117, 154):
        task = strips_random.random_task(seed)
        switched.clear()
        found = solve(task, "S", options=SolverOptions(timeout=20, state_limit=0))
        assert found.status.has_plan, found.reason
        assert validate_plan(task, found.plan).valid
        assert switched[0] is True and switched[-1] is False
    assert len(recorders) == 5 and any(recorder.chosen for recorder in recorders)
