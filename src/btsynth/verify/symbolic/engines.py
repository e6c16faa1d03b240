"""The choice of verification engine: explicit (one configuration at a time), symbolic
(sets of configurations as BDDs), or auto.

`auto` runs the explicit engine, which is faster on small state spaces, and switches to
the symbolic one when the explicit search stops at its configuration limit (with the time
that is left, when there is a time limit). Both engines give the same verdict, figures and
shortest counterexample length; the result says which one ran.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

from btsynth.bt.nodes import Node
from btsynth.errors import InputError, LimitReached
from btsynth.limits import MAX_CONFIGURATIONS
from btsynth.progress import Progress
from btsynth.task.ground import GroundTask
from btsynth.task.regime import Regime
from btsynth.verify.verifier import Verification, verify

ENGINES = ("explicit", "symbolic", "auto")


@dataclass(frozen=True)
class EngineResult:
    verification: Verification
    engine: str  # the engine that gave the verdict: explicit | symbolic

    def to_json(self) -> dict:
        return {**self.verification.to_json(), "engine": self.engine}


def verify_with(engine: str, task: GroundTask, tree: Node, regime: Regime | None = None,
                max_configurations: int = MAX_CONFIGURATIONS,
                source: str | None = None, timeout: float | None = None,
                progress: Progress | None = None) -> EngineResult:
    """Verify with `engine` (one of ENGINES). The configuration limit bounds the explicit
    search only; the time limit bounds both (all of `auto` together); `progress` hears
    from the engine that runs."""
    regime = Regime() if regime is None else regime
    if engine not in ENGINES:
        raise InputError(f"engine must be one of {', '.join(ENGINES)}; found {engine!r}")
    if engine == "symbolic":
        return EngineResult(_symbolic(task, tree, regime, source, timeout, progress),
                            "symbolic")
    began = time.monotonic()
    try:
        return EngineResult(verify(task, tree, regime, max_configurations, source, timeout,
                                   progress), "explicit")
    except LimitReached:
        if engine == "explicit":
            raise
        remaining = None if timeout is None else timeout - (time.monotonic() - began)
        if remaining is not None and remaining <= 0:
            raise
    return EngineResult(_symbolic(task, tree, regime, source, remaining, progress),
                        "symbolic")


def _symbolic(task: GroundTask, tree: Node, regime: Regime, source: str | None,
              timeout: float | None, progress: Progress | None) -> Verification:
    # imported here: dd (and networkx, which dd imports) take longer to load than most
    # explicit verifications take to run
    from btsynth.verify.symbolic.engine import verify_symbolic
    return verify_symbolic(task, tree, regime, source, timeout, progress)
