"""Explanations of unsolvability: a minimal conflict of goal literals (``vbp-asp explain``).

The conflicts are checked against exhaustive search on random one-way tours, where
no goal analysis sees the conflict and only search can; the kitchen's 0+1 is the
invariant case; the CLI's text, JSON and exit codes are checked exactly.
"""

from __future__ import annotations

import dataclasses
import json
import random
from pathlib import Path

import pytest

from tests.test_optimum import solvable_by_search
from vbp_asp.cli import main
from vbp_asp.pddl.loader import load_task, parse_task
from vbp_asp.solver.explain import explain
from vbp_asp.solver.outcome import Status
from vbp_asp.task.model import Task
from vbp_asp.task.validate import validate_plan

ROOT = Path(__file__).resolve().parents[1]
DOMAIN = ROOT / "domains" / "kitchen" / "domain.pddl"

TOUR = """(define (domain tour) (:requirements :strips :typing) (:types room)
 (:predicates (at ?r - room) (link ?a ?b - room) (visited ?r - room))
 (:action move :parameters (?a ?b - room)
  :precondition (and (at ?a) (link ?a ?b))
  :effect (and (not (at ?a)) (at ?b) (visited ?b))))"""


def tour(seed: int) -> Task:
    """Rooms joined by random one-way links, the goal to have visited some of them:
    branches that do not meet make goals that hold alone but not together."""
    rng = random.Random(seed)
    rooms = rng.randint(4, 6)
    links = " ".join(f"(link r{a} r{b})" for a in range(rooms) for b in range(a + 1, rooms)
                     if rng.random() < 0.45)
    goal = " ".join(f"(visited r{r})" for r in sorted(rng.sample(range(1, rooms), 3)))
    objects = " ".join(f"r{i}" for i in range(rooms))
    return parse_task(TOUR, f"(define (problem t{seed}) (:domain tour) "
                            f"(:objects {objects} - room) (:init (at r0) {links}) "
                            f"(:goal (and {goal})))")


def with_goal(task: Task, goal: tuple) -> Task:
    return dataclasses.replace(task, goal=goal)


@pytest.mark.parametrize("seed", range(30))
def test_the_conflict_is_unsolvable_and_every_literal_of_it_is_needed(seed: int) -> None:
    task = tour(seed)
    found = explain(task)
    if solvable_by_search(task):
        assert found.status.has_plan
        assert validate_plan(task, found.plan).valid
        return
    assert found.status is Status.UNSOLVABLE
    assert found.minimal and not found.unsettled
    assert set(found.conflict) <= set(task.goal) and found.conflict
    assert not solvable_by_search(with_goal(task, found.conflict))
    for witness in found.witnesses:
        rest = tuple(lit for lit in found.conflict if lit != witness.literal)
        assert validate_plan(with_goal(task, rest), witness.plan).valid
    assert [w.literal for w in found.witnesses] == list(found.conflict)


def test_the_random_tours_hold_conflicts_only_search_finds() -> None:
    """The property test above is not vacuous: some tours are unsolvable, some of
    their conflicts are smaller than the goal, and none is seen by the goal analysis."""
    from vbp_asp.task.proofs import analyse_goal

    unsolvable = [tour(s) for s in range(30) if not solvable_by_search(tour(s))]
    assert len(unsolvable) >= 5
    assert any(len(explain(t).conflict) < len(t.goal) for t in unsolvable)
    assert any(analyse_goal(t) is None for t in unsolvable)


