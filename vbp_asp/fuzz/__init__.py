"""fuzz: TODO docstring."""
