"""The benchmark harness: runners (with a stand-in Fast Downward), scene growth,
medians, flags, targets, options, and a smoke run on two kitchen goals."""

from __future__ import annotations

import dataclasses
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from vbp_asp.bench.checks import flags, kitchen_targets
from vbp_asp.bench.meta import parse_options
from vbp_asp.bench.model import Instance, RunRecord, parse_row, read_records, record_row
from vbp_asp.bench.mutate import mutation_instances, without_action
from vbp_asp.bench.report import render, stages_md
from vbp_asp.bench.run import build_suites, command, plan_runs
from vbp_asp.bench.run import main as bench_main
from vbp_asp.bench.runners import (
    RunSettings,
    find_fd_driver,
    run_config,
    vbp_command,
    view_profile,
)
from vbp_asp.bench.scale import grow_scene
from vbp_asp.bench.stats import aggregate, cost_text, profile_text, time_text
from vbp_asp.bench.suites import ipc_instances
from vbp_asp.cli import exitcodes
from vbp_asp.cli.main import main as cli_main
from vbp_asp.errors import OptionError
from vbp_asp.pddl.loader import load_task, parse_task
from vbp_asp.task.model import Atom
from vbp_asp.vbp.catalog import load_catalog

ROOT = Path(__file__).resolve().parent.parent
CATALOG = ROOT / "domains" / "kitchen" / "catalog.yaml"

DOMAIN = """(define (domain mini) (:requirements :strips :typing)
  (:types thing device)
  (:predicates (cold ?t - thing) (in ?t - thing ?d - device) (on ?d - device))
  (:action switch_on :parameters (?d - device) :effect (on ?d))
  (:action chill :parameters (?t - thing ?d - device)
    :precondition (and (in ?t ?d) (on ?d)) :effect (cold ?t)))
"""
PROBLEM = """(define (problem p) (:domain mini)
  (:objects cup - thing fridge - device)
  (:init (in cup fridge))
  (:goal (cold cup)))
"""


@pytest.fixture
def mini(tmp_path: Path) -> Instance:
    (tmp_path / "d.pddl").write_text(DOMAIN, encoding="utf-8")
    (tmp_path / "p.pddl").write_text(PROBLEM, encoding="utf-8")
    return Instance("ipc", "mini/p", str(tmp_path / "d.pddl"), str(tmp_path / "p.pddl"),
                    expect="solvable", reference_opt=2, group="mini")


def _load(instance: Instance):  # type: ignore[no-untyped-def]
    return load_task(instance.domain, instance.problem)


def _fake_fd(tmp_path: Path, body: str) -> str:
    """A stand-in for fast-downward.py: ``body`` runs with sys and the cwd's sas_plan."""
    script = tmp_path / "fake-fd.py"
    script.write_text("import sys, time\n" + textwrap.dedent(body), encoding="utf-8")
    return str(script)


def test_fd_runner_validates_the_plan_and_reads_exit_codes(tmp_path: Path, mini: Instance) -> None:
    ok = _fake_fd(tmp_path, """
        open("sas_plan", "w").write("(switch_on fridge)\\n(chill cup fridge)\\n; cost = 2\\n")
        print("Plan cost: 2")
    """)
    record = run_config(mini, "lama-first", 1, RunSettings(5.0, fd_driver=ok), _load)
    assert (record.status, record.cost, record.plan_length, record.valid) == ("solved", 2, 2, True)
    assert record.note == ""
    record = run_config(mini, "seq-opt-lmcut", 1, RunSettings(5.0, fd_driver=ok), _load)
    assert record.status == "solved-optimally" and record.inproc_seconds is None
    bad = _fake_fd(tmp_path, 'open("sas_plan", "w").write("(chill cup fridge)\\n")\n')
    record = run_config(mini, "lama-first", 1, RunSettings(5.0, fd_driver=bad), _load)
    assert record.status == "invalid" and record.valid is False
    assert "validator" in record.note
    for code, status in ((11, "unsolvable"), (12, "failed"), (23, "timeout"), (3, "error")):
        driver = _fake_fd(tmp_path, f"sys.exit({code})\n")
        record = run_config(mini, "lama-first", 1, RunSettings(5.0, fd_driver=driver), _load)
        assert (record.status, record.exit_code, record.cost) == (status, code, None)


