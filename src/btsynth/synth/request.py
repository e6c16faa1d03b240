"""The one option record of the synthesis layer: everything `generate` may be asked.

Each method reads the fields that apply to it; the command line fills them from its flags.
"""

from __future__ import annotations

import time
from typing import NamedTuple

from btsynth.limits import MAX_CONFIGURATIONS, MAX_SEARCH_NODES, MAX_TREE_NODES

DEFAULT_PLANNER = "fast-downward"  # the unified-planning OneshotPlanner engine used by default
DEFAULT_SHAPE = "rldc"
SPENT_TIMEOUT = 1e-9  # seconds: what a request's timeout becomes when its budget is spent


class Request(NamedTuple):
    """What to synthesize and how; None: the method's default."""

    method: str = "backchain"
    engine: str | None = None  # planner method: the unified-planning engine
    shape: str | None = None  # planner method: `registry.SHAPES`
    timeout: float | None = None  # seconds for the whole synthesis, planner calls included
    complete: bool = False
    # robust synthesis (`btsynth.synth.robust.loop`): verify, cover what does not converge, repeat
    robust: bool = False
    start: str | None = None  # regime; None: the spec's `verify:` block, else the defaults
    failures: str | None = None
    disturbances: str | None = None
    max_rounds: int | None = None  # None: limits.MAX_ROUNDS
    max_nodes: int | None = MAX_TREE_NODES  # the largest tree any method may build
    max_search_nodes: int = MAX_SEARCH_NODES  # backward chaining's search budget
    max_configurations: int = MAX_CONFIGURATIONS  # each verification of robust synthesis

    def describe(self) -> str:
        """'planner/rldc/robust': the method and what it was asked beyond its defaults."""
        parts = (self.method, self.engine, self.shape, "complete" if self.complete else None,
                 "robust" if self.robust else None,
                 f"from {self.start}" if self.start else None,
                 f"failures {self.failures}" if self.failures else None,
                 f"disturbances {self.disturbances}" if self.disturbances else None)
        return "/".join(p for p in parts if p)

    def drawn_since(self, began: float) -> Request:
        """This request with the time since `began` (time.monotonic()) taken off its
        timeout: the caller's work before the method starts (importing it, the planner's
        libraries with it) draws on the same budget. A spent budget stays positive, so that
        the method reports it as its own limit."""
        if self.timeout is None:
            return self
        left = self.timeout - (time.monotonic() - began)
        return self._replace(timeout=max(left, SPENT_TIMEOUT))

    @property
    def planner(self) -> str:
        return self.engine or DEFAULT_PLANNER

    @property
    def planner_shape(self) -> str:
        return self.shape or DEFAULT_SHAPE
