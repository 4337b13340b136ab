"""Determinism: the same input and options give byte-identical output.

Each command runs twice as a fresh process, with different ``PYTHONHASHSEED``
values, so that an output depending on the iteration order of a set or dict of
strings (which Python randomizes per process) is caught, not only one that
changes between two calls in the same process.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
BENCH = ROOT.parent / "shared" / "benchmarks"
KITCHEN = ROOT / "domains" / "kitchen"
VIEWS = ROOT / "views" / "kitchen.yaml"
needs_bench = pytest.mark.skipif(not BENCH.is_dir(), reason="shared benchmarks absent")


def run_twice(*args: str | Path) -> str:
    """stdout of ``vbp-asp ARGS`` run under two hash seeds; asserts they are equal."""
    outputs = []
    for hash_seed in ("1", "2"):
        env = {**os.environ, "PYTHONHASHSEED": hash_seed}
        proc = subprocess.run([sys.executable, "-m", "vbp_asp.cli", *map(str, args)],
                              capture_output=True, text=True, cwd=ROOT, env=env, timeout=300)
        assert proc.returncode == 0, proc.stderr
        outputs.append(proc.stdout)
    assert outputs[0] == outputs[1]
    assert outputs[0]
    return outputs[0]


def test_kitchen_goal_4_with_views_oso() -> None:
    out = run_twice("plan", KITCHEN / "domain.pddl", KITCHEN / "scene.pddl", "--views", VIEWS,
                    "--modes", "OSO", "-q")
    assert out.endswith(" (unit cost)\n") and "(use_toaster toaster white_bread)" in out


@needs_bench
@pytest.mark.parametrize("mode", ["O", "S"])
def test_blocksworld_regression_instance(mode: str) -> None:
    out = run_twice("plan", BENCH / "blocksworld" / "domain.pddl",
                    BENCH / "blocksworld" / "instance-4.pddl", "--modes", mode, "-q")
    if mode == "O":
        assert out.endswith("; cost = 12 (unit cost)\n")  # the optimum (reference.csv)


def test_compiled_program_of_a_kitchen_view() -> None:
    text = run_twice("compile", KITCHEN / "domain.pddl", KITCHEN / "scene.pddl",
                     "--views", VIEWS, "--view", "1", "--mode", "O")
    assert '"white_bread"' in text


@needs_bench
def test_compiled_program_of_an_ipc_task() -> None:
    text = run_twice("compile", BENCH / "elevators" / "domain.pddl",
                     BENCH / "elevators" / "instance-2.pddl", "--mode", "S")
    assert "passenger" in text