def test_a_run_past_the_limit_is_killed_and_counts_as_timeout(tmp_path: Path,
                                                             mini: Instance) -> None:
    driver = _fake_fd(tmp_path, "time.sleep(30)\n")
    started = time.perf_counter()
    record = run_config(mini, "lama-first", 1, RunSettings(0.2, fd_driver=driver), _load)
    assert record.status == "timeout" and "killed" in record.note
    assert time.perf_counter() - started < 5.0
    slow = _fake_fd(tmp_path, """
        time.sleep(0.6)
        open("sas_plan", "w").write("(switch_on fridge)\\n(chill cup fridge)\\n")
    """)
    record = run_config(mini, "lama-first", 1, RunSettings(0.3, fd_driver=slow), _load)
    assert record.status == "timeout" and record.cost is None
    assert "after the limit" in record.note


def test_vbp_runner_runs_the_cli_and_records_both_times(mini: Instance) -> None:
    record = run_config(mini, "O", 1, RunSettings(20.0), _load)
    assert (record.status, record.cost, record.valid) == ("solved-optimally", 2, True)
    assert record.inproc_seconds is not None and 0 < record.inproc_seconds < record.wall_seconds
    assert record.profile.startswith("v1O=g") and record.profile.endswith(",h2")
    assert record.first_plan_seconds is not None  # from plans_found: the anytime trace
    assert 0 < record.first_plan_seconds <= record.inproc_seconds
    capped = run_config(mini, "O", 1, RunSettings(20.0, plan_args=("--max-horizon", "1")), _load)
    assert (capped.status, capped.exit_code, capped.cost) == ("capped", 20, None)
    found = flags([record, capped], aggregate([record, capped]))
    assert found == []  # the same config: the cell takes the worse status, no plan to compare
    lama = dataclasses.replace(record, config="lama-first", status="solved", inproc_seconds=None)
    assert flags([lama, capped], aggregate([lama, capped])) == []  # cap 1 < 2 steps: no bug
    wrong = dataclasses.replace(capped, profile=capped.profile.replace(",h1", ",h5"))
    assert flags([lama, wrong], aggregate([lama, wrong])) == [
        "INCOMPLETE: ipc mini/p O reached its horizon cap 5 in view 1 without a plan, but a "
        "plan of 2 steps exists (view 1 relaxes the task, so it must have a plan that short)"]
    with pytest.raises(ValueError, match="needs a views file"):
        run_config(mini, "OSO", 1, RunSettings(20.0), _load)


def test_grow_scene_copies_things_and_their_facts_not_devices() -> None:
    task = parse_task(DOMAIN, PROBLEM)
    grown = grow_scene(task, 3, ["thing"])
    assert list(grown.objects) == ["cup", "fridge", "cup_2", "cup_3"]
    assert grown.init == {Atom("in", ("cup", "fridge")), Atom("in", ("cup_2", "fridge")),
                          Atom("in", ("cup_3", "fridge"))}
    assert grown.goal == task.goal and grow_scene(task, 1, ["thing"]) is task
    with pytest.raises(OptionError, match="unknown type"):
        grow_scene(task, 2, ["a_cup"])


def _record(config: str, status: str, cost: int | None, wall: float, rep: int = 1,
            instance: str = "g", expect: str = "solvable") -> RunRecord:
    return RunRecord("kitchen", instance, instance, 0, 3, expect, None, config, rep, status,
                     cost, wall, None if config.startswith(("lama", "seq")) else wall / 2,
                     None if cost is None else cost, None if cost is None else True, 0)


