"""Mutated catalog tasks: test material that nobody tuned for.

Each mutation takes one goal of a catalog (chosen by a seeded random number
generator) and changes its world the way a new user's kitchen differs from the
shipped one: with probability 1/2 one action schema is gone from the domain (a
robot without a skill), and one to three atoms of the initial state are gone
(a device that is not there, a door not open, a capability missing). Whether
the result is solvable is not known beforehand: Fast Downward's answer beside
vbp-asp's is the reference, and the bench's correctness flags compare them (a
proof of unsolvability where another planner has a plan; every plan is
validated). The same seed gives the same tasks on every machine.

Found with it: two unsolvable goals that ran into the limit (the kept goal
atoms of :mod:`vbp_asp.task.kept`).
"""

from __future__ import annotations

import random
from dataclasses import replace
from pathlib import Path

from vbp_asp.bench.model import Instance
from vbp_asp.files import read_text, write_atomic
from vbp_asp.pddl.lexer import tokenize
from vbp_asp.pddl.sexpr import SList, Source, Word, read_expression
from vbp_asp.pddl.writer import problem_to_pddl
from vbp_asp.vbp.catalog import Catalog

#: Atoms of the initial state one mutation removes, at most.
MAX_REMOVED_ATOMS = 3


def mutation_instances(catalog: Catalog, views: str | None, out_dir: Path, count: int,
                       seed: int) -> list[Instance]:
    """``count`` mutated tasks of ``catalog`` (module docstring), written to
    ``out_dir`` (``m<i>.pddl``, and ``m<i>-domain.pddl`` where a schema is gone)."""
    domain_path = catalog.scene.domain_path
    domain_text = read_text(domain_path)
    out_dir.mkdir(parents=True, exist_ok=True)
    instances = []
    for number in range(count):
        rng = random.Random(f"{seed}:{number}")
        entry = rng.choice(catalog.entries)
        task = catalog.task_for(entry)
        changes = []
        domain = domain_path
        if rng.random() < 0.5:
            name = rng.choice(sorted(action.name for action in task.actions))
            domain = str(out_dir / f"m{number}-domain.pddl")
            write_atomic(domain, without_action(domain_text, name))
            changes.append(f"-{name}")
        atoms = sorted(task.init)
        gone = sorted(rng.sample(atoms, min(len(atoms), rng.randint(1, MAX_REMOVED_ATOMS))))
        task = replace(task, init=task.init - set(gone))
        changes += [f"-{atom}" for atom in gone]
        problem = out_dir / f"m{number}.pddl"
        write_atomic(problem, f"; {entry.id}: {', '.join(changes)}\n" + problem_to_pddl(task))
        instances.append(Instance("mutations", f"m{number}:{entry.id}", domain, str(problem),
                                  views, "", None, entry.id, 0, len(task.objects)))
    return instances


def without_action(domain_text: str, name: str) -> str:
    """The domain text without its ``(:action name ...)`` block, found with the
    PDDL reader's own tokens (comments skipped, the positions of both
    parentheses kept)."""
    root = read_expression(tokenize(domain_text), Source("domain"))
    for item in root.items:
        if isinstance(item, SList) and item.head() == ":action" and len(item.items) > 1 \
                and isinstance(item.items[1], Word) and item.items[1].text == name.lower():
            lines = domain_text.splitlines(keepends=True)
            offset = [0]
            for line in lines:
                offset.append(offset[-1] + len(line))
            begin = offset[item.line - 1] + item.col - 1
            end = offset[item.end.line - 1] + item.end.col
            return domain_text[:begin] + domain_text[end:]
    raise ValueError(f"no action '{name}' in the domain")
