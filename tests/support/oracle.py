"""An independent convergence oracle, written from the definition (docs/design.md §5, the
tick, and §6, verification), sharing no code with the verifier.

It knows the spec as plain data (`OracleSpec`: atoms by name, skills with literal lists) and
ticks a tree of the node kinds btsynth emits (Sequence, ReactiveSequence, Fallback,
ReactiveFallback, Inverter, ForceSuccess, ForceFailure, RetryUntilSuccessful,
KeepRunningUntilFailure, AlwaysSuccess, AlwaysFailure, conditions, actions of duration
0-2) with BehaviorTree.CPP v4 semantics. A tick returns *every* possible result, one per
combination of outcomes of the actions that complete (a list, not a choice callback). A
world is a frozenset of true atom names; a memory maps each node that returned RUNNING (and
was not halted since) to its own state, as a sorted tuple.

The search is a plain breadth-first search over (configuration, may a disturbance fire now)
nodes, and the verdict follows the definition word for word: a dead end, a false success,
or a recoverable configuration whose nominal run (every skill succeeding, no disturbance)
does not reach goal-SUCCESS.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

RUNNING, SUCCESS, FAILURE = "RUNNING", "SUCCESS", "FAILURE"

Literal = tuple[str, bool]  # (atom, value)
World = frozenset


@dataclass(frozen=True)
class OracleSkill:
    name: str
    node_id: str
    pre: tuple[Literal, ...]
    effects: tuple[Literal, ...]
    duration: int
    failures: tuple[tuple[str, tuple[Literal, ...]], ...]  # (name, effects)


@dataclass(frozen=True)
class OracleSpec:
    atoms: tuple[str, ...]
    conditions: dict  # condition node id -> atom
    skills: dict  # action node id -> OracleSkill
    disturbances: tuple[tuple[tuple[Literal, ...], tuple[Literal, ...]], ...]  # (pre, eff)
    initial: World
    goal: tuple[Literal, ...]


def holds(literals, world: World) -> bool:
    return all((atom in world) == value for atom, value in literals)


def apply(effects, world: World) -> World:
    adds = {a for a, v in effects if v}
    return World((world - {a for a, v in effects if not v}) | adds)


# ------------------------------------------------------------------ the tree


@dataclass(frozen=True)
class Flat:
    """A tree in pre-order: kind, children (indices), port num_attempts, subtree end."""

    kinds: tuple[str, ...]
    children: tuple[tuple[int, ...], ...]
    attempts: tuple[int, ...]
    end: tuple[int, ...]  # node i's subtree is range(i, end[i])


def flatten(tree) -> Flat:
    kinds, children, attempts, end = [], [], [], []

    def visit(node) -> int:
        i = len(kinds)
        kinds.append(node.kind)
        children.append(())
        attempts.append(int(dict(node.ports).get("num_attempts", "-1")))
        end.append(0)
        kids = tuple(visit(c) for c in node.children)
        children[i] = kids
        end[i] = len(kinds)
        return i

    visit(tree)
    return Flat(tuple(kinds), tuple(children), tuple(attempts), tuple(end))


class Ticker:
    """One tick of the tree, every outcome: results are (status, world, memory, outcomes)
    with memory a dict (copied before every change) and outcomes the tuple of outcome
    names of the actions that completed."""

    def __init__(self, spec: OracleSpec, tree, failures: str):
        self.spec, self.flat, self.failures = spec, flatten(tree), failures

    def halt(self, node: int, mem: dict) -> dict:
        """Halting resets the node's subtree (no node of these kinds keeps state when not
        running)."""
        stop = self.flat.end[node]
        return {k: v for k, v in mem.items() if not node <= k < stop}

    def tick(self, node: int, world: World, mem: dict) -> list:
        kind = self.flat.kinds[node]
        if kind in self.spec.conditions:
            return [(SUCCESS if self.spec.conditions[kind] in world else FAILURE, world, mem,
                     ())]
        if kind in self.spec.skills:
            return self.action(node, self.spec.skills[kind], world, mem)
        if kind == "AlwaysSuccess":
            return [(SUCCESS, world, mem, ())]
        if kind == "AlwaysFailure":
            return [(FAILURE, world, mem, ())]
        kids = self.flat.children[node]
        if kind in ("Sequence", "Fallback"):
            return self.chain(node, kids, SUCCESS if kind == "Sequence" else FAILURE,
                              world, mem)
        if kind in ("ReactiveSequence", "ReactiveFallback"):
            return self.reactive(node, kids, SUCCESS if kind == "ReactiveSequence"
                                 else FAILURE, world, mem, 0, ())
        if kind in ("Inverter", "ForceSuccess", "ForceFailure", "KeepRunningUntilFailure"):
            return [self.mapped(node, kind, r) for r in self.tick(kids[0], world, mem)]
        if kind == "RetryUntilSuccessful":
            count = mem.get(node, 0)
            return self.retry(node, kids[0], world, self.without(mem, node), count, ())
        raise ValueError(f"the oracle does not know node kind {kind}")

    @staticmethod
    def without(mem: dict, node: int) -> dict:
        return {k: v for k, v in mem.items() if k != node}

    @staticmethod
    def running(mem: dict, node: int, state=True) -> dict:
        out = dict(mem)
        out[node] = state
        return out

    def mapped(self, node: int, kind: str, result) -> tuple:
        status, world, mem, outs = result
        if status == RUNNING:
            return RUNNING, world, self.running(mem, node), outs
        if kind == "KeepRunningUntilFailure":
            if status == SUCCESS:
                return RUNNING, world, self.running(mem, node), outs
            return FAILURE, world, self.without(mem, node), outs
        mem = self.without(mem, node)
        if kind == "Inverter":
            return (FAILURE if status == SUCCESS else SUCCESS), world, mem, outs
        return (SUCCESS if kind == "ForceSuccess" else FAILURE), world, mem, outs

    def action(self, node: int, skill: OracleSkill, world: World, mem: dict) -> list:
        if node not in mem:  # starts now
            if not holds(skill.pre, world):
                return [(FAILURE, world, mem, ())]
            if skill.duration == 0:
                return self.complete(skill, world, mem)
            return [(RUNNING, world, self.running(mem, node, 1), ())]
        progress = mem[node]
        if progress < skill.duration:
            return [(RUNNING, world, self.running(mem, node, progress + 1), ())]
        return self.complete(skill, world, self.without(mem, node))

    def complete(self, skill: OracleSkill, world: World, mem: dict) -> list:
        if not holds(skill.pre, world):  # no longer holds: fails, no effect
            return [(FAILURE, world, mem, ())]
        results = [(SUCCESS, apply(skill.effects, world), mem, ("success",))]
        if self.failures != "none":
            results += [(FAILURE, apply(effects, world), mem, (name,))
                        for name, effects in skill.failures]
        if self.failures == "any":
            results.append((FAILURE, world, mem, ("failed_no_effect",)))
        return results

    def chain(self, node: int, kids, go_on: str, world: World, mem: dict) -> list:
        """Sequence / Fallback: resume at the RUNNING child; reset on completion."""
        start = mem.get(node, 0)
        mem = self.without(mem, node)
        return self._chain(node, kids, go_on, start, world, mem, ())

    def _chain(self, node, kids, go_on, k, world, mem, outs) -> list:
        if k == len(kids):
            return [(go_on, world, mem, outs)]
        results = []
        for status, w2, m2, o2 in self.tick(kids[k], world, mem):
            if status == go_on:
                results += self._chain(node, kids, go_on, k + 1, w2, m2, outs + o2)
            elif status == RUNNING:
                results.append((RUNNING, w2, self.running(m2, node, k), outs + o2))
            else:
                results.append((status, w2, m2, outs + o2))
        return results

    def reactive(self, node, kids, go_on, world, mem, k, outs) -> list:
        """ReactiveSequence / ReactiveFallback: every child from the first, every tick; when
        one returns RUNNING, or ends the node, every other RUNNING child is halted."""
        if k == len(kids):
            return [(go_on, world, self.halt_others(node, kids, None, mem), outs)]
        results = []
        for status, w2, m2, o2 in self.tick(kids[k], world, mem):
            if status == go_on:
                results += self.reactive(node, kids, go_on, w2, m2, k + 1, outs + o2)
                continue
            m2 = self.halt_others(node, kids, k, m2)
            if status == RUNNING:
                m2 = self.running(m2, node)
            results.append((status, w2, m2, outs + o2))
        return results

    def halt_others(self, node, kids, keep, mem: dict) -> dict:
        mem = self.without(mem, node)
        for i, kid in enumerate(kids):
            if i != keep:
                mem = self.halt(kid, mem)
        return mem

    def retry(self, node, kid, world, mem, count, outs) -> list:
        """RetryUntilSuccessful: tries again within the tick after a FAILURE, but yields
        RUNNING after a child that failed without having been RUNNING (BehaviorTree.CPP's
        wake-up); num_attempts -1 is unbounded (the count is then not kept)."""
        limit = self.flat.attempts[node]
        if limit != -1 and count >= limit:
            return [(FAILURE, world, mem, outs)]
        was_running = kid in mem
        results = []
        for status, w2, m2, o2 in self.tick(kid, world, mem):
            o = outs + o2
            if status == RUNNING:
                results.append((RUNNING, w2, self.running(m2, node, count if limit != -1
                                                          else 0), o))
            elif status == SUCCESS:
                results.append((SUCCESS, w2, m2, o))
            else:
                n = count + 1 if limit != -1 else 0
                if (limit == -1 or n < limit) and not was_running:
                    results.append((RUNNING, w2, self.running(m2, node, n), o))
                elif limit != -1 and n >= limit:
                    results.append((FAILURE, w2, m2, o))
                else:
                    results += self.retry(node, kid, w2, m2, n, o)
        return results


# ------------------------------------------------------------------ the closed loop


def freeze(mem: dict) -> tuple:
    return tuple(sorted(mem.items()))


def skill_successors(spec: OracleSpec, world: World):
    for skill in spec.skills.values():
        if holds(skill.pre, world):
            yield apply(skill.effects, world)


def other_successors(spec: OracleSpec, world: World, failures: str, disturbances: bool):
    for skill in spec.skills.values():
        if failures != "none" and holds(skill.pre, world):
            for _, effects in skill.failures:
                yield apply(effects, world)
    if disturbances:
        for pre, effects in spec.disturbances:
            if holds(pre, world):
                yield apply(effects, world)


def reachable_worlds(spec: OracleSpec, failures: str, disturbances: bool) -> set:
    seen = {spec.initial}
    queue = deque(seen)
    while queue:
        w = queue.popleft()
        for nxt in [*skill_successors(spec, w), *other_successors(spec, w, failures,
                                                                  disturbances)]:
            if nxt not in seen:
                seen.add(nxt)
                queue.append(nxt)
    return seen


def recoverable(spec: OracleSpec, world: World, memo: dict) -> bool:
    """The goal can be reached from `world` with the skills' success outcomes."""
    if world not in memo:
        seen = {world}
        queue = deque(seen)
        found = False
        while queue and not found:
            w = queue.popleft()
            if holds(spec.goal, w):
                found = True
            for nxt in skill_successors(spec, w):
                if nxt not in seen:
                    seen.add(nxt)
                    queue.append(nxt)
        memo[world] = found
    return memo[world]