def test_aggregate_takes_medians_and_the_worse_status_on_ties() -> None:
    cells = aggregate([_record("OSO", "solved", 10, 1.0), _record("OSO", "solved", 12, 2.0, 2),
                       _record("OSO", "timeout", None, 21.0, 3),
                       _record("S", "solved", 9, 1.0), _record("S", "timeout", None, 21.0, 2)])
    oso, single = cells[("kitchen", "g", "OSO")], cells[("kitchen", "g", "S")]
    assert (oso.status, oso.cost, oso.wall, oso.inproc, oso.runs) == ("solved", 11, 2.0, 1.0, 3)
    assert single.status == "timeout" and cost_text(single) == "nan" and time_text(single) == "nan"
    assert cost_text(oso) == "11" and time_text(oso) == "2.000"


def test_csv_rows_round_trip() -> None:
    record = _record("OSO", "solved", 10, 1.23456)
    assert parse_row(record_row(record)) == RunRecord(**{**record.__dict__, "wall_seconds": 1.2346,
                                                         "inproc_seconds": 0.6173})


def test_flags_catch_wrong_optima_and_wrong_proofs() -> None:
    records = [_record("seq-opt-lmcut", "solved-optimally", 10, 5.0),
               _record("O", "solved-optimally", 11, 1.0), _record("SSS", "solved", 9, 1.0),
               _record("OSO", "unsolvable", None, 0.2)]
    found = flags(records, aggregate(records))
    assert any(f.startswith("O COST MISMATCH: kitchen g") for f in found)
    assert any(f.startswith("CHEAPER THAN OPTIMUM: kitchen g SSS") for f in found)
    assert any(f.startswith("WRONG UNSOLVABLE: kitchen g OSO") for f in found)


def test_targets_compare_vbp_with_lama_first() -> None:
    records = [_record("lama-first", "solved", 10, 1.0, instance="a"),
               _record("OSO", "solved", 9, 0.5, instance="a"),
               _record("lama-first", "solved", 12, 1.0, instance="b"),
               _record("OSO", "solved", 13, 0.8, instance="b"),
               _record("lama-first", "timeout", None, 21.0, instance="u", expect="unsolvable"),
               _record("OSO", "unsolvable", None, 0.3, instance="u", expect="unsolvable")]
    targets = {t.name: t for t in kitchen_targets(aggregate(records), ["OSO"])}
    assert targets["every solvable goal solved by the best VBP config"].met is True
    cost = targets["cost <= lama-first's on every goal (best VBP config)"]
    assert cost.met is False and cost.misses == (("b", "OSO"),)
    assert targets["median time < lama-first's (best VBP config)"].met is True
    assert targets["unsolvable goals proven by every VBP config in < 0.5 s"].met is True


def test_runs_alternate_configs_and_rotate_per_repetition() -> None:
    a, b = Instance("kitchen", "a", "d", "p"), Instance("kitchen", "b", "d", "p")
    order = [(i.key, c, r) for i, c, r in plan_runs([([a, b], ["x", "y", "z"])], 2)]
    assert order[:6] == [("a", "x", 1), ("a", "y", 1), ("a", "z", 1),
                         ("b", "x", 1), ("b", "y", 1), ("b", "z", 1)]
    assert order[6:9] == [("a", "y", 2), ("a", "z", 2), ("a", "x", 2)]


def test_profiles_render_per_view() -> None:
    views = [{"index": 1, "mode": "S", "ground_seconds": 0.0123, "solve_seconds": 0.5,
              "ground_rules": 4321, "horizon": 7}]
    assert view_profile(views) == "v1S=g0.012,s0.500,r4321,h7"
    assert profile_text("v1S=g0.012,s0.500,r4321,h7") == \
        "v1 S: ground 0.012 s, solve 0.500 s, 4321 rules, h 7"


