"""Running trees: the tick engine bound to a world, Monte-Carlo runs, BehaviorTree.CPP."""
