"""The convergence verifier: the closed-loop graph and the one analysis of it."""
