"""asp: TODO docstring."""
