"""Contingencies (method step 4): reactive recoveries to the left of the mission.

`with_contingencies` is shared by every synthesis method:

    ReactiveSequence(
        ReactiveFallback(Inverter(when_1), recovery_1),   # SUCCESS unless contingency 1 is on
                                                          # (one literal: its opposite)
        ...,
        mission)

While a contingency's trigger holds, its recovery (a subtree that achieves the contingency's
`achieve` literals, SUCCESS once they hold) runs before anything else; a running mission
action is halted. Once the recovery has achieved its literals, the mission continues.

Backward chaining builds each recovery by complete conjunction-level regression on the
`achieve` literals (`plan_recoveries`), so that it works from any state the trigger can
fire in, not only from the states of one run.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import NamedTuple

from btsynth.bt.nodes import Node, control
from btsynth.domain.model import Literal, Spec
from btsynth.synth import idioms as build
from btsynth.synth.backchain import regression
from btsynth.synth.backchain.ppa_tree import ACT, FAILURE, Tick
from btsynth.synth.backchain.reachability import Budget, Mutexes
from btsynth.synth.backchain.regression import Condition, Step
from btsynth.task.ground import GroundTask

Recover = Callable[[tuple[Literal, ...]], Node]
Policy = Callable[[int], Tick]


def _trigger_node(spec: Spec, when: Sequence[Literal], name: str) -> Node:
    """SUCCESS while the trigger does not hold. A one-literal trigger is checked as the
    opposite literal (`not battery_ok` -> `battery_ok`), not as a double negation."""
    if len(when) == 1:
        lit = when[0]
        return build.literal(spec, Literal(lit.atom, not lit.positive, lit.where))
    trigger = build.all_of([build.literal(spec, lit) for lit in when])
    return control("Inverter", trigger, name=f"{name} not triggered")


def with_contingencies(task: GroundTask, spec: Spec, mission: Node, recover: Recover) -> Node:
    """The mission with every contingency of the spec to its left, in spec order; one whose
    trigger can never hold (absent from the ground task) has no branch."""
    active = {c.name for c in task.contingencies}
    contingencies = [c for c in spec.contingencies if c.name in active]
    if not contingencies:
        return mission
    branches = []
    for contingency in contingencies:
        recovery = recover(tuple(contingency.achieve))
        meta = (("_contingency", contingency.name),)
        if not contingency.when:  # always on: the recovery always goes first
            branches.append(build.with_meta(recovery, meta))
            continue
        guard = _trigger_node(spec, contingency.when, contingency.name)
        branches.append(build.reactive_fallback(_guarded(guard, recovery),
                                                name=f"contingency {contingency.name}", meta=meta))
    return build.reactive_sequence(branches + [mission], name="mission with contingencies")


def never_triggered(task: GroundTask) -> tuple[str, ...]:
    """The spec's contingencies whose trigger can never hold: no tree has a branch for them."""
    active = {c.name for c in task.contingencies}
    return tuple(c.name for c in task.spec.contingencies if c.name not in active)


def _guarded(guard: Node, recovery: Node) -> list[Node]:
    """The children of `ReactiveFallback(guard, recovery)`. A recovery that starts by checking
    the guard itself (trigger `not battery_ok`, recovery `ReactiveFallback(battery_ok, ...)`)
    gives its other children directly: the same condition is not checked twice in a row."""
    if recovery.kind == "ReactiveFallback" and recovery.children and \
            recovery.children[0] == guard:
        return [guard, *recovery.children[1:]]
    return [guard, recovery]


class Recovery(NamedTuple):
    """A contingency with its recovery steps (regression steps towards `achieve`)."""

    name: str
    achieve_literals: tuple[Literal, ...]
    when: Condition
    achieve: Condition
    steps: tuple[Step, ...]

    def decide(self, state: int) -> Tick | None:
        """What the contingency branch does in `state`; None when it lets the mission run."""
        if not self.when.holds(state) or self.achieve.holds(state):
            return None
        step = regression.first_step(self.steps, state)
        if step is None:
            return Tick(FAILURE)
        return Tick(ACT, step.skill)


def plan_recoveries(task: GroundTask, mutex: Mutexes, budget: Budget) -> tuple[Recovery, ...]:
    """Complete regression towards each contingency's `achieve` literals, in spec order."""
    ground = {c.name: c for c in task.contingencies}
    out = []
    for contingency in task.spec.contingencies:
        g = ground.get(contingency.name)
        if g is None:
            continue
        achieve = Condition(g.achieve_pos, g.achieve_neg)
        found = regression.search(task, achieve, mutex, budget)
        out.append(Recovery(contingency.name, tuple(contingency.achieve),
                            Condition(g.when_pos, g.when_neg), achieve, found.steps))
    return tuple(out)


def recovery_builder(task: GroundTask, recoveries: tuple[Recovery, ...], failures: str) -> Recover:
    """`recover(achieve_literals)` for `with_contingencies`, from planned recoveries."""
    nodes = {r.achieve_literals: regression.tree(task, r.achieve, r.steps, failures,
                                                 what=f"{r.name} goal")
             for r in recoveries}

    def recover(achieve: tuple[Literal, ...]) -> Node:
        return nodes[tuple(achieve)]
    return recover


def with_recoveries(recoveries: tuple[Recovery, ...], mission: Policy) -> Policy:
    """The symbolic counterpart of `with_contingencies`: what the whole tree does in a state."""
    def decide(state: int) -> Tick:
        for recovery in recoveries:
            result = recovery.decide(state)
            if result is not None:
                return result
        return mission(state)
    return decide
