"""Counterexample-guided rounds: re-synthesis until the verifier is satisfied."""
