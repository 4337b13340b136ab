"""Groups whose check an exact invariant decides (vbp_asp/asp/groups.py, "implied"):
which groups are implied and what they exclude, both modes against the optimum of
the ground task, the union of plans against brute force, and the clingo pipeline,
which names every member instead."""

from __future__ import annotations

import random
import subprocess
import sys

import pytest

from tests.solver_checks import check_both_modes
from tests.test_agenda import prepared_s
from tests.test_plan_union import brute_union, session_of
from tests.test_search_engine import optimum
from vbp_asp.asp.program_text import program_text
from vbp_asp.pddl.answer import plan_of_answer
from vbp_asp.pddl.loader import load_task, parse_task
from vbp_asp.solver.agenda import agenda_plan
from vbp_asp.solver.options import SolverOptions
from vbp_asp.task.model import Task
from vbp_asp.task.validate import validate_plan

#: Items stand in rooms or are held (each at exactly one location). ``fill`` needs
#: the item in some room, not held (``?r``: implied, the hands excluded); ``wash``
#: takes it wherever it is (``?l``: implied, nothing to check); ``check`` needs it
#: in a lit room (two fluents per witness: not implied).
CARRY = """
(define (domain carry)
  (:requirements :strips :typing)
  (:types loc item - object room hand - loc)
  (:predicates (at ?i - item ?l - loc) (free ?h - hand) (link ?a ?b - room)
               (robot ?r - room) (empty ?i - item) (full ?i - item) (dirty ?i - item)
               (clean ?i - item) (lit ?r - room) (checked ?i - item))
  (:action move :parameters (?a ?b - room)
    :precondition (and (robot ?a) (link ?a ?b))
    :effect (and (robot ?b) (not (robot ?a))))
  (:action take :parameters (?i - item ?r - room ?h - hand)
    :precondition (and (robot ?r) (at ?i ?r) (free ?h))
    :effect (and (at ?i ?h) (not (at ?i ?r)) (not (free ?h))))
  (:action put :parameters (?i - item ?r - room ?h - hand)
    :precondition (and (robot ?r) (at ?i ?h))
    :effect (and (at ?i ?r) (free ?h) (not (at ?i ?h))))
  (:action fill :parameters (?i - item ?r - room)
    :precondition (and (at ?i ?r) (empty ?i))
    :effect (and (full ?i) (not (empty ?i))))
  (:action wash :parameters (?i - item ?l - loc)
    :precondition (and (at ?i ?l) (dirty ?i))
    :effect (and (clean ?i) (not (dirty ?i))))
  (:action check :parameters (?i - item ?r - room)
    :precondition (and (at ?i ?r) (lit ?r))
    :effect (checked ?i))
  (:action light :parameters (?r - room)
    :precondition (robot ?r) :effect (lit ?r)))
"""


def carry_problem(seed: int) -> str:
    """A line of 2-4 rooms, 1-2 hands, 1-3 items (some held), random goals."""
    rng = random.Random(seed)
    rooms = [f"r{i}" for i in range(rng.randint(2, 4))]
    hands = [f"h{i}" for i in range(rng.randint(1, 2))]
    items = [f"i{i}" for i in range(rng.randint(1, 3))]
    init = [f"(robot {rng.choice(rooms)})"]
    init += [f"(link {a} {b}) (link {b} {a})" for a, b in zip(rooms, rooms[1:])]
    held = set()
    for item in items:
        free_hands = [h for h in hands if h not in held]
        if free_hands and rng.random() < 0.3:
            held.add(hand := rng.choice(free_hands))
            init.append(f"(at {item} {hand})")
        else:
            init.append(f"(at {item} {rng.choice(rooms)})")
        init.append(f"({rng.choice(['empty', 'full'])} {item})")
        init.append(f"({rng.choice(['dirty', 'clean'])} {item})")
    init += [f"(free {h})" for h in hands if h not in held]
    goal = []
    for item in items:
        goal += [f"({fact} {item})" for fact in ("full", "clean", "checked")
                 if rng.random() < 0.5]
        if rng.random() < 0.4:
            goal.append(f"(at {item} {rng.choice(rooms + hands)})")
    if not goal:
        goal.append(f"(full {items[0]})")
    return (f"(define (problem carry-{seed}) (:domain carry) (:objects "
            f"{' '.join(rooms)} - room {' '.join(hands)} - hand {' '.join(items)} - item) "
            f"(:init {' '.join(init)}) (:goal (and {' '.join(goal)})))")


def _task(seed: int) -> Task:
    return parse_task(CARRY, carry_problem(seed))


