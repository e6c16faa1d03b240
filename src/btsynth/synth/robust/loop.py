"""Counterexample-guided robust synthesis (docs/design.md §5, §6): trees that converge under every
declared failure and disturbance, from every recoverable state they can lead to.

The loop, for either method (`registry.ROBUST_METHODS`):

1. round 0: the method's ordinary tree;
2. verify it under the requested regime (`btsynth.verify.verifier`); it converges: done;
3. otherwise take every recoverable situation it does not converge from, as the verifier's
   analysis sorted them (`uncovered.py`: the worlds where the root fails, and those of
   livelocked configurations), and extend the tree so that they are covered: a regression
   chain from each (backchain), or a planner call from each, its RLDC chain merged into the
   existing one (planner);
4. verify again. Stop when it converges, when a round adds nothing (no progress: the
   situations left are named, with the reason), or at `max_rounds` / the timeout.

Unrecoverable states (the goal cannot be reached from them) are reported, never counted as
the tree's fault. Every round is handed to `on_round` (the CLI prints it on stderr).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, replace

from btsynth import registry
from btsynth.bt.nodes import Node, size
from btsynth.common import Verdict
from btsynth.errors import InputError, LimitReached, NotCovered
from btsynth.limits import MAX_CONFIGURATIONS, MAX_ROUNDS
from btsynth.synth.result import Synthesis, within_size
from btsynth.synth.robust.records import Growth, Left, RobustMethod
from btsynth.synth.robust.uncovered import Situations, situations_of
from btsynth.task.ground import GroundTask
from btsynth.task.regime import Regime, regime_for
from btsynth.verify.verifier import Verification, verify

EXAMPLES = 5  # uncovered worlds named in a round line or an error message

@dataclass(frozen=True)
class Round:
    """One verify-and-extend round."""

    number: int  # 0: the method's ordinary tree
    nodes: int  # size of the tree verified in this round
    verdict: str
    configurations: int
    region_of_attraction: int
    states_considered: int
    uncovered_configurations: int = 0  # recoverable configurations that do not converge
    dead_ends: tuple[int, ...] = ()  # worlds where the root fails (sorted bitsets)
    livelocks: tuple[int, ...] = ()
    added: int = 0  # chains / plans added after this round
    unit: str = ""
    nodes_added: int = 0
    seconds: float = 0.0

    @property
    def uncovered_worlds(self) -> tuple[int, ...]:
        return tuple(sorted(set(self.dead_ends) | set(self.livelocks)))


@dataclass(frozen=True)
class RobustResult:
    synthesis: Synthesis
    regime: Regime
    rounds: tuple[Round, ...]
    verification: Verification  # the last round's: converges

    @property
    def growth(self) -> int:
        """Nodes added to the method's ordinary tree."""
        return self.rounds[-1].nodes - self.rounds[0].nodes


def request_regime(task: GroundTask, request) -> Regime:
    """The regime flags of the request over the spec's `verify:` block (else the defaults:
    from init, declared failures, declared disturbances)."""
    return regime_for(task.spec, request.start, request.failures, request.disturbances)


def _plural(n: int, word: str) -> str:
    return f"{n} {word}" + ("" if n == 1 else "s")


def _examples(task: GroundTask, worlds) -> str:
    worlds = tuple(worlds)
    shown = "; ".join(f"({task.describe(w)})" for w in worlds[:EXAMPLES])
    more = f"; and {len(worlds) - EXAMPLES} more" if len(worlds) > EXAMPLES else ""
    return shown + more


def describe_round(task: GroundTask, r: Round) -> str:
    """The round's line on stderr."""
    head = f"round {r.number}: {r.nodes} nodes, "
    if r.verdict == Verdict.CONVERGES:
        return (head + f"converges ({r.configurations} configurations; reaches the goal from "
                       f"{r.region_of_attraction} of {r.states_considered} start states)")
    uncovered = r.uncovered_worlds
    text = (head + f"{_plural(r.uncovered_configurations, 'uncovered configuration')} in "
                   f"{_plural(len(uncovered), 'recoverable state')} "
                   f"(dead ends: {len(r.dead_ends)}, livelocks: {len(r.livelocks)}): "
                   f"{_examples(task, uncovered)}")
    if r.unit:
        text += f"; added {_plural(r.added, r.unit)}, {r.nodes_added:+d} nodes"
    return text


def _left_text(task: GroundTask, left: tuple[Left, ...]) -> str:
    lines = [f"  ({task.describe(g.world)}): {g.reason}" for g in left[:EXAMPLES]]
    if len(left) > EXAMPLES:
        lines.append(f"  and {len(left) - EXAMPLES} more")
    return "\n".join(lines)


def _stop_message(task: GroundTask, label: str, why: str, result: Verification,
                  worlds: tuple[int, ...], left: tuple[Left, ...] = ()) -> str:
    head = (f"robust synthesis ({label}, {result.regime.describe()}) stopped: {why}; "
            f"{_plural(len(worlds), 'recoverable state')} not covered")
    if left:
        body = _left_text(task, left)
    else:
        body = "  " + _examples(task, worlds).replace("; ", "\n  ")
    first = result.violations[0].explanation if result.violations else ""
    return f"{head}:\n{body}" + (f"\nverifier: {first}" if first else "")


@dataclass(frozen=True)
class _Loop:
    """What does not change between rounds."""

    task: GroundTask
    method: RobustMethod
    label: str
    regime: Regime
    max_rounds: int
    max_configurations: int
    deadline: float | None
    on_round: Callable[[Round], None] | None
    max_nodes: int | None = None

    def report(self, r: Round) -> None:
        if self.on_round is not None:
            self.on_round(r)


