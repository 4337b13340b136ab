"""``python -m vbp_asp.bench``: the same as ``vbp-asp bench`` (:func:`vbp_asp.bench.run.command`)."""

import sys

from vbp_asp.bench.run import command

sys.exit(command(sys.argv[1:]))
