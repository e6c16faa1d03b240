"""The real BehaviorTree.CPP v4 engine (through `behaviortreepy`) running our trees.

Used by the differential test and the tick benchmark to check and measure our engine
against the reference; needs the `test` extra (behaviortreepy). Leaves are Python callbacks
registered per node kind; they receive the leaf's index (its pre-order number among the
domain leaves, carried in the node's `name` as given by `leaf_labels`).
"""

from __future__ import annotations

from dataclasses import replace
from typing import Callable

from btsynth.bt.nodes import BUILTINS, Category, Node, Status
from btsynth.bt.xml import write_xml

ConditionFn = Callable[[int], int]  # leaf index -> status
StartFn = Callable[[int], int]
RunningFn = Callable[[int], int]
HaltedFn = Callable[[int], None]


def leaf_labels(tree: Node) -> Node:
    """The tree with every domain leaf stripped of ports and named `L<i>` (pre-order)."""
    counter = [0]

    def relabel(node: Node) -> Node:
        if node.kind not in BUILTINS and node.category in (Category.CONDITION, Category.ACTION):
            counter[0] += 1
            return Node(node.kind, node.category, (), (), f"L{counter[0] - 1}")
        if not node.children:
            return node
        return replace(node, children=tuple(relabel(c) for c in node.children), meta=())
    return relabel(tree)


class ReferenceTree:
    """A BehaviorTree.CPP tree whose domain leaves call back into Python."""

    def __init__(self, tree: Node, condition: ConditionFn, start: StartFn,
                 running: RunningFn, halted: HaltedFn):
        import behaviortreepy as btcpp  # test extra only

        self._status = {btcpp.NodeStatus.RUNNING: Status.RUNNING,
                        btcpp.NodeStatus.SUCCESS: Status.SUCCESS,
                        btcpp.NodeStatus.FAILURE: Status.FAILURE,
                        btcpp.NodeStatus.IDLE: Status.IDLE}
        to_cpp = {int(Status.RUNNING): btcpp.NodeStatus.RUNNING,
                  int(Status.SUCCESS): btcpp.NodeStatus.SUCCESS,
                  int(Status.FAILURE): btcpp.NodeStatus.FAILURE}
        labelled = leaf_labels(tree)
        kinds = {(n.kind, n.category) for n in labelled.walk()
                 if n.kind not in BUILTINS and n.category in (Category.CONDITION, Category.ACTION)}
        factory = btcpp.BehaviorTreeFactory()

        def index(node) -> int:
            return int(node.name()[1:])

        for kind, category in sorted(kinds, key=lambda kc: kc[0]):
            if category is Category.CONDITION:
                factory.register_simple_condition(
                    kind, lambda node: to_cpp[int(condition(index(node)))])
            else:
                factory.register_simple_stateful_action(
                    kind, lambda node: to_cpp[int(start(index(node)))],
                    lambda node: to_cpp[int(running(index(node)))],
                    lambda node: halted(index(node)))
        self._factory = factory  # keeps the callbacks alive with the tree
        self._tree = factory.create_tree_from_text(write_xml(labelled))

    def tick(self) -> Status:
        return self._status[self._tree.tick_exactly_once()]

    def halt(self) -> None:
        self._tree.halt_tree()
