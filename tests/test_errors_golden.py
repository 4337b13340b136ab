"""Golden error messages end to end: the CLI in process on bad input files.

Each case runs ``vbp-asp`` the way a user would, on files in a fresh directory,
and pins the whole contract of SPEC §9: the exit code, exactly one line on
stderr (``path:line:col: error: ...`` with the position of the offending
token or byte), nothing on stdout, and no output file left behind (the
``--plan-file`` / ``--export`` / ``-o`` target must not appear). The parser-level
messages themselves are also pinned in test_parser.py, test_views.py and
test_catalog.py; here the point is the path through the command line.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from vbp_asp.cli import exitcodes
from vbp_asp.cli.main import main

DOMAIN = """\
(define (domain lamp)
  (:requirements :strips :typing :negative-preconditions :action-costs)
  (:types lamp room - object)
  (:predicates (on ?l - lamp) (off ?l - lamp) (in ?l - lamp ?r - room))
  (:functions (total-cost) - number (watts ?l - lamp) - number)
  (:action switch_on
    :parameters (?l - lamp ?r - room)
    :precondition (and (off ?l) (in ?l ?r))
    :effect (and (on ?l) (not (off ?l)) (increase (total-cost) 1))))
"""
PROBLEM = """\
(define (problem p) (:domain lamp)
  (:objects a b - lamp kitchen - room)
  (:init (off a) (off b) (in a kitchen) (= (watts a) 5))
  (:goal (and (on a)))
  (:metric minimize (total-cost)))
"""
VIEWS = """\
groups:
  state: [on, off]
  place: [in]
views:
  - [state]
  - [state, place]
"""
CATALOG = """\
domain: domain.pddl
scene: problem.pddl
goals:
  - id: "1"
    goal: (on a)
    expect: solvable
  - id: "2"
    goal: (on b)
    expect: solvable
  - id: "1+2"
    combine: ["1", "2"]
    expect: solvable
