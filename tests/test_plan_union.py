"""clingo's union of the plans within a cost bound (HorizonSession.plan_union,
encodings/plan_union.lp), checked against brute force over the same ground task,
and what MODIFY does with it (pins "union", "both", "plan")."""

from __future__ import annotations

import random

import pytest

from tests.test_planner import HEATER_VIEWS, HEATERS, HEATERS_PROBLEM
from vbp_asp.asp.compiler import compile_task
from vbp_asp.asp.encodings import encoding_files
from vbp_asp.asp.session import HorizonSession
from vbp_asp.asp.shots import SolveStats
from vbp_asp.pddl.loader import parse_task
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.model import GroundAction, Task
from vbp_asp.task.validate import validate_plan
from vbp_asp.vbp.options import PlanOptions
from vbp_asp.vbp.planner import plan_task
from vbp_asp.vbp.viewsfile import parse_views

#: Rooms on a ring and a robot that carries parcels: many equal-cost routes.
RING = """
(define (domain ring)
  (:requirements :strips :typing)
  (:types room parcel)
  (:predicates (at-robot ?r - room) (at ?p - parcel ?r - room) (holding ?p - parcel)
               (free) (link ?a - room ?b - room))
  (:action move :parameters (?a - room ?b - room)
    :precondition (and (at-robot ?a) (link ?a ?b))
    :effect (and (at-robot ?b) (not (at-robot ?a))))
  (:action pick :parameters (?p - parcel ?r - room)
    :precondition (and (at-robot ?r) (at ?p ?r) (free))
    :effect (and (holding ?p) (not (at ?p ?r)) (not (free))))
  (:action drop :parameters (?p - parcel ?r - room)
    :precondition (and (at-robot ?r) (holding ?p))
    :effect (and (at ?p ?r) (free) (not (holding ?p)))))
"""


def ring_problem(rooms: int, parcels: list[tuple[int, int]], start: int) -> str:
    names = [f"r{i}" for i in range(rooms)]
    links = " ".join(f"(link r{i} r{(i + 1) % rooms}) (link r{(i + 1) % rooms} r{i})"
                     for i in range(rooms))
    objects = " ".join(names) + " - room " + " ".join(f"p{i}" for i in range(len(parcels)))
    init = " ".join(f"(at p{i} r{a})" for i, (a, _) in enumerate(parcels))
    goal = " ".join(f"(at p{i} r{b})" for i, (_, b) in enumerate(parcels))
    return (f"(define (problem ring-{rooms}) (:domain ring) (:objects {objects} - parcel) "
            f"(:init (at-robot r{start}) (free) {links} {init}) (:goal (and {goal})))")


def session_of(task: Task, nogoods: tuple[frozenset[GroundAction], ...] = (),
               arguments: tuple[str, ...] = (), mode: str = "S"
               ) -> tuple[HorizonSession, GroundTask]:
    """A session of ``task`` in ``mode`` with ``base`` grounded, and its ground task."""
    compiled = compile_task(task, nogoods=nogoods)
    session = HorizonSession(compiled, encoding_files(mode, compiled.strips), list(arguments),
                             SolveStats())
    return session, session.ground_base()


def brute_union(ground: GroundTask, bound: int,
                nogoods: tuple[frozenset[GroundAction], ...] = ()) -> set[GroundAction]:
    """The actions of every sequential plan of cost <= bound (unit or positive costs)."""
    found: set[GroundAction] = set()

    def visit(state: frozenset[int], g: int, used: tuple[int, ...]) -> None:
        if set(ground.goal) <= state and not set(ground.ngoal) & state:
            steps = {ground.actions[i] for i in used}
            if all(steps - nogood for nogood in nogoods):
                found.update(steps)
        for i in range(len(ground.actions)):
            if g + ground.cost[i] > bound or ground.cost[i] <= 0:
                continue
            if not set(ground.pre[i]) <= state or set(ground.npre[i]) & state:
                continue
            visit((state - set(ground.delete[i])) | set(ground.add[i]), g + ground.cost[i],
                  (*used, i))

    visit(frozenset(ground.init), 0, ())
    return found


def union_of(task: Task, bound: int,
             nogoods: tuple[frozenset[GroundAction], ...] = ()
             ) -> tuple[frozenset[GroundAction], bool, GroundTask]:
    """clingo's union with a horizon large enough for every plan within the bound."""
    session, ground = session_of(task, nogoods)
    union = session.plan_union(bound, bound, 10**6, extra_steps=bound)
    return union.actions, union.complete, ground


