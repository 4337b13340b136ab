"""Tests of MODIFY: the paper's Table III walk-through and the subtle cases."""

from __future__ import annotations

import pytest

from vbp_asp.pddl.loader import parse_task
from vbp_asp.task.model import GroundAction, Task
from vbp_asp.vbp.filter import filter_task
from vbp_asp.vbp.modify import (
    ActionOffer,
    count_pinned,
    initial_offer,
    modify,
    pins_for_view,
    restrict_task,
)
from vbp_asp.vbp.views import ViewSpec
from vbp_asp.vbp.viewsfile import parse_views

# The three actions of the paper's Table III, plus a fridge (view-1 plans need
# it), a device-only action (removed whole until view 3) and a zero-parameter one.
DOMAIN = """
(define (domain kitchen-mini)
  (:requirements :strips :typing :negative-preconditions)
  (:types device - container container hand - thing)
  (:constants robot_hand - hand)
  (:predicates (present ?x - thing) (hot ?x - thing) (cold ?x - thing) (warm ?x - thing)
               (wet ?x - thing) (mint ?x - thing) (no_aroma ?x - thing)
               (liquid ?x - thing) (solid ?x - thing) (inside ?x - thing ?y - thing)
               (open ?d - container) (closed ?d - container) (on ?d - device))
  (:action use_microwave
    :parameters (?m - device ?o - thing ?c - container)
    :precondition (and (present ?m) (wet ?o) (inside ?c ?m) (inside ?o ?c)
                       (closed ?m) (on ?m))
    :effect (and (hot ?o) (not (cold ?o)) (not (warm ?o))))
  (:action mint_transfer
    :parameters (?o1 - thing ?o2 - thing ?c - container)
    :precondition (and (mint ?o1) (hot ?o2) (liquid ?o2) (inside ?o1 ?c) (inside ?o2 ?c))
    :effect (and (mint ?o2) (not (no_aroma ?o2))))
  (:action put_in
    :parameters (?o - thing ?c - container ?h - hand)
    :precondition (and (solid ?o) (inside ?o ?h) (open ?c))
    :effect (and (inside ?o ?c) (not (inside ?o ?h))))
  (:action use_fridge
    :parameters (?f - device ?o - thing ?c - container)
    :precondition (and (present ?f) (liquid ?o) (inside ?c ?f) (inside ?o ?c) (closed ?f))
    :effect (and (cold ?o) (not (hot ?o)) (not (warm ?o))))
  (:action open_door
    :parameters (?d - device)
    :precondition (closed ?d)
    :effect (and (open ?d) (not (closed ?d))))
  (:action dry_hand
    :parameters ()
    :precondition (wet robot_hand)
    :effect (not (wet robot_hand)))
)
"""

PROBLEM = """
(define (problem mint-iced-tea) (:domain kitchen-mini)
  (:objects microwave fridge - device water_pitcher glass tray - container
            water mint_tea_bag - thing)
  (:init (present microwave) (present fridge) (present water) (present mint_tea_bag)
         (wet water) (liquid water) (cold water) (no_aroma water) (mint mint_tea_bag)
         (solid mint_tea_bag) (solid water_pitcher) (solid glass)
         (inside water water_pitcher) (inside mint_tea_bag robot_hand)
         (closed microwave) (closed fridge))
  (:goal (and (mint water) (cold water) (inside water glass) (inside glass tray))))
"""

VIEWS = """
groups:
  required: [present]
  elementary: [hot, cold, warm, wet, mint, no_aroma, liquid, solid]
  spatial: [inside]
  device: [open, closed, on]
views:
  - [required, elementary]
  - [required, elementary, spatial]
  - [required, elementary, spatial, device]
"""


def pin(**binding: str) -> frozenset[tuple[str, str]]:
    """A partial grounding written as keyword arguments: pin(m="microwave")."""
    return frozenset((f"?{p}", o) for p, o in binding.items())


def step(text: str) -> GroundAction:
    name, *args = text.strip("()").split()
    return GroundAction(name, tuple(args))


def plan(*steps: str) -> list[GroundAction]:
    return [step(s) for s in steps]


@pytest.fixture(scope="module")
def task() -> Task:
    return parse_task(DOMAIN, PROBLEM, domain_path="d.pddl", problem_path="p.pddl")


@pytest.fixture(scope="module")
def views(task: Task) -> ViewSpec:
    return parse_views(VIEWS, task)


def view_filter(task: Task, offer: ActionOffer, views: ViewSpec, n: int):
    return filter_task(restrict_task(task, offer), views.views[n - 1].predicates)


PLAN_1 = ("(use_microwave microwave water)", "(mint_transfer mint_tea_bag water)",
          "(use_fridge fridge water)")
PLAN_2 = ("(put_in mint_tea_bag water_pitcher robot_hand)",
          "(use_microwave microwave water water_pitcher)",
          "(mint_transfer mint_tea_bag water water_pitcher)",
          "(put_in water_pitcher microwave robot_hand)",
          "(put_in water_pitcher fridge robot_hand)",
          "(use_fridge fridge water water_pitcher)",
          "(put_in water_pitcher fridge robot_hand)",
          "(put_in glass tray robot_hand)")


