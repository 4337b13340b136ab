"""Views derived from the domain (``--views auto``, :mod:`vbp_asp.vbp.derive`).

Checked: the kitchen's derived views against the hand-written ones and with a
catalog run; on random STRIPS domains the file's properties (every predicate in
one group, views strictly growing, the last view the full task, the round trip
through ``load_views``, determinism) and ordered monotonicity, by a checker
written here from the definition; planning with derived views agrees with
planning without views; domains without a hierarchy say so and get one view.
"""

from __future__ import annotations

import dataclasses
import random
from pathlib import Path

import pytest

import vbp_asp
from tests.task_builder import BENCHMARKS, make_task, schema
from vbp_asp.pddl.loader import load_domain, load_task, replace_goal
from vbp_asp.task.model import Task
from vbp_asp.task.validate import validate_plan
from vbp_asp.vbp.catalog import load_catalog, run_catalog
from vbp_asp.vbp.derive import (
    IRRELEVANT_GROUP,
    derive_hierarchy,
    derive_views,
    hierarchy_yaml,
    resolve_views,
)
from vbp_asp.vbp.options import PlanOptions
from vbp_asp.vbp.views import ViewSpec
from vbp_asp.vbp.viewsfile import load_views, parse_views

ROOT = Path(__file__).resolve().parents[1]
KITCHEN = ROOT / "domains" / "kitchen"


def monotonicity_violations(task: Task, spec: ViewSpec) -> list[str]:
    """Where ``spec`` breaks ordered monotonicity, from the definition: a schema that
    changes a relevant fluent changes relevant fluents of one view only, reads no
    fluent that enters in an earlier view than that, and reads no irrelevant one."""
    first = {p: v.index for v in reversed(spec.views) for p in v.predicates}
    irrelevant = set(dict(spec.groups).get(IRRELEVANT_GROUP, ()))
    fluents = task.fluent_predicates
    problems = []
    for action in task.actions:
        changes = {a.predicate for a in (*action.add_effects, *action.del_effects)} - irrelevant
        reads = {lit.atom.predicate for lit in action.preconditions} & fluents
        if not changes:
            continue
        levels = {first[p] for p in changes}
        if len(levels) > 1:
            problems.append(f"{action.name} changes fluents of views {sorted(levels)}")
        for p in sorted(reads):
            if p in irrelevant:
                problems.append(f"{action.name} reads irrelevant {p}")
            elif first[p] < max(levels):
                problems.append(f"{action.name} reads {p} (view {first[p]}) but changes "
                                f"view {max(levels)}")
    return problems


def check_file_properties(task: Task, spec: ViewSpec) -> None:
    owners = [p for _, members in spec.groups for p in members]
    assert sorted(owners) == sorted(task.predicates)  # every predicate in exactly one group
    for before, after in zip(spec.views, spec.views[1:]):
        assert set(before.groups) < set(after.groups)
    assert spec.views[-1].predicates == frozenset(task.predicates)


def random_task(seed: int) -> Task:
    """A random STRIPS domain over unary predicates of two objects, built on hidden
    layers: a schema that changes a predicate of layer k mostly reads predicates of
    deeper layers, and now and then one of any layer (which may merge layers)."""
    rng = random.Random(seed)
    layers = [[f"p{k}{i}" for i in range(rng.randint(1, 3))] for k in range(rng.randint(1, 4))]
    preds = [p for layer in layers for p in layer]
    actions = []
    for k, layer in enumerate(layers):
        deeper = [p for later in layers[k + 1:] for p in later]
        for n, target in enumerate(layer * rng.randint(1, 2)):
            reads = rng.sample(deeper, min(len(deeper), rng.randint(0, 2)))
            if rng.random() < 0.2:
                reads.append(rng.choice(preds))
            side = [p for p in layer if p != target and rng.random() < 0.3]
            pre = [(f"({p} ?x)" if rng.random() < 0.7 else f"(not ({p} ?x))")
                   for p in dict.fromkeys(reads) if p != target]
            add, delete = [f"({target} ?x)"], [f"({p} ?x)" for p in side]
            if rng.random() < 0.3:
                add, delete = delete or add, add if delete else []
            actions.append(schema(f"a_{target}_{n}", "?x - thing", pre=pre, add=add,
                                  delete=delete))
    init = [f"({p} {o})" for p in preds for o in "ab" if rng.random() < 0.3]
    goal = [f"({p} {rng.choice('ab')})" for p in rng.sample(preds, min(len(preds), rng.randint(1, 2)))]
    task = make_task(actions, "a b - thing", init, goal, types={"thing": ("object",)})
    for p in preds:  # a predicate no literal names is still declared
        if p not in task.predicates:
            task = dataclasses.replace(task, predicates={
                **task.predicates, p: dataclasses.replace(next(iter(task.predicates.values())),
                                                          name=p)})
    return task


