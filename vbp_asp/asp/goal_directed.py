"""Goal-directed action selection: clasp's decisions as a planner's (Rintanen 2012).

VSIDS, clasp's default heuristic, knows nothing of plans: on a planning
program it branches on whatever the last conflicts touched, and its learned
clauses list every action that could have made a fluent true (1 000 literals
a clause on IPC parking). Rintanen's heuristic for planning as satisfiability
(*Planning as satisfiability: heuristics*, AIJ 193, 2012) decides as a planner
would: take a goal (or a precondition of an action already chosen) that must
hold at time *t*; go back from *t* to the latest time where it is false or an
action makes it true; in the first case decide an action that makes it true
at that time, in the second make that action's preconditions the next
subgoals. Only when every goal is supported does clasp's own heuristic decide.

:class:`GoalDirected` is a clingo propagator with only a ``decide`` callback:
it reads the assignment of ``occurs/2``, ``holds/2`` and ``added/2`` of the
exists-step encodings (``exists_step.lp``, ``exists_step_adl.lp``) and returns
the literal to decide, or clasp's own choice. An action's preconditions are
subgoals in its own step, as earlier actions of an exists-step step may give
them. The search stays clasp's (propagation, learning, restarts); only the
choice of the next decision literal changes. IPC childsnack-12, horizon 2: a
plan after 495 conflicts, where VSIDS finds none in 15 000 at horizons 3 to 6.
Mode S takes turns between the two (:mod:`vbp_asp.solver.satisficing`).
"""

from __future__ import annotations

from collections.abc import Callable

from clingo import Assignment, Function, Number, PropagateInit, Symbol

from vbp_asp.asp.grounding import Grounded

try:  # clingo's own C call, without the wrapper's allocation per call (0.2 µs, not 1.25)
    from clingo._internal import _ffi, _lib  # type: ignore[attr-defined]
except ImportError:  # pragma: no cover - another clingo build: the public API
    _lib = None

#: clingo_truth_value_t
_FREE, _TRUE, _FALSE = 0, 1, 2


