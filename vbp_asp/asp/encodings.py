"""Locate the shipped ASP encodings (``encodings/*.lp``).

In a wheel the top-level ``encodings/`` folder is installed as the data package
``vbp_asp.encodings_data`` (see ``pyproject.toml``); in a source checkout or an
editable install it is found beside the package. The folder deliberately has no
``__init__.py``: it would shadow Python's own ``encodings`` module.
"""

from __future__ import annotations

import importlib.util
from collections.abc import Mapping
from pathlib import Path


def encodings_dir() -> Path:
    """The directory holding the ``.lp`` encodings."""
    spec = importlib.util.find_spec("vbp_asp.encodings_data")
    if spec is not None and spec.submodule_search_locations:
        for location in spec.submodule_search_locations:
            if Path(location, "transition.lp").is_file():
                return Path(location)
    return Path(__file__).resolve().parents[2] / "encodings"


def encoding_path(name: str) -> Path:
    """Path of one encoding file, e.g. ``encoding_path("incremental.lp")``."""
    return encodings_dir() / name


#: Encoding files per mode letter, in load order (all under ``encodings/``).
_ENCODINGS: Mapping[str, tuple[str, ...]] = {
    "O": ("reachability.lp", "initial.lp", "relevance.lp", "transition.lp", "sequential.lp",
          "sequential_order.lp", "goal_count.lp", "landmarks.lp", "mutex.lp", "nogoods.lp",
          "goal.lp"),
    "S": ("reachability.lp", "initial.lp", "relevance.lp", "exists_step.lp", "mutex.lp",
          "nogoods.lp", "goal.lp"),
    # Not planning modes: mode O's relaxation for proofs with zero-cost actions
    # (without the nogoods it is a relaxation still, so its proofs hold under them),
    # and the chunks of mode S's goal agenda (vbp_asp/solver/agenda.py): sequential
    # ("Q", the shortest chunk plans) and exists-step ("A", for chunks too long for Q).
    "Z": ("reachability.lp", "initial.lp", "relevance.lp", "zero_relaxed.lp", "mutex.lp"),
    "Q": ("reachability.lp", "relevance.lp", "transition.lp", "sequential.lp", "mutex.lp",
          "chunk.lp"),
    "A": ("reachability.lp", "relevance.lp", "exists_step.lp", "mutex.lp", "chunk.lp"),
    # The same two for the chunks toward a landmark (any fluent may be wanted).
    "QL": ("reachability.lp", "relevance.lp", "transition.lp", "sequential.lp", "mutex.lp",
           "chunk.lp", "chunk_landmark.lp"),
    "AL": ("reachability.lp", "relevance.lp", "exists_step.lp", "mutex.lp", "chunk.lp",
           "chunk_landmark.lp"),
}

#: The encodings that choose only the representative of a group of interchangeable
#: actions (:mod:`vbp_asp.asp.groups`); a session loading one adds the groups' facts.
CHOOSING_REPRESENTATIVES = frozenset({"exists_step.lp", "sequential.lp"})

#: The encodings that read the action order ``aid/2``; a session loading none adds
#: no ``aid`` facts (one per candidate).
READING_AIDS = frozenset({"sequential_order.lp"})

#: The encodings whose sessions may let clasp decide as a planner
#: (:mod:`vbp_asp.asp.goal_directed`: it reads their occurs/2, holds/2, added/2).
DECIDING_GOAL_DIRECTED = frozenset({"exists_step.lp", "exists_step_adl.lp"})

#: The same for a task with conditional effects or derived predicates. Left out, as
#: they read the unconditional effects only: goal counting, landmarks, the ordering
#: of independent actions, the mutexes (there are no verified invariants) and the
#: zero-cost relaxation (mode O proves with horizons alone there).
_ADL_ENCODINGS: Mapping[str, tuple[str, ...]] = {
    "O": ("reachability.lp", "initial.lp", "relevance.lp", "adl.lp", "transition.lp",
          "conditional.lp", "sequential.lp", "nogoods.lp", "goal.lp"),
    "S": ("reachability.lp", "initial.lp", "relevance.lp", "adl.lp", "exists_step_adl.lp",
          "nogoods.lp", "goal.lp"),
}


def encoding_files(mode: str, strips: bool = True) -> list[Path]:
    """The encoding files mode ``"O"`` (sequential) or ``"S"`` (exists-step) loads
    (``"Z"``: mode O's zero-cost relaxation, used for proofs only); ``strips``
    False: those of a task with conditional effects or derived predicates."""
    letter = mode.strip().upper()
    table = _ENCODINGS if strips else _ADL_ENCODINGS
    if letter not in table:
        if letter in _ENCODINGS:
            raise ValueError(f"mode '{letter}' has no encoding for conditional effects "
                             f"and derived predicates")
        raise ValueError(f"mode must be 'S' or 'O' (got '{mode}')")
    return [encoding_path(name) for name in table[letter]]