@pytest.mark.parametrize("seed", range(60))
def test_random_domains_get_monotonic_well_formed_views(seed: int) -> None:
    task = random_task(seed)
    for goal_directed in (True, False):
        hierarchy = derive_hierarchy(task, goal_directed)
        spec = hierarchy.spec(task)
        check_file_properties(task, spec)
        assert monotonicity_violations(task, spec) == []
        text = hierarchy_yaml(hierarchy, "random")
        assert parse_views(text, task) == spec  # the printed file reads back as derived
        shuffled = dataclasses.replace(task, actions=task.actions[::-1], predicates=dict(
            reversed(list(task.predicates.items()))))
        assert hierarchy_yaml(derive_hierarchy(shuffled, goal_directed), "random") == text
        if len(spec.views) == 1:
            assert hierarchy.note.startswith("no useful hierarchy")
    goal = {lit.atom.predicate for lit in task.goal} & task.fluent_predicates
    if goal:
        assert goal & derive_views(task).views[0].predicates


def test_the_checker_catches_a_hierarchy_turned_upside_down() -> None:
    task = load_task(KITCHEN / "domain.pddl", KITCHEN / "scene.pddl")
    hierarchy = derive_hierarchy(task, goal_directed=False)
    levels = hierarchy._replace(levels=hierarchy.levels[::-1])
    assert monotonicity_violations(task, hierarchy.spec(task)) == []
    assert monotonicity_violations(task, levels.spec(task))


LAMP = [
    schema("switch_on", "?l - lamp", pre=["(off ?l)"], add=["(on ?l)"], delete=["(off ?l)"]),
    schema("heat", "?l - lamp", pre=["(on ?l)"], add=["(hot ?l)"], delete=["(cold ?l)"]),
    schema("cool", "?l - lamp", pre=["(not (on ?l))"], add=["(cold ?l)"], delete=["(hot ?l)"]),
]


def test_lamp_the_goal_first_then_what_its_actions_need() -> None:
    task = make_task(LAMP, "a - lamp", ["(off a)", "(cold a)"], ["(hot a)"],
                     types={"lamp": ("object",)})
    hierarchy = derive_hierarchy(task)
    assert [level.predicates for level in hierarchy.levels] == [("hot",), ("off", "on")]
    assert hierarchy.irrelevant == ("cold",)  # nothing that serves (hot a) reads it
    assert [str(w) for w in hierarchy.levels[1].witnesses] == ["cool changes hot and reads on"]
    spec = hierarchy.spec(task)
    assert [sorted(v.predicates) for v in spec.views] == [["hot"], ["cold", "hot", "off", "on"]]
    result = vbp_asp.plan(task, spec, modes="O")
    assert (result.status.value, result.cost) == ("solved-optimally", 2)


def test_kitchen_derived_views_next_to_the_hand_written_ones() -> None:
    """Goal 4 (toast on a plate on the tray): the hand-written views are elementary
    attributes | + spatial | + device states. Derived: the goal's attributes and
    what serves them (hot, hard, brown, warm, wet) | + the relations and switches the
    devices need (close, distant, whole, inside, on, off) | + the doors (open,
    closed) and the 15 attributes no step towards the goal reads."""
    catalog = load_catalog(KITCHEN / "catalog.yaml")
    task = catalog.task_for(catalog.entries[0])
    hierarchy = derive_hierarchy(task)
    assert [level.predicates for level in hierarchy.levels] == [
        ("brown", "hard", "hot", "warm", "wet"),
        ("close", "distant", "inside", "off", "on", "whole"),
        ("closed", "open")]
    assert len(hierarchy.irrelevant) == 15 and "cold" in hierarchy.irrelevant
    assert set(hierarchy.static) >= {"present", "absent"}  # the hand-written 'required'
    hand = catalog.views
    assert hand is not None and len(hand.views) == len(hierarchy.spec(task).views) == 3
    # Monotonic both; the hand-written ones keep spatial relations before switches.
    assert monotonicity_violations(task, hierarchy.spec(task)) == []
    assert monotonicity_violations(task, hand) == []


