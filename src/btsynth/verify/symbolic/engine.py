"""The convergence rule (docs/design.md, verification) decided over sets of configurations.

A configuration is (world, tree memory); sets of them are BDDs (`worlds`), the closed loop
is `model.Model`. Runs start from the start worlds with fresh memory; a *node* is a
configuration with a flag (0: the next event is a tick; 1: reached by a tick, so one
disturbance may fire before the next tick), as in the explicit search (`explore.py`).

1. R, breadth first by forward images, layer by layer (the layers give shortest runs);
2. recoverable worlds: the least fixpoint of skill-success pre-images from the goal (or,
   when every skill move in the world space is undone by another skill move, all of the
   space or none of it: skills then connect its worlds both ways);
3. the tick's terminal outcomes: dead ends (root FAILURE in a recoverable world), false
   successes (root SUCCESS, goal false), goal-SUCCESS by the nominal tick;
4. nominal convergence: the least fixpoint of nominal pre-images (every action that
   completes takes its success outcome; no disturbance) from the nominal goal-SUCCESS
   ticks; a configuration of R with a recoverable world outside it is a livelock;
5. the region of attraction: start worlds whose start configuration converges nominally
   and from whose start node no violating configuration is reachable (a backward fixpoint
   over nodes).
Counts are exact integers; a counterexample is one shortest run, re-enacted tick by tick
in the explicit engine's tick function, so its steps read exactly like the explicit
engine's.
"""

from __future__ import annotations

import functools
import operator
import time
from dataclasses import dataclass

from btsynth.bt.control import FAILURE, SUCCESS
from btsynth.bt.nodes import Node, Status
from btsynth.common import Start, StepKind
from btsynth.errors import LimitReached
from btsynth.progress import Progress
from btsynth.progress import Step as ProgressStep
from btsynth.sim.tick import Executable, compile_tree
from btsynth.task.ground import GroundTask
from btsynth.task.regime import Regime
from btsynth.task.statespace import (
    Recoverability,
    other_moves,
    reachable_states,
    skill_moves,
)
from btsynth.verify.symbolic.model import (
    Group,
    Model,
    check_deadline,
    closure,
    memory_bits,
    memory_table,
    move_image,
    move_preimage,
    undone_by,
    world_moves,
)
from btsynth.verify.symbolic.tick import Branch, SymbolicTree
from btsynth.verify.symbolic.worlds import Function, WorldVars
from btsynth.verify.verifier import (
    CONVERGES,
    DEAD_END,
    DOES_NOT_CONVERGE,
    FALSE_SUCCESS,
    LIVELOCK,
    Step,
    Verification,
    Violation,
    describe_tick,
)

_LASSO_LIMIT = 200
_FEW_WORLDS = 4096  # up to this many worlds asked about from the initial state are
_SEARCH_BUDGET = 100_000  # decided one by one, each search within this many world states
_ENUMERATED = 100_000  # a world space up to this size is enumerated world by world
PROGRESS_SECONDS = 1.0  # the least time between two progress reports


def verify_symbolic(task: GroundTask, tree: Node, regime: Regime | None = None,
                    source: str | None = None, timeout: float | None = None,
                    progress: Progress | None = None) -> Verification:
    """`verifier.verify` computed symbolically: the same verdict, figures and shortest
    counterexample length, for state spaces far beyond enumeration. LimitReached after
    `timeout` seconds (no verdict is claimed). `progress` hears, every PROGRESS_SECONDS
    at most, which fixpoint is being computed, how far it got and how large its BDD is."""
    began = time.perf_counter()
    regime = Regime() if regime is None else regime
    deadline = None if timeout is None else time.monotonic() + timeout
    exe = compile_tree(tree, task, regime.failures, source, deadline=deadline)
    result = _Verification(exe, task, regime, deadline, _Reporter(progress)).run()
    return Verification(seconds=time.perf_counter() - began, **result)


