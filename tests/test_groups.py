"""Groups of interchangeable actions (vbp_asp/asp/groups.py): which candidates
group, the member a plan takes, and the solvers with groups against
breadth-first search, brute-force plan unions and the clingo pipeline."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from tests.strips_random import optimum, random_task
from tests.solver_checks import check_both_modes
from tests.test_plan_union import brute_union, session_of
from vbp_asp.asp.compiler import compile_task
from vbp_asp.asp.groups import action_groups, pick_members
from vbp_asp.asp.program_text import program_text
from vbp_asp.pddl.answer import plan_of_answer
from vbp_asp.pddl.loader import load_task, parse_task
from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.outcome import Status
from vbp_asp.solver.solve import solve
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.reachability import relaxed_reachable
from vbp_asp.task.model import GroundAction
from vbp_asp.task.validate import validate_plan
from vbp_asp.vbp.filter import filter_task

#: A robot on a line of rooms enters a room only where one of the room's lamps is
#: lit (``?l``: a witness in one fluent) and drops a parcel on a table that is
#: clear and steady (``?t``: a witness in two fluents).
LAMPS = """
(define (domain lamps)
  (:requirements :strips :typing)
  (:types room lamp table parcel)
  (:predicates (at-robot ?r - room) (link ?a ?b - room) (in ?l - lamp ?r - room)
               (lit ?l - lamp) (off ?l - lamp) (holding ?p - parcel) (free)
               (at ?p - parcel ?r - room) (on-table ?t - table ?r - room)
               (clear ?t - table) (steady ?t - table))
  (:action move :parameters (?a ?b - room ?l - lamp)
    :precondition (and (at-robot ?a) (link ?a ?b) (in ?l ?b) (lit ?l))
    :effect (and (at-robot ?b) (not (at-robot ?a))))
  (:action switch-on :parameters (?l - lamp)
    :precondition (off ?l) :effect (and (lit ?l) (not (off ?l))))
  (:action steady :parameters (?t - table)
    :precondition (clear ?t) :effect (steady ?t))
  (:action pick :parameters (?p - parcel ?r - room)
    :precondition (and (at-robot ?r) (at ?p ?r) (free))
    :effect (and (holding ?p) (not (at ?p ?r)) (not (free))))
  (:action drop :parameters (?p - parcel ?r - room ?t - table)
    :precondition (and (at-robot ?r) (holding ?p) (on-table ?t ?r) (clear ?t) (steady ?t))
    :effect (and (at ?p ?r) (free) (not (holding ?p)))))
