"""Plan -> tree shapes (docs/design.md §4): RLDC, the good-weather sequence, and a parallel RLDC.

Conditions are (positive mask, negative mask) pairs over the ground task's atoms. The RLDC
regression is c_{n+1} = G and c_i = pre(a_i) ∪ (c_{i+1} minus what a_i adds); negative literals
regress the same way through what a_i deletes.

The RLDC tree is `ReactiveFallback(G, KeepRunningUntilFailure(ReactiveFallback(step_n, ...,
step_1)))` with step_i = `ReactiveSequence(c_i..., ForceSuccess(a_i))`. The inner
ReactiveFallback alone would return SUCCESS as soon as an intermediate action succeeds;
KeepRunningUntilFailure turns that SUCCESS into RUNNING, so the next tick re-checks from the
goal and the root returns SUCCESS only when the goal holds. ForceSuccess does the same for an
action that fails (a declared failure, say a missed grasp): instead of falling through to the
steps to its right, whose conditions do not hold, and failing the whole tree, the step ends
and the next tick starts again from the goal, in whatever state the failure left. The root
fails only when no step's condition holds (a dead end).

Several plans (from different start states) chain into one tree: each step is ranked by how
many actions remain after it in its plan, and steps are tried closest-to-goal first. The
leftmost step whose condition holds then always has the smallest rank, and its success makes
the next step of its plan applicable, so in good weather every tick of progress lowers the
rank until the goal holds.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import networkx as nx

from btsynth.bt.nodes import Node, control
from btsynth.domain.model import Literal
from btsynth.synth import idioms as build
from btsynth.task.ground import GroundSkill, GroundTask

Mask = tuple[int, int]  # (atoms that must be true, atoms that must be false)


@dataclass(frozen=True)
class ChainStep:
    """One guarded step of an RLDC: run `skills` (one, or several in parallel) when `condition`
    holds."""

    rank: int  # actions left to the goal after this step, plus one
    condition: Mask
    skills: tuple[GroundSkill, ...]
    numbers: tuple[int, ...]  # 1-based plan step number of each skill
    frame: Mask = (0, 0)  # parallel steps: the part of `condition` no skill of the step touches


def regress(skill: GroundSkill, condition: Mask) -> Mask:
    """pre(a) ∪ (c minus what a makes true) for positives; likewise for negatives."""
    pos, neg = condition
    return (skill.pre_pos | (pos & ~skill.add), skill.pre_neg | (neg & ~skill.delete))


def regressed_conditions(steps: Sequence[GroundSkill], goal: Mask) -> tuple[Mask, ...]:
    """(c_1, ..., c_n, c_{n+1} = G)."""
    conditions = [goal]
    for skill in reversed(steps):
        conditions.append(regress(skill, conditions[-1]))
    return tuple(reversed(conditions))


def literals(task: GroundTask, condition: Mask) -> tuple[Literal, ...]:
    """The condition as literals, in atom order."""
    pos, neg = condition
    found = []
    for i, atom in enumerate(task.atoms):
        if pos >> i & 1:
            found.append(Literal(atom, True))
        elif neg >> i & 1:
            found.append(Literal(atom, False))
    return tuple(found)


def condition_nodes(task: GroundTask, condition: Mask) -> tuple[Node, ...]:
    return tuple(build.literal(task.spec, lit) for lit in literals(task, condition))


def action_node(task: GroundTask, skill: GroundSkill, number: int) -> Node:
    return build.action(task.spec, skill.skill, skill.args, (("_step", str(number)),))


def retried(act: Node) -> Node:
    """`ForceSuccess(a)`: a failed action ends the step, and the next tick re-checks from the
    goal."""
    return control("ForceSuccess", act)


def chain_steps(steps: Sequence[GroundSkill], goal: Mask) -> tuple[ChainStep, ...]:
    """The RLDC steps of one plan, closest to the goal first."""
    conditions = regressed_conditions(steps, goal)
    n = len(steps)
    return tuple(ChainStep(n - i, conditions[i], (steps[i],), (i + 1,))
                 for i in reversed(range(n)))


def merge_chains(chains: Sequence[Sequence[ChainStep]]) -> tuple[ChainStep, ...]:
    """Steps of several plans, by rank then plan order; a repeated (condition, skills) is kept
    once."""
    ordered = sorted(((step.rank, c, s) for c, chain in enumerate(chains)
                      for s, step in enumerate(chain)))
    seen: set[tuple] = set()
    merged = []
    for _, c, s in ordered:
        step = chains[c][s]
        key = (step.condition, step.skills)
        if key not in seen:
            seen.add(key)
            merged.append(step)
    return tuple(merged)


def good_weather_end(steps: Sequence[ChainStep], goal: Mask, state: int) -> int | None:
    """Where ticking the chained RLDC ends when every action succeeds: a goal state, or None
    when no step's condition holds (a dead end)."""
    for _ in range(max((s.rank for s in steps), default=0) + 1):
        if holds(goal, state):
            return state
        chosen = next((s for s in steps if holds(s.condition, state)), None)
        if chosen is None:
            return None
        for skill in chosen.skills:
            state = skill.apply(state)
    return state if holds(goal, state) else None