def test_table_iii_view_1_filter(task: Task, views: ViewSpec) -> None:
    offer = initial_offer(task)
    assert offer.offered == frozenset(a.name for a in task.actions)
    f1 = view_filter(task, offer, views, 1)
    assert f1.kept_parameters["use_microwave"] == ("?m", "?o")
    assert f1.kept_parameters["mint_transfer"] == ("?o1", "?o2")
    assert f1.removed_actions == ("put_in", "open_door")
    assert pins_for_view(offer, f1) == {}


def test_table_iii_modify_after_view_1(task: Task, views: ViewSpec) -> None:
    offer0 = initial_offer(task)
    f1 = view_filter(task, offer0, views, 1)
    offer1 = modify(task, offer0, f1, plan(*PLAN_1))
    assert offer1.pins == {
        "use_microwave": frozenset({pin(m="microwave", o="water")}),
        "mint_transfer": frozenset({pin(o1="mint_tea_bag", o2="water")}),
        "use_fridge": frozenset({pin(f="fridge", o="water")}),
    }
    # used schemas plus those FILTER removed whole; dry_hand was given and not used
    assert offer1.offered == {"use_microwave", "mint_transfer", "use_fridge",
                              "put_in", "open_door"}
    assert offer1.considered == {"use_microwave", "mint_transfer", "use_fridge", "dry_hand"}
    assert offer1.pinned_count == 3


def test_table_iii_view_2_c_returns_and_put_in_returns_unrestricted(
        task: Task, views: ViewSpec) -> None:
    offer0 = initial_offer(task)
    offer1 = modify(task, offer0, view_filter(task, offer0, views, 1), plan(*PLAN_1))
    f2 = view_filter(task, offer1, views, 2)
    assert [a.name for a in f2.task.actions] == ["use_microwave", "mint_transfer",
                                                 "put_in", "use_fridge"]
    assert f2.removed_actions == ("open_door",)
    assert f2.kept_parameters["use_microwave"] == ("?m", "?o", "?c")
    assert f2.kept_parameters["mint_transfer"] == ("?o1", "?o2", "?c")
    assert f2.kept_parameters["put_in"] == ("?o", "?c", "?h")
    pins = pins_for_view(offer1, f2)
    assert pins == offer1.pins          # ?c unbound; put_in absent = unrestricted
    assert "put_in" not in pins


def test_table_iii_after_view_2_and_view_3(task: Task, views: ViewSpec) -> None:
    offer0 = initial_offer(task)
    offer1 = modify(task, offer0, view_filter(task, offer0, views, 1), plan(*PLAN_1))
    f2 = view_filter(task, offer1, views, 2)
    offer2 = modify(task, offer1, f2, plan(*PLAN_2))
    assert offer2.pins["use_microwave"] == {pin(m="microwave", o="water", c="water_pitcher")}
    assert offer2.pins["mint_transfer"] == {pin(o1="mint_tea_bag", o2="water",
                                                c="water_pitcher")}
    assert offer2.pins["put_in"] == {       # five steps, four partial groundings
        pin(o="mint_tea_bag", c="water_pitcher", h="robot_hand"),
        pin(o="glass", c="tray", h="robot_hand"),
        pin(o="water_pitcher", c="microwave", h="robot_hand"),
        pin(o="water_pitcher", c="fridge", h="robot_hand"),
    }
    # removed whole in views 1 and 2: returns in view 3, unrestricted
    assert "open_door" in offer2.offered and "open_door" not in offer2.pins
    f3 = view_filter(task, offer2, views, 3)
    assert f3.removed_actions == ()
    assert f3.task.action("open_door").parameter_names == ("?d",)
    pins3 = pins_for_view(offer2, f3)
    assert pins3 == offer2.pins
    assert count_pinned(pins3) == 7


def test_offered_and_unused_schemas_die_out(task: Task, views: ViewSpec) -> None:
    offer0 = initial_offer(task)
    offer1 = modify(task, offer0, view_filter(task, offer0, views, 1),
                    plan("(use_microwave microwave water)"))
    assert offer1.offered == {"use_microwave", "put_in", "open_door"}
    restricted = restrict_task(task, offer1)
    assert [a.name for a in restricted.actions] == ["use_microwave", "put_in", "open_door"]
    assert restricted.action("use_microwave") == task.action("use_microwave")
    assert len(task.actions) == 6


def test_a_schema_used_with_several_bindings_gets_their_union(task: Task,
                                                             views: ViewSpec) -> None:
    offer0 = initial_offer(task)
    offer1 = modify(task, offer0, view_filter(task, offer0, views, 1),
                    plan("(use_microwave microwave water)", "(use_microwave fridge water)",
                         "(use_microwave microwave water)",
                         "(use_microwave microwave mint_tea_bag)"))
    assert offer1.pins == {"use_microwave": frozenset({
        pin(m="microwave", o="water"), pin(m="fridge", o="water"),
        pin(m="microwave", o="mint_tea_bag")})}
    assert offer1.pinned_count == 3