def _seconds_left(loop: _Loop) -> float | None:
    """What is left of the one budget of the whole synthesis, for the verifier."""
    return None if loop.deadline is None else loop.deadline - time.monotonic()


def _round(loop: _Loop, number: int, tree: Node, began: float) -> tuple[Round, Verification]:
    result = verify(loop.task, tree, loop.regime, loop.max_configurations,
                    timeout=_seconds_left(loop))
    return Round(number, size(tree), result.verdict, result.configurations,
                 result.region_of_attraction, result.states_considered,
                 seconds=time.perf_counter() - began), result


def _situations(loop: _Loop, result: Verification) -> Situations:
    situations = situations_of(result)
    if situations.false_successes:
        raise NotCovered(_stop_message(
            loop.task, loop.label, "the tree returns SUCCESS while the goal does not hold, "
            "which covering more states cannot repair", result, situations.false_successes))
    if not situations.to_cover:
        raise NotCovered(_stop_message(loop.task, loop.label, "the verifier's violation is "
                                       "not in any state a new chain could cover", result, ()))
    return situations


def _check_limits(loop: _Loop, number: int, result: Verification, worlds) -> None:
    if number >= loop.max_rounds:
        raise LimitReached(_stop_message(loop.task, loop.label, f"limit reached: "
                                         f"{_plural(loop.max_rounds, 'round')} (`max_rounds`)",
                                         result, worlds), "max_rounds")
    if loop.deadline is not None and time.monotonic() > loop.deadline:
        raise LimitReached(_stop_message(loop.task, loop.label, "limit reached: the "
                                         "`timeout` budget is spent", result, worlds),
                           "timeout")


def _with_growth(r: Round, situations: Situations, growth: Growth, nodes_after: int) -> Round:
    return replace(r, uncovered_configurations=situations.stuck_configurations,
                   dead_ends=situations.dead_ends, livelocks=situations.livelocks,
                   added=growth.added, unit=growth.unit, nodes_added=nodes_after - r.nodes)


def _run(loop: _Loop, state) -> tuple[object, Node, tuple[Round, ...], Verification]:
    task, method = loop.task, loop.method
    rounds: list[Round] = []
    current = within_size(method.tree(task, state), loop.max_nodes, "synthesis")
    for number in range(loop.max_rounds + 1):
        began = time.perf_counter()
        r, result = _round(loop, number, current, began)
        if result.converges:
            loop.report(r)
            rounds.append(r)
            return state, current, tuple(rounds), result
        situations = _situations(loop, result)
        _check_limits(loop, number, result, situations.to_cover)
        growth = method.extend(task, state, situations)
        grown = within_size(method.tree(task, growth.state), loop.max_nodes,
                            f"robust round {number}")
        r = _with_growth(r, situations, growth, size(grown))
        loop.report(r)
        rounds.append(r)
        if growth.added == 0:
            raise NotCovered(_stop_message(task, loop.label, f"no progress in round {number}",
                                           result, situations.to_cover, growth.left))
        state, current = growth.state, grown
    raise AssertionError("unreachable: the last round either converges or stops")


def synthesize_robust(task: GroundTask, request,
                      on_round: Callable[[Round], None] | None = None,
                      max_configurations: int = MAX_CONFIGURATIONS) -> RobustResult:
    """A tree for `request.method` that the verifier proves convergent under the request's
    regime (`request_regime`), grown round by round from the method's ordinary tree.

    Raises NotCovered (no progress: the message names each recoverable state left and why)
    or LimitReached (`request.max_rounds`, `request.timeout`, verifier configurations), both
    exit 1; the method's own errors (NoTreeError, ToolError, InputError) pass through.
    """
    loaded = time.monotonic()
    method: RobustMethod = registry.load(registry.ROBUST_METHODS, request.method, "method")
    request = request.drawn_since(loaded)  # importing the method draws on the budget
    max_rounds = MAX_ROUNDS if request.max_rounds is None else request.max_rounds
    if max_rounds < 0:
        raise InputError(f"`max_rounds` must be 0 or more; found {max_rounds}")
    began = time.perf_counter()
    regime = request_regime(task, request)
    deadline = None if request.timeout is None else time.monotonic() + request.timeout
    loop = _Loop(task, method, request.method, regime, max_rounds, max_configurations,
                 deadline, on_round, request.max_nodes)
    state = method.begin(task, request, regime)
    state, tree, rounds, result = _run(loop, state)
    details = method.details(state) + (
        ("robust", "yes"), ("regime", regime.describe()), ("rounds", str(len(rounds) - 1)),
        ("nodes_added", str(rounds[-1].nodes - rounds[0].nodes)),
        ("region_of_attraction", f"{result.region_of_attraction}/{result.states_considered}"),
        ("unrecoverable_states", str(result.unrecoverable_states)))
    synthesis = Synthesis(request.method, tree, time.perf_counter() - began, details)
    return RobustResult(synthesis, regime, rounds, result)


def describe_result(task: GroundTask, result: RobustResult) -> str:
    """The closing lines on stderr: what was proven, and the unrecoverable states met."""
    v = result.verification
    text = (f"robust: converges {result.regime.describe()} after "
            f"{_plural(len(result.rounds) - 1, 'round')}: {result.rounds[-1].nodes} nodes "
            f"({result.growth:+d}), always reaches the goal from {v.region_of_attraction} of "
            f"{v.states_considered} start states, {v.configurations} configurations")
    if v.unrecoverable_states:
        text += (f"\nrobust: {_plural(v.unrecoverable_states, 'unrecoverable state')} met "
                 f"(the goal cannot be reached from them; not counted against the tree): "
                 + "; ".join(f"({e})" for e in v.unrecoverable_examples))
    return text
