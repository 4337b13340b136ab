"""The command line, in process: outputs, files, exit codes, error messages."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

import vbp_asp

from vbp_asp.cli import exitcodes
from vbp_asp.cli.main import main

ROOT = Path(__file__).resolve().parents[1]
BENCH = ROOT.parent / "shared" / "benchmarks"
needs_bench = pytest.mark.skipif(not BENCH.is_dir(), reason="shared benchmarks absent")

DOMAIN = """
(define (domain lamp)
  (:requirements :strips :typing :negative-preconditions)
  (:types lamp)
  (:predicates (on ?l - lamp) (off ?l - lamp) (hot ?l - lamp) (cold ?l - lamp))
  (:action switch_on :parameters (?l - lamp)
    :precondition (and (off ?l)) :effect (and (on ?l) (not (off ?l))))
  (:action heat :parameters (?l - lamp)
    :precondition (and (on ?l)) :effect (and (hot ?l) (not (cold ?l))))
  (:action cool :parameters (?l - lamp)
    :precondition (and (not (on ?l))) :effect (and (cold ?l) (not (hot ?l)))))
"""
PROBLEM = """
(define (problem p) (:domain lamp) (:objects a - lamp)
  (:init (off a) (cold a)) (:goal (and GOAL)))
"""


def _write_task(tmp_path: Path, domain_text: str, goal: str = "(hot a)") -> tuple[Path, Path]:
    """A lamp domain text and a problem with ``goal``, written to ``tmp_path``."""
    domain, problem = tmp_path / "d.pddl", tmp_path / "p.pddl"
    domain.write_text(domain_text)
    problem.write_text(PROBLEM.replace("GOAL", goal))
    return domain, problem


@pytest.fixture
def lamp(tmp_path: Path):
    def write(goal: str = "(hot a)") -> tuple[str, str]:
        domain = tmp_path / "domain.pddl"
        problem = tmp_path / "problem.pddl"
        domain.write_text(DOMAIN)
        problem.write_text(PROBLEM.replace("GOAL", goal))
        return str(domain), str(problem)
    return write


def test_plan_prints_ipc_plan_and_writes_plan_file(lamp, tmp_path, capsys) -> None:
    domain, problem = lamp()
    out = tmp_path / "out.plan"
    assert main(["plan", domain, problem, "--modes", "O", "--plan-file", str(out)]) == 0
    captured = capsys.readouterr()
    assert captured.out == "(switch_on a)\n(heat a)\n; cost = 2 (unit cost)\n"
    assert "view 1/1 [O] solved-optimally" in captured.err
    assert out.read_text() == captured.out
    assert main(["validate", domain, problem, str(out)]) == exitcodes.SOLVED
    assert "plan valid: 2 steps, cost = 2 (unit cost)" in capsys.readouterr().out


def test_plan_json(lamp, capsys) -> None:
    domain, problem = lamp()
    assert main(["plan", domain, problem, "--json", "-q"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["status"] == "solved" and data["cost"] == 2
    assert data["plan"] == ["(switch_on a)", "(heat a)"]
    (view,) = data["views"]
    assert view["index"] == 1 and view["horizon"] >= 1 and view["ground_rules"] > 0
    assert set(view["predicates"]) == {"on", "off", "hot", "cold"}
    assert (data["tool"], data["version"]) == ("vbp-asp", vbp_asp.__version__)
    assert data["inputs"] == {"domain": domain, "problem": problem, "views": None}
    assert data["plan_steps"] == [{"name": "switch_on", "args": ["a"]},
                                  {"name": "heat", "args": ["a"]}]
    assert view["groups"] == ["all"] and view["plan_steps"] == data["plan_steps"]
    (found,) = data["plans_found"]  # the anytime trace: one plan, the answer
    assert found["cost"] == 2 and 0 < found["seconds"] <= data["seconds"]


@needs_bench
def test_plans_found_trace_each_cheaper_plan_as_it_came(capsys) -> None:
    domain = BENCH / "blocksworld" / "domain.pddl"
    problem = BENCH / "blocksworld" / "instance-13.pddl"
    assert main(["plan", str(domain), str(problem), "--modes", "S", "--json", "-q"]) == 0
    data = json.loads(capsys.readouterr().out)
    costs = [found["cost"] for found in data["plans_found"]]
    seconds = [found["seconds"] for found in data["plans_found"]]
    assert costs and costs == sorted(set(costs), reverse=True) and costs[-1] == data["cost"]
    assert seconds == sorted(seconds) and seconds[-1] <= data["seconds"]


def test_json_names_each_views_groups_and_the_catalogs_goal(lamp, tmp_path, capsys) -> None:
    domain, problem = lamp()
    views = tmp_path / "views.yaml"
    views.write_text("groups:\n  temperature: [hot, cold]\n  switch: [on, off]\n"
                     "views:\n  - [temperature]\n  - [temperature, switch]\n")
    assert main(["plan", domain, problem, "--views", str(views), "--json", "-q"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert [v["groups"] for v in data["views"]] == [["temperature"], ["temperature", "switch"]]
    assert data["inputs"]["views"] == str(views)
    catalog = tmp_path / "catalog.yaml"
    catalog.write_text(f"domain: {domain}\nscene: {problem}\nviews: {views}\ngoals:\n"
                       "  - id: hot\n    goal: (hot a)\n    expect: solvable\n")
    assert main(["catalog", str(catalog), "--json", "-q"]) == 0
    (entry,) = json.loads(capsys.readouterr().out)
    assert entry["inputs"] == {"catalog": str(catalog), "goal": "hot"}
    assert entry["views"][1]["groups"] == ["temperature", "switch"]


def test_unsolvable_exit_code_and_reason(lamp, capsys) -> None:
    domain, problem = lamp("(hot a) (cold a)")
    assert main(["plan", domain, problem]) == exitcodes.UNSOLVABLE
    err = capsys.readouterr().err
    assert "status: unsolvable" in err and "(hot a)" in err and "(cold a)" in err


def test_validate_rejects_a_broken_plan(lamp, tmp_path, capsys) -> None:
    domain, problem = lamp()
    bad = tmp_path / "bad.plan"
    bad.write_text("(heat a)\n")
    assert main(["validate", domain, problem, str(bad)]) == exitcodes.PLAN_INVALID
    assert "plan invalid" in capsys.readouterr().err


def test_validate_points_at_the_failing_step(lamp, tmp_path, capsys) -> None:
    domain, problem = lamp()
    bad = tmp_path / "bad.plan"
    bad.write_text("; a comment line\n(switch_on a)\n\n  (heat a)\n  (cool a)\n")
    assert main(["validate", domain, problem, str(bad)]) == exitcodes.PLAN_INVALID
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"{bad}:5:3: error: plan invalid: step 3 (cool a)")


def test_validate_points_at_the_last_step_when_the_goal_is_missed(lamp, tmp_path, capsys) -> None:
    domain, problem = lamp()
    short = tmp_path / "short.plan"
    short.write_text("(switch_on a)\n; cost = 1 (unit cost)\n")
    assert main(["validate", domain, problem, str(short)]) == exitcodes.PLAN_INVALID
    err = capsys.readouterr().err
    assert err.startswith(f"{short}:1:1: error: plan invalid: goal literal")


@pytest.mark.parametrize("argv, code, message", [
    (["plan", "nope.pddl", "nope.pddl"], exitcodes.INPUT_ERROR, "nope.pddl:1:1: error: no such file 'nope.pddl'"),
    (["plan"], exitcodes.INPUT_ERROR, "error: the following arguments are required: domain, problem"),
    (["frobnicate"], exitcodes.INPUT_ERROR, "error: argument command: invalid choice: 'frobnicate'"),
    (["plan", "d", "p", "--timeout", "-3"], exitcodes.INPUT_ERROR, "expected a positive number of seconds, got '-3'"),
])
def test_bad_invocations_give_one_line_and_exit_30(argv, code, message, capsys) -> None:
    assert main(argv) == code
    err = capsys.readouterr().err
    assert message in err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_bad_modes(lamp, capsys) -> None:
    domain, problem = lamp()
    assert main(["plan", domain, problem, "--modes", "OX"]) == exitcodes.INPUT_ERROR
    assert "error: modes must be letters S or O" in capsys.readouterr().err


def test_unsupported_feature_exit_31(tmp_path, capsys) -> None:
    domain, problem = _write_task(tmp_path, DOMAIN.replace("(and (hot ?l) (not (cold ?l)))",
                                                           "(and (when (on ?l) (decrease "
                                                           "(total-cost) 1)))"))
    assert main(["plan", str(domain), str(problem)]) == exitcodes.UNSUPPORTED
    err = capsys.readouterr().err
    assert "error: unsupported PDDL feature 'decrease'" in err and f"{domain}:" in err


def test_compile_runs_with_plain_clingo(lamp, tmp_path, capsys) -> None:
    domain, problem = lamp()
    program = tmp_path / "view.lp"
    assert main(["compile", domain, problem, "-o", str(program)]) == 0
    assert main(["encodings", "--mode", "O"]) == 0
    files = capsys.readouterr().out.split()
    assert files and all(Path(f).is_file() for f in files)
    assert main(["encodings", "--mode", "S", "--adl"]) == 0
    adl = capsys.readouterr().out.split()
    assert any(f.endswith("exists_step_adl.lp") for f in adl) and all(Path(f).is_file() for f in adl)
    run = subprocess.run([sys.executable, "-m", "clingo", str(program), "--outf=2"],
                         capture_output=True, text=True, timeout=60)
    data = json.loads(run.stdout)
    assert data["Result"] in ("OPTIMUM FOUND", "SATISFIABLE")
    assert data["Models"]["Costs"][-1] == 2


@needs_bench
def test_keep_programs_writes_each_view(tmp_path, capsys) -> None:
    domain = BENCH / "blocksworld" / "domain.pddl"
    problem = BENCH / "blocksworld" / "instance-1.pddl"
    keep = tmp_path / "programs"
    assert main(["plan", str(domain), str(problem), "--modes", "O", "--keep-programs", str(keep)]) == 0
    assert "; cost = 6 (unit cost)" in capsys.readouterr().out
    assert sorted(p.name for p in keep.iterdir()) == ["view-1.lp", "view-1.pins.json"]


def test_kept_view_programs_reproduce_each_views_cost_with_plain_clingo(tmp_path, capsys) -> None:
    catalog = ROOT / "domains" / "kitchen" / "catalog.yaml"
    assert main(["catalog", str(catalog), "--export", str(tmp_path), "-q"]) == 0
    keep = tmp_path / "keep"
    argv = ["plan", str(ROOT / "domains" / "kitchen" / "domain.pddl"), str(tmp_path / "4.pddl"),
            "--views", str(ROOT / "views" / "kitchen.yaml"), "--modes", "OOO", "--json", "-q",
            "--chain", "strict", "--keep-programs", str(keep)]
    assert main(argv) == 0
    views = json.loads(capsys.readouterr().out)["views"]
    assert [v["optimality_proven"] for v in views] == [True, True, True]
    for view in views:
        program = keep / f"view-{view['index']}.lp"
        run = subprocess.run([sys.executable, "-m", "clingo", str(program), "--outf=2"],
                             capture_output=True, text=True, timeout=120)
        data = json.loads(run.stdout)
        assert data["Result"] == "OPTIMUM FOUND"
        assert data["Models"]["Costs"][-1] == view["cost"]
    # the pins file of view 3 rebuilds the same program through `compile`
    again = tmp_path / "again.lp"
    assert main(["compile", argv[1], argv[2], "--views", argv[4], "--view", "3",
                 "--pins", str(keep / "view-3.pins.json"), "-o", str(again), "-q"]) == 0
    assert again.read_text() == (keep / "view-3.lp").read_text()


def test_kept_programs_of_a_recovered_run_hold_the_nogoods_for_plain_clingo(tmp_path, capsys) -> None:
    """The heaters of tests/test_planner.py: view 1's first plan (the cheap heater)
    cannot be refined; the kept program of view 1's second attempt holds the
    nogood as ASP facts, and plain clingo finds that attempt's cost (the dear heater)."""
    from tests.test_planner import HEATER_VIEWS, HEATERS, HEATERS_PROBLEM
    (tmp_path / "d.pddl").write_text(HEATERS)
    (tmp_path / "p.pddl").write_text(HEATERS_PROBLEM)
    (tmp_path / "v.yaml").write_text(HEATER_VIEWS)
    keep = tmp_path / "keep"
    argv = ["plan", str(tmp_path / "d.pddl"), str(tmp_path / "p.pddl"), "--views",
            str(tmp_path / "v.yaml"), "--modes", "OS", "--json", "-q", "--keep-programs", str(keep)]
    assert main(argv) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["backtracks"] == 1 and result["cost"] == 6
    assert [(a["view"], a["nogoods"], a["status"]) for a in result["attempts"]] == [
        (1, 0, "solved-optimally"), (2, 0, "unsolvable"), (1, 1, "solved-optimally"),
        (2, 0, "solved")]
    # the views of the returned chain keep their names; the others are numbered
    assert sorted(p.name for p in keep.glob("*.lp")) == [
        "attempt-1-view-1.lp", "attempt-2-view-2.lp", "view-1.lp", "view-2.lp"]
    program = (keep / "view-1.lp").read_text()
    assert "nogood_id(1)." in program and 'nogood(1,act("use_heater","cheap","pot")).' in program
    run = subprocess.run([sys.executable, "-m", "clingo", str(keep / "view-1.lp"), "--outf=2"],
                         capture_output=True, text=True, timeout=120)
    data = json.loads(run.stdout)
    assert data["Result"] == "OPTIMUM FOUND"
    assert data["Models"]["Costs"][-1] == result["views"][0]["cost"] == 5
    # compile rebuilds that program from the kept pins file, nogoods included
    again = tmp_path / "again.lp"
    assert main(["compile", argv[1], argv[2], "--views", argv[4], "--view", "1", "--mode", "O",
                 "--pins", str(keep / "view-1.pins.json"), "-o", str(again), "-q"]) == 0
    assert again.read_text() == program