def holds(condition: Mask, state: int) -> bool:
    pos, neg = condition
    return state & pos == pos and not state & neg


def _effects(skill: GroundSkill) -> Mask:
    return (skill.add, skill.delete & ~skill.add)


def _parallel_step_node(task: GroundTask, step: ChainStep) -> Node:
    """One parallel step of an RLDC:

    `ReactiveSequence(frame..., (eff(a) or pre(a))..., Parallel(ReactiveFallback(eff(a), a)...))`.
    """
    guards = list(condition_nodes(task, step.frame))
    branches = []
    for skill, number in zip(step.skills, step.numbers, strict=True):
        done = condition_nodes(task, _effects(skill))
        ready = condition_nodes(task, (skill.pre_pos, skill.pre_neg))
        act = retried(action_node(task, skill, number))
        if not done:  # no effect to check: the skill always runs when its step is chosen
            guards.extend(ready)
            branches.append(act)
            continue
        if ready:
            guards.append(control("Fallback", build.all_of(done), build.all_of(ready)))
        branches.append(build.reactive_fallback((build.all_of(done), act)))
    parallel = control("Parallel", *branches, success_count=str(len(branches)), failure_count="1")
    return build.guarded((tuple(guards), parallel))


def step_node(task: GroundTask, step: ChainStep) -> Node:
    if len(step.skills) == 1:
        return build.guarded((condition_nodes(task, step.condition),
                              retried(action_node(task, step.skills[0], step.numbers[0]))))
    return _parallel_step_node(task, step)


def chain_tree(task: GroundTask, goal_literals: Sequence[Literal], steps: Sequence[ChainStep],
               name: str | None = None) -> Node:
    """`ReactiveFallback(G, KeepRunningUntilFailure(ReactiveFallback(steps...)))`."""
    goal_nodes = tuple(build.literal(task.spec, lit) for lit in goal_literals)
    if not goal_nodes:  # an empty goal always holds
        return control("AlwaysSuccess", name=name)
    if not steps:
        return build.all_of(goal_nodes, name)
    inner = build.reactive_fallback(tuple(step_node(task, s) for s in steps))
    keep = control("KeepRunningUntilFailure", inner)
    return build.reactive_fallback((build.all_of(goal_nodes), keep), name)


def rldc_tree(task: GroundTask, goal_literals: Sequence[Literal], goal: Mask,
              plans: Sequence[Sequence[GroundSkill]]) -> Node:
    """The RLDC of one or several plans to the same goal."""
    chains = [chain_steps(p, goal) for p in plans]
    return chain_tree(task, goal_literals, merge_chains(chains))


def sequence_tree(task: GroundTask, steps: Sequence[GroundSkill]) -> Node:
    """The good-weather tree: a plain Sequence of the plan's actions (method step 2)."""
    actions = tuple(action_node(task, s, k) for k, s in enumerate(steps, start=1))
    if not actions:
        return control("AlwaysSuccess")
    return control("Sequence", *actions)


