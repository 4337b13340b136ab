"""Mode O's clingo Controls: a portfolio in time, and the ordering switch they share.

No clasp configuration is best at both halves of mode O's search. Measured
with each alone: on IPC miconic-31 the default needs 13 s to find the plan at
the LM-cut horizon, ``frumpy`` 3 s; on IPC elevators-1 ``frumpy`` misses the
optimum the default proves. So once a round has run out of its slice, rounds
alternate between two Controls (:meth:`Portfolio.take_turns`; the second,
with ``frumpy``, is created then, on the same ground task); each keeps what it
learned. Only with positive action costs: with zero-cost actions the proof
comes from the zero-cost relaxation's own Control, and on IPC elevators a
second member only takes time from it. Not done when the caller chose a
configuration (``--clingo``).
"""

from __future__ import annotations

from collections.abc import Callable

from vbp_asp.asp.session import HorizonSession

#: The clingo arguments of the portfolio's second member.
PORTFOLIO_ARGUMENTS = ("--configuration=frumpy",)


class Portfolio:
    """The Controls of one mode-O run; ``session`` is the one on turn."""

    def __init__(self, first: HorizonSession, open_member: Callable[[], HorizonSession],
                 enabled: bool) -> None:
        """``open_member`` makes the second member (base grounded, facts added,
        ``stop_when`` set); ``enabled``: take turns at all (module docstring)."""
        self.members = [first]
        self.session = first
        self._open_member = open_member
        self._enabled = enabled
        self.ordered = False  # the ordering symmetry is broken (sequential_order.lp)

    def break_symmetry(self) -> None:
        """Refuting is hard: break the ordering symmetry of independent neighbours
        in every member, from now on."""
        if self.ordered:
            return
        self.ordered = True
        for member in self.members:
            member.switch_ordering_on()

    def take_turns(self) -> None:
        """Hand the next round to the other member (created on the first call)."""
        if not self._enabled:
            return
        if len(self.members) == 1:
            member = self._open_member()
            if self.ordered:
                member.switch_ordering_on()
            self.members.append(member)
        self.session = self.members[1] if self.session is self.members[0] else self.members[0]
