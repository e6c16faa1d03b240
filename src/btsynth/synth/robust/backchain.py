"""Robust synthesis, backward chaining: regression chains from every uncovered state.

Round 0 is the backward-chained tree (`backchain.synthesize`, asked to withstand the regime's
failures and disturbances). When the verifier finds recoverable states it does not converge
from, each such state gets a conjunction-level regression chain (`regression.search` with the
state as its start: the cheapest chain of regressed conditions from a condition that holds
there to the goal), unless a step of the extension is already guarded there. The steps of
all chains are merged, each kept once, ordered by how many steps are left to the goal (then
by cost): nearer-to-goal steps first, so in good weather every success lowers the rank of
the leftmost guarded step until the goal holds. The mission becomes

    ReactiveFallback(goal,
                     KeepRunningUntilFailure(ReactiveFallback(robust steps...)),
                     backward-chained mission)

The robust steps run where their guards hold and hand back to the backward-chained mission
(FAILURE of the inner fallback) everywhere else; contingencies stay to the left of it all.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from btsynth.bt.nodes import Node, control
from btsynth.errors import InputError
from btsynth.synth import idioms as build
from btsynth.synth.backchain import regression
from btsynth.synth.backchain.analysis import WorldAnalysis
from btsynth.synth.backchain.expander import synthesize
from btsynth.synth.backchain.literals import conjunction_node
from btsynth.synth.backchain.reachability import Budget, Mutexes
from btsynth.synth.result import Synthesis
from btsynth.synth.robust.records import Growth, Left, RobustMethod
from btsynth.synth.robust.uncovered import Situations
from btsynth.task.ground import GroundTask


@dataclass(frozen=True)
class RankedStep:
    rank: int  # steps left to the goal, this one included
    step: regression.Step

    @property
    def key(self) -> tuple:
        s = self.step
        return (self.rank, s.cost_to_goal, s.condition.pos, s.condition.neg, s.skill)


@dataclass(frozen=True)
class BackchainState:
    base: Synthesis
    failures: str
    mutex: Mutexes
    budget: Budget  # shared by every round's regression searches (counts what they spend)
    steps: tuple[RankedStep, ...] = ()  # the robust steps, in tree order
    chains: int = 0


def begin(task: GroundTask, request, regime) -> BackchainState:
    for option, value in (("planner", request.engine), ("shape", request.shape)):
        if value is not None:
            raise InputError(f"`{option}` applies to `method` planner, not `method` backchain")
    world = WorldAnalysis(task)  # h2 mutexes computed once, for round 0 and every extension
    base = synthesize(task, complete=request.complete, max_nodes=request.max_search_nodes,
                      timeout=request.timeout, analysis=world,
                      failures=regime.failures, disturbances=regime.disturbances)
    return BackchainState(base, regime.failures, world.mutexes,
                          Budget(request.max_search_nodes, request.timeout))


def _split(task: GroundTask, tree: Node) -> tuple[Node, tuple[Node, ...]]:
    """(mission, contingency branches) of a tree built by `contingency.with_contingencies`."""
    n = len(task.contingencies)  # the ones that can trigger have a branch
    if not n:
        return tree, ()
    if tree.kind != "ReactiveSequence" or len(tree.children) != n + 1:
        raise ValueError("expected the mission with its contingencies to its left, found "
                         f"a {tree.kind} of {len(tree.children)} children")
    return tree.children[-1], tree.children[:-1]


def _robust_mission(task: GroundTask, state: BackchainState, mission: Node) -> Node:
    goal = regression.goal_condition(task)
    steps = [regression.step_node(task, s.step, state.failures) for s in state.steps]
    chain = build.reactive_fallback(steps, name="robust steps towards the goal",
                                    meta=(("_robust", "regression"),))
    keep = control("KeepRunningUntilFailure", chain,
                   name="keep stepping while a robust step applies")
    check = conjunction_node(task, goal.lits(), name="goal holds")
    return build.reactive_fallback([check, keep, mission], name="robust mission")


def tree(task: GroundTask, state: BackchainState) -> Node:
    if not state.steps:
        return state.base.tree
    mission, branches = _split(task, state.base.tree)
    robust = _robust_mission(task, state, mission)
    if not branches:
        return robust
    return replace(state.base.tree, children=branches + (robust,))


def _in_charge(task: GroundTask, world: int) -> str | None:
    ground = {c.name: c for c in task.contingencies}
    for contingency in task.spec.contingencies:
        g = ground.get(contingency.name)
        if g is not None and g.triggered(world) and not regression.Condition(
                g.achieve_pos, g.achieve_neg).holds(world):
            return contingency.name
    return None


def _merge(old: tuple[RankedStep, ...], new: list[RankedStep]) -> tuple[RankedStep, ...]:
    """Each (condition, skill) once, at its lowest rank; nearest the goal first."""
    best: dict[tuple, RankedStep] = {}
    for ranked in list(old) + new:
        k = (ranked.step.condition, ranked.step.skill)
        if k not in best or ranked.key < best[k].key:
            best[k] = ranked
    return tuple(sorted(best.values(), key=lambda r: r.key))


def extend(task: GroundTask, state: BackchainState, situations: Situations) -> Growth:
    goal = regression.goal_condition(task)
    steps, chains, left = state.steps, 0, []
    for world in situations.to_cover:
        contingency = _in_charge(task, world)
        if contingency is not None:
            left.append(Left(world, f"the recovery of contingency '{contingency}' (complete "
                                    "regression) has no step there: its `achieve` cannot be "
                                    "reached from it"))
            continue
        if goal.holds(world) or regression.first_step(tuple(s.step for s in steps), world):
            left.append(Left(world, "a robust step is already guarded there, yet the run "
                                    "from it does not converge (another chain cannot change "
                                    "that)"))
            continue
        found = regression.search(task, goal, state.mutex, state.budget, start=world)
        if not found.covers_start:
            left.append(Left(world, f"regression from the goal exhausted {found.expanded} "
                                    "conditions without one that holds there"))
            continue
        steps = _merge(steps, [RankedStep(i + 1, s) for i, s in enumerate(found.steps)])
        chains += 1
    grown = replace(state, steps=steps, chains=state.chains + chains)
    return Growth(grown, chains, "chain", tuple(left))


def details(state: BackchainState) -> tuple[tuple[str, str], ...]:
    kept = tuple((k, v) for k, v in state.base.details if k not in ("nodes", "depth", "robust"))
    return kept + (("robust_chains", str(state.chains)),
                                 ("robust_steps", str(len(state.steps))))


METHOD = RobustMethod(begin=begin, tree=tree, extend=extend, details=details)
