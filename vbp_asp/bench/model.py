"""The benchmark's data: instances, configurations, one record per run, the CSV.

An :class:`Instance` is one domain + problem file pair (a kitchen goal exported
from the catalog, an IPC instance, or a grown kitchen scene). A configuration is
a name: a mode string for vbp-asp (``S`` and ``O`` are single view, i.e. no
VBP; ``SSS``, ``OSO``, ... plan with the instance's views file), optionally
with a variant of the chain after a slash (``SSS/strict``: the paper's
Algorithm 1; ``SSS/plan``, ``SSS/both``: what MODIFY pins; ``S/auto``, ``O/auto``:
the views derived from each instance, ``--views auto``; :data:`VARIANTS`),
or a Fast Downward configuration (``lama-first``, ``seq-opt-lmcut``). Every run becomes a
:class:`RunRecord`, one CSV row, so a report can be rebuilt from the CSV alone.
"""

from __future__ import annotations

import csv
import dataclasses
import os
from dataclasses import dataclass

FD_CONFIGS = ("lama-first", "seq-opt-lmcut", "seq-opt-blind")
#: Those run unless ``--fd-configs`` says otherwise; ``seq-opt-blind``
#: (``astar(blind())``) is the optimal configuration for conditional effects and
#: axioms, which LM-cut refuses.
FD_DEFAULT = ("lama-first", "seq-opt-lmcut")
VBP_CONFIGS = ("S", "O", "SSS", "OOO", "OSO", "SSO")

#: Statuses of a record. ``timeout``: no answer within the limit (``nan`` in the
#: tables); ``unsolvable``: proven (``inf``); ``failed``: no plan and no proof
#: (VBP's MODIFY incompleteness, or Fast Downward's incomplete search, exit 12);
#: ``capped``: vbp-asp stopped at its horizon cap without a plan, before the time
#: limit (its exit status is ``timeout``; not a proof); ``invalid``: a plan that
#: the independent validator rejects (a bug); ``unsupported``: a Fast Downward
#: configuration that refuses the task's features (exit 34: LM-cut and
#: conditional effects or axioms), not a fault of the run.
STATUSES = ("solved-optimally", "solved", "unsolvable", "failed", "capped", "timeout", "error",
            "invalid", "unsupported")


#: Variants of a vbp-asp configuration (``MODES/variant``) and their plan arguments,
#: so that the chains are compared in one run and one table.
VARIANTS = {"strict": ("--chain", "strict"), "recover": ("--chain", "recover"),
            "plan": ("--pins", "plan"), "union": ("--pins", "union"),
            "both": ("--pins", "both"), "auto": ("--views", "auto"),
            "clingo": ("--state-limit", "0")}  # clingo alone: no state-space search


def modes_of(config: str) -> str:
    """The mode string of a vbp-asp configuration (``SSS/strict`` -> ``SSS``)."""
    return config.split("/", 1)[0]


def variant_args(config: str) -> tuple[str, ...]:
    """The plan arguments of a configuration's variant (none without one)."""
    _, _, variant = config.partition("/")
    return VARIANTS[variant] if variant else ()


def is_fd(config: str) -> bool:
    """True for a Fast Downward configuration, false for a vbp-asp mode string."""
    return config in FD_CONFIGS


def uses_views(config: str) -> bool:
    """True for a VBP mode string (one letter per view of the instance's views file),
    false for single view, derived views (``/auto``, one letter) or FD."""
    return not is_fd(config) and len(modes_of(config)) > 1


def derives_views(config: str) -> bool:
    """True for a configuration that plans with the views derived per instance."""
    return config.partition("/")[2] == "auto"


@dataclass(frozen=True)
class Instance:
    """One planning problem of a suite.

    ``key`` identifies it in its suite (goal id, ``domain/instance``, ``4@k2``);
    ``group`` is the goal id or IPC domain; ``scale`` the scene copy count k
    (0 outside the scaling suite); ``expect`` is ``solvable``/``unsolvable``
    when known; ``reference_opt`` the optimum from ``reference.csv``.
    """

    suite: str
    key: str
    domain: str
    problem: str
    views: str | None = None
    expect: str = ""
    reference_opt: int | None = None
    group: str = ""
    scale: int = 0
    objects: int = 0


