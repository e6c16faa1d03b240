"""What every synthesis method returns."""

from __future__ import annotations

from dataclasses import dataclass, field

from btsynth.bt.nodes import Node


@dataclass(frozen=True)
class Synthesis:
    method: str  # "backchain" | "planner" (shape in `details`)
    tree: Node
    seconds: float
    details: tuple[tuple[str, str], ...] = field(default=())  # e.g. (("planner", "fast-downward"), ("plan_length", "4"))
