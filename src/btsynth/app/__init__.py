"""Whole jobs built on the stages: comparing methods, the repository gate."""
