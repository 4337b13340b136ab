"""LM-cut on small relaxed tasks: exact values, cuts, unreachability, layers."""

from __future__ import annotations

from vbp_asp.search.lmcut import RelaxedAction, lmcut, relaxed_levels


def test_a_chain_needs_every_action() -> None:
    # facts 0 -> 1 -> 2 (goal), one action per link, costs 2 and 3
    actions = [RelaxedAction((0,), (1,), 2), RelaxedAction((1,), (2,), 3)]
    result = lmcut(3, [0], [2], actions)
    assert result.value == 5
    assert sorted(result.cuts) == [(0,), (1,)]


def test_alternatives_form_one_cut_of_the_cheapest_cost() -> None:
    actions = [RelaxedAction((0,), (1,), 4), RelaxedAction((0,), (1,), 1)]
    result = lmcut(2, [0], [1], actions)
    assert result.value == 1 and result.cuts == ((0, 1),)


def test_two_goals_need_two_actions_and_unit_cuts_are_disjoint() -> None:
    actions = [RelaxedAction((), (1,), 1), RelaxedAction((), (2,), 1), RelaxedAction((1,), (2,), 1)]
    result = lmcut(3, [0], [1, 2], actions)
    assert result.value == 2
    seen = [a for cut in result.cuts for a in cut]
    assert len(seen) == len(set(seen))


def test_an_unreachable_goal_has_no_bound() -> None:
    assert lmcut(2, [0], [1], [RelaxedAction((1,), (0,), 1)]).value is None


def test_zero_cost_actions_and_a_satisfied_goal() -> None:
    assert lmcut(2, [0], [1], [RelaxedAction((0,), (1,), 0)]).value == 0
    assert lmcut(1, [0], [0], []).value == 0


def test_relaxed_levels_are_first_layers() -> None:
    actions = [RelaxedAction((0,), (1,), 7), RelaxedAction((1,), (2,), 7),
               RelaxedAction((3,), (0,), 7)]
    assert relaxed_levels(4, [0], actions) == [0, 1, float("inf")]
