"""MODIFY (SPEC §4, the paper's Algorithm 1): which actions view n+1 may use.

After view n found plan Πⁿ, view n+1 is offered

(a) for every step of Πⁿ, the *original* schema partially grounded with the
    parameters that step bound (:meth:`FilterResult.binding`); equal partial
    groundings are merged, and each may be used any number of times, in any
    order;
(b) every schema that no view so far was given to SOLVE -- FILTER removed it
    whole in all views so far (A \\ A_C) -- as the offer had it: unrestricted
    in the paper's chain, which starts from :func:`initial_offer`.

Schemas that a view was given and did not use die out, as in the paper: once in
A_C a schema returns only through (a). (A pinned schema that the next view's
FILTER removes whole therefore dies too; with growing views that cannot happen,
since the effects that made it survive view n are kept in view n+1.)

The state carried from view to view is an :class:`ActionOffer`, which also
remembers A_C, so the loop is just::

    offer = initial_offer(task)
    for view in spec.views:
        filtered = filter_task(restrict_task(task, offer), view.predicates)
        pins = pins_for_view(offer, filtered)       # what the ASP compiler gets
        plan = solve(filtered.task, pins)
        offer = modify(task, offer, filtered, plan)

The partial groundings are over original parameter names; ``pins_for_view``
projects them onto the parameters the next view's FILTER kept. With growing
views a pinned parameter is always kept; if it were not, the pin on it is
dropped, and a partial grounding left empty makes the schema unrestricted in
that view (the weaker restriction is the one that can still be met).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

from vbp_asp.task.model import GroundAction, Pins, Task
from vbp_asp.vbp.filter import FilterResult

PartialGrounding = frozenset[tuple[str, str]]


@dataclass(frozen=True)
class ActionOffer:
    """The schemas offered to one view and how MODIFY restricted them.

    ``offered``: schema names offered (before that view's FILTER); ``pins``:
    schema -> its partial groundings, for offered schemas that are restricted
    (an unrestricted schema is absent, never mapped to an empty grounding);
    ``considered``: A_C, the schemas given to SOLVE in the views before.
    """

    offered: frozenset[str]
    pins: Pins = field(default_factory=dict)
    considered: frozenset[str] = frozenset()

    @property
    def pinned_count(self) -> int:
        """How many partially grounded actions the offer holds."""
        return count_pinned(self.pins)


def count_pinned(pins: Pins) -> int:
    """The number of partial groundings in ``pins`` (for the per-view record)."""
    return sum(len(groundings) for groundings in pins.values())


def initial_offer(task: Task) -> ActionOffer:
    """The offer to view 1: every schema, unrestricted, nothing considered yet."""
    return ActionOffer(offered=frozenset(a.name for a in task.actions))


def restrict_task(task: Task, offer: ActionOffer) -> Task:
    """The original task with only the offered schemas (in their original order)."""
    actions = tuple(a for a in task.actions if a.name in offer.offered)
    return dataclasses.replace(task, actions=actions)


def pins_for_view(offer: ActionOffer, filtered: FilterResult) -> Pins:
    """The offer's restriction of ``filtered.task``'s schemas, as the compiler takes it.

    Each partial grounding is projected onto the parameters the view's FILTER
    kept (duplicates merged); a grounding projected to nothing frees the schema.
    A schema of ``filtered.task`` that is not offered maps to the empty set, so
    the result is right whether or not the task was first ``restrict_task``-ed.
    """
    pins: dict[str, frozenset[PartialGrounding]] = {}
    for action in filtered.task.actions:
        name = action.name
        if name not in offer.offered:
            pins[name] = frozenset()
        elif name in offer.pins:
            kept = set(filtered.kept_parameters[name])
            projected = frozenset(
                frozenset((p, o) for p, o in grounding if p in kept)
                for grounding in offer.pins[name]
            )
            if projected and frozenset() not in projected:
                pins[name] = projected
    return pins


def modify(task: Task, offer: ActionOffer, filtered: FilterResult,
           plan: Sequence[GroundAction]) -> ActionOffer:
    """MODIFY(A, Πⁿ, A_C): the offer to the next view.

    ``offer`` is what this view was offered, ``filtered`` its FILTER result and
    ``plan`` the view's plan (steps of ``filtered.task``). ValueError if a step
    does not fit the view: an unknown or not offered schema, a wrong arity, an
    object of the wrong type, or a step outside the view's pins.
    """
    solved_with = offer.offered & frozenset(a.name for a in filtered.task.actions)
    considered = offer.considered | solved_with
    view_pins = pins_for_view(offer, filtered)
    used: dict[str, set[PartialGrounding]] = {}
    for step in plan:
        if step.name not in solved_with:
            raise ValueError(f"step {step} uses a schema this view was not given")
        binding = filtered.binding(step)
        _check_pins(step, filtered, view_pins)
        used.setdefault(step.name, set()).add(binding)
    pins = pins_of(used)
    never_given = offer.offered - considered
    pins.update((name, offer.pins[name]) for name in never_given if name in offer.pins)
    return ActionOffer(offered=frozenset(used) | never_given, pins=pins,
                       considered=considered)


def pins_of(groundings: Mapping[str, Iterable[PartialGrounding]]
            ) -> dict[str, frozenset[PartialGrounding]]:
    """The pins of schemas used with these partial groundings: a schema with an
    empty grounding among them is unrestricted, so it has no entry."""
    pins = {name: frozenset(used) for name, used in groundings.items()}
    return {name: used for name, used in pins.items() if frozenset() not in used}


def _check_pins(step: GroundAction, filtered: FilterResult, pins: Pins) -> None:
    """ValueError unless ``step`` agrees with one of its schema's pins (if any)."""
    if step.name not in pins:
        return
    full = frozenset(zip(filtered.kept_parameters[step.name], step.args))
    if not any(grounding <= full for grounding in pins[step.name]):
        raise ValueError(f"step {step} matches none of the partial groundings MODIFY "
                         f"allowed for '{step.name}': {_show(pins[step.name])}")


def _show(groundings: Iterable[PartialGrounding]) -> str:
    parts = sorted(" ".join(f"{p}={o}" for p, o in sorted(g)) for g in groundings)
    return "; ".join(f"[{part}]" for part in parts) or "none"