def test_views_prints_a_file_that_plan_and_load_views_read(lamp, tmp_path, capsys) -> None:
    from vbp_asp.pddl.loader import load_task
    from vbp_asp.vbp.derive import derive_views
    from vbp_asp.vbp.viewsfile import load_views

    domain, problem = lamp()
    assert main(["views", domain, problem]) == exitcodes.SOLVED
    captured = capsys.readouterr()
    assert "level1: [hot]" in captured.out and "irrelevant: [cold]" in captured.out
    assert "# level2: no goal; not earlier, since cool changes hot and reads on" in captured.out
    assert captured.err == "derived 2 views\n"
    path = tmp_path / "views.yaml"
    path.write_text(captured.out)
    task = load_task(domain, problem)
    assert load_views(path, task) == derive_views(task)
    assert main(["views", domain, "-o", str(tmp_path / "domain-only.yaml"), "-q"]) == 0
    text = (tmp_path / "domain-only.yaml").read_text()
    assert "(no problem: no goal)" in " ".join(w for w in text.split() if w != "#")
    assert "goal" not in text.split("groups:")[1]
    assert capsys.readouterr() == ("", "")


def test_plan_with_views_auto_reports_the_derivation(lamp, capsys) -> None:
    domain, problem = lamp()
    assert main(["plan", domain, problem, "--views", "auto", "--json"]) == exitcodes.SOLVED
    captured = capsys.readouterr()
    result = json.loads(captured.out)
    assert result["status"] == "solved" and result["cost"] == 2
    derived = result["derived_views"]
    assert derived["views"] == 2 and derived["groups"] == [["level1"], ["level2", "irrelevant"]]
    assert 0 <= derived["seconds"] < 1 and derived["note"] == ""
    assert "views: 2 derived in" in captured.err and "(level1 | level2+irrelevant)" in captured.err
    assert main(["plan", domain, problem, "--views", "auto", "--modes", "SSS"]) == \
        exitcodes.INPUT_ERROR
    assert "modes 'SSS' has 3 letters but there are 2 views" in capsys.readouterr().err