class _Reporter:
    """Tells `progress` a step at most every PROGRESS_SECONDS (a run shorter than that
    hears nothing): what is done, and the BDD size of the set it grows, the union of
    `growing` (made and counted only then)."""

    def __init__(self, progress: Progress | None) -> None:
        self.progress = progress
        self.next = time.monotonic() + PROGRESS_SECONDS

    def __call__(self, done: int, total: int, doing: str, *growing: Function) -> None:
        if self.progress is None:
            return
        now = time.monotonic()
        if now >= self.next:
            self.next = now + PROGRESS_SECONDS
            nodes = len(functools.reduce(operator.or_, growing))
            self.progress(ProgressStep(done, total, f"{doing}, {nodes:,} BDD nodes"))


@dataclass(frozen=True)
class _Node:
    depth: int
    flag: int
    world: int
    memory: int


class _Verification:
    def __init__(self, exe: Executable, task: GroundTask, regime: Regime,
                 deadline: float | None, report: _Reporter) -> None:
        self.exe, self.task, self.regime, self.deadline = exe, task, regime, deadline
        self.report = report
        self.worlds = w = WorldVars(len(task.atoms), variable_order(task))
        self.tree = SymbolicTree(exe, w, deadline)
        self.table = memory_table(self.tree, deadline)
        w.add_memory(memory_bits(len(self.table.memories)))
        self.model = Model(w, self.table)
        self.goal = w.false if task.goal_impossible else w.cube(task.goal_pos, task.goal_neg)
        self.disturbances = world_moves(w, ((d.pre_pos, d.pre_neg, d.add, d.delete)
                                            for d in task.disturbances)) \
            if regime.with_disturbances else ()
        self.layers: list[tuple[Function, Function]] = []

    def _check(self, doing: str) -> None:
        check_deadline(self.deadline, doing)

    # ------------------------------------------------------------------ world sets

    def _closure(self, seeds: Function, groups: tuple[Group, ...], backward: bool,
                 doing: str, within: Function | None = None) -> Function:
        """Everything `groups` lead to from `seeds` (forward), or that leads to them
        (backward), within `within` (`model.closure`: no layers are kept, none are
        asked for)."""
        def stage(done: int, total: int, level: int, found: Function) -> None:
            self.report(done, total, f"{doing}, stage by stage", found)

        return closure(self.worlds, seeds, groups, backward, within,
                       lambda: self._check(doing), stage)

    def starts(self) -> Function:
        w, task = self.worlds, self.task
        initial = w.world(task.initial)
        if self.regime.start == Start.INIT:
            return initial
        return self.world_space(initial, "enumerating the start states")

    def space(self, starts: Function) -> Function:
        """Every world the closed loop can meet: the start worlds and what skills, failure
        outcomes and disturbances lead to (closed under skill successes)."""
        if self.regime.start == Start.ALL:
            return starts
        return self.world_space(starts, "enumerating the world states")

    def world_space(self, seeds: Function, doing: str) -> Function:
        """The worlds that skills, failure outcomes and disturbances lead to from `seeds`.
        A small space is enumerated one world at a time, as the explicit engine does, and
        made a BDD in one pass (faster there than the closure's images); a larger one, at
        the first world past `_ENUMERATED`, is closed symbolically."""
        w, task, regime = self.worlds, self.task, self.regime
        try:
            listed = reachable_states(task, regime.failures, regime.with_disturbances,
                                      w.members(seeds), _ENUMERATED, self.deadline)
        except LimitReached as stopped:
            if stopped.limit == "timeout":
                raise
        else:
            return w.from_worlds(listed)
        moves = world_moves(w, skill_moves(task) + other_moves(
            task, regime.failures, regime.with_disturbances))
        return self._closure(seeds, moves, False, doing)

    def recoverable_among(self, asked: Function, starts: Function) -> Function:
        """A set of worlds that agrees with recoverability on `asked`. From the initial
        state, when few worlds are asked about, each is decided by the explicit engine's
        search (`Recoverability`, within a budget): the world space need not be enumerated
        then."""
        w = self.worlds
        if asked == w.false:
            return w.false
        if self.regime.start == Start.INIT and w.count(asked, memory=False) <= _FEW_WORLDS:
            decide = Recoverability(self.task, None, _SEARCH_BUDGET, self.deadline)
            try:
                good = [world for world in w.members(asked) if decide.recoverable(world)]
            except LimitReached:
                pass  # a search too large: the fixpoint below decides instead
            else:
                out = w.false
                for world in good:
                    out |= w.world(world)
                return out
        return self.recoverable(self.space(starts))

    def recoverable(self, space: Function) -> Function:
        """The worlds of `space` from which skill successes reach the goal (exact there:
        `space` is closed under them)."""
        w, task = self.worlds, self.task
        skills = skill_moves(task)
        goal = self.goal & space
        changes = {m for m in other_moves(task, self.regime.failures,
                                          self.regime.with_disturbances) if m[2] | m[3]}
        if changes <= set(skills) and undone_by(w, space, skills, skills):
            # space is what skills reach from the initial world, and each skill move in it
            # is undone by another: skills connect its worlds both ways, so the goal is
            # reachable from all of them or from none
            return space if goal != w.false else w.false
        return self._closure(goal, world_moves(w, skills), True, "deciding recoverability",
                             space)

    # ------------------------------------------------------------------ R

    def reach(self, starts: Function) -> Function:
        """R, keeping the layers of newly reached nodes (flag 0, flag 1) per depth."""
        w, model = self.worlds, self.model
        f0, f1 = starts & w.memory(0), w.false
        seen0, seen1 = f0, f1
        self.layers = [(f0, f1)]
        while True:
            self._check("exploring the configurations")
            depth = len(self.layers)
            self.report(depth, 0, f"exploring the configurations: depth {depth:,}",
                        seen0, seen1)
            ticked = model.tick_image(f0 | f1, model.ticks)
            disturbed = move_image(w, f1, self.disturbances) if self.disturbances else w.false
            f1, f0 = ticked & ~seen1, disturbed & ~seen0
            if f0 == w.false and f1 == w.false:
                return seen0 | seen1
            seen0, seen1 = seen0 | f0, seen1 | f1
            self.layers.append((f0, f1))

    def nominal_good(self, goal_ticks: Function, reached: Function) -> tuple[Function, int | None]:
        """(the configurations of `reached` whose nominal continuation reaches
        goal-SUCCESS, the most nominal ticks that takes from one of them)."""
        w, model = self.worlds, self.model
        goal_ticks &= reached  # R is closed under ticks: its nominal runs stay in R
        good, frontier, k = goal_ticks, goal_ticks, 1
        worst = 1 if goal_ticks & reached != w.false else None
        while frontier != w.false:
            self._check("deciding nominal convergence")
            self.report(k, 0, f"deciding nominal convergence: {k:,} ticks from the goal",
                        good)
            frontier = model.tick_preimage(frontier, model.nominal) & reached & ~good
            k += 1
            if frontier & reached != w.false:
                worst = k
            good |= frontier
        return good, worst

    def reaches_bad(self, bad: Function, reached: Function) -> Function:
        """The configurations (of `reached`) whose flag-0 node can reach one of `bad`."""
        w, model = self.worlds, self.model
        b0 = b1 = d0 = d1 = bad
        steps = 0
        while d0 != w.false or d1 != w.false:
            self._check("computing the region of attraction")
            steps += 1
            self.report(steps, 0, f"computing the region of attraction: {steps:,} steps "
                                  f"back from the violations", b0)
            ticked = model.tick_preimage(d1, model.ticks) & reached if d1 != w.false \
                else w.false
            disturbed = move_preimage(w, d0, self.disturbances) & reached \
                if self.disturbances and d0 != w.false else w.false
            d1 = (ticked | disturbed) & ~b1
            d0 = ticked & ~b0
            b1, b0 = b1 | d1, b0 | d0
        return b0

    # ------------------------------------------------------------------ the verdict

    def run(self) -> dict:
        w, model, task = self.worlds, self.model, self.task
        starts = self.starts()
        reached = self.reach(starts)
        goal_ticks = _union(w, model.terminal_sources((SUCCESS,), self.goal, nominal_only=True))
        good, worst = self.nominal_good(goal_ticks, reached)
        worlds_in_r = w.bdd.exist(set(w.m), reached)
        met = worlds_in_r | self.failure_worlds(reached)  # where recoverability is asked
        # a nominal run to the goal moves by skill successes only: its worlds are recoverable
        known = w.bdd.exist(set(w.m), reached & good)
        recoverable = self.recoverable_among(met & ~known, starts) | known
        dead = model.terminal_sources((FAILURE,), recoverable)
        false_success = model.terminal_sources((SUCCESS,), ~self.goal)
        dead_sources, false_sources = _union(w, dead), _union(w, false_success)
        livelocked = reached & recoverable & ~good
        violations = []
        if dead_sources & reached != w.false:
            violations.append(self.terminal_violation(DEAD_END, dead, reached, recoverable))
        if false_sources & reached != w.false:
            violations.append(self.terminal_violation(FALSE_SUCCESS, false_success, reached,
                                                      recoverable))
        if livelocked != w.false:
            violations.append(self.livelock_violation(livelocked))
        bad = (dead_sources | false_sources | livelocked) & reached
        fresh = w.memory(0)
        region = starts & fresh & good
        if bad != w.false:
            region &= ~self.reaches_bad(bad, reached)
        region = w.bdd.exist(set(w.m), region)
        unrecoverable = met & ~recoverable
        converges = not violations
        return dict(
            verdict=CONVERGES if converges else DOES_NOT_CONVERGE, regime=self.regime,
            configurations=w.count(reached), world_states=w.count(worlds_in_r, memory=False),
            region_of_attraction=w.count(region, memory=False),
            states_considered=w.count(starts, memory=False),
            worst_case_ticks=worst if converges else None,
            violations=tuple(violations),
            counterexample=min((v.counterexample for v in violations), key=len, default=()),
            unrecoverable_states=w.count(unrecoverable, memory=False),
            unrecoverable_examples=tuple(task.describe(s) for s in w.smallest(unrecoverable, 5)),
            tick_edges=sum(w.count(reached & e) for e in model.edges_by_choices().values()),
            acyclic=None)  # not computed: the worst case counts nominal ticks

    def failure_worlds(self, reached: Function) -> Function:
        """The worlds in which a tick from `reached` ends with root FAILURE."""
        w = self.worlds
        out = w.false
        for mid, row in enumerate(self.table.branches):
            configs = reached & w.memory(mid)
            if configs == w.false:
                continue
            here = w.bdd.exist(set(w.m), configs)
            for b in row:
                if b.status == FAILURE:
                    out |= move_image(w, here, (Group(b.set, b.clear, b.guard),))
        return out

    # ------------------------------------------------------------------ counterexamples

    def first(self, target: Function) -> _Node:
        """A node of the earliest layer that meets `target`."""
        w = self.worlds
        for depth, (f0, f1) in enumerate(self.layers):
            for flag, layer in ((0, f0), (1, f1)):
                hit = layer & target
                if hit != w.false:
                    world, memory = w.pick(hit)
                    return _Node(depth, flag, world, memory)
        raise AssertionError("the target meets no layer of R")

    def path(self, node: _Node) -> list[tuple[str, int, object]]:
        """A shortest run to `node`: (event, world before, choices or disturbance index)."""
        w, model, task = self.worlds, self.model, self.task
        events: list[tuple[str, int, object]] = []
        current = node
        for depth in reversed(range(node.depth)):
            f0, f1 = self.layers[depth]
            point = w.world(current.world) & w.memory(current.memory)
            if current.flag == 1:
                options = model.tick_preimage(point, model.ticks) & (f0 | f1)
                world, memory = w.pick(options)
                flag = 0 if w.holds(f0, world, memory) else 1
                branch = self.running_branch(world, memory, current.world, current.memory)
                events.append((StepKind.TICK, world, branch.choices))
            else:
                options = move_preimage(w, point, self.disturbances) & f1
                world, memory = w.pick(options)
                flag = 1
                index = next(i for i, d in enumerate(task.disturbances)
                             if d.applicable(world) and d.apply(world) == current.world)
                events.append((StepKind.DISTURBANCE, world, index))
            current = _Node(depth, flag, world, memory)
        return events[::-1]

    def branches_at(self, world: int, memory: int) -> list[Branch]:
        w = self.worlds
        return [b for b in self.table.branches[memory] if w.holds(b.guard, world)]

    def running_branch(self, world: int, memory: int, world_after: int,
                       memory_after: int) -> Branch:
        row, targets = self.table.branches[memory], self.table.targets[memory]
        for b, target in zip(row, targets, strict=True):
            if target == memory_after and _after(b, world) == world_after and \
                    self.worlds.holds(b.guard, world):
                return b
        raise AssertionError("no tick branch between two consecutive configurations")

    def replay(self, events) -> tuple[list[Step], int, tuple]:
        """The events as Steps, re-enacted in the explicit tick function; the world and the
        explicit memory after them."""
        exe, task = self.exe, self.task
        memory = exe.initial_memory
        steps: list[Step] = []
        world: int = events[0][1] if events else -1
        for event, before, data in events:
            if before != world:
                raise AssertionError("the explicit tick disagrees with the symbolic one")
            if event == StepKind.TICK:
                step, world, memory = describe_tick(exe, task, before, memory, data)
            else:
                d = task.disturbances[data]
                world = d.apply(before)
                step = Step(tuple(map(str, task.true_atoms(before))), StepKind.DISTURBANCE, d.label,
                            "fired", "", tuple(map(str, task.true_atoms(world))), (), data)
            steps.append(step)
        return steps, world, memory

    def terminal_violation(self, kind: str, sources: dict, reached: Function,
                           recoverable: Function) -> Violation:
        w, task = self.worlds, self.task
        union = _union(w, sources)
        node = self.first(union)
        status = FAILURE if kind == DEAD_END else SUCCESS
        final = next(b for b in self.branches_at(node.world, node.memory)
                     if b.status == status and
                     (w.holds(recoverable, _after(b, node.world)) if kind == DEAD_END
                      else not task.goal_holds(_after(b, node.world))))
        events = self.path(node) + [(StepKind.TICK, node.world, final.choices)]
        steps, last, _ = self.replay(events)
        count = sum(w.count(reached & s) for s in sources.values())
        goal = _goal_text(task)
        if kind == DEAD_END:
            why = (f"dead end: the root returned FAILURE in a recoverable state "
                   f"({task.describe(last)}); the goal {goal} can still be reached with the "
                   f"domain's skills")
        else:
            why = (f"false success: the root returned SUCCESS but the goal {goal} does not "
                   f"hold in ({task.describe(last)})")
        return Violation(kind, count, why, tuple(steps))

    def livelock_violation(self, livelocked: Function) -> Violation:
        exe, task = self.exe, self.task
        node = self.first(livelocked)
        steps, world, memory = self.replay(self.path(node))
        if not steps:
            world, memory = node.world, exe.initial_memory
        start = world
        on_path = {(world, memory): 0}
        for _ in range(_LASSO_LIMIT):
            choices: list[int] = []

            def nominal(action: int, n_outcomes: int, made: list[int] = choices) -> int:
                made.append(0)
                return 0
            status, after, after_memory = exe.tick(world, memory, nominal)
            step, _, _ = describe_tick(exe, task, world, memory, tuple(choices))
            steps.append(step)
            if status != Status.RUNNING:
                ending = f"the run ends with root {status.name}"
                break
            key = (after, after_memory)
            if key in on_path:
                ending = f"the last {len(on_path) - on_path[key]} tick(s) repeat forever"
                break
            on_path[key] = len(on_path)
            world, memory = after, after_memory
        else:
            ending = (f"the run continues for more than {_LASSO_LIMIT} ticks without "
                      f"reaching the goal")
        why = (f"livelock: from ({task.describe(start)}) the goal {_goal_text(task)} is "
               f"reachable with the domain's skills, but the nominal continuation (every "
               f"action succeeds, no disturbance fires) never reaches goal-SUCCESS; {ending}")
        return Violation(LIVELOCK, self.worlds.count(livelocked), why, tuple(steps))


def variable_order(task: GroundTask) -> list[int]:
    """World bits in BDD order: atoms about the same objects next to each other (by their
    arguments, then predicate), which keeps sets of world states small where facts about
    one object constrain each other (one location, one holder)."""
    atoms = task.atoms
    return sorted(range(len(atoms)), key=lambda i: (atoms[i].args, atoms[i].predicate))


def _after(branch: Branch, world: int) -> int:
    return (world & ~branch.clear) | branch.set


def _union(worlds: WorldVars, sets: dict) -> Function:
    out = worlds.false
    for u in sets.values():
        out |= u
    return out


def _goal_text(task: GroundTask) -> str:
    return ", ".join(str(g) for g in task.spec.goal) or "(empty goal)"

