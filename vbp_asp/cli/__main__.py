"""``python -m vbp_asp.cli``: the ``vbp-asp`` command."""

import sys

from vbp_asp.cli.main import main

sys.exit(main())
