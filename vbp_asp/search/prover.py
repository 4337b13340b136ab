"""Mode O's state-space prover as a process: in process first, then in a child.

:class:`StateSpaceProver` runs :func:`vbp_asp.search.astar.astar` on one
ground task: up to :data:`SYNC_STATES` states in process (so small tasks are
settled before clingo solves anything and their output does not depend on
which prover finishes first), then, if undecided, in a forked child process
(:class:`BackgroundSearch`) up to the caller's state limit, on the second
core while clingo searches on the first; the child's memory (about 300
bytes per state) never lands in the planner's process.
"""

from __future__ import annotations

import os
import pickle
import signal

from vbp_asp.search.astar import astar
from vbp_asp.search.problem import SearchProblem, SearchResult, SearchStatus, budget

#: States searched in process before a child process takes over: small tasks
#: are settled before clingo solves anything, so their results do not depend on
#: which prover happens to finish first. Each state costs time in proportion to
#: the candidate actions, so the budget shrinks with them (:func:`budget`):
#: about 0.1-0.2 s of search at most.
SYNC_STATES = 10_000
SYNC_WORK = 2_000_000


class StateSpaceProver:
    """The search of one ground task: in process up to :data:`SYNC_STATES`
    states (fewer with many actions), then (if undecided) in a
    :class:`BackgroundSearch` up to ``max_states``. :meth:`poll` gives only a
    decisive result (OPTIMAL or UNSOLVABLE); a search that ran out of states or
    time stays silent."""

    def __init__(self, problem: SearchProblem, max_states: int, deadline: float | None) -> None:
        self._result: SearchResult | None = None
        self._background: BackgroundSearch | None = None
        if max_states <= 0 or not problem.searchable:
            return
        here = min(max_states, budget(SYNC_STATES, SYNC_WORK, problem.per_state))
        first = astar(problem, here, deadline)
        if first.status in (SearchStatus.OPTIMAL, SearchStatus.UNSOLVABLE):
            self._result = first
        elif first.status is SearchStatus.LIMIT and max_states > here:
            background = BackgroundSearch(problem, max_states, deadline)
            self._background = background if background.started else None

    def poll(self) -> SearchResult | None:
        if self._result is None and self._background is not None:
            found = self._background.poll()
            if found is not None:
                self._background.stop()
                self._background = None
                if found.status in (SearchStatus.OPTIMAL, SearchStatus.UNSOLVABLE):
                    self._result = found
        return self._result

    def stop(self) -> None:
        if self._background is not None:
            self._background.stop()
            self._background = None


class BackgroundSearch:
    """:func:`astar` in a forked child process; :meth:`poll` gives its result.

    A plain ``os.fork`` with a pipe, not :mod:`multiprocessing`: the planner
    may itself run in a daemonic worker (a process pool), which multiprocessing
    forbids to have children. The child touches no lock and no clingo object,
    ignores SIGINT (the parent decides what an interrupt means) and ends by
    itself when its deadline passes or its parent is gone, so a parent that
    ends abruptly (``os._exit`` of the hard time limit) leaves nothing running.
    Where ``fork`` does not exist, :attr:`started` is False and nothing runs.
    """

    def __init__(self, problem: SearchProblem, max_states: int, deadline: float | None) -> None:
        self._result: SearchResult | None = None
        self._data = bytearray()
        self._pid = 0
        self.started = hasattr(os, "fork")
        if not self.started:
            return
        parent = os.getpid()
        self._read, write = os.pipe()
        pid = os.fork()
        if pid == 0:  # the child
            os.close(self._read)
            _child(problem, max_states, deadline, write, parent)  # never returns
        os.close(write)
        os.set_blocking(self._read, False)
        self._pid = pid

    def poll(self) -> SearchResult | None:
        """The result if the child has finished, else None (never blocks)."""
        if self._result is not None or not self._pid:
            return self._result
        try:
            while chunk := os.read(self._read, 1 << 16):
                self._data += chunk
        except BlockingIOError:
            return None  # more to come
        # End of file: the child has written everything and exited (or died).
        try:
            found = pickle.loads(bytes(self._data))
        except (pickle.UnpicklingError, EOFError, ValueError):
            found = SearchResult(SearchStatus.STOPPED)
        self._result = found if isinstance(found, SearchResult) else SearchResult(
            SearchStatus.STOPPED)
        self._reap(kill=False)
        return self._result

    def stop(self) -> None:
        """End the child (if it still runs) and release its resources."""
        self._reap(kill=True)

    def _reap(self, kill: bool) -> None:
        if not self._pid:
            return
        if kill:
            try:
                os.kill(self._pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        try:
            os.waitpid(self._pid, 0)
        except ChildProcessError:
            pass
        os.close(self._read)
        self._pid = 0
        if self._result is None:
            self._result = SearchResult(SearchStatus.STOPPED)


def _child(problem: SearchProblem, max_states: int, deadline: float | None, write: int,
           parent: int) -> None:
    """The forked child's work: search, write the pickled result, exit at once."""
    status = 0
    try:
        if hasattr(signal, "set_wakeup_fd"):
            try:  # the child must not write into the parent's wakeup pipe
                signal.set_wakeup_fd(-1)
            except ValueError:
                pass
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_DFL)
        outcome = astar(problem, max_states, deadline, should_stop=lambda: os.getppid() != parent)
        data = memoryview(pickle.dumps(outcome))
        while data:
            data = data[os.write(write, data):]
    except BaseException:  # noqa: BLE001 -- nothing may escape a forked child
        status = 1
    finally:
        os._exit(status)
