"""Robust synthesis, planner method: one more planner call from every uncovered state.

The tree is the planner method's chained RLDC (`planner.method.planner_tree`): the mission's
plans and, per contingency, the plans of its recovery. Round 0 builds exactly what the planner
method builds, from the same parts (`planner.method.first_round`). Each later round takes the
world states the tree does not converge from and sorts them by the branch of the tree that is
in charge there: the first contingency whose trigger holds and whose `achieve` does not (its
recovery runs), else the mission. For each branch, `planner.method.cover` plans from every
such state that no guard of the branch covers yet (a guard added earlier in the same round
counts), and the new plans are merged into the branch's RLDC by rank: steps nearer to their
goal come first, and a step already in the chain is not repeated.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from btsynth.bt.nodes import Node
from btsynth.domain.model import Literal
from btsynth.errors import InputError
from btsynth.synth.planner import method as gen
from btsynth.synth.planner import rldc
from btsynth.synth.planner import up_planner as planners
from btsynth.synth.request import Request
from btsynth.synth.robust.records import Growth, Left, RobustMethod
from btsynth.synth.robust.uncovered import Situations
from btsynth.task.ground import GroundTask


@dataclass(frozen=True)
class PlannerState:
    engine: str
    deadline: gen.Deadline
    mission: tuple[tuple, ...]  # plans to the goal, each a tuple of GroundSkill
    recoveries: tuple[tuple[str, gen.Covering, tuple[int, ...]], ...]  # per spec contingency
    planner_calls: int
    first: planners.Plan

    def recovery_table(self) -> dict[str, tuple[gen.Covering, tuple[int, ...]]]:
        return {name: (covering, starts) for name, covering, starts in self.recoveries}


def begin(task: GroundTask, request: Request, regime) -> PlannerState:
    """Round 0: the planner method's own tree (one plan, its neighbourhood's recoveries, the
    mission planned on from where they end; with `complete`, every reachable state)."""
    del regime  # round 0 is the plain planner method; the loop brings in the regime
    if request.planner_shape != "rldc":
        raise InputError(f"`robust` with `method` planner needs `shape` rldc (found `shape` "
                         f"{request.planner_shape}): only an RLDC can take in plans from "
                         "more states")
    deadline = gen.Deadline.after(request.timeout)
    parts = gen.first_round(task, request, deadline)
    recoveries = tuple((c.name,) + parts.recoveries[c.name] for c in task.spec.contingencies
                       if parts.recoveries)
    return PlannerState(request.planner, deadline, parts.mission, recoveries,
                        parts.planner_calls, parts.first)


def tree(task: GroundTask, state: PlannerState) -> Node:
    return gen.planner_tree(task, "rldc", state.mission, state.recovery_table())


def _in_charge(task: GroundTask, world: int) -> str | None:
    """The contingency whose recovery runs in `world` (spec order), or None: the mission."""
    ground = {c.name: c for c in task.contingencies}
    for contingency in task.spec.contingencies:
        g = ground.get(contingency.name)
        if g is None or not g.triggered(world):
            continue
        if not rldc.holds((g.achieve_pos, g.achieve_neg), world):
            return contingency.name
    return None


def _guarded(task: GroundTask, target: tuple[Literal, ...], plans, world: int) -> bool:
    """Whether the target holds in `world` or a step of the chained plans is guarded there."""
    mask = planners.goal_masks(task, target)
    if rldc.holds(mask, world):
        return True
    return any(rldc.holds(step.condition, world) for p in plans
               for step in rldc.chain_steps(p, mask))


def _cover_branch(task: GroundTask, state: PlannerState, target: tuple[Literal, ...],
                  plans: tuple[tuple, ...], worlds: tuple[int, ...], what: str):
    """(new plans, planner calls, what is left uncovered and why) for one branch."""
    guarded_before = {w for w in worlds if _guarded(task, target, plans, w)}
    covering = gen.cover(task, target, worlds, plans, state.engine, state.deadline)
    left = []
    for w in worlds:
        if w in guarded_before:
            left.append(Left(w, f"a step of the {what} is already guarded there, yet the run "
                                f"from it does not converge (more plans cannot change that)"))
        elif not _guarded(task, target, covering.plans, w):
            left.append(Left(w, f"planner {state.engine} found no plan from it to "
                                f"{', '.join(map(str, target)) or 'true'}"))
    return covering, tuple(left)


def extend(task: GroundTask, state: PlannerState, situations: Situations) -> Growth:
    """Plan from every uncovered world, in the branch in charge there."""
    by_branch: dict[str | None, list[int]] = {}
    for world in situations.to_cover:
        by_branch.setdefault(_in_charge(task, world), []).append(world)
    mission, calls, added, left = state.mission, state.planner_calls, 0, []
    worlds = tuple(by_branch.get(None, ()))
    if worlds:
        covering, gaps = _cover_branch(task, state, task.spec.goal, mission, worlds, "mission")
        added += len(covering.plans) - len(mission)
        mission, calls = covering.plans, calls + covering.planner_calls
        left.extend(gaps)
    recoveries = []
    achieve = {c.name: tuple(c.achieve) for c in task.spec.contingencies}
    for name, old, starts in state.recoveries:
        worlds = tuple(by_branch.get(name, ()))
        if not worlds:
            recoveries.append((name, old, starts))
            continue
        covering, gaps = _cover_branch(task, state, achieve[name], old.plans, worlds,
                                       f"recovery of contingency '{name}'")
        added += len(covering.plans) - len(old.plans)
        calls += covering.planner_calls
        merged = gen.Covering(covering.plans, old.planner_calls + covering.planner_calls,
                              old.unrecoverable + covering.unrecoverable)
        recoveries.append((name, merged, tuple(sorted(set(starts) | set(worlds)))))
        left.extend(gaps)
    grown = replace(state, mission=mission, recoveries=tuple(recoveries), planner_calls=calls)
    return Growth(grown, added, "plan", tuple(sorted(left, key=lambda g: g.world)))


def details(state: PlannerState) -> tuple[tuple[str, str], ...]:
    return (("planner", state.engine), ("shape", "rldc"),
            ("plan", "; ".join(s.name for s in state.first.steps)),
            ("plan_length", str(len(state.first.steps))), ("plans", str(len(state.mission))),
            ("planner_calls", str(state.planner_calls)),
            ("optimal", "yes" if state.first.optimal else "no"))


METHOD = RobustMethod(begin=begin, tree=tree, extend=extend, details=details)
