"""Skill specifications: the model, and the loaders that produce it."""
