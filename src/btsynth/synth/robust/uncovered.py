"""Where a tree fails to converge: the recoverable situations robust synthesis must cover.

The verifier (`btsynth.verify.verifier`) decides convergence and shows the shortest
counterexample of each kind of violation. Counterexample-guided synthesis needs more:
*every* world state from which the tree does not converge, so that one round can cover them
all. The verifier's one analysis of the closed loop (`btsynth.verify.analysis`) sorts them
already, by the same rule as the verdict, and hands them over in `Verification.uncovered`:

- a **dead end** is a tick whose root returns FAILURE in a recoverable world state; the world
  it ends in is where the tree has nothing to do;
- a **livelock** configuration has a recoverable world and a nominal continuation (every
  skill succeeding, no disturbance) that never reaches goal-SUCCESS, nor runs into a dead end
  or a false success (its trouble is its own);
- a **false success** is a tick whose root returns SUCCESS while the goal does not hold (a
  fault of the tree's shape, which covering more states cannot repair);
- **stuck** configurations are all those with a recoverable world whose nominal continuation
  misses goal-SUCCESS (the "recoverable configurations from which it does not converge").

Unrecoverable world states (the goal cannot be reached from them with the domain's skills)
are listed separately: they are never the tree's fault.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

from btsynth.bt.nodes import Node
from btsynth.limits import MAX_CONFIGURATIONS
from btsynth.task.ground import GroundTask
from btsynth.task.regime import Regime
from btsynth.verify.verifier import Verification, verify


@dataclass(frozen=True)
class Situations:
    """The world states (sorted bitsets) from which a tree does not converge, by kind."""

    dead_ends: tuple[int, ...]  # recoverable worlds in which the root returns FAILURE
    dead_end_sources: tuple[int, ...]  # worlds the ticks that end in a dead end start from
    livelocks: tuple[int, ...]  # recoverable worlds of livelocked configurations
    false_successes: tuple[int, ...]  # worlds in which the root returns SUCCESS, goal false
    unrecoverable: tuple[int, ...]  # worlds met where the goal is out of reach
    stuck_configurations: int  # recoverable configurations that do not converge
    configurations: int  # configurations explored

    @property
    def to_cover(self) -> tuple[int, ...]:
        """The world states a synthesis round should give the tree something to do in: where
        the root fails, where the ticks that fail start (an action may complete and the tree
        fail in the same tick: acting differently there avoids it), and livelocks."""
        return tuple(sorted(set(self.dead_ends) | set(self.dead_end_sources)
                            | set(self.livelocks)))

    @property
    def clean(self) -> bool:
        return not (self.dead_ends or self.livelocks or self.false_successes)


def situations_of(result: Verification) -> Situations:
    """The uncovered situations of a verification, as its analysis sorted them."""
    u = result.uncovered
    return Situations(u.dead_ends, u.dead_end_sources, u.livelocks, u.false_successes,
                      u.unrecoverable, u.stuck_configurations, result.configurations)


def find_situations(task: GroundTask, tree: Node, regime: Regime,
                    max_configurations: int = MAX_CONFIGURATIONS,
                    deadline: float | None = None) -> Situations:
    """Every recoverable situation of the closed loop from which `tree` does not converge.
    LimitReached at `deadline` (time.monotonic())."""
    timeout = None if deadline is None else deadline - time.monotonic()
    return situations_of(verify(task, tree, regime, max_configurations, timeout=timeout))