def test_views_without_a_hierarchy_says_so(tmp_path, capsys) -> None:
    domain, problem = _write_task(tmp_path, DOMAIN.replace(
        "(:action heat", "(:action heat_and_switch").replace(
        "(and (hot ?l) (not (cold ?l)))", "(and (hot ?l) (not (cold ?l)) (not (on ?l)))"))
    assert main(["views", str(domain), str(problem)]) == exitcodes.SOLVED
    captured = capsys.readouterr()
    assert captured.out.count("\n  - [") == 1  # one view
    assert "derived 1 view; no useful hierarchy: all 3 relevant fluents" in captured.err
    assert main(["views", str(tmp_path / "missing.pddl")]) == exitcodes.INPUT_ERROR
    assert "missing.pddl:1:1: error: no such file" in capsys.readouterr().err


def test_catalog_and_compile_take_derived_views(lamp, tmp_path, capsys) -> None:
    domain, problem = lamp()
    catalog = tmp_path / "catalog.yaml"
    catalog.write_text(f"domain: {domain}\nscene: {problem}\nviews: auto\ngoals:\n"
                       "  - id: hot\n    goal: (hot a)\n    expect: solvable\n"
                       "  - id: on\n    goal: (on a)\n    expect: solvable\n")
    assert main(["catalog", str(catalog), "-q"]) == exitcodes.SOLVED
    out = capsys.readouterr().out
    rows = {line.split()[0]: line.split() for line in out.splitlines()[2:]}
    assert rows["hot"][1:4] == ["solved", "2", "1/2"]  # view costs: 1 abstract step, then 2
    assert rows["on"][1:4] == ["solved", "1", "1"]  # no hierarchy: one view
    assert main(["catalog", str(catalog), "--modes", "SS"]) == exitcodes.INPUT_ERROR
    err = capsys.readouterr().err
    assert "goal on: modes 'SS' has 2 letters but there are 1 views" in err
    assert "'views: auto' derives the views per goal" in err
    assert main(["compile", domain, problem, "--views", "auto", "--view", "1",
                 "-o", str(tmp_path / "view.lp")]) == exitcodes.SOLVED
    assert "occurs" in (tmp_path / "view.lp").read_text()