@pytest.mark.parametrize("seed", range(8))
def test_the_union_is_every_action_of_every_plan_within_the_bound(seed: int) -> None:
    # Small rings: proving that no further plan exists at a long ∃-step horizon
    # takes clingo up to a million conflicts from five rooms and two parcels on.
    rng = random.Random(seed)
    rooms = rng.randint(3, 4)
    parcels = [(rng.randrange(rooms), rng.randrange(rooms))]
    task = parse_task(RING, ring_problem(rooms, parcels, rng.randrange(rooms)))
    _, _, ground = union_of(task, 0)
    optimum = next(b for b in range(0, 12) if brute_union(ground, b) or b == 11)
    for bound in (optimum, optimum + 1):
        found, complete, ground = union_of(task, bound)
        assert complete
        assert set(found) == brute_union(ground, bound)


def test_the_union_respects_the_nogoods() -> None:
    task = parse_task(RING, ring_problem(4, [(0, 2)], 0))
    found, _, ground = union_of(task, 6)
    # Forbid the plans that go round one way: every plan must leave the set.
    one_way = frozenset(a for a in found if str(a) not in {"(move r0 r3)", "(move r3 r2)",
                                                           "(move r2 r3)", "(move r3 r0)"})
    restricted, complete, ground = union_of(task, 6, (one_way,))
    assert complete
    assert set(restricted) == brute_union(ground, 6, (one_way,))
    assert restricted < found


def test_a_bound_below_the_optimum_gives_an_empty_complete_union() -> None:
    task = parse_task(RING, ring_problem(4, [(0, 2)], 0))
    found, complete, _ = union_of(task, 3)  # pick, two moves, drop: 4
    assert found == frozenset() and complete


def test_a_spent_budget_keeps_what_was_found_and_says_so() -> None:
    task = parse_task(RING, ring_problem(6, [(0, 3), (1, 4)], 0))
    session, ground = session_of(task)
    union = session.plan_union(14, 14, 1, extra_steps=14)
    assert not union.complete
    assert set(union.actions) <= brute_union(ground, 14)


def tied_heaters() -> tuple[Task, object]:
    task = parse_task(HEATERS, HEATERS_PROBLEM.replace("(= (heat-cost dear) 5)",
                                                       "(= (heat-cost dear) 1)"))
    return task, parse_views(HEATER_VIEWS, task)


def test_pinned_unions_let_the_last_view_choose_the_device() -> None:
    task, views = tied_heaters()
    result = plan_task(task, views, PlanOptions(modes="SS", pins="union"))
    assert result.status.has_plan and result.cost == 2 and result.backtracks == 0
    assert validate_plan(task, result.plan).valid
    assert any(record.widened for record in result.attempts)
    view1 = result.attempts[0]
    assert {str(s) for s in (*view1.plan, *view1.outcome.alternatives)} == {
        "(use_heater cheap pot)", "(use_heater dear pot)"}


def test_both_refines_the_plan_only_chain_first() -> None:
    task, views = tied_heaters()
    result = plan_task(task, views, PlanOptions(modes="SS", pins="both"))
    assert result.status.has_plan and result.cost == 2
    # the plan-only chain took the heater that cannot be switched on and backtracked
    assert result.backtracks == 1 and not result.attempts[0].widened


def test_the_strict_chain_pins_the_plan_only() -> None:
    task, views = tied_heaters()
    result = plan_task(task, views, PlanOptions(modes="SS", chain="strict"))
    assert all(record.outcome.alternatives == () for record in result.attempts)
    assert not any(record.widened for record in result.attempts)
    assert result.views[1].actions_pinned == 1


def test_both_keeps_the_plan_only_chain_when_the_union_offers_nothing_new() -> None:
    task = parse_task(HEATERS, HEATERS_PROBLEM)  # the dear heater costs 5: no tie
    views = parse_views(HEATER_VIEWS, task)
    result = plan_task(task, views, PlanOptions(modes="SS", pins="both"))
    # View 1 takes the cheap heater, which cannot be switched on: one backtrack;
    # view 1's next plan (the dear heater) has no other plan within its cost.
    assert result.status.has_plan and result.cost == 6 and result.backtracks == 1
    assert not any(record.widened for record in result.attempts)
