"""What every synthesis method returns."""

from __future__ import annotations

from dataclasses import dataclass, field

from btsynth.bt.nodes import Node, size
from btsynth.errors import LimitReached

DEFAULT_MAX_NODES = 200_000  # `generate --max-nodes`: the largest tree synthesis may build
DEFAULT_MAX_ROUNDS = 20  # robust synthesis: extension rounds allowed


@dataclass(frozen=True)
class Synthesis:
    method: str  # "backchain" | "planner" (shape in `details`)
    tree: Node
    seconds: float
    # e.g. (("planner", "fast-downward"), ("plan_length", "4"))
    details: tuple[tuple[str, str], ...] = field(default=())


def within_size(tree: Node, max_nodes: int | None, stage: str = "synthesis") -> Node:
    """`tree`, unless it has more nodes than `max_nodes` allows (LimitReached, exit 1)."""
    nodes = size(tree)
    if max_nodes is not None and nodes > max_nodes:
        raise LimitReached(f"limit reached: {stage} built a tree of {nodes:,} nodes, more than "
                           f"--max-nodes {max_nodes:,}")
    return tree