@pytest.fixture(scope="module")
def kitchen_goals(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("goals")
    assert main(["catalog", str(ROOT / "domains" / "kitchen" / "catalog.yaml"), "--export",
                 str(out), "-q"]) == 0
    return out


def test_kitchen_hot_and_cold_cola_is_the_conflict_of_goal_0_plus_1(kitchen_goals: Path) -> None:
    task = load_task(DOMAIN, kitchen_goals / "0+1.pddl")
    found = explain(task)
    assert found.status is Status.UNSOLVABLE and found.minimal
    assert [str(lit) for lit in found.conflict] == ["(hot cola)", "(cold cola)"]
    assert "mutually exclusive under the verified invariant" in found.proof
    assert len(task.goal) == 4  # the glass and the tray are not part of the conflict


def test_explain_prints_the_conflict_its_proof_and_minimality(
        kitchen_goals: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["explain", str(DOMAIN), str(kitchen_goals / "0+1.pddl"), "-q"])
    assert code == 10
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "unsolvable: (hot cola) and (cold cola) cannot both hold"
    assert lines[1] == ("proof: goal literals (hot cola) and (cold cola) are mutually exclusive "
                        "under the verified invariant 'at most one of {cold(?x), hot(?x), warm(?x)}'")
    assert lines[2].startswith("minimal: without any one of them a plan exists (without (hot cola): ")
    assert len(lines) == 3


def test_explain_on_a_solvable_goal_says_there_is_nothing_to_explain(
        kitchen_goals: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["explain", str(DOMAIN), str(kitchen_goals / "4.pddl"), "-q"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("solvable: a plan of ") and out.endswith("nothing to explain\n")


def test_explain_json(kitchen_goals: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["explain", str(DOMAIN), str(kitchen_goals / "0+1.pddl"), "--json", "-q"]) == 10
    record = json.loads(capsys.readouterr().out)
    assert record["status"] == "unsolvable" and record["minimal"] is True
    assert record["conflict"] == ["(hot cola)", "(cold cola)"]
    assert set(record["witnesses"]) == {"(hot cola)", "(cold cola)"}


def test_the_json_of_an_unsolvable_plan_run_holds_the_explanation(
        kitchen_goals: Path, capsys: pytest.CaptureFixture[str]) -> None:
    problem = str(kitchen_goals / "0+1.pddl")
    assert main(["plan", str(DOMAIN), problem, "--json", "-q"]) == 10
    record = json.loads(capsys.readouterr().out)
    assert record["status"] == "unsolvable"
    assert record["explanation"]["conflict"] == ["(hot cola)", "(cold cola)"]
    assert main(["plan", str(DOMAIN), problem, "--json", "-q", "--no-explain"]) == 10
    assert "explanation" not in json.loads(capsys.readouterr().out)


def test_without_time_for_the_witnesses_the_conflict_is_not_claimed_minimal(
        kitchen_goals: Path) -> None:
    found = explain(load_task(DOMAIN, kitchen_goals / "0+1.pddl"), timeout=1e-9)
    assert found.status is Status.UNSOLVABLE and not found.minimal
    assert [str(lit) for lit in found.unsettled] == ["(hot cola)", "(cold cola)"]
    assert found.minimality() == ("not proven minimal: leaving out (hot cola), (cold cola) "
                                  "was not settled in time")


def test_a_goal_without_a_proof_in_time_is_not_explained() -> None:
    seed = next(s for s in range(30) if not solvable_by_search(tour(s)))
    found = explain(tour(seed), timeout=1e-9)
    from vbp_asp.task.proofs import analyse_goal
    if analyse_goal(tour(seed)) is None:
        assert found.status is Status.TIMEOUT and not found.conflict


GRILL_TOASTS = ROOT / "domains" / "kitchen" / "variants" / "grill_toasts"


def explained_soft_toast(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> list[str]:
    """``vbp-asp explain`` on grill_toasts' soft_toast (exported first): its lines."""
    assert main(["catalog", str(GRILL_TOASTS / "catalog.yaml"), "--export", str(tmp_path),
                 "-q", "--only", "soft_toast"]) == 0
    capsys.readouterr()
    args = ["explain", str(GRILL_TOASTS / "domain.pddl"), str(tmp_path / "soft_toast.pddl"), "-q"]
    assert main(args) == 10
    return capsys.readouterr().out.splitlines()


def test_a_kept_goal_atom_explains_soft_toast_at_once(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """grill_toasts' soft_toast: the goal analysis proves it (the toaster deletes
    the soft the goal keeps, and then nothing browns the bread)."""
    lines = explained_soft_toast(tmp_path, capsys)
    assert lines[0] == "unsolvable: (brown white_bread) and (soft white_bread) cannot both hold"
    assert lines[1].startswith("proof: goal atom (brown white_bread) is unreachable once the "
                               "actions that delete (soft white_bread) are dropped")
    assert lines[2] == ("minimal: without any one of them a plan exists (without (brown "
                        "white_bread): 0 steps; without (soft white_bread): 4 steps)")


def test_a_view_that_has_no_plan_proves_the_goal_unsolvable(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch) -> None:
    """soft_toast again, with the kept-goal proof off (the goal analysis's and the
    one on the grounding): the task's horizons run for long, but view 1 (a
    relaxation, derived) has three states and no plan; then the conflict shrinks
    to the two literals no plan reaches together."""
    from vbp_asp.solver import prepare
    from vbp_asp.task import proofs
    monkeypatch.setattr(proofs, "_kept_goals", lambda task, actions: None)
    monkeypatch.setattr(prepare, "refutes_ground", lambda ground: None)
    lines = explained_soft_toast(tmp_path, capsys)
    assert lines[0] == ("unsolvable: (hot white_bread) and (brown white_bread) and "
                        "(soft white_bread) cannot all hold")
    assert lines[1].startswith("proof: view 1 (") and "a relaxation of the task, has no plan" in lines[1]
    assert lines[2] == "unsolvable: (brown white_bread) and (soft white_bread) cannot both hold"
    assert lines[-1].startswith("minimal: ")
    task = load_task(GRILL_TOASTS / "domain.pddl", tmp_path / "soft_toast.pddl")
    assert not solvable_by_search(with_goal(task, tuple(
        lit for lit in task.goal if lit.atom.predicate in ("brown", "soft"))))


def test_the_catalogs_json_explains_its_unsolvable_goals(capsys: pytest.CaptureFixture[str]) -> None:
    catalog = str(ROOT / "domains" / "kitchen" / "catalog.yaml")
    assert main(["catalog", catalog, "--only", "4,0+1", "--json", "-q"]) == 0
    runs = {run["id"]: run for run in json.loads(capsys.readouterr().out)}
    assert runs["0+1"]["explanation"]["conflict"] == ["(hot cola)", "(cold cola)"]
    assert "explanation" not in runs["4"]
    assert main(["catalog", catalog, "--only", "0+1", "--json", "-q", "--no-explain"]) == 0
    assert "explanation" not in json.loads(capsys.readouterr().out)[0]
