"""Tests of the views file loader: good files and one golden message per error kind."""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

from vbp_asp.errors import InputFileError, ViewsError
from vbp_asp.pddl.loader import parse_task
from vbp_asp.task.model import Task
from vbp_asp.vbp.views import View, single_view
from vbp_asp.vbp.viewsfile import load_views, parse_views

PREDICATES = ("present", "hot", "cold", "inside", "open", "on")

DOMAIN = """
(define (domain d)
  (:predicates (present ?x) (hot ?x) (COLD ?x) (inside ?x ?y) (open ?x) (on ?x)))
"""
PROBLEM = "(define (problem p) (:domain d) (:objects a) (:init) (:goal (and)))"


def make_task(predicates: tuple[str, ...] = PREDICATES) -> Task:
    """A task declaring ``predicates`` (one argument each): all the loader looks at."""
    domain = DOMAIN if predicates == PREDICATES else (
        "(define (domain d) (:predicates " + " ".join(f"({p} ?x)" for p in predicates) + "))")
    return parse_task(domain, PROBLEM)


GOOD = """\
groups:
  required: [present]
  elementary: [hot, cold]
  spatial: [inside]
  device: [open, on]
views:
  - [required, elementary]
  - [required, elementary, spatial]
  - [required, elementary, spatial, device]
"""


def message(text: str, path: str = "v.yaml") -> str:
    with pytest.raises(ViewsError) as info:
        parse_views(textwrap.dedent(text), make_task(), path=path)
    return info.value.render()


def test_good_file_gives_groups_and_growing_views() -> None:
    spec = parse_views(GOOD, make_task())
    assert spec.groups == (("required", ("present",)), ("elementary", ("hot", "cold")),
                           ("spatial", ("inside",)), ("device", ("open", "on")))
    assert spec.views == (
        View(1, ("required", "elementary"), frozenset({"present", "hot", "cold"})),
        View(2, ("required", "elementary", "spatial"),
             frozenset({"present", "hot", "cold", "inside"})),
        View(3, ("required", "elementary", "spatial", "device"), frozenset(PREDICATES)),
    )


def test_on_and_off_stay_names_not_booleans() -> None:
    task = make_task(("on", "off", "yes"))
    spec = parse_views("groups: {d: [on, Off], x: [YES]}\nviews: [[d, x]]\n", task)
    assert spec.groups == (("d", ("on", "off")), ("x", ("yes",)))


def test_names_are_case_insensitive() -> None:
    spec = parse_views("Groups:\n  R: [PRESENT, Hot, cold, inside, open, On]\nVIEWS:\n  - [r]\n",
                       make_task())
    assert spec.views == (View(1, ("r",), frozenset(PREDICATES)),)


def test_block_style_lists_and_a_single_view() -> None:
    spec = parse_views("groups:\n  all:\n    - present\n    - hot\n    - cold\n    - inside\n"
                       "    - open\n    - 'on'\nviews:\n  - - all\n", make_task())
    assert [v.predicates for v in spec.views] == [frozenset(PREDICATES)]


def test_single_view_holds_every_predicate() -> None:
    spec = single_view(make_task())
    assert len(spec.views) == 1
    assert spec.views[0].index == 1
    assert spec.views[0].predicates == frozenset(PREDICATES)


def test_load_views_reads_the_file(tmp_path: Path) -> None:
    path = tmp_path / "views.yaml"
    path.write_text(GOOD, encoding="utf-8")
    assert load_views(path, make_task()) == parse_views(GOOD, make_task())


