"""cli: TODO docstring."""

from vbp_asp.cli.main import main

__all__ = ["main"]
