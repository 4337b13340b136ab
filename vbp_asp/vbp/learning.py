"""What a later view's proven failure teaches the recovering chain: where to go back, what to bar.

When view k has no plan under what view j's plan let MODIFY offer it, the
recovering chain forbids view j that plan's set of actions (a nogood): every
plan of view j must use an action outside it. A plan inside the set would give
view k the same pins or fewer, so where the failure is a proof, the nogood
loses no plan. But the set is only the plan's: the next plan of view j may
differ from it in a container and fail in view k for the same reason
(:func:`culprit_view` finds view j, :func:`learned_nogood` the set). Kitchen
variant broken_microwave, goal iced_mint_tea: view 1 offers the kettle and the
microwave, view 2 heats the water in the jammed microwave, and four such plans
of view 2, each failing in view 3, spent the chain's backtracks before the full
task was solved without MODIFY (15.8 s).

:func:`learned_nogood` widens the set to every action of view j whose pin
keeps view k refuted. View j's candidates are grouped by what MODIFY would
pin for them in view k (their partial grounding, projected onto the
parameters view k keeps; candidates with one key are one unit), and the
units the failed plan lacks are added, by halving, wherever view k's goal
stays delete-relaxed unreachable under the plan's units and those added so
far. A check is a relaxed reachability over view k's candidates under view
j's own offer (grounded once: every offer MODIFY derives from a plan of view
j allows a part of them), restricted to those the chosen units' pins allow.
That over-approximates what view k can reach under MODIFY of any plan inside
the set, so each check that says "unreachable" is a proof and the nogood
loses no plan; the checks are counted (:data:`LEARNING_WORK`), so the nogood
is the same on any machine. With conditional effects or derived predicates,
or where the failure is not refuted by the relaxation, the nogood is the
plan's own set, as before. On broken_microwave's iced_mint_tea the learned
nogood holds 1 058 actions of view 2, every one but those a heating with the
kettle needs; the next plan of view 2 uses the kettle (one backtrack, 0.5 s
of learning, the goal in 2.4 s instead of 15.8 s).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from vbp_asp.search.lmcut import INFINITY, fact_levels
from vbp_asp.solver.prepare import unrefuted_ground
from vbp_asp.solver.union import relevant_ground
from vbp_asp.task.ground import GroundTask
from vbp_asp.task.model import GroundAction, Task
from vbp_asp.vbp.modify import ActionOffer
from vbp_asp.vbp.program import ViewProgram, view_program
from vbp_asp.vbp.views import View

#: The work one nogood may take: relaxed reachability checks times view k's
#: candidates (each check a pass over them; a few checks per unit the failed plan
#: lacks and view k needs: broken_microwave's iced_mint_tea, 22 over 931 candidates).
LEARNING_WORK = 2_000_000

Key = tuple[str, frozenset[tuple[str, str]]]


@dataclass(frozen=True)
class Culprit:
    """Where a proven failure of a later view goes back to (:func:`culprit_view`):
    view ``index`` (0-based; -1: the failure is refuted under every offer, a
    proof for the task, and ``reason`` says why), with the failed view's
    ``program`` and ``ground`` task under that view's offer."""

    index: int
    program: ViewProgram | None = None
    ground: GroundTask | None = None
    reason: str = ""


def culprit_view(task: Task, failed: View, mode: str, offers: Sequence[ActionOffer]) -> Culprit:
    """The view whose plan a proven failure of ``failed`` goes back to
    (backjumping), with ``failed``'s program and ground task under that view's
    offer (for :func:`learned_nogood`).

    ``offers[i]`` is what view i was offered. Every offer MODIFY derives from a
    plan of view i allows only instances that ``offers[i]`` allows, so where
    ``failed`` has no plan even under ``offers[i]`` (shown by
    :func:`vbp_asp.solver.prepare.unrefuted_ground`: delete relaxation, kept
    goal atoms or a small exhausted state space), no plan of views i.. can
    help: the blame lies with an earlier view. The result is the last view i
    under whose offer ``failed`` is not refuted that way, or -1 with the reason
    when it is refuted under every offer (view 1's offer restricts nothing).
    """
    reason = ""
    for i in range(len(offers) - 1, -1, -1):
        program = view_program(task, failed, offers[i], mode)
        ground = unrefuted_ground(program.filtered.task, program.pins)
        if not isinstance(ground, str):
            return Culprit(i, program, ground)
        reason = ground
    return Culprit(-1, reason=reason)


