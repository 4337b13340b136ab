"""The fuzzer of the command line: seeded mutations of the shipped inputs (SPEC §9).

Takes: a case count (or case indices to replay), a seed, the ``--timeout`` of
each plan, worker processes (``python -m vbp_asp.fuzz``); the shipped kitchen
files and the small IPC instances of ``shared/benchmarks`` as inputs.
Gives: per case a verdict (plan, status, error, rejected, ok or failure) on
what ``vbp-asp`` did with the mutated files, a summary with counts and every
failure with its case, and exit 1 if any case failed.

- ``run``: the runner (``run_fuzz``, ``main``): cases to workers, a watchdog, the report.
- ``targets``: the input sets a case starts from.
- ``mutations``: seeded edits of a file's bytes, tokens, brackets and names.
- ``cases``: one case from (seed, index): mutated files and command lines.
- ``worker``: worker processes running ``vbp_asp.cli.main`` in process, output captured.
- ``verdict``: a case's runs judged against the contract of SPEC §9.
"""
