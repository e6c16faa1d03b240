"""The shared vocabulary of the pipeline: the regime and its settings' values, verdicts,
violation kinds, run outcomes and the words for what an action did during a tick
(docs/design.md §6).

String-valued enums: they compare equal to, format as, and serialize to JSON as the plain
strings the outputs have always carried ("converges", "dead_end", "success"...); where a
writer wants exactly `str` (networkx's GraphML, the generated tick code), `str(member)` or
`member.value` gives it. The tick status itself is `btsynth.bt.nodes.Status`
(BehaviorTree.CPP's values).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

from btsynth.errors import InputError

# The regime settings' values (docs/design.md §6), each from the weakest to the strongest: a
# later value checks more runs (`btsynth.task.regime` ranks them by this order). The spec
# readers refuse other values, the command line offers these as choices.


class Start(enum.StrEnum):
    """Where runs start."""

    INIT = "init"  # the initial state
    ALL = "all"  # every world state reachable in the domain


class Failures(enum.StrEnum):
    """Which skill outcomes besides success exist."""

    NONE = "none"  # skills always succeed
    DECLARED = "declared"  # the spec's declared failures
    ANY = "any"  # also "failed, no effect" for every skill


class Disturbances(enum.StrEnum):
    """Whether the spec's disturbances fire between ticks."""

    NONE = "none"
    DECLARED = "declared"


def values(vocabulary: type[enum.StrEnum]) -> tuple[str, ...]:
    """The plain strings of a vocabulary, in its order (for choices and messages)."""
    return tuple(member.value for member in vocabulary)


@dataclass(frozen=True)
class Regime:
    """The regime a tree is simulated or verified under, and the one a domain asks for in its
    `verify:` block (docs/design.md §6); `btsynth.task.regime` ranks and combines them."""

    start: str = Start.INIT
    failures: str = Failures.DECLARED
    disturbances: str = Disturbances.DECLARED

    def __post_init__(self) -> None:
        for value, vocabulary, what in ((self.start, Start, "start"),
                                        (self.failures, Failures, "failures"),
                                        (self.disturbances, Disturbances, "disturbances")):
            allowed = values(vocabulary)
            if value not in allowed:
                raise InputError(f"{what} regime must be one of {', '.join(allowed)}; "
                                 f"found {value!r}")

    @property
    def with_disturbances(self) -> bool:
        return self.disturbances == Disturbances.DECLARED

    def describe(self) -> str:
        return (f"from {self.start}, failures {self.failures}, "
                f"disturbances {self.disturbances}")


class Verdict(enum.StrEnum):
    """What the verifier proves about a tree."""

    CONVERGES = "converges"
    DOES_NOT_CONVERGE = "does_not_converge"


# a report's verdict cell when the verifier stopped at a limit, without a verdict
LIMIT_REACHED = "limit_reached"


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


class StepKind(enum.StrEnum):
    """What moves a run on by one step, in simulated runs and in counterexamples."""

    TICK = "tick"  # a tick of the tree
    DISTURBANCE = "disturbance"  # a disturbance, between ticks


# the names of the outcomes every action has besides its spec's declared failures
SUCCESS_OUTCOME = "success"  # outcome 0
NO_EFFECT_OUTCOME = "failed_no_effect"  # failures `any`: failed, with no effect


@dataclass(frozen=True)
class EventWords:
    """How an action event is written: `word` in simulation traces; in the verifier's
    counterexamples the word and, when there is one, the `reason` in parentheses."""

    word: str
    reason: str = ""

    @property
    def explained(self) -> str:
        return f"{self.word} ({self.reason})" if self.reason else self.word


class Event(enum.StrEnum):
    """What an action did during a tick: the first word of each entry of the tick engine's
    log, (event, action index) or (COMPLETE, action index, outcome index)."""

    START = "start"
    RUNNING = "running"
    COMPLETE = "complete"
    FAIL_START = "fail_start"
    FAIL_COMPLETE = "fail_complete"
    HALT = "halt"
    TICK = "tick"  # a condition was ticked (the scripted leaves of `btsynth.bt.scripted` only)


# how each event besides completing with an outcome is written
EVENTS: dict[str, EventWords] = {
    Event.START: EventWords("started"),
    Event.RUNNING: EventWords("running"),
    Event.FAIL_START: EventWords("failed at start", "preconditions false"),
    Event.FAIL_COMPLETE: EventWords("failed on completion", "preconditions no longer hold"),
    Event.HALT: EventWords("halted"),
}
