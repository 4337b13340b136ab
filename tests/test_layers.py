"""The package's house rules: every module imports, imports point down the layers, no circles.

The layers, lowest first (a module may import its own layer and the ones below):

0. ``errors``, ``files``, ``argtypes``: what every stage shares;
1. ``task/``: the model and what is proven on it (no parser, no clingo);
2. ``pddl/``: PDDL text and plan files to the model and back;
3. ``search/``: state-space searches on the ground task (no clingo);
4. ``asp/``: the task compiled to ASP, the clingo session;
5. ``solver/``: one task, one mode: which engine runs when;
6. ``vbp/``: views, FILTER, MODIFY, the planner loop, the catalog;
7. ``api``;
8. ``bench/``: the benchmark tool (imports the package, never imported by it);
9. ``cli/`` and ``__main__``: the command line (``vbp-asp bench`` dispatches to the tool);
   ``up``: the unified-planning engine, beside it (imports the API, never imported);
10. ``fuzz/``: the command line's fuzzer.

The package ``__init__`` is the lazy facade of the public API and stands apart.
"""

from __future__ import annotations

import ast
import importlib
import pkgutil
import subprocess
import sys
from pathlib import Path

import pytest

import vbp_asp

PACKAGE = Path(vbp_asp.__file__).resolve().parent

LAYERS = {
    "errors": 0, "files": 0, "argtypes": 0,
    "task": 1, "pddl": 2, "search": 3, "asp": 4, "solver": 5, "vbp": 6, "api": 7,
    "bench": 8, "cli": 9, "__main__": 9, "up": 9, "fuzz": 10,
}

#: Modules that need an optional extra, with the package it brings: they import
#: only where it is installed (CI installs the test extra alone).
OPTIONAL = {"vbp_asp.up": "unified_planning"}

#: No module is longer than this (lines); the median is about half of it.
MAX_LINES = 420


def module_names() -> list[str]:
    return sorted(info.name for info in pkgutil.walk_packages([str(PACKAGE)], "vbp_asp."))


def module_file(name: str) -> Path:
    relative = Path(*name.split(".")[1:])
    package_init = PACKAGE / relative / "__init__.py"
    return package_init if package_init.is_file() else (PACKAGE / relative).with_suffix(".py")


def is_module(name: str) -> bool:
    relative = Path(*name.split(".")[1:])
    return (PACKAGE / relative).with_suffix(".py").is_file() or (PACKAGE / relative).is_dir()


def imports_of(name: str) -> set[str]:
    """The package's modules that ``name`` imports, anywhere in its text
    (also inside functions and ``TYPE_CHECKING`` blocks)."""
    tree = ast.parse(module_file(name).read_text())
    found: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names if alias.name.startswith("vbp_asp."))
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            if node.module.startswith("vbp_asp."):
                found.add(node.module)
            if node.module.startswith("vbp_asp"):
                found.update(f"{node.module}.{alias.name}" for alias in node.names
                             if is_module(f"{node.module}.{alias.name}"))
    return {module for module in found if module != name}


def layer(name: str) -> int:
    return LAYERS[name.split(".")[1]]


MODULES = module_names()


@pytest.mark.parametrize("name", [name for name in MODULES if not name.endswith(".__main__")])
def test_every_module_imports_cleanly(name: str) -> None:
    if name in OPTIONAL:
        pytest.importorskip(OPTIONAL[name], reason=f"{name} needs {OPTIONAL[name]}")
    importlib.import_module(name)


def test_every_top_level_room_has_a_layer() -> None:
    rooms = {name.split(".")[1] for name in MODULES}
    assert rooms <= set(LAYERS), sorted(rooms - set(LAYERS))


def upward(name: str, imported: set[str]) -> list[str]:
    """The modules of ``imported`` that lie in a layer above ``name``'s."""
    return sorted(module for module in imported if layer(module) > layer(name))


@pytest.mark.parametrize("name", MODULES)
def test_imports_point_down_the_layers(name: str) -> None:
    found = upward(name, imports_of(name))
    assert not found, f"{name} (layer {layer(name)}) imports from above: {found}"


