"""Locate the shipped ASP encodings (``encodings/*.lp``).

In a wheel the top-level ``encodings/`` folder is installed as the data package
``vbp_asp.encodings_data`` (see ``pyproject.toml``); in a source checkout or an
editable install it is found beside the package. The folder deliberately has no
``__init__.py``: it would shadow Python's own ``encodings`` module.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path


def encodings_dir() -> Path:
    """The directory holding the ``.lp`` encodings."""
    spec = importlib.util.find_spec("vbp_asp.encodings_data")
    if spec is not None and spec.submodule_search_locations:
        for location in spec.submodule_search_locations:
            if Path(location, "transition.lp").is_file():
                return Path(location)
    return Path(__file__).resolve().parent.parent / "encodings"


def encoding_path(name: str) -> Path:
    """Path of one encoding file, e.g. ``encoding_path("incremental.lp")``."""
    return encodings_dir() / name
