"""vbp: TODO docstring."""