"""
PLAN = ["plan", "domain.pddl", "problem.pddl", "--plan-file", "out.plan"]


def edit(text: str, old: str, new: str) -> str:
    assert text.count(old) == 1, old
    return text.replace(old, new)


@pytest.fixture
def run(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]):
    """Write the files, run ``main(argv)`` in ``tmp_path``; return (code, stderr line)
    after checking stdout is empty and no file but the inputs exists afterwards."""
    monkeypatch.chdir(tmp_path)

    def go(argv: list[str], files: dict[str, str | bytes] | None = None) -> tuple[int, str]:
        contents = {"domain.pddl": DOMAIN, "problem.pddl": PROBLEM, **(files or {})}
        for name, data in contents.items():
            if data is not None:
                path = tmp_path / name
                path.parent.mkdir(parents=True, exist_ok=True)
                if isinstance(data, bytes):
                    path.write_bytes(data)
                else:
                    path.write_text(data)
        before = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*"))
        code = main(argv)
        out, err = capsys.readouterr()
        assert out == ""
        assert sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*")) == before
        assert err.endswith("\n") and err.count("\n") == 1, err
        return code, err.rstrip("\n")

    return go


# -- command line and unreadable files --------------------------------------------------


def test_unknown_option(run) -> None:
    assert run(PLAN + ["--frobnicate"]) == (
        exitcodes.INPUT_ERROR, "error: unrecognized arguments: --frobnicate")


def test_option_without_its_value(run) -> None:
    assert run(PLAN + ["--modes"]) == (
        exitcodes.INPUT_ERROR,
        "error: argument --modes: expected one argument (see 'vbp-asp plan --help')")


def test_unbalanced_quote_in_clingo_options(run) -> None:
    assert run(PLAN + ["--clingo", "'-t 2"]) == (
        exitcodes.INPUT_ERROR, "error: --clingo: No closing quotation")


def test_missing_problem_file(run) -> None:
    assert run(["plan", "domain.pddl", "nope.pddl", "--plan-file", "out.plan"]) == (
        exitcodes.INPUT_ERROR, "nope.pddl:1:1: error: no such file 'nope.pddl'")


def test_directory_instead_of_file(run, tmp_path: Path) -> None:
    (tmp_path / "dir.pddl").mkdir()
    assert run(["plan", "dir.pddl", "problem.pddl", "--plan-file", "out.plan"]) == (
        exitcodes.INPUT_ERROR, "dir.pddl:1:1: error: 'dir.pddl' is a directory, not a file")


@pytest.mark.parametrize("blank", ["", " \n\t\n", "\ufeff"])
def test_empty_problem_file(run, blank: str) -> None:
    assert run(PLAN, {"problem.pddl": blank}) == (
        exitcodes.INPUT_ERROR, "problem.pddl:1:1: error: 'problem.pddl' is empty")


def test_non_utf8_byte_is_reported_at_its_line_and_column(run) -> None:
    data = PROBLEM.encode().replace(b"(off b)", b"(off \xe9b)")
    assert run(PLAN, {"problem.pddl": data}) == (
        exitcodes.INPUT_ERROR, "problem.pddl:3:23: error: invalid UTF-8 byte 0xe9 in 'problem.pddl'")


def test_truncated_utf8_sequence_at_the_end(run) -> None:
    assert run(PLAN, {"domain.pddl": DOMAIN.encode() + b"; caf\xc3"}) == (
        exitcodes.INPUT_ERROR, "domain.pddl:10:6: error: invalid UTF-8 byte 0xc3 in 'domain.pddl'")


def test_non_utf8_views_file(run) -> None:
    data = VIEWS.encode().replace(b"place:", b"pl\xffce:")
    assert run(PLAN + ["--views", "views.yaml"], {"views.yaml": data}) == (
        exitcodes.INPUT_ERROR, "views.yaml:3:5: error: invalid UTF-8 byte 0xff in 'views.yaml'")


# -- malformed or inconsistent PDDL ------------------------------------------------------


def test_unclosed_parenthesis(run) -> None:
    assert run(PLAN, {"problem.pddl": PROBLEM.rstrip().removesuffix(")")}) == (
        exitcodes.INPUT_ERROR,
        "problem.pddl:1:1: error: expected ')' to close this '(', got end of file")


def test_deeply_nested_goal_is_no_recursion_error(run) -> None:
    deep = "(and " * 5000 + "(onn a)" + ")" * 5000
    problem = edit(PROBLEM, "(:goal (and (on a)))", f"(:goal {deep})")
    assert run(PLAN, {"problem.pddl": problem}) == (
        exitcodes.INPUT_ERROR, "problem.pddl:4:25011: error: unknown predicate 'onn'")


def test_deeply_nested_effect_is_no_recursion_error(run) -> None:
    deep = "(and " * 5000 + "(of ?l)" + ")" * 5000
    domain = edit(DOMAIN, "(on ?l) (not (off ?l))", f"{deep} (not (off ?l))")
    assert run(PLAN, {"domain.pddl": domain}) == (
        exitcodes.INPUT_ERROR, "domain.pddl:9:25019: error: unknown predicate 'of'")


def test_duplicate_object(run) -> None:
    problem = edit(PROBLEM, "a b - lamp", "a b a - lamp")
    assert run(PLAN, {"problem.pddl": problem}) == (
        exitcodes.INPUT_ERROR,
        "problem.pddl:2:17: error: duplicate object 'a' (first declared at problem.pddl:2:13)")


def test_duplicate_action(run) -> None:
    domain = edit(DOMAIN, "  (:action switch_on\n", "  (:action switch_on)\n  (:action switch_on\n")
    assert run(PLAN, {"domain.pddl": domain}) == (
        exitcodes.INPUT_ERROR,
        "domain.pddl:7:12: error: duplicate action 'switch_on' (first declared at "
        "domain.pddl:6:12)")


def test_arity_error_in_goal(run) -> None:
    problem = edit(PROBLEM, "(:goal (and (on a)))", "(:goal (and (on a kitchen)))")
    assert run(PLAN, {"problem.pddl": problem}) == (
        exitcodes.INPUT_ERROR, "problem.pddl:4:16: error: predicate 'on' takes 1 argument, got 2")


def test_arity_error_in_precondition(run) -> None:
    domain = edit(DOMAIN, "(in ?l ?r))", "(in ?l))")
    assert run(PLAN, {"domain.pddl": domain}) == (
        exitcodes.INPUT_ERROR, "domain.pddl:8:34: error: predicate 'in' takes 2 arguments, got 1")


def test_object_of_the_wrong_type_in_init(run) -> None:
    problem = edit(PROBLEM, "(in a kitchen)", "(in kitchen a)")
    assert run(PLAN, {"problem.pddl": problem}) == (
        exitcodes.INPUT_ERROR,
        "problem.pddl:3:30: error: object 'kitchen' has type 'room', but argument 1 of "
        "predicate 'in' needs type 'lamp'")


def test_object_of_the_wrong_type_in_goal(run) -> None:
    problem = edit(PROBLEM, "(:goal (and (on a)))", "(:goal (and (on kitchen)))")
    assert run(PLAN, {"problem.pddl": problem}) == (
        exitcodes.INPUT_ERROR,
        "problem.pddl:4:19: error: object 'kitchen' has type 'room', but argument 1 of "
        "predicate 'on' needs type 'lamp'")


def test_number_too_big_for_clingo(run) -> None:
    problem = edit(PROBLEM, "(= (watts a) 5)", "(= (watts a) 99999999999999999999)")
    assert run(PLAN, {"problem.pddl": problem}) == (
        exitcodes.INPUT_ERROR,
        "problem.pddl:3:54: error: a function value must be at most 2147483647, "
        "got '99999999999999999999'")


def test_cyclic_type_hierarchy(run) -> None:
    domain = edit(DOMAIN, "(:types lamp room - object)", "(:types lamp - room room - lamp)")
    assert run(PLAN, {"domain.pddl": domain}) == (
        exitcodes.INPUT_ERROR, "domain.pddl:3:18: error: cyclic type hierarchy: room - lamp - room")


# -- views and catalogs ------------------------------------------------------------------


def test_views_naming_an_unknown_predicate(run) -> None:
    views = edit(VIEWS, "[on, off]", "[on, off, lit]")
    assert run(PLAN + ["--views", "views.yaml"], {"views.yaml": views}) == (
        exitcodes.INPUT_ERROR,
        "views.yaml:2:20: error: unknown predicate 'lit' in group 'state' "
        "(not in the domain)")


def test_views_with_a_control_character(run) -> None:
    views = edit(VIEWS, "place:", "pl\x1bace:")
    assert run(PLAN + ["--views", "views.yaml"], {"views.yaml": views}) == (
        exitcodes.INPUT_ERROR,
        "views.yaml:3:5: error: invalid YAML: unacceptable character #x001b: "
        "special characters are not allowed")


def test_views_nested_too_deeply(run) -> None:
    views = edit(VIEWS, "[in]", "[" * 100 + "in" + "]" * 100)
    assert run(PLAN + ["--views", "views.yaml"], {"views.yaml": views}) == (
        exitcodes.INPUT_ERROR, "views.yaml:3:72: error: invalid YAML: nested deeper than 64 levels")


EXPORT = ["catalog", "catalog.yaml", "--export", "out"]


def test_catalog_combining_an_unknown_id(run) -> None:
    catalog = edit(CATALOG, '["1", "2"]', '["1", "7"]')
    assert run(EXPORT, {"catalog.yaml": catalog}) == (
        exitcodes.INPUT_ERROR,
        "catalog.yaml:11:20: error: unknown goal id '7' (ids must be defined before they "
        "are combined)")


def test_catalog_id_too_long_for_a_file_name(run) -> None:
    catalog = edit(CATALOG, 'id: "2"', f'id: "{"x" * 300}"')
    assert run(EXPORT, {"catalog.yaml": catalog}) == (
        exitcodes.INPUT_ERROR,
        "catalog.yaml:7:9: error: a goal id must have at most 200 characters (this one has 300)")


def test_catalog_ids_with_the_same_export_file_name(run) -> None:
    catalog = edit(CATALOG, 'id: "2"', 'id: "1?"').replace('"2"]', '"1?"]')
    catalog = edit(catalog, 'id: "1"', 'id: "1*"').replace('["1",', '["1*",')
    assert run(EXPORT, {"catalog.yaml": catalog}) == (
        exitcodes.INPUT_ERROR,
        "catalog.yaml:7:9: error: goal ids '1*' and '1?' would both be exported as '1_.pddl'")


def test_catalog_with_a_nul_byte(run) -> None:
    catalog = edit(CATALOG, "goal: (on b)", "goal: (on\x00 b)")
    assert run(EXPORT, {"catalog.yaml": catalog}) == (
        exitcodes.INPUT_ERROR,
        "catalog.yaml:8:14: error: YAML syntax error: unacceptable character #x0000: "
        "special characters are not allowed")


def test_catalog_goal_error_points_into_the_catalog(run) -> None:
    catalog = edit(CATALOG, "goal: (on b)", "goal: (on b kitchen)")
    assert run(EXPORT, {"catalog.yaml": catalog}) == (
        exitcodes.INPUT_ERROR, "catalog.yaml:8:12: error: predicate 'on' takes 1 argument, got 2")


def test_compile_error_writes_no_program(run) -> None:
    problem = edit(PROBLEM, "(on a)", "(onn a)")
    argv = ["compile", "domain.pddl", "problem.pddl", "-o", "view.lp"]
    assert run(argv, {"problem.pddl": problem}) == (
        exitcodes.INPUT_ERROR, "problem.pddl:4:16: error: unknown predicate 'onn'")


# -- outside the fragment: exit 31 -------------------------------------------------------

EFFECT = "(and (on ?l) (not (off ?l)) (increase (total-cost) 1))"
PRECONDITION = "(and (off ?l) (in ?l ?r))"
UNSUPPORTED = [
    # (or, imply, forall, exists, when and :derived are parsed: tests/test_parse_adl.py)
    ("cost in a when", "domain.pddl", EFFECT,
     "(and (on ?l) (when (in ?l ?r) (increase (total-cost) 1)))", "9:44",
     "conditional action costs"),
    ("decrease", "domain.pddl", "(increase (total-cost) 1)", "(decrease (total-cost) 1)", "9:42",
     "decrease"),
    ("when in a precondition", "domain.pddl", PRECONDITION, "(and (off ?l) (when (on ?l) (on ?l)))",
     "8:34", "when"),
    ("preference", "domain.pddl", PRECONDITION, "(and (off ?l) (preference p (on ?l)))", "8:34",
     "preference"),
    ("axiom", "domain.pddl", "  (:action", "  (:axiom (on ?l - lamp) (off ?l))\n  (:action",
     "6:4", ":axiom"),
    ("durative action", "domain.pddl", "(:action", "(:durative-action", "6:4", ":durative-action"),
    ("numeric precondition", "domain.pddl", PRECONDITION, "(and (off ?l) (> (watts ?l) 2))",
     "8:34", "numeric comparison"),
    ("assign", "domain.pddl", "(increase (total-cost) 1)", "(assign (total-cost) 1)", "9:42",
     "assign"),
    ("equality in the goal", "problem.pddl", "(and (on a))", "(and (on a) (= a b))", "4:23",
     "equality in goal"),
]


@pytest.mark.parametrize(("name", "file", "old", "new", "where", "feature"), UNSUPPORTED,
                         ids=[u[0] for u in UNSUPPORTED])
def test_unsupported_feature_exit_31(run, name: str, file: str, old: str, new: str, where: str,
                                     feature: str) -> None:
    text = {"domain.pddl": DOMAIN, "problem.pddl": PROBLEM}[file]
    assert run(PLAN, {file: edit(text, old, new)}) == (
        exitcodes.UNSUPPORTED, f"{file}:{where}: error: unsupported PDDL feature '{feature}'")