class GoalDirected:
    """A clingo propagator whose ``decide`` is the goal-directed selection.

    ``horizon`` is the horizon being solved (the goal holds there) and
    ``grounded`` the largest grounded one; the session sets both with each
    :meth:`~vbp_asp.asp.session.HorizonSession.select`.
    """

    def __init__(self, base: Grounded) -> None:
        self.horizon = 0
        self.active = False  # False: clasp decides alone
        self.grounded = 0  # the largest grounded horizon
        self._base = base
        #: The actions the encodings choose; per fluent, those of them that add it
        #: (aid order); per action, the preconditions every member of its group
        #: has. Built when first active (unpinned kitchen view 2 at k = 3: 94 010 candidates).
        self._chosen: list[int] = []
        self._adders: list[list[int]] = []
        self._pre: list[tuple[int, ...]] = []
        self._goals = tuple(reversed(base.task.goal))  # popped from the end: first goal first
        #: Per time point, the solver literals (0: no atom, false) of each action's
        #: occurs/2 and each fluent's holds/2 and added/2 (:meth:`init`).
        self._occurs: list[list[int]] = []
        self._holds: list[list[int]] = []
        self._added: list[list[int]] = []
        #: Per solver thread, the walk of :meth:`decide`: the (sub)goals (fluent,
        #: time) still to look at, and those seen.
        self._walks: dict[int, tuple[list[tuple[int, int]], set[tuple[int, int]]]] = {}

    def init(self, init: PropagateInit) -> None:
        """Map the atoms of the time points grounded since the last call to solver
        literals. Those of earlier time points stay as they were: clasp keeps an
        atom's variable across solve calls (and a stale literal would only make
        a worse choice, never a wrong answer: any free literal may be decided)."""
        if not self.active:
            return  # mapped when first needed: init is called before every solve
        if not self._holds:
            self._tables()
        atoms, solver = init.symbolic_atoms, init.solver_literal
        base = self._base

        def literal(symbol: Symbol) -> int:
            atom = atoms[symbol]
            return 0 if atom is None else solver(atom.literal)
        for t in range(len(self._holds), self.grounded + 1):
            number = Number(t)
            occurs = [0] * len(base.actions)
            added = [0] * len(base.fluents)
            if t > 0:
                for i in self._chosen:
                    occurs[i] = literal(Function("occurs", [base.actions[i], number]))
                added = [literal(Function("added", [f, number])) for f in base.fluents]
            self._occurs.append(occurs)
            self._added.append(added)
            self._holds.append([literal(Function("holds", [f, number])) for f in base.fluents])
        self._walks.clear()  # the horizon may have changed

    def _tables(self) -> None:
        task, groups = self._base.task, self._base.groups
        self._chosen = [i for i in range(len(task.actions))
                        if groups is None or groups.rep[i] == i]
        self._adders = [[] for _ in task.fluents]
        self._pre = [()] * len(task.actions)
        for i in self._chosen:
            adds = set(task.add[i])
            if task.effects:
                adds.update(f for effect in task.effects[i] for f in effect[2])
            for f in sorted(adds):
                self._adders[f].append(i)
            common = groups.common.get(i) if groups is not None else None
            self._pre[i] = tuple(task.pre[i]) if common is None else tuple(sorted(common))

    def decide(self, thread_id: int, assignment: Assignment, fallback: int) -> int:
        """An unassigned action that makes an unsupported (sub)goal true at the
        latest time it is false, else ``fallback`` (clasp's choice).

        The walk over the (sub)goals goes on where the last call left it, and
        starts again from the goals only once it has run out: so a call costs
        the (sub)goals up to the next one without support, not a walk over all
        that are supported (on IPC miconic-101 every goal's support chain to
        time 0, milliseconds a decision). A (sub)goal passed as supported may
        have lost its support since; the next walk finds it again."""
        if not self.active:
            return fallback
        value = _truth(assignment)
        occurs, holds, added = self._occurs, self._holds, self._added
        adders, pre = self._adders, self._pre
        for _ in range(2):  # the rest of the last walk, then one new walk
            stack, seen = self._walks.get(thread_id) or self._restart(thread_id)
            while stack:
                f, t = stack.pop()
                for before in range(t - 1, -1, -1):
                    step = before + 1
                    made = added[step][f]
                    if made and value(made) == _TRUE:
                        row = occurs[step]
                        for a in adders[f]:
                            literal = row[a]
                            if literal and value(literal) == _TRUE:
                                for p in pre[a]:
                                    if (p, step) not in seen:
                                        seen.add((p, step))
                                        stack.append((p, step))
                                break
                        break
                    literal = holds[before][f]
                    if not literal or value(literal) == _FALSE:
                        row = occurs[step]
                        for a in adders[f]:
                            literal = row[a]
                            if literal and value(literal) == _FREE:
                                stack.append((f, t))  # next call: its new support's preconditions
                                return literal
                        break
            del self._walks[thread_id]
        return fallback

    def _restart(self, thread_id: int) -> tuple[list[tuple[int, int]], set[tuple[int, int]]]:
        """A new walk of ``thread_id``, from the goals at the horizon."""
        horizon = min(self.horizon, len(self._holds) - 1)
        stack = [(f, horizon) for f in self._goals]
        walk = self._walks[thread_id] = (stack, set(stack))
        return walk


def _truth(assignment: Assignment) -> Callable[[int], int]:
    """A reader of the literals' truth values (_FREE, _TRUE, _FALSE) in ``assignment``."""
    if _lib is None:
        return lambda literal: {None: _FREE, True: _TRUE, False: _FALSE}[assignment.value(literal)]
    rep, read, out = assignment._rep, _lib.clingo_assignment_truth_value, \
        _ffi.new("clingo_truth_value_t*")

    def truth(literal: int) -> int:
        read(rep, literal, out)
        return out[0]
    return truth
