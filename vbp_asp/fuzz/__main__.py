"""``python -m vbp_asp.fuzz``: the mutation fuzzer of the command line."""

import os
import sys

os.environ.setdefault("PYTHONHASHSEED", "0")

from vbp_asp.fuzz.run import main  # noqa: E402  (after the hash seed is fixed)

sys.exit(main())
