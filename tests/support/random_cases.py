"""Random small cases for the oracle comparison: specs, trees from both generators, their
mutants, and random trees.

A spec is drawn as plain data (4-7 atoms f0.., 3-6 skills a0.. with durations 0-2,
failures with effects, disturbances), written as YAML for btsynth, and handed to the
oracle as an `OracleSpec`.
"""

from __future__ import annotations

import random
from collections import deque
from dataclasses import dataclass, replace

from btsynth.bt import randtree
from btsynth.bt.nodes import Category, Node, control
from btsynth.domain.load import load_domain
from btsynth.errors import BtsynthError
from btsynth.synth.generate import Request, generate
from btsynth.synth.planner.rldc import rldc_tree
from btsynth.task.ground import GroundTask, ground
from tests.support.oracle import OracleSkill, OracleSpec, World, apply, holds

REGIMES = tuple((start, failures, disturbances) for start in ("init", "all")
                for failures in ("none", "declared", "any")
                for disturbances in ("none", "declared"))


@dataclass(frozen=True)
class RandomSpec:
    yaml: str
    oracle: OracleSpec


def _literals(rng: random.Random, atoms, low: int, high: int, positive: float):
    chosen = rng.sample(atoms, rng.randint(low, min(high, len(atoms))))
    return tuple((a, rng.random() < positive) for a in chosen)


def _yaml_list(literals) -> str:
    return "[" + ", ".join(a if v else f"not {a}" for a, v in literals) + "]"


def random_spec(rng: random.Random) -> RandomSpec:
    """A random spec whose goal does not hold initially; mostly (not always) reachable."""
    for _ in range(10):
        spec = _random_spec(rng)
        if _solvable(spec.oracle):
            break
    return spec


def _solvable(spec: OracleSpec) -> bool:
    seen, queue = {spec.initial}, deque([spec.initial])
    while queue:
        w = queue.popleft()
        if holds(spec.goal, w):
            return True
        for s in spec.skills.values():
            if holds(s.pre, w) and apply(s.effects, w) not in seen:
                seen.add(apply(s.effects, w))
                queue.append(apply(s.effects, w))
    return False


def _random_spec(rng: random.Random) -> RandomSpec:
    atoms = tuple(f"f{i}" for i in range(rng.randint(4, 7)))
    skills = []
    for i in range(rng.randint(3, 6)):
        pre = _literals(rng, atoms, 0, 2, 0.7)
        effects = _literals(rng, atoms, 1, 2, 0.6)
        failures = tuple((f"broke{k}", _literals(rng, atoms, 0, 1, 0.5))
                         for k in range(1 if rng.random() < 0.5 else 0))
        skills.append(OracleSkill(f"a{i}", f"A{i}", pre, effects, rng.randint(0, 2), failures))
    disturbances = tuple((_literals(rng, atoms, 0, 1, 0.6), _literals(rng, atoms, 1, 1, 0.5))
                         for _ in range(rng.randint(0, 2)))
    initial = World(a for a in atoms if rng.random() < 0.4)
    goal = _literals(rng, atoms, 1, 2, 0.7)
    while all((a in initial) == v for a, v in goal):  # a goal that already holds is no task
        goal = _literals(rng, atoms, 1, 2, 0.7)
    lines = ["domain: random", "predicates:"] + [f"  {a}: {{}}" for a in atoms] + ["skills:"]
    for s in skills:
        lines += [f"  {s.name}:", f"    preconditions: {_yaml_list(s.pre)}",
                  f"    effects: {_yaml_list(s.effects)}", f"    duration: {s.duration}"]
        if s.failures:
            lines.append("    failures:")
            lines += [f"      - {{name: {name}, effects: {_yaml_list(eff)}}}"
                      for name, eff in s.failures]
    if disturbances:
        lines.append("disturbances:")
        for k, (pre, eff) in enumerate(disturbances):
            lines += [f"  - name: d{k}", f"    preconditions: {_yaml_list(pre)}",
                      f"    effects: {_yaml_list(eff)}"]
    lines += [f"initial: [{', '.join(sorted(initial))}]", f"goal: {_yaml_list(goal)}"]
    oracle = OracleSpec(atoms, {f"F{a[1:]}": a for a in atoms},
                        {s.node_id: s for s in skills}, disturbances, initial, goal)
    return RandomSpec("\n".join(lines) + "\n", oracle)


def load_task(spec: RandomSpec, tmp_path, name: str) -> GroundTask:
    path = tmp_path / f"{name}.yaml"
    path.write_text(spec.yaml)
    return ground(load_domain([str(path)]))


# ------------------------------------------------------------------ trees


def bfs_plan(task: GroundTask):
    """A shortest plan of ground skills from the initial state (None: the goal is out of
    reach), by breadth-first search over success outcomes."""
    parent = {task.initial: None}
    queue = deque([task.initial])
    while queue:
        w = queue.popleft()
        if task.goal_holds(w):
            plan = []
            while parent[w] is not None:
                w, skill = parent[w]
                plan.append(skill)
            return plan[::-1]
        for skill in task.skills:
            if w & skill.pre_pos == skill.pre_pos and not w & skill.pre_neg:
                nxt = (w & ~skill.delete) | skill.add
                if nxt not in parent:
                    parent[nxt] = (w, skill)
                    queue.append(nxt)
    return None


