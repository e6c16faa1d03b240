"""Backward chaining: PPA trees by regression, contingencies, reachability."""
