"""The fuzzer's inputs: the shipped input sets a case starts from, unmutated.

A :class:`Target` is one set of files and the command it feeds: the kitchen
domain and scene (``plan``), the same with the kitchen views file (``views``),
the goal catalog with everything it names (``catalog``), the IPC instances
small enough to plan in a fraction of a second (``plan``), the ADL ones (the
tray domain, some of ``benchmarks/extended``), and a known valid
plan for some of them (``validate``). :func:`load_targets` finds those present
in the source tree and in ``../shared/benchmarks``; the weights set how often
:func:`vbp_asp.fuzz.cases.make_case` picks each.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
BENCHMARKS = ROOT / ".." / "shared" / "benchmarks"

#: IPC instances small enough to plan in a fraction of a second: (domain, instance, weight).
IPC_INSTANCES = (
    ("blocksworld", 1, 3), ("blocksworld", 2, 2), ("blocksworld", 3, 2), ("blocksworld", 4, 1),
    ("blocksworld", 5, 1), ("blocksworld", 6, 1), ("miconic", 1, 3), ("miconic", 2, 2),
    ("miconic", 6, 1), ("visitall", 1, 2), ("visitall", 2, 1), ("logistics", 1, 1),
    ("logistics", 2, 1), ("rovers", 1, 1), ("rovers", 2, 1), ("elevators", 2, 0.5),
    ("childsnack", 1, 0.2),
)

#: ADL and derived-predicate instances of ``benchmarks/extended`` (a folder with
#: ``domain-N.pddl`` files gives instance N its own domain).
EXTENDED_INSTANCES = (
    ("adl-miconic-full", 1, 1), ("adl-schedule", 1, 1), ("adl-assembly", 3, 0.5),
    ("derived-psr-middle", 2, 0.5), ("derived-philosophers", 1, 0.5),
)

#: Valid plans of some inputs, mutated for ``vbp-asp validate`` cases.
KNOWN_PLANS = {
    "kitchen": "(switch_on toaster)\n(get_out white_bread table robot_hand)\n"
               "(put_in white_bread toaster robot_hand)\n(use_toaster toaster white_bread)\n"
               "(get_out white_bread toaster robot_hand)\n(get_out plate table robot_hand)\n"
               "(put_in plate tray robot_hand)\n(put_in white_bread plate robot_hand)\n"
               "; cost = 8 (unit cost)\n",
    "blocksworld/instance-1": "(pick-up b)\n(stack b a)\n(pick-up c)\n(stack c b)\n"
                              "(pick-up d)\n(stack d c)\n; cost = 6 (unit cost)\n",
    "miconic/instance-1": "(up f0 f1)\n(board f1 p0)\n(down f1 f0)\n(depart f0 p0)\n"
                          "; cost = 4 (unit cost)\n",
}


@dataclass(frozen=True)
class Target:
    """One input set: ``files`` (case-relative path -> original bytes), the paths that
    may be mutated, and how to run it (``plan``, ``views``, ``catalog``, ``validate``)."""

    name: str
    command: str
    files: tuple[tuple[str, bytes], ...]
    mutable: tuple[str, ...]
    weight: float


def load_targets(root: Path = ROOT, benchmarks: Path = BENCHMARKS) -> list[Target]:
    """Every input set found under ``root`` (kitchen) and ``benchmarks`` (IPC)."""
    targets: list[Target] = []
    kitchen = root / "domains" / "kitchen"
    views = root / "views" / "kitchen.yaml"
    if (kitchen / "domain.pddl").is_file():
        dom, scene = (kitchen / "domain.pddl").read_bytes(), (kitchen / "scene.pddl").read_bytes()
        pddl = (("domain.pddl", dom), ("problem.pddl", scene))
        targets.append(Target("kitchen", "plan", pddl, ("domain.pddl", "problem.pddl"), 2))
        if views.is_file():
            targets.append(Target("kitchen views", "views", pddl + (("views.yaml", views.read_bytes()),),
                                  ("views.yaml",), 2))
            catalog = (("domains/kitchen/catalog.yaml", (kitchen / "catalog.yaml").read_bytes()),
                       ("domains/kitchen/domain.pddl", dom), ("domains/kitchen/scene.pddl", scene),
                       ("views/kitchen.yaml", views.read_bytes()))
            targets.append(Target("kitchen catalog", "catalog", catalog,
                                  ("domains/kitchen/catalog.yaml",) * 4
                                  + ("views/kitchen.yaml", "domains/kitchen/scene.pddl"), 3))
    for domain, number, weight in IPC_INSTANCES:
        folder = benchmarks / domain
        if (folder / f"instance-{number}.pddl").is_file():
            pddl = (("domain.pddl", (folder / "domain.pddl").read_bytes()),
                    ("problem.pddl", (folder / f"instance-{number}.pddl").read_bytes()))
            targets.append(Target(f"{domain}/instance-{number}", "plan", pddl,
                                  ("domain.pddl", "problem.pddl"), weight))
    tray = root / "domains" / "tray"
    if (tray / "domain.pddl").is_file():
        pddl = (("domain.pddl", (tray / "domain.pddl").read_bytes()),
                ("problem.pddl", (tray / "scene.pddl").read_bytes()))
        targets.append(Target("tray", "plan", pddl, ("domain.pddl", "problem.pddl"), 2))
    for domain, number, weight in EXTENDED_INSTANCES:
        folder = benchmarks / "extended" / domain
        own = folder / f"domain-{number}.pddl"
        if (folder / f"instance-{number}.pddl").is_file():
            pddl = (("domain.pddl", (own if own.is_file() else folder / "domain.pddl").read_bytes()),
                    ("problem.pddl", (folder / f"instance-{number}.pddl").read_bytes()))
            targets.append(Target(f"{domain}/instance-{number}", "plan", pddl,
                                  ("domain.pddl", "problem.pddl"), weight))
    for target in list(targets):
        if target.name in KNOWN_PLANS and target.command == "plan":
            files = target.files + (("plan.txt", KNOWN_PLANS[target.name].encode()),)
            targets.append(Target(f"{target.name} plan", "validate", files,
                                  ("plan.txt",) * 4 + target.mutable, 1.5))
    return targets
