"""task: TODO docstring."""
