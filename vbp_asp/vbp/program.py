"""One view's program: FILTER and MODIFY applied, the solver's input for that view.

:func:`view_program` restricts the task to the schemas MODIFY offered
(``restrict_task``), drops the literals of the predicates outside the view
(FILTER) and turns the offer's partial groundings into pins; with the view's
nogoods this is what the solver gets, and what ``--keep-programs`` and
``vbp-asp compile`` write for plain clingo.
"""

from __future__ import annotations

from dataclasses import dataclass

from vbp_asp.task.model import Nogoods, Pins, Task
from vbp_asp.vbp.filter import FilterResult, filter_task
from vbp_asp.vbp.modify import ActionOffer, initial_offer, pins_for_view, restrict_task
from vbp_asp.vbp.views import View


@dataclass(frozen=True)
class ViewProgram:
    """What one view hands to the solver: the filtered task, its pins, the offer."""

    index: int
    mode: str
    offer: ActionOffer
    filtered: FilterResult
    pins: Pins
    nogoods: Nogoods = ()

    def text(self, horizon: int, mode: str | None = None) -> str:
        """The view's self-contained ASP program at ``horizon`` (the clingo pipeline)."""
        from vbp_asp.asp.program_text import program_text  # clingo's AST: only to write one

        return program_text(self.filtered.task, self.pins, mode or self.mode, horizon,
                            self.nogoods)


def view_program(task: Task, view: View, offer: ActionOffer | None = None,
                 mode: str = "O", nogoods: Nogoods = ()) -> ViewProgram:
    """FILTER and MODIFY for one view: the program the solver gets for it."""
    offer = offer if offer is not None else initial_offer(task)
    filtered = filter_task(restrict_task(task, offer), view.predicates)
    return ViewProgram(view.index, mode, offer, filtered, pins_for_view(offer, filtered),
                       nogoods)