@pytest.mark.parametrize("clingo_args, refused", [("--foo", "unknown option: 'foo'"),
                                                  ("--outf=2", "unknown option: 'outf'")])
def test_clingo_arguments_clingo_refuses_are_an_input_error(lamp, clingo_args, refused,
                                                            capsys) -> None:
    domain, problem = lamp()
    assert main(["plan", domain, problem, f"--clingo={clingo_args}"]) == exitcodes.INPUT_ERROR
    err = capsys.readouterr().err
    assert err == f"error: --clingo: clingo refuses '{clingo_args}': {refused}\n"
    assert main(["plan", domain, problem, "--clingo=--opt-strategy=usc", "-q"]) == 0


@pytest.mark.parametrize("umask, mode", [(0o022, 0o644), (0o077, 0o600), (0o002, 0o664)])
def test_output_files_get_the_users_umask(lamp, tmp_path, umask, mode, capsys) -> None:
    domain, problem = lamp()
    old = os.umask(umask)
    try:
        out = tmp_path / "out.plan"
        assert main(["plan", domain, problem, "--plan-file", str(out), "-q"]) == 0
        assert out.stat().st_mode & 0o777 == mode
        out.chmod(0o640)  # a file replaced keeps its mode
        assert main(["plan", domain, problem, "--plan-file", str(out), "-q"]) == 0
        assert out.stat().st_mode & 0o777 == 0o640
    finally:
        os.umask(old)