@dataclass(frozen=True)
class RunRecord:
    """One run of one configuration on one instance (a CSV row).

    ``wall_seconds`` is the whole process (start-up included); ``inproc_seconds``
    is vbp-asp's own measurement from its JSON (None for Fast Downward);
    ``profile`` is vbp-asp's per-view ``ground_seconds/solve_seconds/ground_rules``
    as ``v1=g0.01,s0.20,r1234;v2=...``; ``valid`` is the bench's own check
    of the plan with :func:`vbp_asp.task.validate.validate_plan`;
    ``derived_views``/``derive_seconds``: with ``--views auto``, how many views were
    derived and how long that took (from the JSON); ``first_plan_seconds``: when
    vbp-asp announced its first complete plan, in process (``plans_found``).
    """

    suite: str
    instance: str
    group: str
    scale: int
    objects: int
    expect: str
    reference_opt: int | None
    config: str
    repetition: int
    status: str
    cost: int | None
    wall_seconds: float
    inproc_seconds: float | None
    plan_length: int | None
    valid: bool | None
    exit_code: int
    profile: str = ""
    note: str = ""
    derived_views: int | None = None
    derive_seconds: float | None = None
    first_plan_seconds: float | None = None

    @property
    def has_plan(self) -> bool:
        return self.status in ("solved", "solved-optimally")


FIELDS = tuple(f.name for f in dataclasses.fields(RunRecord))


def record_row(record: RunRecord) -> dict[str, str]:
    """The CSV cells of one record (empty cell for None, fixed float precision)."""
    row: dict[str, str] = {}
    for name in FIELDS:
        value = getattr(record, name)
        if value is None:
            row[name] = ""
        elif isinstance(value, bool):
            row[name] = "yes" if value else "no"
        elif isinstance(value, float):
            row[name] = f"{value:.4f}"
        else:
            row[name] = str(value)
    return row


def _opt_int(text: str) -> int | None:
    return int(text) if text.strip() else None


def _opt_float(text: str) -> float | None:
    return float(text) if text.strip() else None


def _opt_bool(text: str) -> bool | None:
    return None if not text.strip() else text.strip() == "yes"


def parse_row(row: dict[str, str]) -> RunRecord:
    """The record of one CSV row written by :func:`record_row`."""
    return RunRecord(
        suite=row["suite"], instance=row["instance"], group=row["group"],
        scale=int(row["scale"]), objects=int(row["objects"]), expect=row["expect"],
        reference_opt=_opt_int(row["reference_opt"]), config=row["config"],
        repetition=int(row["repetition"]), status=row["status"], cost=_opt_int(row["cost"]),
        wall_seconds=float(row["wall_seconds"]), inproc_seconds=_opt_float(row["inproc_seconds"]),
        plan_length=_opt_int(row["plan_length"]), valid=_opt_bool(row["valid"]),
        exit_code=int(row["exit_code"]), profile=row["profile"], note=row["note"],
        derived_views=_opt_int(row.get("derived_views", "")),
        derive_seconds=_opt_float(row.get("derive_seconds", "")),
        first_plan_seconds=_opt_float(row.get("first_plan_seconds", "")),
    )


class CsvLog:
    """The CSV of every run, appended row by row so an interrupted run keeps its data."""

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = os.fspath(path)
        with open(self.path, "w", encoding="utf-8", newline="") as handle:
            csv.DictWriter(handle, FIELDS).writeheader()

    def append(self, record: RunRecord) -> None:
        with open(self.path, "a", encoding="utf-8", newline="") as handle:
            csv.DictWriter(handle, FIELDS).writerow(record_row(record))


def read_records(path: str | os.PathLike[str]) -> list[RunRecord]:
    """Every record of a CSV written by :class:`CsvLog`."""
    with open(path, encoding="utf-8", newline="") as handle:
        return [parse_row(row) for row in csv.DictReader(handle)]