def test_the_stages_table_splits_the_whole_process() -> None:
    """Outside the planner: wall - in-process - Python start - imports; inside:
    in-process - grounding - solving (summed over the views)."""
    run = RunRecord(suite="kitchen", instance="4", group="4", scale=0, objects=0,
                    expect="solvable", reference_opt=None, config="OSO", repetition=0,
                    status="solved", cost=8, wall_seconds=1.0, inproc_seconds=0.6,
                    plan_length=8, valid=True, exit_code=0,
                    profile="v1O=g0.050,s0.050,r10,h1;v2S=g0.050,s0.150,r10,h2")
    table = stages_md([run], {"startup": {"python": 0.05, "imports": 0.15}})
    assert "| OSO | 1 | 1.000 | 0.050 | 0.150 | 0.200 | 0.600 | 0.100 | 0.200 | 0.300 |" \
        in table
    assert "| 1.000 | - | - | - | 0.600 |" in stages_md([run], {})  # start-up not measured


@pytest.mark.parametrize("argv, message", [
    (["--configs", "SX"], "'SX' is neither a mode string"),
    (["--configs", "SSS/greedy"], "unknown variant 'greedy'"),
    (["--fd-configs", "lama"], "unknown configuration(s) lama"),
    (["--timeout", "0"], "expected a positive number"),
    (["--suite", "nope"], "invalid choice"),
    (["--catalog", "/nonexistent/catalog.yaml"], "no such file"),
    (["--plan-args", "'--seed 1"], "--plan-args: No closing quotation"),
    (["--ipc-set", "all"], "invalid choice"),
    (["--configs", "OSO/auto"], "/auto takes one mode letter for all views"),
])
def test_bad_options_raise_option_error(argv: list[str], message: str) -> None:
    with pytest.raises(OptionError) as err:
        parse_options(argv)
    assert message in err.value.message


def test_a_variant_after_a_slash_gives_its_chain_options_in_the_same_run() -> None:
    options = parse_options(["--configs", "sss,SSS/strict,oso/Plan", "--no-fd"])
    assert options is not None
    assert options.configs == ("SSS", "SSS/strict", "OSO/plan")
    instance = Instance("kitchen", "4", "d.pddl", "p.pddl", views="v.yaml")
    command = vbp_command(instance, "SSS/strict", RunSettings(5.0))
    assert command[command.index("--modes") + 1] == "SSS"
    assert command[command.index("--chain") + 1] == "strict"
    assert command[command.index("--views") + 1] == "v.yaml"
    plan_only = vbp_command(instance, "OSO/plan", RunSettings(5.0))
    assert plan_only[plan_only.index("--pins") + 1] == "plan"
    assert "--pins" not in vbp_command(instance, "SSS", RunSettings(5.0))
    alone = vbp_command(instance, "OSO/clingo", RunSettings(5.0))  # clingo alone
    assert alone[alone.index("--state-limit") + 1] == "0"
    assert "--state-limit" not in vbp_command(instance, "OSO", RunSettings(5.0))


def test_auto_configs_plan_with_derived_views_and_record_the_derivation(mini: Instance,
                                                                         tmp_path: Path) -> None:
    options = parse_options(["--configs", "S,s/auto,O/AUTO", "--no-fd"])
    assert options is not None and options.configs == ("S", "S/auto", "O/auto")
    kitchen = Instance("kitchen", "4", "d.pddl", "p.pddl", views="v.yaml")
    command = vbp_command(kitchen, "S/auto", RunSettings(5.0))
    assert command[command.index("--views") + 1] == "auto" and "v.yaml" not in command
    fields = run_config(mini, "S/auto", 1, RunSettings(20.0), _load)
    assert (fields.status, fields.cost, fields.valid) == ("solved", 2, True)
    assert fields.derived_views == 2 and 0 <= (fields.derive_seconds or 0) < 1
    assert parse_row(record_row(fields)).derived_views == 2
    report, _ = render([fields], {"configs": ["S/auto"]})
    assert "## Derived views (--views auto)" in report and "bar: at most 5% -- met" in report


