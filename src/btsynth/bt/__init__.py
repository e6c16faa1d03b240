"""Behavior trees: the node model, BehaviorTree.CPP v4 XML, the tick engine, pictures."""