def test_an_unknown_requirement_is_an_error_at_its_position(tmp_path, capsys) -> None:
    domain, problem = _write_task(tmp_path, DOMAIN.replace(":negative-preconditions)",
                                                           ":negative-precondition)"))
    assert main(["plan", str(domain), str(problem)]) == exitcodes.INPUT_ERROR
    assert capsys.readouterr().err == (
        f"{domain}:3:34: error: unknown requirement ':negative-precondition'; "
        "did you mean ':negative-preconditions'?\n")


def test_a_dash_reads_the_problem_or_the_domain_from_standard_input(lamp, monkeypatch,
                                                                   capsys) -> None:
    import io

    from vbp_asp import files

    domain, problem = lamp()
    for args, text in (([domain, "-"], PROBLEM.replace("GOAL", "(hot a)")),
                       (["-", problem], DOMAIN)):
        monkeypatch.setattr(files, "_stdin_read", False)
        monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BytesIO(text.encode())))
        assert main(["plan", *args, "-q"]) == exitcodes.SOLVED
        assert capsys.readouterr().out.endswith("; cost = 2 (unit cost)\n")
    monkeypatch.setattr(files, "_stdin_read", False)
    monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BytesIO(b"(define (domain")))
    assert main(["plan", "-", problem]) == exitcodes.INPUT_ERROR
    assert capsys.readouterr().err.startswith("<stdin>:1:")
    monkeypatch.setattr(files, "_stdin_read", False)
    monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BytesIO(DOMAIN.encode())))
    assert main(["plan", "-", "-"]) == exitcodes.INPUT_ERROR
    assert "standard input ('-') can be read only once" in capsys.readouterr().err