def test_the_scaling_suite_follows_only_and_configs(tmp_path: Path) -> None:
    options = parse_options(["--suite", "scaling", "--only", "4", "--configs", "OSO", "--no-fd",
                             "--scale-max", "2", "--out", str(tmp_path)])
    assert options is not None
    [(instances, configs)] = build_suites(options)
    assert [i.key for i in instances] == ["4@k1", "4@k2"] and configs == ["OSO"]
    default = parse_options(["--suite", "scaling", "--no-fd", "--out", str(tmp_path)])
    assert default is not None and default.scale_goals == ("4", "1", "3", "0+2")
    assert default.scale_configs == ("OSO", "SSO", "S", "lama-first")


def test_an_ipc_table_without_sets_is_taken_whole(tmp_path: Path) -> None:
    (tmp_path / "reference.csv").write_text(
        "key,domain,problem,opt_cost,lmcut_s,lama_cost,lama_s\n"
        "mini/p,mini/d.pddl,mini/p.pddl,2,0.1,2,0.1\n")
    instances = ipc_instances(tmp_path, ("regression",))
    assert [(i.key, i.reference_opt, i.group) for i in instances] == [("mini/p", 2, "mini")]


def test_a_fast_downward_name_among_the_configs_is_a_fast_downward_config() -> None:
    options = parse_options(["--configs", "oso,lama-first", "--fd-configs", ""])
    assert options is not None and options.configs == ("OSO",)
    assert options.fd_configs == (("lama-first",) if find_fd_driver() else ())
    no_fd = parse_options(["--configs", "OSO,lama-first", "--no-fd"])
    assert no_fd is not None and no_fd.configs == ("OSO",) and no_fd.fd_configs == ()


def test_report_only_needs_an_earlier_run(tmp_path: Path) -> None:
    with pytest.raises(OptionError, match="--report-only needs"):
        bench_main(["--report-only", "--out", str(tmp_path / "empty")])
    assert not (tmp_path / "empty").exists()


def test_help_returns_zero(capsys: pytest.CaptureFixture[str]) -> None:
    assert bench_main(["--help"]) == 0
    assert "--suite" in capsys.readouterr().out


