"""The outcome model shared by the simulation engines: which outcomes an action has under a
failure regime, their probabilities, and how one random number picks one."""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from btsynth.common import EVENTS, NO_EFFECT_OUTCOME, SUCCESS_OUTCOME, Failures
from btsynth.errors import InputError
from btsynth.task.ground import GroundSkill

DEFAULT_FAILURE_PROBABILITY = 0.1
DEFAULT_DISTURBANCE_PROBABILITY = 0.05


Draw = Callable[[Sequence[float]], int]


@dataclass(frozen=True)
class Probabilities:
    """Defaults for outcomes and disturbances that the spec gives no probability."""

    failure: float = DEFAULT_FAILURE_PROBABILITY  # shared by a skill's undeclared failures
    disturbance: float = DEFAULT_DISTURBANCE_PROBABILITY  # per applicable disturbance, per tick

    def __post_init__(self) -> None:
        for what, p in (("failure", self.failure), ("disturbance", self.disturbance)):
            if not 0.0 <= p <= 1.0:
                raise InputError(f"`{what}_probability` must be between 0 and 1; found {p}")


def outcome_names(skill: GroundSkill | None, failures: str) -> tuple[str, ...]:
    """The outcomes of a ground skill under a failure regime; 0 is success."""
    names = [SUCCESS_OUTCOME]
    if skill is not None and failures != Failures.NONE:
        names += [f.name for f in skill.failures]
    if failures == Failures.ANY:
        names.append(NO_EFFECT_OUTCOME)
    return tuple(names)


def outcome_weights(skill: GroundSkill | None, names: Sequence[str],
                    probabilities: Probabilities) -> tuple[float, ...]:
    """Probability of each named outcome: declared ones from the spec, the rest share
    `probabilities.failure`; success gets what is left."""
    declared = {f.name: f.probability for f in (skill.failures if skill else ())
                if f.probability is not None}
    undeclared = [n for n in names[1:] if n not in declared]
    share = probabilities.failure / len(undeclared) if undeclared else 0.0
    failures = [declared.get(n, share) for n in names[1:]]
    success = 1.0 - sum(failures)
    if success < -1e-9:
        what = skill.name if skill else "an action"
        raise InputError(f"failure probabilities of {what} add up to {sum(failures):.3f}; "
                         f"expected at most 1")
    return (max(success, 0.0), *failures)


def draw_index(rng: random.Random, weights: Sequence[float]) -> int:
    """One random number, mapped to an index by the cumulative weights."""
    r = rng.random() * sum(weights) if sum(weights) > 1.0 else rng.random()
    total = 0.0
    for i, w in enumerate(weights):
        total += w
        if r < total:
            return i
    return len(weights) - 1


# the simulation traces' words for the tick engine's action events (one table: `common.EVENTS`)
EVENT_WORDS = {kind: words.word for kind, words in EVENTS.items()}