"""


def lamps_problem(rooms: int, lit: set[tuple[int, int]], steady: set[int]) -> str:
    """Rooms r0..; two lamps per room (``lit``: (room, lamp) pairs on), two tables
    per room (``steady``: the rooms whose first table is steady); the parcel goes
    from the first room to the last."""
    names = " ".join(f"r{i}" for i in range(rooms))
    lamps = " ".join(f"l{i}{k}" for i in range(rooms) for k in range(2))
    tables = " ".join(f"t{i}{k}" for i in range(rooms) for k in range(2))
    init = [f"(link r{i} r{i + 1}) (link r{i + 1} r{i})" for i in range(rooms - 1)]
    for i in range(rooms):
        for k in range(2):
            init.append(f"(in l{i}{k} r{i}) (on-table t{i}{k} r{i}) (clear t{i}{k})")
            init.append(f"(lit l{i}{k})" if (i, k) in lit else f"(off l{i}{k})")
        if i in steady:
            init.append(f"(steady t{i}0)")
    return (f"(define (problem lamps-{rooms}) (:domain lamps) (:objects {names} - room "
            f"{lamps} - lamp {tables} - table p - parcel) (:init (at-robot r0) (free) "
            f"(at p r0) {' '.join(init)}) (:goal (at p r{rooms - 1})))")


def ground(pre, add, delete, npre=None, cost=None) -> GroundTask:
    n = len(pre)
    return GroundTask(fluents=(), actions=tuple(GroundAction(f"a{i}", ()) for i in range(n)),
                      pre=pre, npre=npre or ((),) * n, add=add, delete=delete,
                      cost=cost or (1,) * n, init=(0,), goal=(9,))


def test_candidates_group_by_effects_negative_preconditions_and_cost() -> None:
    task = ground(pre=((0, 1), (0, 2), (0, 3), (0, 1), (0,)),
                  add=((5,), (5,), (5,), (6,), (5,)), delete=((7,),) * 5,
                  npre=((), (), (4,), (), ()), cost=(1, 1, 1, 1, 2))
    groups = action_groups(task)
    assert groups.rep == (0, 0, 2, 3, 4)
    assert groups.members == {0: (0, 1)}
    assert groups.common == {0: frozenset({0})}
    assert groups.merged() == 1
    # Actions in different nogoods do not stand in for each other.
    split = action_groups(task, (frozenset({task.actions[1]}),))
    assert split.members == {}


def test_a_representative_stands_for_the_first_member_that_can_run() -> None:
    # a0 needs 1, a1 needs 2 (both add 3); a2 adds 2.
    task = ground(pre=((0, 1), (0, 2), (0,)), add=((3,), (3,), (2,)), delete=((), (), ()))
    groups = action_groups(task)
    assert groups.members == {0: (0, 1)}
    assert pick_members(groups, task, [[2], [0]]) == [[2], [1]]
    # In one step the later action sees the earlier one's effects.
    assert pick_members(groups, task, [[2, 0]]) == [[2, 1]]


def _lamps_task():
    return parse_task(LAMPS, lamps_problem(3, {(1, 1), (2, 0)}, {2}))


@pytest.mark.parametrize("state_limit", [SolverOptions().state_limit, 0],
                         ids=["default", "clingo"])
def test_plans_take_the_member_whose_witness_holds(state_limit: int) -> None:
    task = _lamps_task()
    session, base = session_of(task)
    assert session.base is not None and session.base.groups is not None
    assert session.base.groups.merged() > 0
    options = SolverOptions(timeout=20, state_limit=state_limit)
    found = solve(task, "O", options=options)
    assert found.status is Status.SOLVED_OPTIMALLY, found.reason
    # move r0 r1 (l11 lit), pick, move r1 r2 (l20 lit), drop on the steady table
    assert found.cost == 4
    assert validate_plan(task, found.plan).valid
    assert GroundAction("move", ("r0", "r1", "l11")) in found.plan
    assert GroundAction("drop", ("p", "r2", "t20")) in found.plan
    satisficing = solve(task, "S", options=options)
    report = validate_plan(task, satisficing.plan)
    assert report.valid, report.message


def test_the_union_holds_every_member_that_could_stand_in_a_plan() -> None:
    # Both lamps of r1 and r2 lit: two witnesses per move; both tables steady.
    task = parse_task(LAMPS, lamps_problem(3, {(1, 0), (1, 1), (2, 0), (2, 1)}, {2}))
    session, ground_task = session_of(task)
    bound = 5
    union = session.plan_union(bound, bound, 10**6, extra_steps=bound)
    assert union.complete
    assert set(union.actions) == brute_union(ground_task, bound)
    assert {GroundAction("move", ("r0", "r1", "l10")),
            GroundAction("move", ("r0", "r1", "l11"))} <= union.actions


def test_the_clingo_pipeline_decodes_the_picked_members(tmp_path) -> None:
    task = _lamps_task()
    domain, problem = tmp_path / "d.pddl", tmp_path / "p.pddl"
    domain.write_text(LAMPS)
    problem.write_text(lamps_problem(3, {(1, 1), (2, 0)}, {2}))
    loaded = load_task(str(domain), str(problem))
    for mode, horizon in (("O", 6), ("S", 4)):
        program = program_text(loaded, None, mode, horizon)
        assert "picked" in program
        answer = subprocess.run([sys.executable, "-m", "clingo", "-", "--outf=0"],
                                input=program, capture_output=True, text=True).stdout
        plan = plan_of_answer(answer, loaded)
        report = validate_plan(task, plan)
        assert report.valid, (mode, report.message, plan)


#: Seeds of ``random_task`` with a plan (breadth-first search, 400 seeds tried):
#: every one with a shortest plan of two steps or more, and the first 15 of one step.
LONGER = (7, 9, 34, 42, 53, 89, 106, 117, 132, 154, 158, 177, 185, 188, 197, 206, 207,
          208, 218, 229, 243, 259, 262, 268, 276, 277, 282, 285, 290, 297, 307, 312, 325,
          333, 351, 374, 376, 382, 396)
SHORT = (5, 8, 22, 23, 35, 38, 43, 47, 49, 50, 52, 55, 62, 65, 73)
SEEDS = LONGER + SHORT


def _case(seed: int):
    task = random_task(seed)
    best = optimum(task)
    assert best is not None and (best >= 2) == (seed in LONGER)
    return task, best


def test_the_random_tasks_have_groups() -> None:
    grouped = 0
    for seed in SEEDS:
        session, _ = session_of(random_task(seed))
        assert session.base is not None and session.base.groups is not None
        grouped += session.base.groups.merged() > 0
    assert grouped >= 40


@pytest.mark.parametrize("state_limit", [SolverOptions().state_limit, 0],
                         ids=["default", "clingo"])
@pytest.mark.parametrize("seed", SEEDS)
def test_mode_o_finds_the_optimum_and_mode_s_a_valid_plan(seed: int, state_limit: int) -> None:
    task, best = _case(seed)
    check_both_modes(task, best, SolverOptions(timeout=20, state_limit=state_limit))


@pytest.mark.parametrize("seed", LONGER[:25])
def test_the_union_of_random_tasks_equals_brute_force(seed: int) -> None:
    task, best = _case(seed)
    session, ground_task = session_of(task)
    union = session.plan_union(best, best, 10**6, extra_steps=best)
    assert union.complete
    assert set(union.actions) == brute_union(ground_task, best)


@pytest.mark.parametrize("seed", LONGER[:25])
def test_a_view_without_the_witness_fluents_is_a_relaxation(seed: int) -> None:
    task, best = _case(seed)
    for dropped in ("p", "q", "r"):
        view = filter_task(task, frozenset(task.predicates) - {dropped}).task
        found = solve(view, "O", options=SolverOptions(timeout=20, state_limit=0))
        assert found.status is Status.SOLVED_OPTIMALLY, found.reason
        assert found.cost <= best
        assert validate_plan(view, found.plan).valid


@pytest.mark.parametrize("name", ["lamps", "kitchen", *(f"random-{s}" for s in LONGER[:12])])
def test_reachability_without_witnesses_keeps_every_instance(name: str) -> None:
    """Schemas with witness parameters ground reachability without them
    (asp/projection.py): the candidates and the irrelevant instances together are
    still exactly the delete-relaxed reachable actions (reachability.py, which
    shares nothing with the compiler)."""
    if name == "lamps":
        task = _lamps_task()
    elif name == "kitchen":
        kitchen = Path(__file__).resolve().parents[1] / "domains" / "kitchen"
        task = load_task(str(kitchen / "domain.pddl"), str(kitchen / "scene.pddl"))
    else:
        task = random_task(int(name.split("-")[1]))
    compiled = compile_task(task)
    if name in ("lamps", "kitchen"):
        assert "pposs(" in compiled.rules and compiled.irrelevant_rules
    session, ground_task = session_of(task)
    reachable = set(relaxed_reachable(task)[1])
    candidates = set(ground_task.actions)
    irrelevant = session.irrelevant_actions()
    assert candidates <= reachable
    assert not candidates & irrelevant
    assert candidates | irrelevant == reachable