def test_an_option_error_is_one_line_and_exit_30_both_ways(
        capsys: pytest.CaptureFixture[str]) -> None:
    """``vbp-asp bench`` and ``python -m vbp_asp.bench`` share :func:`command`."""
    expected = "error: argument --suite: invalid choice: 'nope'"
    assert command(["--suite", "nope"]) == exitcodes.INPUT_ERROR == 30
    assert capsys.readouterr().err.startswith(expected)
    assert cli_main(["bench", "--suite", "nope"]) == exitcodes.INPUT_ERROR
    assert capsys.readouterr().err.startswith(expected)
    run = subprocess.run([sys.executable, "-m", "vbp_asp.bench", "--suite", "nope"],
                         capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert run.returncode == exitcodes.INPUT_ERROR
    assert run.stderr.startswith(expected) and len(run.stderr.splitlines()) == 1


def test_ipc_instances_follow_the_reference_table(tmp_path: Path) -> None:
    (tmp_path / "reference.csv").write_text(
        "key,domain,problem,opt_cost,lmcut_s,lama_cost,lama_s,set,source\n"
        "bw/i-1,bw/domain.pddl,bw/i-1.pddl,6,0.1,6,0.1,regression,x\n"
        "bw/i-9,bw/domain.pddl,bw/i-9.pddl,,60,40,0.2,performance,x\n", encoding="utf-8")
    regression = ipc_instances(tmp_path, ["regression"])
    assert [(i.key, i.reference_opt, i.group) for i in regression] == [("bw/i-1", 6, "bw")]
    both = ipc_instances(tmp_path, ["regression", "performance"], only=["bw"])
    assert [i.reference_opt for i in both] == [6, None]
    with pytest.raises(OptionError, match="no IPC reference table"):
        ipc_instances(tmp_path / "missing", ["regression"])


def test_smoke_two_kitchen_goals(tmp_path: Path) -> None:
    """Goal 4 and the unsolvable 0+1 with VBP OSO (and lama-first when installed)."""
    out = tmp_path / "out"
    fd = ["--fd-configs", "lama-first"] if find_fd_driver() else ["--no-fd"]
    argv = ["--catalog", str(CATALOG), "--only", "4,0+1", "--configs", "OSO",
            "--timeout", "15", "--out", str(out), *fd]
    code = bench_main(argv)
    records = read_records(out / "runs.csv")
    expected_configs = ["lama-first", "OSO"] if find_fd_driver() else ["OSO"]
    assert [(r.instance, r.config) for r in records] == \
        [(g, c) for g in ("4", "0+1") for c in expected_configs]
    by_key = {(r.instance, r.config): r for r in records}
    assert by_key[("0+1", "OSO")].status == "unsolvable"
    assert all(r.valid is not False for r in records) and code == 0
    report = (out / "report.md").read_text(encoding="utf-8")
    assert "### Cost (Table II layout)" in report and "| 0+1 |" in report
    assert "### Where the time goes" in report and "| OSO | 2 |" in report
    assert f"vbp-asp bench {' '.join(argv)}" in report
    assert (out / "problems" / "kitchen" / "0+1.pddl").is_file()
    assert bench_main([*argv, "--report-only"]) == 0
    assert (out / "report.md").read_text(encoding="utf-8") == report
    if sys.modules.get("matplotlib") is not None:
        assert (out / "plots" / "kitchen-time.png").is_file()


def test_mutations_are_seeded_parse_and_remove_what_they_say(tmp_path: Path) -> None:
    catalog = load_catalog(CATALOG)
    first = mutation_instances(catalog, None, tmp_path / "a", 8, seed=3)
    again = mutation_instances(catalog, None, tmp_path / "b", 8, seed=3)
    assert [i.key for i in first] == [i.key for i in again]
    assert [Path(i.problem).read_text() for i in first] == [Path(i.problem).read_text()
                                                           for i in again]
    schemas = {a.name for a in load_task(catalog.scene.domain_path,
                                         catalog.scene.problem_path).actions}
    dropped_schema = 0
    for instance in first:
        goal, changes = Path(instance.problem).read_text().split("\n", 1)[0][2:].split(": ")
        entry = next(e for e in catalog.entries if e.id == goal)
        original = catalog.task_for(entry)
        task = load_task(instance.domain, instance.problem)
        gone_schemas = schemas - {a.name for a in task.actions}
        gone_atoms = original.init - task.init
        assert changes.split(", ") == [*(f"-{s}" for s in gone_schemas),
                                   *(f"-{a}" for a in sorted(gone_atoms))]
        assert 1 <= len(gone_atoms) <= 3 and task.goal == original.goal
        assert instance.expect == "" and instance.group == goal
        dropped_schema += bool(gone_schemas)
    assert 0 < dropped_schema < 8


def test_without_action_matches_parentheses_outside_comments() -> None:
    text = textwrap.dedent("""\
        (define (domain d)
          ; (:action b is mentioned in a comment (
          (:action a :parameters () :precondition (p) :effect (q)) ; a closes here (
          (:action b :parameters () :effect (and (p) ; not ) yet
                                               (not (q))))
          (:action bb :parameters () :effect (p)))
        """)
    lines = text.splitlines(keepends=True)
    assert without_action(text, "b") == "".join([*lines[:3], "  \n", lines[5]])
    with pytest.raises(ValueError):
        without_action(text, "c")


def test_the_mutations_suite_reports_against_fast_downward_answers(tmp_path: Path) -> None:
    options = parse_options(["--suite", "mutations", "--mutations", "2", "--configs", "OSO",
                             "--no-fd", "--out", str(tmp_path)])
    assert options is not None and options.mutations == 2 and options.mutation_seed == 0
    [(instances, configs)] = build_suites(options)
    assert [i.suite for i in instances] == ["mutations"] * 2 and configs == ["OSO"]
    assert parse_options(["--suite", "all", "--no-fd"]).suites == {"kitchen", "ipc", "scaling"}
