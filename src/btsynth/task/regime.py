"""The regime a tree is simulated or verified under (docs/design.md §6, §8): its settings'
ranks, the domain's regime with flags over it, and how one regime is weaker than another.
The record itself, `Regime`, lives with the vocabulary in `btsynth.common`, below the spec
that carries one in its `verify:` block.

A regime says where runs start (`init`: the initial state; `all`: every world state reachable
in the domain), which skill outcomes exist (`none`: skills always succeed; `declared`: success
and the spec's declared failures; `any`: also "failed, no effect" for every skill), and whether
the spec's disturbances fire between ticks. A domain may ask for its own defaults in a
`verify:` block; command-line flags override them one by one.
"""

from __future__ import annotations

from btsynth.common import Disturbances, Failures, Regime, Start, values
from btsynth.domain.model import Spec

__all__ = ["DISTURBANCES", "FAILURES", "SETTINGS", "STARTS", "Regime", "rank", "regime_for",
           "weakenings"]

# Each setting's values from the weakest to the strongest (`btsynth.common`): a later value
# checks more runs, and a value's rank is its index.
STARTS = values(Start)
FAILURES = values(Failures)
DISTURBANCES = values(Disturbances)
SETTINGS = (("start", STARTS), ("failures", FAILURES), ("disturbances", DISTURBANCES))


def regime_for(spec: Spec, start: str | None = None, failures: str | None = None,
               disturbances: str | None = None) -> Regime:
    """The spec's `verify:` block (else the defaults: from init, failures and disturbances
    declared), overridden by the given settings."""
    default = spec.verify or Regime()
    return Regime(start if start is not None else default.start,
                  failures if failures is not None else default.failures,
                  disturbances if disturbances is not None else default.disturbances)


def rank(setting: str, value: str) -> int:
    """How strong `value` is for `setting` ("start", "failures", "disturbances")."""
    return dict(SETTINGS)[setting].index(value)


def weakenings(regime: Regime, than: Regime) -> tuple[tuple[str, str, str], ...]:
    """(setting, value in `regime`, value in `than`) for each setting in which `regime`
    checks fewer runs than `than`."""
    return tuple((setting, getattr(regime, setting), getattr(than, setting))
                 for setting, _ in SETTINGS
                 if rank(setting, getattr(regime, setting)) < rank(setting, getattr(than, setting)))
