"""The immutable behavior-tree node model (docs/design.md §4).

One `Node` class for every kind. `kind` is the BehaviorTree.CPP node ID: a built-in
("Sequence", "ReactiveFallback", "Inverter", ...) or a domain node ID ("RobotAt", "MoveTo").
`ports` are the XML attributes that BehaviorTree.CPP reads, in order; `meta` are our `_`
attributes (provenance: which skill, goal, contingency or plan step a node stands for), which
BehaviorTree.CPP ignores.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field


class Status(enum.IntEnum):
    """The one status enum; values match BehaviorTree.CPP's NodeStatus."""

    IDLE = 0
    RUNNING = 1
    SUCCESS = 2
    FAILURE = 3


class Category(enum.Enum):
    CONTROL = "Control"
    DECORATOR = "Decorator"
    CONDITION = "Condition"
    ACTION = "Action"
    SUBTREE = "SubTree"


# Built-in node kinds: kind -> (category, allowed ports with defaults, in order)
BUILTINS: dict[str, tuple[Category, tuple[tuple[str, str], ...]]] = {
    "Sequence": (Category.CONTROL, ()),
    "SequenceWithMemory": (Category.CONTROL, ()),
    "ReactiveSequence": (Category.CONTROL, ()),
    "Fallback": (Category.CONTROL, ()),
    "ReactiveFallback": (Category.CONTROL, ()),
    "Parallel": (Category.CONTROL, (("success_count", "-1"), ("failure_count", "1"))),
    "Inverter": (Category.DECORATOR, ()),
    "ForceSuccess": (Category.DECORATOR, ()),
    "ForceFailure": (Category.DECORATOR, ()),
    "RetryUntilSuccessful": (Category.DECORATOR, (("num_attempts", "-1"),)),
    "Repeat": (Category.DECORATOR, (("num_cycles", "-1"),)),
    "KeepRunningUntilFailure": (Category.DECORATOR, ()),
    "AlwaysSuccess": (Category.ACTION, ()),
    "AlwaysFailure": (Category.ACTION, ()),
    "SubTree": (Category.SUBTREE, (("ID", ""),)),
}


@dataclass(frozen=True)
class Node:
    kind: str
    category: Category
    children: tuple[Node, ...] = ()
    ports: tuple[tuple[str, str], ...] = ()
    name: str | None = None
    meta: tuple[tuple[str, str], ...] = ()
    # where the node was read (its XML element's line); not part of what a node is
    line: int | None = field(default=None, compare=False)

    @property
    def is_leaf(self) -> bool:
        return self.category in (Category.CONDITION, Category.ACTION)

    def port(self, key: str, default: str | None = None) -> str | None:
        for k, v in self.ports:
            if k == key:
                return v
        return default

    def meta_value(self, key: str, default: str | None = None) -> str | None:
        for k, v in self.meta:
            if k == key:
                return v
        return default

    def walk(self):
        """Pre-order iteration over this subtree."""
        stack = [self]
        while stack:
            node = stack.pop()
            yield node
            stack.extend(reversed(node.children))


def control(kind: str, *children: Node, name: str | None = None,
            meta: tuple[tuple[str, str], ...] = (), **ports: str) -> Node:
    """A built-in control, decorator or leaf node; `ports` are e.g. num_attempts="3"."""
    category, _ = BUILTINS[kind]
    return Node(kind, category, tuple(children), tuple((k, str(v)) for k, v in ports.items()),
                name, meta)


def size(node: Node) -> int:
    return sum(1 for _ in node.walk())


def depth(node: Node) -> int:
    """Levels of the tree (a leaf: 1); iterative, for trees hundreds of levels deep."""
    deepest = 0
    stack = [(node, 1)]
    while stack:
        current, level = stack.pop()
        deepest = max(deepest, level)
        stack.extend((child, level + 1) for child in current.children)
    return deepest
