"""The small types robust synthesis passes between its loop and its per-method extenders."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from btsynth.bt.nodes import Node


@dataclass(frozen=True)
class Left:
    """A world state a round could not give the tree anything (new) to do in, and why."""

    world: int
    reason: str


@dataclass(frozen=True)
class Growth:
    """What one round of extension did: the method's new state, how many chains (plans or
    regression chains) it added, and the uncovered worlds it could do nothing about."""

    state: Any
    added: int
    unit: str  # "plan" | "chain": what `added` counts
    left: tuple[Left, ...] = ()


@dataclass(frozen=True)
class RobustMethod:
    """One synthesis method's part in the robust loop.

    begin(task, request, regime) -> state: round 0 (the method's ordinary tree);
    tree(task, state) -> Node; extend(task, state, situations) -> Growth;
    details(state) -> the method's figures for `Synthesis.details`.
    """

    begin: Callable[..., Any]
    tree: Callable[..., Node]
    extend: Callable[..., Growth]
    details: Callable[[Any], tuple[tuple[str, str], ...]]