def test_clingo_stats_prints_clingos_statistics_per_view(lamp, capsys) -> None:
    domain, problem = lamp()
    assert main(["plan", domain, problem, "--clingo=--stats", "-q", "--modes", "S"]) == 0
    captured = capsys.readouterr()
    assert captured.out.endswith("; cost = 2 (unit cost)\n")  # stdout stays the plan
    (line,) = captured.err.splitlines()
    assert line.startswith("clingo statistics, view 1 [S]: ") and " conflicts, " in line
    assert main(["plan", domain, problem, "--json", "-q"]) == 0
    (view,) = json.loads(capsys.readouterr().out)["views"]
    assert {"shots", "choices", "conflicts"} <= set(view) and view["choices"] >= 0


def _clingo_answer(program: Path) -> str:
    run = subprocess.run([sys.executable, "-m", "clingo", str(program)], capture_output=True,
                         text=True, timeout=120)
    assert "OPTIMUM FOUND" in run.stdout, run.stdout[-500:]
    return run.stdout


@pytest.mark.parametrize("mode", ["S", "O"])
def test_compile_clingo_decode_validate_is_a_pipeline(mode, tmp_path, capsys) -> None:
    domain, problem = ROOT / "domains" / "kitchen" / "domain.pddl", tmp_path / "2.pddl"
    assert main(["catalog", str(ROOT / "domains" / "kitchen" / "catalog.yaml"), "--export",
                 str(tmp_path), "-q"]) == 0
    program = tmp_path / "view.lp"
    assert main(["compile", str(domain), str(problem), "--mode", mode, "-o", str(program),
                 "-q"]) == 0
    answer = tmp_path / "answer.txt"
    answer.write_text(_clingo_answer(program))
    plan = tmp_path / "view.plan"
    assert main(["decode", str(domain), str(problem), str(answer), "-o", str(plan)]) == 0
    assert main(["validate", str(domain), str(problem), str(plan)]) == exitcodes.SOLVED
    assert "plan valid" in capsys.readouterr().out
    text = plan.read_text()
    costs = re.findall(r"Optimization: (\d+)", answer.read_text())
    assert text.endswith(f"; cost = {costs[-1]} (unit cost)\n")  # clingo's optimum