def test_load_views_positions_name_the_file(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(GOOD.replace("[open, on]", "[open, on, zzz]"), encoding="utf-8")
    with pytest.raises(ViewsError) as info:
        load_views(path, make_task())
    assert info.value.render() == (f"{path}:5:22: error: unknown predicate 'zzz' in group "
                                   "'device' (not in the domain)")


def test_missing_and_empty_files_are_input_errors(tmp_path: Path) -> None:
    with pytest.raises(InputFileError):
        load_views(tmp_path / "none.yaml", make_task())
    empty = tmp_path / "empty.yaml"
    empty.write_text("  \n", encoding="utf-8")
    with pytest.raises(InputFileError):
        load_views(empty, make_task())


# -- golden error messages, one per kind, with exact positions -----------------------

@pytest.mark.parametrize("text, expected", [
    ("groups: [a\nviews: []\n",
     "v.yaml:2:6: error: invalid YAML: expected ',' or ']', but got ':'"),
    ("groups:\n  r: [present]\n\tviews: []\n",
     "v.yaml:3:1: error: invalid YAML: found character '\\t' that cannot start any token"),
    ("a: 1\n---\nb: 2\n",
     "v.yaml:2:1: error: invalid YAML: expected a single document in the stream "
     "but found another document"),
    ("groups:\n  r: [present, hot\x07]\n",
     "v.yaml:2:19: error: invalid YAML: unacceptable character #x0007: special characters "
     "are not allowed"),
    ("---\n",
     "v.yaml:1:1: error: the views file holds no document: expected a mapping with keys "
     "'groups' and 'views'"),
    ("# only a comment\n",
     "v.yaml:1:1: error: the views file holds no document: expected a mapping with keys "
     "'groups' and 'views'"),
])
def test_yaml_errors(text: str, expected: str) -> None:
    assert message(text) == expected


@pytest.mark.parametrize("text, expected", [
    ("- [present]\n",
     "v.yaml:1:1: error: the views file must be a mapping with keys 'groups' and 'views'"),
    ("groups:\n  r: [present, hot, cold, inside, open, on]\n",
     "v.yaml:1:1: error: missing key 'views'"),
    ("\nviews:\n  - [r]\n",
     "v.yaml:2:1: error: missing key 'groups'"),
    ("groups: {r: [present, hot, cold, inside, open, on]}\nviews: [[r]]\nview: [[r]]\n",
     "v.yaml:3:1: error: unknown top-level key 'view' (expected 'groups' and 'views')"),
    ("groups: {r: [present, hot, cold, inside, open, on]}\nviews: [[r]]\nViews: [[r]]\n",
     "v.yaml:3:1: error: duplicate top-level key 'views'"),
    ("groups: {r: [present, hot, cold, inside, open, on]}\n[x]: 1\n",
     "v.yaml:2:1: error: expected a top-level key, got a list"),
])
def test_top_level_errors(text: str, expected: str) -> None:
    assert message(text) == expected


@pytest.mark.parametrize("text, expected", [
    ("groups: [present]\nviews: [[r]]\n",
     "v.yaml:1:9: error: 'groups' must be a mapping from group names to lists of predicates"),
    ("groups:\nviews: [[r]]\n",
     "v.yaml:1:1: error: 'groups' must be a mapping from group names to lists of predicates"),
    ("groups:\n  r:\nviews: [[r]]\n",
     "v.yaml:2:3: error: group 'r' must be a list of predicate names, got an empty value"),
    ("groups:\n  r: present\nviews: [[r]]\n",
     "v.yaml:2:6: error: group 'r' must be a list of predicate names, got a scalar 'present'"),
    ("groups:\n  r: [present, [hot]]\nviews: [[r]]\n",
     "v.yaml:2:16: error: expected a predicate name, got a list"),
    ("groups:\n  r: [present, ~]\nviews: [[r]]\n",
     "v.yaml:2:16: error: expected a predicate name, got an empty value"),
    ("groups:\n  r: []\nviews: [[r]]\n",
     "v.yaml:2:6: error: group 'r' is empty"),
    ("groups:\n  r: [present]\n  R: [hot]\nviews: [[r]]\n",
     "v.yaml:3:3: error: duplicate group name 'r'"),
])
def test_group_shape_errors(text: str, expected: str) -> None:
    assert message(text) == expected


def test_predicate_in_two_groups_names_both() -> None:
    assert message("""\
        groups:
          required: [present, hot]
          elementary: [cold, HOT]
        views: [[required, elementary]]
        """) == ("v.yaml:3:22: error: predicate 'hot' is in group 'required' and in "
                 "group 'elementary'")


def test_predicate_twice_in_one_group() -> None:
    assert message("groups:\n  r: [present, hot, present]\nviews: [[r]]\n") == (
        "v.yaml:2:21: error: predicate 'present' is twice in group 'r'")


def test_unknown_predicate_with_suggestion() -> None:
    assert message("groups:\n  r: [present, hott]\nviews: [[r]]\n") == (
        "v.yaml:2:16: error: unknown predicate 'hott' in group 'r' (not in the domain); "
        "did you mean 'hot'?")


def test_predicates_in_no_group_point_at_the_groups_key() -> None:
    assert message("# views\ngroups:\n  r: [present, hot]\nviews: [[r]]\n") == (
        "v.yaml:2:1: error: predicates of the domain in no group: cold, inside, on, open")


ALL_GROUPS = "groups:\n  r: [present]\n  e: [hot, cold]\n  s: [inside]\n  d: [open, on]\n"


@pytest.mark.parametrize("views, expected", [
    ("views: []\n", "v.yaml:6:8: error: 'views' is empty: at least one view is needed"),
    ("views:\n", "v.yaml:6:1: error: 'views' must be a list of views, got an empty value"),
    ("views: [r, e]\n", "v.yaml:6:9: error: view 1 must be a list of group names, "
                        "got a scalar 'r'"),
    ("views: {a: [r]}\n", "v.yaml:6:8: error: 'views' must be a list of views, got a mapping"),
    ("views:\n  - []\n", "v.yaml:7:5: error: view 1 is empty"),
    ("views:\n  - [r, e]\n  - [r, e, spatial]\n",
     "v.yaml:8:12: error: unknown group 'spatial' in view 2"),
    ("views:\n  - [r, e, r]\n", "v.yaml:7:12: error: group 'r' is listed twice in view 1"),
    ("views:\n  - [r, e]\n  - [r, s]\n  - [r, e, s, d]\n",
     "v.yaml:8:5: error: view 2 is not a strict superset of view 1: it drops group 'e'"),
    ("views:\n  - [r, e]\n  - [E, R]\n",
     "v.yaml:8:5: error: view 2 is not a strict superset of view 1: it adds no group"),
    ("views:\n  - [r, e, s]\n  - [d]\n",
     "v.yaml:8:5: error: view 2 is not a strict superset of view 1: it drops groups "
     "'r', 'e', 's'"),
    ("views:\n  - [r, e]\n  - [r, e, s]\n",
     "v.yaml:8:5: error: the last view (view 2) must hold every predicate; it misses "
     "group 'd' (on, open)"),
    ("views:\n  - [r]\n",
     "v.yaml:7:5: error: the last view (view 1) must hold every predicate; it misses "
     "groups 'e', 's', 'd' (cold, hot, inside, on, open)"),
])
def test_view_errors(views: str, expected: str) -> None:
    assert message(ALL_GROUPS + views) == expected


def test_view_superset_is_checked_before_the_last_view() -> None:
    # view 2 drops a group and the last view is incomplete: the first problem wins
    assert message(ALL_GROUPS + "views: [[r, e], [r]]\n") == (
        "v.yaml:6:17: error: view 2 is not a strict superset of view 1: it drops group 'e'")
