"""The real BehaviorTree.CPP v4 engine (through `behaviortreepy`) running our trees.

Used by the differential test and the tick benchmark to check and measure our engine
against the reference; needs the `test` extra (behaviortreepy). Every domain leaf becomes
its own registered node kind `L<i>` (i = its pre-order number among the domain leaves), whose
Python callbacks receive i.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

from btsynth.bt.nodes import BUILTINS, Category, Node, Status
from btsynth.bt.xml import write_xml

ConditionFn = Callable[[int], int]  # leaf index -> status
StartFn = Callable[[int], int]
RunningFn = Callable[[int], int]
HaltedFn = Callable[[int], None]


def leaf_labels(tree: Node) -> Node:
    """The tree with every domain leaf i (pre-order) turned into a port-less node of kind
    and name `L<i>`, so that each leaf gets its own registered callback."""
    counter = [0]

    def relabel(node: Node) -> Node:
        if node.kind not in BUILTINS and node.category in (Category.CONDITION, Category.ACTION):
            counter[0] += 1
            label = f"L{counter[0] - 1}"
            return Node(label, node.category, (), (), label)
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
        to_cpp = (None, btcpp.NodeStatus.RUNNING, btcpp.NodeStatus.SUCCESS,
                  btcpp.NodeStatus.FAILURE)  # indexed by our status value
        labelled = leaf_labels(tree)
        leaves = [n for n in labelled.walk()
                  if n.kind not in BUILTINS and n.category in (Category.CONDITION, Category.ACTION)]
        factory = btcpp.BehaviorTreeFactory()
        for index, leaf in enumerate(leaves):
            if leaf.category is Category.CONDITION:
                factory.register_simple_condition(
                    leaf.kind, lambda node, i=index: to_cpp[condition(i)])
            else:
                factory.register_simple_stateful_action(
                    leaf.kind, lambda node, i=index: to_cpp[start(i)],
                    lambda node, i=index: to_cpp[running(i)],
                    lambda node, i=index: halted(i))
        self._factory = factory  # keeps the callbacks alive with the tree
        self._tree = factory.create_tree_from_text(write_xml(labelled))

    def tick(self) -> Status:
        return self._status[self._tree.tick_exactly_once()]

    def halt(self) -> None:
        self._tree.halt_tree()