def generated_trees(task: GroundTask) -> list[tuple[str, Node]]:
    """The backchain tree and the RLDC of a shortest plan, those that exist."""
    trees = []
    try:
        trees.append(("backchain", generate(task, Request(method="backchain")).tree))
    except BtsynthError:
        pass
    plan = bfs_plan(task)
    if plan is not None:
        trees.append(("rldc", rldc_tree(task, task.spec.goal, (task.goal_pos, task.goal_neg),
                                        [plan])))
    return trees


def _positions(node: Node, path=()):
    yield path, node
    for i, child in enumerate(node.children):
        yield from _positions(child, path + (i,))


def _replace_at(node: Node, path, new: Node) -> Node:
    if not path:
        return new
    kids = list(node.children)
    kids[path[0]] = _replace_at(kids[path[0]], path[1:], new)
    return replace(node, children=tuple(kids))


def mutant(tree: Node, rng: random.Random) -> Node | None:
    """One random mutation: drop a guard, swap two children, ReactiveFallback -> Fallback,
    drop a KeepRunningUntilFailure or an Inverter, wrap a node in RetryUntilSuccessful or
    KeepRunningUntilFailure. None if the drawn mutation does not apply."""
    nodes = list(_positions(tree))
    what = rng.choice(("drop_guard", "swap", "fallback", "drop_decorator", "retry", "keep"))
    if what == "drop_guard":
        spots = [(p, n) for p, n in nodes if n.kind in ("ReactiveSequence", "Sequence")
                 and len(n.children) > 1
                 and any(c.category is Category.CONDITION for c in n.children)]
        if not spots:
            return None
        path, node = rng.choice(spots)
        guards = [i for i, c in enumerate(node.children) if c.category is Category.CONDITION]
        drop = rng.choice(guards)
        kids = tuple(c for i, c in enumerate(node.children) if i != drop)
        return _replace_at(tree, path, replace(node, children=kids))
    if what == "swap":
        spots = [(p, n) for p, n in nodes if len(n.children) > 1]
        if not spots:
            return None
        path, node = rng.choice(spots)
        i, j = rng.sample(range(len(node.children)), 2)
        kids = list(node.children)
        kids[i], kids[j] = kids[j], kids[i]
        return _replace_at(tree, path, replace(node, children=tuple(kids)))
    if what == "fallback":
        spots = [(p, n) for p, n in nodes if n.kind == "ReactiveFallback"]
        if not spots:
            return None
        path, node = rng.choice(spots)
        return _replace_at(tree, path, replace(node, kind="Fallback"))
    if what == "drop_decorator":
        spots = [(p, n) for p, n in nodes if n.kind in ("KeepRunningUntilFailure", "Inverter")]
        if not spots:
            return None
        path, node = rng.choice(spots)
        return _replace_at(tree, path, node.children[0])
    path, node = rng.choice(nodes)
    if what == "retry":
        wrapper = control("RetryUntilSuccessful", node,
                          num_attempts=rng.choice(("-1", "1", "2", "3")))
    else:
        wrapper = control("KeepRunningUntilFailure", node)
    return _replace_at(tree, path, wrapper)


_AS_SUPPORTED = {"SequenceWithMemory": "Sequence", "Parallel": "Sequence",
                 "Repeat": "RetryUntilSuccessful"}


def random_world_tree(spec: OracleSpec, rng: random.Random, size: int) -> Node:
    """A random tree (`btsynth.bt.randtree`) over the oracle's node kinds, with the spec's
    conditions and actions as leaves."""
    conditions, actions = sorted(spec.conditions), sorted(spec.skills)

    def convert(node: Node) -> Node:
        if node.kind == randtree.CONDITION_KIND:
            return Node(rng.choice(conditions), Category.CONDITION)
        if node.kind == randtree.ACTION_KIND:
            return Node(rng.choice(actions), Category.ACTION)
        if node.kind == "SubTree":
            return convert(node.children[0])
        kids = tuple(convert(c) for c in node.children)
        kind = _AS_SUPPORTED.get(node.kind, node.kind)
        if kind == "RetryUntilSuccessful":
            ports = (("num_attempts", dict(node.ports).get("num_attempts")
                      or dict(node.ports).get("num_cycles", "-1")),)
        else:
            ports = ()
        return replace(node, kind=kind, children=kids, ports=ports, name=None)

    return convert(randtree.random_tree(rng, size))


def trees_for(task: GroundTask, spec: RandomSpec, rng: random.Random) -> list[tuple[str, Node]]:
    """Both generators' trees, two mutants of each, and two random trees, each with its
    origin."""
    out = generated_trees(task)
    for origin, tree in list(out):
        for _ in range(2):
            m = mutant(tree, rng)
            if m is not None:
                out.append((f"{origin} mutant", m))
    out += [("random", random_world_tree(spec.oracle, rng, rng.randint(3, 12)))
            for _ in range(2)]
    return out
