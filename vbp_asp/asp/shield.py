"""Signals while clingo may call back into Python.

clingo's Python bindings end the process with a C++ abort if one of their
callbacks raises: the logger, a propagator's ``init``, a model handler. Python
runs a signal's handler in the main thread at the next bytecode it executes,
and while the main thread is inside ``Control.ground`` or ``Control.solve``
that bytecode can be a callback's. A Ctrl-C there (``KeyboardInterrupt``), or
the CLI's SIGTERM handler, would then abort the process instead of stopping
it cleanly.

:func:`shielded` wraps such calls: while inside, SIGINT and SIGTERM only
record themselves; on the way out the handler that was in place runs once,
outside clingo, and raises as it would have. The time a signal waits is the
call's own (a grounding step; the CLI's watchdog ends a longer one, see
:mod:`vbp_asp.cli.deadline`). Signals whose handler is not Python's
(``SIG_DFL``, ``SIG_IGN``) are left alone, and so is every thread but the main
one, where Python runs no handlers.
"""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator
from types import FrameType

_SIGNALS = (signal.SIGINT, signal.SIGTERM)


@contextlib.contextmanager
def shielded() -> Iterator[None]:
    """While inside, SIGINT and SIGTERM are deferred to the block's end (see the
    module's docstring); nested blocks defer to the outermost one."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    pending: list[int] = []

    def defer(signum: int, frame: FrameType | None) -> None:
        pending.append(signum)

    previous = {}
    for signum in _SIGNALS:
        handler = signal.getsignal(signum)
        if callable(handler):
            previous[signum] = handler
            signal.signal(signum, defer)
    try:
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
        if pending:
            previous[pending[0]](pending[0], None)