def test_no_import_circles() -> None:
    graph = {name: {m for m in imports_of(name) if m in graph_nodes} for name in MODULES
             for graph_nodes in [set(MODULES)]}
    # A package imports its own submodules to export them: those edges are its facade.
    graph = {name: {m for m in targets if not m.startswith(name + ".")}
             for name, targets in graph.items()}
    state: dict[str, int] = {}
    path: list[str] = []

    def visit(node: str) -> None:
        state[node] = 1
        path.append(node)
        for nxt in sorted(graph[node]):
            if state.get(nxt) == 1:
                raise AssertionError("import circle: " + " -> ".join(
                    [*path[path.index(nxt):], nxt]))
            if nxt not in state:
                visit(nxt)
        path.pop()
        state[node] = 2

    for name in MODULES:
        if name not in state:
            visit(name)


def test_the_layer_check_catches_an_upward_import() -> None:
    """The check itself: a search module importing clingo's session, or the model
    importing the parser, is reported; the other direction is not."""
    assert upward("vbp_asp.search.astar", {"vbp_asp.asp.session", "vbp_asp.task.model"}) == [
        "vbp_asp.asp.session"]
    assert upward("vbp_asp.task.model", {"vbp_asp.pddl.parser"}) == ["vbp_asp.pddl.parser"]
    assert upward("vbp_asp.pddl.parser", {"vbp_asp.task.model", "vbp_asp.errors"}) == []


@pytest.mark.parametrize("name", MODULES)
def test_modules_stay_small(name: str) -> None:
    lines = len(module_file(name).read_text().splitlines())
    assert lines <= MAX_LINES, f"{name}: {lines} lines"


def test_package_inits_say_what_the_stage_takes_and_gives() -> None:
    for name in MODULES:
        path = module_file(name)
        if path.name == "__init__.py":
            doc = ast.get_docstring(ast.parse(path.read_text())) or ""
            assert "Takes" in doc and "Gives" in doc, f"{name}: docstring lacks Takes/Gives"


def test_the_public_api_is_all_the_package_lists() -> None:
    public = [name for name in dir(vbp_asp) if not name.startswith("_")]
    assert sorted(public) == sorted(vbp_asp.__all__)
    for name in vbp_asp.__all__:
        assert getattr(vbp_asp, name) is not None


#: What ``plan`` without a views file never needs: YAML (views and catalog files),
#: the catalog, the explanation of an unsolvable task (its own command), the pins
#: file and clingo's AST (both only to write a program for plain clingo).
NOT_FOR_PLAIN_PLAN = ("yaml", "vbp_asp.vbp.viewsfile", "vbp_asp.vbp.catalog",
                      "vbp_asp.solver.explain", "vbp_asp.vbp.pinfile", "clingo.ast")

_LAMP = ("(define (domain lamp) (:requirements :strips) (:predicates (on) (off))"
         " (:action switch :parameters () :precondition (off) :effect (and (on) (not (off)))))",
         "(define (problem p) (:domain lamp) (:init (off)) (:goal (on)))",
         "groups:\n  all: [on, off]\nviews:\n  - [all]\n")


def _imported_by_plan(tmp_path: Path, *extra: str) -> set[str]:
    """The modules of NOT_FOR_PLAIN_PLAN that a fresh ``vbp-asp plan`` process imports."""
    for name, text in zip(("d.pddl", "p.pddl", "v.yaml"), _LAMP):
        (tmp_path / name).write_text(text)
    code = ("import sys\nfrom vbp_asp.cli.main import main\n"
            f"code = main(['plan', 'd.pddl', 'p.pddl', '-q', *{list(extra)!r}])\n"
            f"print(' '.join(m for m in {NOT_FOR_PLAIN_PLAN!r} if m in sys.modules))\n"
            "sys.exit(code)")
    run = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True,
                         text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    return set(run.stdout.splitlines()[-1].split())


def test_plan_without_a_views_file_imports_no_yaml_nor_other_commands(tmp_path: Path) -> None:
    """Start-up is part of every plan's latency: ``plan`` imports what it uses."""
    assert _imported_by_plan(tmp_path) == set()
    assert _imported_by_plan(tmp_path, "--views", "v.yaml") == {"yaml", "vbp_asp.vbp.viewsfile"}