def learned_nogood(task: Task, offer: ActionOffer, program: ViewProgram,
                   handed: Sequence[GroundAction], widest: ViewProgram, later: GroundTask
                   ) -> frozenset[GroundAction]:
    """The nogood for view j (``program``, solved under ``offer``), whose plan
    ``handed`` let a later view be refuted: the actions of view j under which
    that view stays refuted (module docstring), at least ``handed``. ``widest``
    and ``later`` are the later view's program and ground task under ``offer``
    (:func:`culprit_view`)."""
    own = frozenset(handed)
    if not later.strips:
        return own
    # Actions with equal bindings on the parameters the later view keeps pin alike there.
    kept = widest.filtered.kept_parameters
    bind = program.filtered.bind

    def key(action: GroundAction) -> Key:
        return action.name, frozenset((p, o) for p, o in bind(action)
                                      if p in kept.get(action.name, ()))

    solved_with = {a.name for a in program.filtered.task.actions} & offer.offered
    inside = {key(a) for a in handed}
    if not _unreachable(later, _usable(_allowers(later, inside, kept, solved_with), inside)):
        return own  # refuted otherwise (a small exhausted state space): nothing to widen
    candidates = relevant_ground(program.filtered.task, program.pins)
    if not candidates.strips:
        return own
    key_of = {a: key(a) for a in dict.fromkeys((*handed, *candidates.actions))}
    units = list(dict.fromkeys(key_of.values()))
    allowed_by = _allowers(later, units, kept, solved_with)
    checks = [max(1, LEARNING_WORK // max(1, len(later.actions)))]

    def refuted(chosen: set[Key]) -> bool:
        checks[0] -= 1
        return _unreachable(later, _usable(allowed_by, chosen))

    grown = _grow(inside, [unit for unit in units if unit not in inside], refuted, checks)
    return own | {a for a, unit in key_of.items() if unit in grown}


def _usable(allowed_by: list[frozenset[Key] | None], chosen: set[Key]) -> list[int]:
    """The later view's candidates that the units ``chosen`` allow."""
    return [i for i, by in enumerate(allowed_by) if by is None or not by.isdisjoint(chosen)]


def _grow(inside: set[Key], rest: list[Key], refuted, checks: list[int]) -> set[Key]:
    """``inside`` with the units of ``rest`` added, by halving, wherever the
    failure stays refuted; stops when the checks run out."""
    if not rest or checks[0] <= 0:
        return inside
    if refuted(inside | set(rest)):
        return inside | set(rest)
    if len(rest) == 1:
        return inside
    middle = len(rest) // 2
    inside = _grow(inside, rest[:middle], refuted, checks)
    return _grow(inside, rest[middle:], refuted, checks)


def _allowers(ground: GroundTask, keys: Iterable[Key], kept: dict[str, tuple[str, ...]],
              solved_with: set[str]) -> list[frozenset[Key] | None]:
    """Per candidate of the later view, the units whose pin allows it (their
    binding agrees with its arguments), or None if MODIFY does not restrict its
    schema by view j's plan (view j was not given it). The units are indexed by
    schema and bound parameters, so a candidate looks up one unit per set of them."""
    index: dict[str, dict[tuple[str, ...], dict[tuple[str, ...], Key]]] = {}
    for key in keys:
        name, binding = key
        pairs = sorted(binding)
        by_values = index.setdefault(name, {}).setdefault(tuple(p for p, _ in pairs), {})
        by_values[tuple(o for _, o in pairs)] = key
    allowers: list[frozenset[Key] | None] = []
    for action in ground.actions:
        if action.name not in solved_with:
            allowers.append(None)
            continue
        value = dict(zip(kept[action.name], action.args))
        found = []
        for parameters, by_values in index.get(action.name, {}).items():
            key = by_values.get(tuple(value.get(p) for p in parameters))
            if key is not None:
                found.append(key)
        allowers.append(frozenset(found))
    return allowers


def _unreachable(ground: GroundTask, usable: list[int]) -> bool:
    """Whether a goal literal fails in the delete relaxation with only the
    candidates ``usable``: a goal fluent never added, or a fluent the goal wants
    false that holds initially and is never deleted. (Kept goal atoms,
    :mod:`vbp_asp.task.kept`, would refute more, but cost a fixpoint per check
    wherever goals hold initially: IPC parking with views, 722 checks and 6.3 s
    in its first two failures.)"""
    pres = [ground.pre[i] for i in usable]
    levels = fact_levels(len(ground.fluents), pres, [ground.add[i] for i in usable])(ground.init)
    if any(levels[goal] == INFINITY for goal in ground.goal):
        return True
    deleted = {fluent for i, pre in zip(usable, pres) if all(levels[f] < INFINITY for f in pre)
               for fluent in ground.delete[i]}
    return any(fluent in ground.init and fluent not in deleted for fluent in ground.ngoal)