#: The seeds of 0..59 whose problem has a plan of two steps or more (seed 8 has
#: none); SHORT: those of at most six steps, for brute force.
SEEDS = (2, 3, 5, 7, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 33, 34, 36, 37, 38, 39, 42, 43, 45, 46, 47, 49, 50, 52, 53, 54, 56, 57, 58, 59)
SHORT = (2, 3, 7, 9, 10, 11, 14, 15, 16, 17, 18, 19, 22, 23, 24, 25, 28, 31, 33, 34, 36, 38, 39, 42, 45, 46, 47, 49, 52, 57, 58)


def test_fill_excludes_the_hands_wash_checks_nothing_check_is_not_implied() -> None:
    task = parse_task(CARRY, """(define (problem p) (:domain carry)
      (:objects r0 r1 r2 - room h0 h1 - hand i0 i1 - item)
      (:init (robot r0) (link r0 r1) (link r1 r0) (link r1 r2) (link r2 r1)
             (at i0 h0) (free h1) (empty i0) (dirty i0) (at i1 r0) (full i1) (clean i1))
      (:goal (and (full i0) (clean i0) (at i0 h0) (checked i1))))""")
    session, ground = session_of(task)
    groups = session.base.groups
    named = {ground.actions[r].name: r for r in groups.members}
    assert set(named) == {"fill", "wash", "check"}
    fill, wash = named["fill"], named["wash"]
    assert set(groups.implied) == {fill, wash}
    assert {str(ground.fluents[f]) for f in groups.implied[fill]} == {"(at i0 h0)", "(at i0 h1)"}
    assert str(ground.actions[named["check"]]).startswith("(check i1 ")
    assert groups.implied[wash] == frozenset()
    # The step programs chain the excluded fluents for fill, no rest for wash.
    assert groups.mentioned(fill, ground) == {*groups.common[fill], *groups.implied[fill]}
    assert groups.mentioned(wash, ground) == set(groups.common[wash])
    # i0 held initially and at the end: put down, filled, taken again, washed
    # anywhere; i1 checked once r0 is lit.
    assert optimum(ground) == 6
    check_both_modes(task, 6, SolverOptions(timeout=20, state_limit=0))


def test_the_random_problems_have_implied_groups() -> None:
    implied = 0
    for seed in SEEDS:
        session, _ = session_of(_task(seed))
        implied += bool(session.base.groups.implied)
    assert implied >= 0.7 * len(SEEDS)


@pytest.mark.parametrize("seed", (86, 135, *SEEDS[:10]))
def test_the_goal_agendas_chunks_pick_members_where_they_start(seed: int) -> None:
    # A chunk starts where the chunks before it ended, not in the initial state:
    # a representative stands for the member that runs there (seeds 86 and 135
    # were invalid when the members were picked from the initial state).
    task = _task(seed)
    model = agenda_plan(prepared_s(task))
    assert model is not None
    report = validate_plan(task, model.plan)
    assert report.valid, report.message


@pytest.mark.parametrize("state_limit", [SolverOptions().state_limit, 0],
                         ids=["default", "clingo"])
@pytest.mark.parametrize("seed", SEEDS[:30])
def test_mode_o_finds_the_optimum_and_mode_s_a_valid_plan(seed: int, state_limit: int) -> None:
    task = _task(seed)
    _, ground = session_of(task)
    check_both_modes(task, optimum(ground), SolverOptions(timeout=20, state_limit=state_limit))


@pytest.mark.parametrize("seed", SHORT[:20])
def test_the_union_takes_every_member_of_an_implied_representative(seed: int) -> None:
    """Brute force's union, where an implied group's member stands for all of its
    group (the state chooses which member runs)."""
    task = _task(seed)
    session, ground = session_of(task)
    best = optimum(ground)
    union = session.plan_union(best, best, 10**6, extra_steps=best)
    assert union.complete
    groups = session.base.groups
    index = {action: i for i, action in enumerate(ground.actions)}
    expected = set()
    for action in brute_union(ground, best):
        rep = groups.rep[index[action]]
        members = groups.members[rep] if rep in groups.implied else (index[action],)
        expected.update(ground.actions[m] for m in members)
    assert set(union.actions) == expected


@pytest.mark.parametrize("seed", SHORT[:6])
def test_the_clingo_pipeline_names_the_members_of_every_group(seed: int, tmp_path) -> None:
    domain, problem = tmp_path / "d.pddl", tmp_path / "p.pddl"
    domain.write_text(CARRY)
    problem.write_text(carry_problem(seed))
    loaded = load_task(str(domain), str(problem))
    _, ground = session_of(loaded)
    best = optimum(ground)
    for mode, horizon in (("O", best), ("S", best)):
        program = program_text(loaded, None, mode, horizon)
        assert "altnot(act(" not in program and "picked" in program
        answer = subprocess.run([sys.executable, "-m", "clingo", "-", "--outf=0"],
                                input=program, capture_output=True, text=True).stdout
        plan = plan_of_answer(answer, loaded)
        report = validate_plan(loaded, plan)
        assert report.valid, (mode, report.message, plan)
