"""Options of a whole planning run, and the mode letters per view.

:class:`PlanOptions` holds what concerns the views (modes, the chain, its
budgets) and, in ``solver``, the options every view's solver call starts from
(:data:`vbp_asp.solver.options.DEFAULTS`: each default written once).
"""

from __future__ import annotations

from dataclasses import dataclass

from vbp_asp.errors import OptionError
from vbp_asp.solver.options import DEFAULTS, SolverOptions

MODE_LETTERS = frozenset("SO")

#: The chains over the views: the paper's one-shot Algorithm 1, or the one that
#: backtracks with nogoods and falls back to the full task (:mod:`vbp_asp.vbp.planner`).
CHAINS = ("recover", "strict")

#: What MODIFY pins of a view's plan: its steps (Algorithm 1), its steps and the
#: union of the view's other plans within its cost, or first the steps and then,
#: where a union offered more, the union too, the cheaper plan kept.
PINS = ("union", "plan", "both")


@dataclass(frozen=True)
class PlanOptions:
    """Options of a whole planning run (all views).

    ``modes``: one letter per view, or one for all (:func:`expand_modes`);
    ``timeout``: seconds for the whole run (None: no limit); ``solver``: the
    options of every view's solver call, of which the planner sets per view
    ``timeout`` (the time left), ``goal_analysis`` (view 1), ``refined_later``
    and ``pin_alternatives`` (where MODIFY pins unions) and ``s_fallback``.
    ``chain``: ``"recover"`` (backtracking with nogoods, then the full task) or
    ``"strict"`` (the paper's one-shot Algorithm 1); ``backtracks``: most
    backtracks before the full task is solved without MODIFY's restriction;
    ``alternatives``: abstract plans of view 1 refined after the first complete
    plan, in search of a cheaper one; ``pins``: what MODIFY pins (:data:`PINS`;
    None: the chain's own, ``"union"`` for ``recover`` and Algorithm 1's
    ``"plan"`` for ``strict``; :mod:`vbp_asp.vbp.planner`).
    """

    modes: str = "S"
    timeout: float | None = None
    solver: SolverOptions = DEFAULTS
    chain: str = "recover"
    backtracks: int = 4
    alternatives: int = 0
    pins: str | None = None

    def __post_init__(self) -> None:
        if self.chain not in CHAINS:
            raise OptionError(f"chain must be one of {', '.join(CHAINS)} (got '{self.chain}')")
        if self.pins is not None and self.pins not in PINS:
            raise OptionError(f"pins must be one of {', '.join(PINS)} (got '{self.pins}')")
        if self.backtracks < 0 or self.alternatives < 0:
            raise OptionError("backtracks and alternatives must be >= 0")

    @property
    def pinned(self) -> str:
        """What MODIFY pins in this run (``pins``, or the chain's own)."""
        if self.pins is not None:
            return self.pins
        return "union" if self.chain == "recover" else "plan"


def expand_modes(modes: str, view_count: int) -> str:
    """One mode letter per view: ``"O"`` -> ``"OOO"``; raises OptionError if malformed."""
    letters = modes.strip().upper()
    if not letters or any(c not in MODE_LETTERS for c in letters):
        raise OptionError(f"modes must be letters S or O, one per view (got '{modes}')")
    if len(letters) == 1:
        return letters * view_count
    if len(letters) != view_count:
        raise OptionError(
            f"modes '{modes}' has {len(letters)} letters but there are {view_count} views"
        )
    return letters
