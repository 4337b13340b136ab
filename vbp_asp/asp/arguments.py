"""clingo's command-line options as vbp-asp takes them (``--clingo``)."""

from __future__ import annotations

from collections.abc import Sequence

import clingo

from vbp_asp.asp.shield import shielded
from vbp_asp.errors import OptionError


def check_clingo_arguments(arguments: Sequence[str]) -> None:
    """OptionError with clingo's own message if clingo refuses ``arguments`` (an
    unknown option, or one of the clingo application's, such as ``--outf``, that
    its Control does not take), so a bad ``--clingo`` is an input error."""
    if not arguments:
        return
    try:
        with shielded():
            clingo.Control(list(arguments), logger=lambda code, message: None)
    except RuntimeError as exc:
        message = str(exc).removeprefix("In context '<libclingo>': ").strip()
        raise OptionError(f"--clingo: clingo refuses {' '.join(arguments)!r}: {message}") \
            from None