def _dependent(a: GroundSkill, b: GroundSkill) -> bool:
    """Whether the two skills interfere: one changes what the other reads or changes."""
    touch_a, touch_b = a.add | a.delete, b.add | b.delete
    reads_a, reads_b = a.pre_pos | a.pre_neg, b.pre_pos | b.pre_neg
    return bool(touch_a & (reads_b | touch_b) or touch_b & reads_a)


def partial_order(steps: Sequence[GroundSkill]) -> tuple[tuple[int, int], ...]:
    """Orderings (j, k), j < k, 0-based, between every two interfering plan steps.

    This covers causal links (j adds what k needs), threats (j deletes what k needs, or k
    deletes what j needs) and write-write conflicts. Any linearization of this order is a
    valid plan with the same final state, and two unordered steps may run at once.
    """
    return tuple((j, k) for k in range(len(steps)) for j in range(k)
                 if _dependent(steps[j], steps[k]))


def plan_order(steps: Sequence[GroundSkill]) -> nx.DiGraph:
    """The plan's partial order as its transitive reduction: an edge j -> k when step k must
    follow step j and no other step has to come between them."""
    order = nx.DiGraph()
    order.add_nodes_from(range(len(steps)))
    order.add_edges_from(partial_order(steps))
    return nx.transitive_reduction(order)


def layers(steps: Sequence[GroundSkill]) -> tuple[tuple[int, ...], ...]:
    """Steps grouped by their longest chain of predecessors (the order's topological
    generations); each layer's steps are independent."""
    return tuple(tuple(sorted(generation))
                 for generation in nx.topological_generations(plan_order(steps)))


def parallel_steps(steps: Sequence[GroundSkill], goal: Mask) -> tuple[ChainStep, ...]:
    """RLDC steps over the plan's layers, closest to the goal first."""
    groups = layers(steps)
    condition = goal
    chained = []
    for rank, group in enumerate(reversed(groups), start=1):
        skills = tuple(steps[k] for k in group)
        add = delete = pre_pos = pre_neg = 0
        for s in skills:
            add, delete = add | s.add, delete | s.delete
            pre_pos, pre_neg = pre_pos | s.pre_pos, pre_neg | s.pre_neg
        pos, neg = condition
        frame = (pos & ~add & ~delete, neg & ~add & ~delete)
        before = (pre_pos | (pos & ~add), pre_neg | (neg & ~delete))
        chained.append(ChainStep(rank, before, skills, tuple(k + 1 for k in group), frame))
        condition = before
    return tuple(chained)


def parallel_tree(task: GroundTask, goal_literals: Sequence[Literal], goal: Mask,
                  steps: Sequence[GroundSkill]) -> Node:
    """The plan as layers of independent actions run under Parallel nodes, RLDC-guarded.

    A layer of one action is an ordinary RLDC step. A layer of several is guarded by the part
    of its regressed condition none of its actions touches, plus, per action, "its effects
    hold or its preconditions hold" (which the other, independent actions cannot change);
    each branch skips its action when the effects already hold. A layer waits for its slowest
    action before the next layer starts.
    """
    return chain_tree(task, goal_literals, parallel_steps(steps, goal))


# -- the shapes of `registry.SHAPES`: (task, goal, goal mask, plans) -> the mission's tree

def sequence_shape(task: GroundTask, goal_literals: Sequence[Literal], goal: Mask,
                   plans: Sequence[Sequence[GroundSkill]]) -> Node:
    """The good-weather baseline: the first plan as a plain Sequence."""
    return sequence_tree(task, plans[0])


def parallel_shape(task: GroundTask, goal_literals: Sequence[Literal], goal: Mask,
                   plans: Sequence[Sequence[GroundSkill]]) -> Node:
    """The first plan's layers of independent actions under Parallel nodes, RLDC-guarded."""
    return parallel_tree(task, goal_literals, goal, plans[0])