def test_kitchen_catalog_with_views_auto(tmp_path: Path) -> None:
    text = (KITCHEN / "catalog.yaml").read_text()
    text = text.replace("views: ../../views/kitchen.yaml", "views: auto")
    text = text.replace("domain: domain.pddl", f"domain: {KITCHEN / 'domain.pddl'}")
    text = text.replace("scene: scene.pddl", f"scene: {KITCHEN / 'scene.pddl'}")
    path = tmp_path / "catalog.yaml"
    path.write_text(text)
    catalog = load_catalog(path)
    assert catalog.auto_views and catalog.views is None
    runs = run_catalog(catalog, PlanOptions(modes="S", timeout=60),
                       only=("4", "2", "3", "1+5", "0+1"))
    assert [r.as_expected for r in runs] == [True] * 5
    for run in runs:
        task = catalog.task_for(run.entry)
        assert len(run.result.views) >= len(catalog.views_for(run.entry).views) or \
            run.result.status.value == "unsolvable"
        if run.result.status.has_plan:
            assert validate_plan(task, run.result.plan).valid
    with pytest.raises(vbp_asp.errors.OptionError, match="goal .*: modes 'OS'.*one letter"):
        catalog.check_modes("OS")


@pytest.mark.parametrize("seed", range(40))
def test_planning_with_derived_views_agrees_with_one_view(seed: int) -> None:
    task = random_task(seed)
    single = vbp_asp.plan(task, None, modes="O", timeout=30)
    derived = vbp_asp.plan(task, derive_views(task), modes="S", timeout=30)
    assert derived.status.has_plan == single.status.has_plan
    if derived.status.has_plan:
        assert validate_plan(task, derived.plan).valid
        assert derived.cost >= single.cost
    else:
        assert derived.status.value == single.status.value == "unsolvable"


@pytest.mark.skipif(not Path(BENCHMARKS).is_dir(), reason="shared benchmarks absent")
@pytest.mark.parametrize("domain, views", [("blocksworld", 1), ("logistics", 1),
                                           ("visitall", 1), ("elevators", 2),
                                           ("miconic", 2), ("childsnack", 2)])
def test_ipc_domains_one_view_where_there_is_no_hierarchy(domain: str, views: int) -> None:
    bench = Path(BENCHMARKS) / domain
    task = load_task(bench / "domain.pddl", bench / "instance-1.pddl")
    hierarchy = derive_hierarchy(task)
    assert hierarchy.view_count == views
    assert bool(hierarchy.note) == (views == 1)
    if views == 1:
        assert "constrain each other" in hierarchy.note and "one view" in hierarchy.note
    spec = hierarchy.spec(task)
    check_file_properties(task, spec)
    assert monotonicity_violations(task, spec) == []


def test_the_file_round_trips_through_load_views(tmp_path: Path) -> None:
    domain = load_domain(KITCHEN / "domain.pddl")
    assert domain.goal == () and not domain.init
    task = load_task(KITCHEN / "domain.pddl", KITCHEN / "scene.pddl")
    for hierarchy in (derive_hierarchy(domain, goal_directed=False), derive_hierarchy(task)):
        path = tmp_path / "views.yaml"
        path.write_text(hierarchy_yaml(hierarchy, "the kitchen"))
        assert load_views(path, task) == hierarchy.spec(task)
    assert "quoted" not in path.read_text() and '"on"' in path.read_text()


def test_resolve_views_names_one_view_auto_or_a_file(tmp_path: Path) -> None:
    task = load_task(KITCHEN / "domain.pddl", KITCHEN / "scene.pddl")
    spec, hierarchy = resolve_views(None, task)
    assert len(spec.views) == 1 and hierarchy is None
    spec, hierarchy = resolve_views("auto", replace_goal(task, task.goal))
    assert hierarchy is not None and spec == derive_views(task)
    spec, hierarchy = resolve_views(str(ROOT / "views" / "kitchen.yaml"), task)
    assert [v.groups[-1] for v in spec.views] == ["elementary", "spatial", "device"]
