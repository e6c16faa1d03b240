"""The ground task: grounding, the regime, the world state space and its recoverability."""
