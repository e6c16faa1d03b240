"""The shared vocabulary of the pipeline's results: verdicts, violation kinds, run outcomes
and the words for what an action did during a tick (docs/design.md §6).

String-valued enums: they compare equal to, format as, and serialize to the plain strings
the JSON and text outputs have always carried ("converges", "dead_end", "success"...). The
tick status itself is `btsynth.bt.nodes.Status` (BehaviorTree.CPP's values).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass


class Verdict(enum.StrEnum):
    """What the verifier proves about a tree."""

    CONVERGES = "converges"
    DOES_NOT_CONVERGE = "does_not_converge"


class ViolationKind(enum.StrEnum):
    """Why a tree does not converge (docs/design.md §6)."""

    DEAD_END = "dead_end"  # the root fails in a state the goal can still be reached from
    FALSE_SUCCESS = "false_success"  # the root succeeds while the goal does not hold
    LIVELOCK = "livelock"  # runs that never end, without progress to the goal


class RunOutcome(enum.StrEnum):
    """How one simulated run ends."""

    SUCCESS = "success"  # the root succeeded and the goal holds
    FAILED = "failed"  # the root failed
    FALSE_SUCCESS = "false_success"  # the root succeeded, the goal does not hold
    TIMEOUT = "timeout"  # still running after the tick limit


@dataclass(frozen=True)
class EventWords:
    """How an action event is written: `word` in simulation traces; in the verifier's
    counterexamples the word and, when there is one, the `reason` in parentheses."""

    word: str
    reason: str = ""

    @property
    def explained(self) -> str:
        return f"{self.word} ({self.reason})" if self.reason else self.word


# what an action did during a tick (the tick engine's log), besides completing with an outcome
EVENTS: dict[str, EventWords] = {
    "start": EventWords("started"),
    "running": EventWords("running"),
    "fail_start": EventWords("failed at start", "preconditions false"),
    "fail_complete": EventWords("failed on completion", "preconditions no longer hold"),
    "halt": EventWords("halted"),
}