@dataclass(frozen=True)
class OracleVerdict:
    converges: bool
    kinds: frozenset  # of "dead_end", "false_success", "livelock"
    region_of_attraction: int
    states_considered: int
    worst_case_ticks: int | None


def oracle_verify(spec: OracleSpec, tree, start: str, failures: str,
                  disturbances: bool) -> OracleVerdict:
    ticker = Ticker(spec, tree, failures)
    starts = [spec.initial] if start == "init" else sorted(
        reachable_worlds(spec, failures, disturbances), key=sorted)
    fresh = ()
    # node: (world, memory, flag); flag 1: reached by a tick, a disturbance may fire now
    edges: dict = {}  # node -> successor nodes
    ticks: dict = {}  # configuration -> [(status, world', memory', outcomes)]
    queue = deque((w, fresh, 0) for w in starts)
    seen = set(queue)
    while queue:
        node = queue.popleft()
        world, mem, flag = node
        config = (world, mem)
        if config not in ticks:
            ticks[config] = [(s, w2, freeze(m2), o) for s, w2, m2, o
                             in ticker.tick(0, world, dict(mem))]
        succ = [(w2, m2, 1) for s, w2, m2, _ in ticks[config] if s == RUNNING]
        if flag and disturbances:
            succ += [(apply(eff, world), mem, 0) for pre, eff in spec.disturbances
                     if holds(pre, world)]
        edges[node] = succ
        for nxt in succ:
            if nxt not in seen:
                seen.add(nxt)
                queue.append(nxt)
    memo: dict = {}

    def nominal(config):
        return next(r for r in ticks[config] if all(o == "success" for o in r[3]))

    def nominal_ticks(config) -> int | None:
        """Ticks of the nominal run from `config` to goal-SUCCESS; None if it never does."""
        visited = set()
        n = 0
        while config not in visited:
            visited.add(config)
            status, w2, m2, _ = nominal(config)
            n += 1
            if status == SUCCESS:
                return n if holds(spec.goal, w2) else None
            if status == FAILURE:
                return None
            config = (w2, m2)
        return None

    to_goal = {config: nominal_ticks(config) for config in ticks}
    bad, kinds = set(), set()
    for config, results in ticks.items():
        for status, w2, _, _ in results:
            if status == FAILURE and recoverable(spec, w2, memo):
                kinds.add("dead_end")
                bad.add(config)
            if status == SUCCESS and not holds(spec.goal, w2):
                kinds.add("false_success")
                bad.add(config)
        if to_goal[config] is None and recoverable(spec, config[0], memo):
            bad.add(config)
            end = nominal_end(config, nominal)
            if not (end is not None and (
                    (end[0] == FAILURE and recoverable(spec, end[1], memo))
                    or (end[0] == SUCCESS and not holds(spec.goal, end[1])))):
                kinds.add("livelock")
    region = 0
    for w in starts:
        start_node = (w, fresh, 0)
        if to_goal[(w, fresh)] is None:
            continue
        reach, stack = {start_node}, [start_node]
        clean = True
        while stack and clean:
            node = stack.pop()
            if (node[0], node[1]) in bad:
                clean = False
            for nxt in edges[node]:
                if nxt not in reach:
                    reach.add(nxt)
                    stack.append(nxt)
        region += clean
    converges = not kinds
    worst = max((t for t in to_goal.values() if t is not None), default=None) \
        if converges else None
    return OracleVerdict(converges, frozenset(kinds), region, len(starts), worst)


def nominal_end(config, nominal):
    """(status, world) of the terminal the nominal run from `config` ends in, or None when
    it cycles."""
    visited = set()
    while config not in visited:
        visited.add(config)
        status, w2, m2, _ = nominal(config)
        if status != RUNNING:
            return status, w2
        config = (w2, m2)
    return None