def test_a_used_schema_that_binds_nothing_stays_unrestricted(task: Task,
                                                            views: ViewSpec) -> None:
    offer0 = initial_offer(task)
    f1 = view_filter(task, offer0, views, 1)
    assert f1.kept_parameters["dry_hand"] == ()
    offer1 = modify(task, offer0, f1, plan("(dry_hand)"))
    assert "dry_hand" in offer1.offered
    assert "dry_hand" not in offer1.pins


def test_pin_to_an_object_of_a_subtype(task: Task, views: ViewSpec) -> None:
    # ?c is a container; the microwave is a device, a subtype of container
    offer = ActionOffer(offered=frozenset({"put_in"}), considered=frozenset({"put_in"}))
    f = view_filter(task, offer, views, 2)
    after = modify(task, offer, f, plan("(put_in water_pitcher microwave robot_hand)"))
    assert after.pins == {"put_in": frozenset({
        pin(o="water_pitcher", c="microwave", h="robot_hand")})}


def test_projection_drops_pins_on_parameters_filter_removes(task: Task,
                                                           views: ViewSpec) -> None:
    # Cannot happen with growing views; a pin whose parameters are all removed
    # leaves the schema unrestricted in that view, partly removed ones merge.
    offer = ActionOffer(
        offered=frozenset({"use_microwave", "mint_transfer", "put_in"}),
        pins={
            "use_microwave": frozenset({pin(c="water_pitcher"), pin(c="glass")}),
            "mint_transfer": frozenset({pin(o1="mint_tea_bag", c="water_pitcher"),
                                        pin(o1="mint_tea_bag", c="glass")}),
            "put_in": frozenset({pin(o="glass", c="tray", h="robot_hand")}),
        },
    )
    f1 = filter_task(restrict_task(task, offer), views.views[0].predicates)
    assert pins_for_view(offer, f1) == {
        "mint_transfer": frozenset({pin(o1="mint_tea_bag")}),
    }


def test_an_empty_pin_set_or_an_unoffered_schema_is_not_offered(task: Task,
                                                              views: ViewSpec) -> None:
    offer = ActionOffer(offered=frozenset({"use_microwave"}))
    full = filter_task(task, views.views[0].predicates)     # not restricted first
    pins = pins_for_view(offer, full)
    assert pins == {"mint_transfer": frozenset(), "use_fridge": frozenset(),
                    "dry_hand": frozenset()}
    assert count_pinned(pins) == 0


def test_a_schema_removed_whole_in_view_1_and_2_returns_in_view_3(task: Task,
                                                                 views: ViewSpec) -> None:
    offer = initial_offer(task)
    for n, steps in ((1, PLAN_1), (2, PLAN_2)):
        f = view_filter(task, offer, views, n)
        assert "open_door" in f.removed_actions
        offer = modify(task, offer, f, plan(*steps))
    assert "open_door" in offer.offered
    assert "open_door" not in offer.considered
    f3 = view_filter(task, offer, views, 3)
    assert "open_door" in [a.name for a in f3.task.actions]
    assert "open_door" not in pins_for_view(offer, f3)


@pytest.mark.parametrize("steps, message", [
    (("(put_in glass tray robot_hand)",),
     "step (put_in glass tray robot_hand) uses a schema this view was not given"),
    (("(use_microwave microwave)",),
     "step (use_microwave microwave): the filtered schema 'use_microwave' takes "
     "3 arguments, not 1"),
    (("(use_microwave fridge water glass)",),
     "step (use_microwave fridge water glass) matches none of the partial groundings "
     "MODIFY allowed for 'use_microwave': [?m=microwave ?o=water]"),
])
def test_modify_rejects_steps_that_do_not_fit_the_view(task: Task, views: ViewSpec,
                                                       steps, message) -> None:
    offer0 = initial_offer(task)
    offer1 = modify(task, offer0, view_filter(task, offer0, views, 1),
                    plan("(use_microwave microwave water)"))
    offer1 = ActionOffer(offered=offer1.offered - {"put_in"}, pins=offer1.pins,
                         considered=offer1.considered)
    f2 = view_filter(task, offer1, views, 2)
    with pytest.raises(ValueError) as info:
        modify(task, offer1, f2, plan(*steps))
    assert str(info.value) == message


def test_matching_step_in_a_pinned_view_is_accepted(task: Task, views: ViewSpec) -> None:
    offer0 = initial_offer(task)
    offer1 = modify(task, offer0, view_filter(task, offer0, views, 1),
                    plan("(use_microwave microwave water)"))
    f2 = view_filter(task, offer1, views, 2)
    offer2 = modify(task, offer1, f2, plan("(use_microwave microwave water glass)"))
    assert offer2.pins == {"use_microwave": frozenset({
        pin(m="microwave", o="water", c="glass")})}
    assert offer2.offered == {"use_microwave", "open_door"}
