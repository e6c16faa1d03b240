"""btsynth: behavior trees from robot skill specifications, verified by exhaustive simulation."""

__version__ = "0.1.0"
