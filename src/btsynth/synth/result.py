"""What every synthesis method returns."""

from __future__ import annotations

from typing import NamedTuple

from btsynth.bt.nodes import Node, size
from btsynth.errors import LimitReached


class Synthesis(NamedTuple):
    method: str  # "backchain" | "planner" (shape in `details`)
    tree: Node
    seconds: float
    # e.g. (("planner", "fast-downward"), ("plan_length", "4"))
    details: tuple[tuple[str, str], ...] = ()
    report: tuple[str, ...] = ()  # lines for the user after the tree (robust synthesis)

    def with_report(self, *lines: str) -> Synthesis:
        return self._replace(report=self.report + lines)


def within_size(tree: Node, max_nodes: int | None, stage: str = "synthesis") -> Node:
    """`tree`, unless it has more nodes than `max_nodes` allows (LimitReached, exit 1)."""
    nodes = size(tree)
    if max_nodes is not None and nodes > max_nodes:
        raise LimitReached(f"limit reached: {stage} built a tree of {nodes:,} nodes, more than "
                           f"`max_nodes` {max_nodes:,}", "max_nodes")
    return tree
