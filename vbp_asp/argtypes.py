"""Argument types shared by the command lines (``vbp-asp`` and ``vbp-asp bench``).

Each is an argparse ``type=``: it turns the option's text into a number or
raises :class:`argparse.ArgumentTypeError`, whose message argparse puts in the
one-line option error (``error: argument --timeout: expected a positive number
of seconds, got '-3'``).
"""

from __future__ import annotations

import argparse
from collections.abc import Callable


def positive_float(text: str) -> float:
    """An argparse type: a number of seconds > 0."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, got '{text}'") from None
    if not value > 0:
        raise argparse.ArgumentTypeError(f"expected a positive number of seconds, got '{text}'")
    return value


def whole_number(minimum: int) -> Callable[[str], int]:
    """An argparse type: a whole number >= ``minimum``."""
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a whole number, got '{text}'") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(
                f"expected a whole number >= {minimum}, got '{text}'")
        return value
    return parse