def test_decode_a_pinned_later_view_and_bad_answers(tmp_path, capsys) -> None:
    domain = ROOT / "domains" / "kitchen" / "domain.pddl"
    assert main(["catalog", str(ROOT / "domains" / "kitchen" / "catalog.yaml"), "--export",
                 str(tmp_path), "-q"]) == 0
    problem, keep = tmp_path / "4.pddl", tmp_path / "keep"
    assert main(["plan", str(domain), str(problem), "--views", str(ROOT / "views" / "kitchen.yaml"),
                 "--modes", "OOO", "--chain", "strict", "--keep-programs", str(keep), "-q"]) == 0
    capsys.readouterr()
    answer = tmp_path / "answer.txt"
    answer.write_text(_clingo_answer(keep / "view-3.lp"))
    assert main(["decode", str(domain), str(problem), str(answer)]) == 0
    plan = tmp_path / "view-3.plan"
    plan.write_text(capsys.readouterr().out)
    assert main(["validate", str(domain), str(problem), str(plan)]) == exitcodes.SOLVED
    assert "cost = 8" in capsys.readouterr().out
    # a step whose parameters a view's FILTER dropped is not a step of the task
    answer.write_text('Solving...\nAnswer: 1\noccurs(act("use_toaster","toaster"),1)\n')
    assert main(["decode", str(domain), str(problem), str(answer)]) == exitcodes.INPUT_ERROR
    err = capsys.readouterr().err
    assert err.startswith(f"{answer}:3:8: error: step (use_toaster toaster): 'use_toaster' "
                          "takes 2 arguments, not 1")
    answer.write_text("clingo version 5.8.3\nSolving...\nUNSATISFIABLE\n")
    assert main(["decode", str(domain), str(problem), str(answer)]) == exitcodes.INPUT_ERROR
    assert "holds no model (UNSATISFIABLE: the program has no plan)" in capsys.readouterr().err


def test_the_clingo_pipeline_runs_in_a_shell(lamp) -> None:
    domain, problem = lamp()
    vbp = f"{sys.executable} -m vbp_asp"
    pipeline = (f"{vbp} compile {domain} {problem} -q | {sys.executable} -m clingo "
                f"| {vbp} decode {domain} {problem} | {vbp} validate {domain} {problem} -")
    run = subprocess.run(["bash", "-o", "pipefail", "-c", pipeline], capture_output=True,
                         text=True, timeout=120)
    assert run.returncode == exitcodes.SOLVED, run.stderr
    assert "plan valid" in run.stdout


def test_the_real_command_line_flushes_all_its_output_before_it_ends(lamp, tmp_path) -> None:
    """The process ends without the interpreter's teardown (``os._exit``): a short
    plan and a program of a few hundred kilobytes written to a pipe still arrive
    whole (the program the same as written to a file), with exit code 0; a bad
    file still gives 30."""
    domain, problem = lamp()
    buffered = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}
    plan = subprocess.run([sys.executable, "-m", "vbp_asp", "plan", domain, problem, "-q"],
                          capture_output=True, text=True, timeout=120, env=buffered)
    assert plan.returncode == 0 and plan.stdout.startswith("(switch_on a)\n(heat a)\n"), plan
    kitchen = ROOT / "domains" / "kitchen"
    command = [sys.executable, "-m", "vbp_asp", "compile", str(kitchen / "domain.pddl"),
               str(kitchen / "scene.pddl"), "--horizon", "3", "-q"]
    piped = subprocess.run(command, capture_output=True, timeout=120, env=buffered)
    written = subprocess.run([*command, "-o", str(tmp_path / "view.lp")], capture_output=True,
                             timeout=120)
    assert piped.returncode == written.returncode == 0, piped.stderr
    assert len(piped.stdout) > 100_000
    assert piped.stdout == (tmp_path / "view.lp").read_bytes()
    bad = subprocess.run([*command[:4], str(tmp_path / "none.pddl"), *command[5:]],
                         capture_output=True, text=True, timeout=120)
    assert bad.returncode == exitcodes.INPUT_ERROR and "none.pddl:1:1: error" in bad.stderr
