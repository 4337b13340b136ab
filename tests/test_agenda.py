"""Mode S's goal agenda (vbp_asp.solver.agenda): its order, its plans, its hand-over."""

from __future__ import annotations

import random

import pytest

from vbp_asp.pddl.loader import parse_task
from vbp_asp.solver import optimal, satisficing
from vbp_asp.solver import agenda as agenda_module
from vbp_asp.solver import chunks as chunks_module
from vbp_asp.solver.agenda import agenda_plan, dead_end_actions, goal_agenda
from vbp_asp.solver.options import SolverOptions
from vbp_asp.solver.outcome import Status
from vbp_asp.solver.prepare import Prepared, prepare
from vbp_asp.solver.progress import Clock
from vbp_asp.solver.solve import solve
from vbp_asp.task.model import GroundAction, Task
from vbp_asp.task.validate import validate_plan

BLOCKS = """(define (domain blocks)
  (:requirements :strips)
  (:predicates (on ?x ?y) (ontable ?x) (clear ?x) (handempty) (holding ?x))
  (:action pick-up :parameters (?x)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down :parameters (?x)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack :parameters (?x ?y)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack :parameters (?x ?y)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty))
                 (not (on ?x ?y)))))"""


def towers(blocks: int, seed: int, extra_goal: str = "") -> Task:
    """``blocks`` blocks in random towers, to be rebuilt as other random towers."""
    rng = random.Random(seed)

    def stacks() -> list[list[str]]:
        names = [f"b{i}" for i in range(blocks)]
        rng.shuffle(names)
        cuts = sorted(rng.sample(range(1, blocks), rng.randint(1, blocks // 3)))
        return [names[a:b] for a, b in zip([0, *cuts], [*cuts, blocks])]

    init = ["(handempty)"]
    for tower in stacks():
        init += [f"(ontable {tower[0]})", f"(clear {tower[-1]})"]
        init += [f"(on {upper} {lower})" for lower, upper in zip(tower, tower[1:])]
    goal = [f"(on {upper} {lower})" for tower in stacks() for lower, upper in zip(tower, tower[1:])]
    problem = (f"(define (problem towers) (:domain blocks) (:objects "
               f"{' '.join(f'b{i}' for i in range(blocks))}) (:init {' '.join(init)}) "
               f"(:goal (and {' '.join(goal)} {extra_goal})))")
    return parse_task(BLOCKS, problem)


def prepared_s(task: Task) -> Prepared:
    prepared = prepare(task, "S", None, (), SolverOptions(), Clock(None), None)
    assert isinstance(prepared, Prepared)
    return prepared


def test_the_agenda_builds_towers_from_the_bottom() -> None:
    task = parse_task(BLOCKS, """(define (problem abc) (:domain blocks) (:objects a b c)
        (:init (ontable a) (ontable b) (ontable c) (clear a) (clear b) (clear c) (handempty))
        (:goal (and (on a b) (on b c))))""")
    prepared = prepared_s(task)
    ground = prepared.ground
    groups = [group for group, _ in prepared.session.mutexes.groups(ground)]
    assert [str(ground.fluents[g]) for g in goal_agenda(ground, groups)] == [
        "(on b c)", "(on a b)"]
    # Without the invariants the states after (on a b) would hold (holding b): no order.
    assert [str(ground.fluents[g]) for g in goal_agenda(ground)] == ["(on a b)", "(on b c)"]


@pytest.mark.parametrize("seed", range(4))
def test_agenda_plans_are_valid_plans_of_the_whole_task(seed: int) -> None:
    task = towers(12, seed)
    model = agenda_plan(prepared_s(task))
    assert model is not None
    report = validate_plan(task, model.plan)
    assert report.valid, report.message
    assert report.cost == model.cost == len(model.plan)


def test_negative_goal_literals_are_reached_by_the_last_chunk() -> None:
    task = towers(8, 7, extra_goal="(not (ontable b0)) (not (clear b1))")
    model = agenda_plan(prepared_s(task))
    assert model is not None
    assert validate_plan(task, model.plan).valid


def test_a_goal_true_initially_and_kept_needs_no_plan() -> None:
    task = parse_task(BLOCKS, """(define (problem kept) (:domain blocks) (:objects a b)
        (:init (on a b) (ontable b) (clear a) (handempty)) (:goal (on a b)))""")
    model = agenda_plan(prepared_s(task))
    assert model is not None and model.plan == ()


def test_no_agenda_under_nogoods() -> None:
    task = towers(6, 1)
    nogood = frozenset({GroundAction("pick-up", ("b0",))})
    prepared = prepare(task, "S", None, (nogood,), SolverOptions(), Clock(None), None)
    assert isinstance(prepared, Prepared)
    assert agenda_plan(prepared) is None


def test_a_stalled_first_plan_search_hands_over_to_the_agenda(
        monkeypatch: pytest.MonkeyPatch) -> None:
    task = towers(10, 3)
    monkeypatch.setattr(satisficing, "AGENDA_AFTER", 0)  # stalled at once
    outcome = solve(task, "S", options=SolverOptions(state_limit=0, timeout=60))
    assert outcome.status.has_plan
    assert outcome.proof.startswith("first plan along the goal agenda")
    assert validate_plan(task, outcome.plan).valid


def test_the_whole_goal_search_stops_at_the_agendas_plan(monkeypatch: pytest.MonkeyPatch
                                                           ) -> None:
    """Once the agenda has a plan, no horizon of the stalled whole-goal search is
    solved again: the plan goes on to be improved as any first plan."""
    task = towers(10, 3)
    monkeypatch.setattr(satisficing, "AGENDA_AFTER", 0)
    events: list[str] = []
    outcome = solve(task, "S", options=SolverOptions(state_limit=0, timeout=60),
                    on_event=lambda event: events.append(event.kind))
    assert outcome.proof.startswith("first plan along the goal agenda")
    assert events.count("horizon") == 1  # the first shot, after which the agenda was asked
    assert events.index("plan") > events.index("horizon")


def test_mode_o_asks_the_agenda_when_its_mode_s_probe_stalls(monkeypatch: pytest.MonkeyPatch
                                                             ) -> None:
    """Mode O's probe for a first plan is mode S's search, goal agenda included
    (IPC miconic-101, mode O: no plan in 20 s before, 81 steps now)."""
    task = parking(6, 4, 0)
    monkeypatch.setattr(satisficing, "AGENDA_AFTER", 0)  # stalled at once
    asked = []

    def counted(prepared: Prepared):
        found = agenda_plan(prepared)
        asked.append(found is not None)
        return found

    monkeypatch.setattr(optimal, "agenda_plan", counted)
    outcome = solve(task, "O", options=SolverOptions(state_limit=0, timeout=60))
    assert asked == [True]
    assert outcome.status is Status.SOLVED_OPTIMALLY and outcome.cost == 11
    assert validate_plan(task, outcome.plan).valid

ONE_WAY = """(define (domain one-way)
  (:requirements :strips)
  (:predicates (at ?p) (road ?p ?q) (flag ?p))
  (:action go :parameters (?p ?q)
    :precondition (and (at ?p) (road ?p ?q)) :effect (and (at ?q) (not (at ?p))))
  (:action raise :parameters (?p) :precondition (at ?p) :effect (flag ?p)))"""


def test_a_chunk_that_leads_into_a_dead_end_ends_the_agenda() -> None:
    # Roads a->b and a->c only: the first goal in order, the nearer (flag b), strands
    # the robot in b, from where (flag c) is unreachable; the whole goal has no plan.
    task = parse_task(ONE_WAY, """(define (problem fork) (:domain one-way) (:objects a b c)
        (:init (at a) (road a b) (road a c)) (:goal (and (flag b) (flag c))))""")
    assert agenda_plan(prepared_s(task)) is None


PARKING = """(define (domain parking)
  (:requirements :strips :typing)
  (:types car curb)
  (:predicates (at-curb ?car - car) (at-curb-num ?car - car ?curb - curb)
               (behind-car ?car ?front-car - car) (car-clear ?car - car) (curb-clear ?curb - curb))
  (:action move-curb-to-curb :parameters (?car - car ?curbsrc ?curbdest - curb)
    :precondition (and (car-clear ?car) (curb-clear ?curbdest) (at-curb-num ?car ?curbsrc))
    :effect (and (not (curb-clear ?curbdest)) (curb-clear ?curbsrc)
                 (at-curb-num ?car ?curbdest) (not (at-curb-num ?car ?curbsrc))))
  (:action move-curb-to-car :parameters (?car - car ?curbsrc - curb ?cardest - car)
    :precondition (and (car-clear ?car) (car-clear ?cardest) (at-curb-num ?car ?curbsrc)
                       (at-curb ?cardest))
    :effect (and (not (car-clear ?cardest)) (curb-clear ?curbsrc) (behind-car ?car ?cardest)
                 (not (at-curb-num ?car ?curbsrc)) (not (at-curb ?car))))
  (:action move-car-to-curb :parameters (?car - car ?carsrc - car ?curbdest - curb)
    :precondition (and (car-clear ?car) (curb-clear ?curbdest) (behind-car ?car ?carsrc))
    :effect (and (not (curb-clear ?curbdest)) (car-clear ?carsrc) (at-curb-num ?car ?curbdest)
                 (not (behind-car ?car ?carsrc)) (at-curb ?car)))
  (:action move-car-to-car :parameters (?car - car ?carsrc - car ?cardest - car)
    :precondition (and (car-clear ?car) (car-clear ?cardest) (behind-car ?car ?carsrc)
                       (at-curb ?cardest))
    :effect (and (not (car-clear ?cardest)) (car-clear ?carsrc) (behind-car ?car ?cardest)
                 (not (behind-car ?car ?carsrc)))))"""


def parking(cars: int, curbs: int, seed: int) -> Task:
    """``cars`` cars at ``curbs`` curbs, two deep at most, to be parked elsewhere."""
    rng = random.Random(seed)

    def lots() -> list[list[str]]:
        names = [f"car{i}" for i in range(cars)]
        rng.shuffle(names)
        slots = [[] for _ in range(curbs)]
        for name in names:
            rng.choice([slot for slot in slots if len(slot) < 2]).append(name)
        return slots

    def facts(slots: list[list[str]], init: bool) -> list[str]:
        out = []
        for curb, slot in enumerate(slots):
            if slot:
                out += [f"(at-curb-num {slot[0]} curb{curb})"]
                out += [f"(behind-car {slot[1]} {slot[0]})"] if len(slot) > 1 else []
                out += [f"(at-curb {slot[0]})", f"(car-clear {slot[-1]})"] if init else []
            elif init:
                out.append(f"(curb-clear curb{curb})")
        return out

    problem = (f"(define (problem lot) (:domain parking) (:objects "
               f"{' '.join(f'car{i}' for i in range(cars))} - car "
               f"{' '.join(f'curb{i}' for i in range(curbs))} - curb) "
               f"(:init {' '.join(facts(lots(), True))}) "
               f"(:goal (and {' '.join(facts(lots(), False))})))")
    return parse_task(PARKING, problem)


def test_the_dead_end_actions_are_those_that_park_a_car_behind_itself() -> None:
    # Behind itself a car is never clear again (the mutexes: a car is clear or has
    # one behind it), so it never reaches its goal place; every other move can be
    # undone. (move-car-to-car c c c needs c behind itself and clear: it never runs.)
    prepared = prepared_s(parking(5, 3, 0))
    ground, session = prepared.ground, prepared.session
    mutexes = [group for group, _ in session.mutexes.groups(ground)]
    dead = dead_end_actions(ground, mutexes, session.base.groups)
    names = {ground.actions[i] for i in dead}
    selfish = {a for a in ground.actions
               if a.name in ("move-curb-to-car", "move-car-to-car")
               and a.args[0] == a.args[2] != a.args[1]}
    assert selfish and names == selfish


@pytest.mark.parametrize("seed", range(4))
def test_the_agenda_forbids_dead_end_actions_and_solves_the_chunk_again(seed: int) -> None:
    task = parking(6, 4, seed)
    found = agenda_plan(prepared_s(task))
    assert found is not None
    assert validate_plan(task, found.plan).valid
    assert not any(step.args[0] == step.args[2] for step in found.plan if len(step.args) == 3
                   and step.name in ("move-curb-to-car", "move-car-to-car"))


@pytest.mark.parametrize("limit", [("SEQUENTIAL_HORIZONS", 1), ("SEQUENTIAL_CONFLICTS", 0)])
@pytest.mark.parametrize("seed", range(3))
def test_a_chunk_too_long_for_a_sequential_plan_starts_the_agenda_over_with_exists_steps(
        seed: int, limit: tuple[str, int], monkeypatch: pytest.MonkeyPatch) -> None:
    task = towers(9, seed)
    monkeypatch.setattr(chunks_module, *limit)  # too little for most chunks
    kinds: list[str] = []
    solve = chunks_module.Chunks.solve

    def spy(self, *args):  # type: ignore[no-untyped-def]
        kinds.append("A" if self.long else "Q")  # the kind this chunk runs as
        return solve(self, *args)

    monkeypatch.setattr(chunks_module.Chunks, "solve", spy)
    found = agenda_plan(prepared_s(task))
    assert found is not None and validate_plan(task, found.plan).valid
    assert "A" in kinds and "Q" not in kinds[kinds.index("A"):]


@pytest.mark.parametrize("grounded_first", [False, True])
@pytest.mark.parametrize("banned, kept", [("b", "c"), ("c", "b")])
def test_a_forbidden_action_never_occurs_in_a_chunk(grounded_first: bool, banned: str,
                                                    kept: str) -> None:
    # a -> b -> d and a -> c -> d: forbidding the road into one leaves the way over
    # the other, whether the steps were grounded before or not.
    task = parse_task(ONE_WAY, """(define (problem square) (:domain one-way)
        (:objects a b c d) (:init (at a) (road a b) (road b d) (road a c) (road c d))
        (:goal (flag d)))""")
    chunks = chunks_module.Chunks(prepared_s(task))
    session, ground = chunks.session("Q"), chunks.ground
    if grounded_first:
        session.extend_to(3)
    chunks.forbid({ground.actions.index(GroundAction("go", ("a", banned)))})
    session.restart(set(ground.init), list(ground.goal), ())
    for horizon in range(1, 4):
        session.extend_to(horizon)
        shot = session.solve(optimize=False, conflicts=1_000)
        if shot.model is not None:
            break
    assert shot.model is not None
    assert shot.model.plan == (GroundAction("go", ("a", kept)), GroundAction("go", (kept, "d")),
                               GroundAction("raise", ("d",)))


#: Blocks carried from a depot onto a row of places and stacked there; a block goes
#: on a place as high as the one the robot stands on (IPC termes, in one row).
STACKS = """(define (domain stacks)
  (:requirements :strips :negative-preconditions)
  (:predicates (at ?p) (height ?p ?h) (succ ?a ?b) (next ?p ?q) (depot ?p) (holding))
  (:action move :parameters (?p ?q ?h)
    :precondition (and (at ?p) (next ?p ?q) (height ?p ?h) (height ?q ?h))
    :effect (and (at ?q) (not (at ?p))))
  (:action up :parameters (?p ?hp ?q ?hq)
    :precondition (and (at ?p) (next ?p ?q) (height ?p ?hp) (height ?q ?hq) (succ ?hp ?hq))
    :effect (and (at ?q) (not (at ?p))))
  (:action down :parameters (?p ?hp ?q ?hq)
    :precondition (and (at ?p) (next ?p ?q) (height ?p ?hp) (height ?q ?hq) (succ ?hq ?hp))
    :effect (and (at ?q) (not (at ?p))))
  (:action place :parameters (?r ?b ?h ?g)
    :precondition (and (at ?r) (next ?r ?b) (height ?r ?h) (height ?b ?h) (succ ?h ?g)
                       (holding) (not (depot ?b)))
    :effect (and (height ?b ?g) (not (height ?b ?h)) (not (holding))))
  (:action take :parameters (?r ?b ?h ?g)
    :precondition (and (at ?r) (next ?r ?b) (height ?r ?g) (height ?b ?h) (succ ?g ?h)
                       (not (holding)))
    :effect (and (height ?b ?g) (not (height ?b ?h)) (holding)))
  (:action make :parameters (?p) :precondition (and (at ?p) (depot ?p) (not (holding)))
    :effect (holding))
  (:action drop :parameters (?p) :precondition (and (at ?p) (depot ?p) (holding))
    :effect (not (holding))))"""


def stack_task(places: int, tower: int) -> Task:
    """A row of ``places`` places (p0 the depot), a tower of ``tower`` blocks wanted at
    the last one and every other place empty again: stairs built and taken down."""
    heights = " ".join(f"(succ h{i} h{i + 1})" for i in range(tower))
    row = " ".join(f"(next p{i} p{i + 1}) (next p{i + 1} p{i})" for i in range(places - 1))
    empty = " ".join(f"(height p{i} h0)" for i in range(places))
    keep = " ".join(f"(height p{i} h0)" for i in range(1, places - 1))
    objects = " ".join([*(f"p{i}" for i in range(places)), *(f"h{i}" for i in range(tower + 1))])
    return parse_task(STACKS, f"""(define (problem row) (:domain stacks) (:objects {objects})
        (:init (at p0) (depot p0) {heights} {row} {empty})
        (:goal (and (height p{places - 1} h{tower}) {keep} (not (holding)))))""")


@pytest.mark.parametrize("places, steps", [(3, 6), (4, 12), (5, 12)])
def test_a_goal_too_far_for_one_chunk_is_reached_through_its_landmarks(
        places: int, steps: int, monkeypatch: pytest.MonkeyPatch) -> None:
    """A tower of two at the row's end: its heights are landmarks (the second block
    on the first); the other places' goals hold at first, are deferred while the
    stair stands, and are reached again at the end. With sequential chunks of at most
    ``steps`` steps and exists-step ones of three, no chunk reaches the tower at
    once, and without the landmarks the agenda finds no plan."""
    task = stack_task(places, 2)
    monkeypatch.setattr(chunks_module, "SEQUENTIAL_HORIZONS", steps)
    monkeypatch.setattr(chunks_module, "CHUNK_HORIZONS", 3)
    toward: list[bool] = []
    solve = chunks_module.Chunks.solve

    def spy(self, state, wanted, avoid, shortest, landmark=False):  # type: ignore[no-untyped-def]
        toward.append(landmark)
        return solve(self, state, wanted, avoid, shortest, landmark)

    monkeypatch.setattr(chunks_module.Chunks, "solve", spy)
    found = agenda_plan(prepared_s(task))
    assert found is not None and validate_plan(task, found.plan).valid
    assert any(toward)
    monkeypatch.setattr(agenda_module.Backchaining, "landmarks", lambda self, state, target: [])
    assert agenda_plan(prepared_s(task)) is None
