"""solver: TODO docstring."""
