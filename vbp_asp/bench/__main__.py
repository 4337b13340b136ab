"""``python -m vbp_asp.bench``: the same as ``vbp-asp bench``."""

import sys

from vbp_asp.bench.run import main
from vbp_asp.errors import VbpError

try:
    sys.exit(main(sys.argv[1:]))
except VbpError as exc:
    print(exc.render(), file=sys.stderr)
    sys.exit(30)
