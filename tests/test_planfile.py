"""Tests of the IPC plan format: writing, reading, and positioned syntax errors."""

from __future__ import annotations

import pytest

from vbp_asp.errors import PddlSyntaxError
from vbp_asp.pddl.planfile import format_plan, parse_plan
from vbp_asp.task.model import GroundAction

PLAN = (
    GroundAction("put_in", ("mint_tea_bag", "water_pitcher", "robot_hand")),
    GroundAction("close", ("fridge",)),
)


def test_format_unit_cost() -> None:
    assert format_plan(PLAN, 2, unit_cost=True) == (
        "(put_in mint_tea_bag water_pitcher robot_hand)\n(close fridge)\n; cost = 2 (unit cost)\n"
    )


def test_format_general_cost_and_empty_plan() -> None:
    assert format_plan(PLAN, 37, unit_cost=False).endswith("; cost = 37 (general cost)\n")
    assert format_plan((), 0, unit_cost=True) == "; cost = 0 (unit cost)\n"


def test_round_trip() -> None:
    assert parse_plan(format_plan(PLAN, 2, unit_cost=True), "p.plan") == PLAN


def test_fast_downward_sas_plan_with_comments_case_and_blank_lines() -> None:
    text = (
        "; produced by a planner\n"
        "\n"
        "(PUT_IN Mint_Tea_Bag water_pitcher robot_hand)   ; first step\n"
        "   ( close   fridge )\n"
        "(wait)\n"
        "; cost = 3 (unit cost)\n"
    )
    assert parse_plan(text, "sas_plan") == (*PLAN, GroundAction("wait"))


def test_step_numbers_and_hyphenated_names() -> None:
    text = "0: (move-up f0 f1)\n1.000: (board p-1 f1)\n"
    assert parse_plan(text, "p") == (
        GroundAction("move-up", ("f0", "f1")),
        GroundAction("board", ("p-1", "f1")),
    )


def test_empty_text_is_the_empty_plan() -> None:
    assert parse_plan("", "p") == ()
    assert parse_plan("; cost = 0 (unit cost)\n", "p") == ()


@pytest.mark.parametrize(
    ("text", "rendered"),
    [
        ("(close fridge)\nclose fridge\n",
         "p.plan:2:1: error: expected '(' to start a plan step, got 'close'"),
        ("(close fridge\n", "p.plan:1:14: error: missing ')' at the end of the plan step"),
        ("(close fridge) (open fridge)\n",
         "p.plan:1:16: error: unexpected '(open' after the plan step (one step per line)"),
        ("  ()\n", "p.plan:1:4: error: empty plan step '()'"),
        ("(close (fridge))\n", "p.plan:1:8: error: expected a name or ')', got '(fridge))'"),
        ("(close fr!dge)\n", "p.plan:1:10: error: unexpected character '!' in a name"),
    ],
)
def test_malformed_lines_are_positioned(text: str, rendered: str) -> None:
    with pytest.raises(PddlSyntaxError) as info:
        parse_plan(text, "p.plan")
    assert info.value.render() == rendered
