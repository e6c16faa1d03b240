"""Tick speed: our engine vs BehaviorTree.CPP (behaviortreepy) vs py_trees, same random trees.

    python -m benchmarks.tick [--sizes 10,100,500,2000] [--seconds 0.3] [--seed 1] [--repeat 3]

Columns (ticks per second; higher is better):
  ours/script   our engine, leaves are Python callbacks returning scripted statuses
  ours/world    our engine, leaves are world-model bit tests and actions (docs/design.md §5)
  btcpp/script  BehaviorTree.CPP through behaviortreepy, the same Python leaf callbacks
  py_trees      py_trees, the nearest equivalent node kinds, scripted leaves
  ours/builtin  our engine, tree whose leaves are only AlwaysSuccess/AlwaysFailure
  btcpp/builtin BehaviorTree.CPP, same built-in-leaf tree (no Python in the tick)
Ratios: ours/script over btcpp/script and over py_trees; ours/builtin over btcpp/builtin.
Times are CPU time of this process (robust on a shared machine); with --repeat N each
figure is the best of N measurements. Targets: ours/script faster than btcpp/script at
every size, and at least 10x py_trees.
"""

from __future__ import annotations

import argparse
import random
import time
from dataclasses import replace

from btsynth.bt import randtree
from btsynth.bt.nodes import Category, Node, Status, control
from btsynth.bt.randtree import ACTION_KIND, CONDITION_KIND, random_tree
from btsynth.bt.scripted import compile_scripted
from btsynth.domain.model import Atom, ObjectDecl, Predicate, Skill, Spec
from btsynth.sim.tick import compile_tree
from btsynth.task.ground import GroundSkill, GroundTask

N_FLUENTS = 24
PERIOD = 5


class Script:
    """Cyclic per-leaf statuses: conditions SUCCESS/FAILURE, actions mostly RUNNING."""

    def __init__(self, rng: random.Random, leaves: tuple[Node, ...]):
        self.table = []
        for leaf in leaves:
            ends = (int(Status.SUCCESS), int(Status.FAILURE))
            options = (ends if leaf.category is Category.CONDITION
                       else (int(Status.RUNNING),) * 2 + ends)
            self.table.append([rng.choice(options) for _ in range(PERIOD)])
        self.position = [0] * len(self.table)

    def __call__(self, index: int) -> int:
        k = self.position[index]
        self.position[index] = k + 1
        return self.table[index][k % PERIOD]


def synthetic_task(rng: random.Random) -> GroundTask:
    """Fluents f0..f23 (no parameters) and skills a0..a23 with random masks."""
    predicates = tuple(Predicate(f"f{i}", (), f"F{i}") for i in range(N_FLUENTS))
    skills = tuple(Skill(f"a{i}", (), (), (), f"A{i}", duration=i % 3) for i in range(N_FLUENTS))
    spec = Spec("synthetic", "synthetic", (), (ObjectDecl("o", "object"),), predicates, skills,
                (), ())
    ground = []
    for i in range(N_FLUENTS):
        pre = 1 << rng.randrange(N_FLUENTS) if rng.random() < 0.5 else 0
        add, delete = 1 << rng.randrange(N_FLUENTS), 1 << rng.randrange(N_FLUENTS)
        ground.append(GroundSkill(f"a{i}", (), pre, 0, add, delete & ~add, i % 3))
    atoms = tuple(Atom(f"f{i}") for i in range(N_FLUENTS))
    return GroundTask(spec, atoms, frozenset(), rng.getrandbits(N_FLUENTS), 0, 0, tuple(ground))


def world_leaves(tree: Node, rng: random.Random) -> Node:
    return randtree.world_leaves(tree, rng, N_FLUENTS)


def builtin_leaves(tree: Node, rng: random.Random) -> Node:
    def fill(node: Node) -> Node:
        if node.kind in (CONDITION_KIND, ACTION_KIND):
            return control("AlwaysSuccess" if rng.random() < 0.6 else "AlwaysFailure")
        return replace(node, children=tuple(fill(c) for c in node.children))
    return fill(tree)


def rate(step, seconds: float) -> float:
    """Ticks per second of `step()`, measured for about `seconds`."""
    count, start = 0, time.process_time()
    batch = 1
    while True:
        for _ in range(batch):
            step()
        count += batch
        elapsed = time.process_time() - start
        if elapsed >= seconds:
            return count / elapsed
        batch = min(batch * 2, 4096)


def ours_scripted(tree: Node, script: Script):
    exe = compile_scripted(tree)
    state = [exe.initial_memory]

    def step() -> None:
        _, state[0] = exe.tick(state[0], script)
    return step


def ours_world(tree: Node, task: GroundTask, rng: random.Random):
    exe = compile_tree(tree, task, "any")
    world, memory = task.initial, exe.initial_memory
    choose = lambda i, n: rng.randrange(n)  # noqa: E731

    def step() -> None:
        nonlocal world, memory
        status, after, memory = exe.tick(world, memory, choose)
        world = after if status is Status.RUNNING else task.initial
    return step


def btcpp_tree(tree: Node, script: Script):
    from btsynth.sim.reference import ReferenceTree
    reference = ReferenceTree(tree, script, script, script, lambda i: None)
    return reference.tick


def py_trees_tree(tree: Node, script: Script):
    import py_trees
    from py_trees import behaviours, common, composites, decorators

    status = {int(Status.SUCCESS): common.Status.SUCCESS,
              int(Status.FAILURE): common.Status.FAILURE,
              int(Status.RUNNING): common.Status.RUNNING}

    class Leaf(py_trees.behaviour.Behaviour):
        def __init__(self, index: int):
            super().__init__(f"L{index}")
            self.index = index

        def update(self):
            return status[script(self.index)]

    def convert(node: Node):
        kids = [convert(c) for c in node.children]
        kind = node.kind
        if kind in (CONDITION_KIND, ACTION_KIND):
            if node.name is None:
                raise ValueError("a leaf of a benchmark tree is named L<index>")
            return Leaf(int(node.name[1:]))
        table = {
            "Sequence": lambda: composites.Sequence("seq", memory=True, children=kids),
            "SequenceWithMemory": lambda: composites.Sequence("swm", memory=True, children=kids),
            "ReactiveSequence": lambda: composites.Sequence("rseq", memory=False, children=kids),
            "Fallback": lambda: composites.Selector("fb", memory=True, children=kids),
            "ReactiveFallback": lambda: composites.Selector("rfb", memory=False, children=kids),
            "Parallel": lambda: composites.Parallel(
                "par", common.ParallelPolicy.SuccessOnOne()
                if node.port("success_count") == "1" else common.ParallelPolicy.SuccessOnAll(),
                children=kids),
            "Inverter": lambda: decorators.Inverter("inv", kids[0]),
            "ForceSuccess": lambda: decorators.FailureIsSuccess("fs", kids[0]),
            "ForceFailure": lambda: decorators.SuccessIsFailure("ff", kids[0]),
            "RetryUntilSuccessful": lambda: decorators.Retry(
                "retry", kids[0], max(1, int(node.port("num_attempts") or "-1"))),
            "Repeat": lambda: decorators.Repeat(
                "repeat", kids[0], max(1, int(node.port("num_cycles") or "-1"))),
            "KeepRunningUntilFailure": lambda: decorators.SuccessIsRunning("kruf", kids[0]),
            "SubTree": lambda: kids[0],
            "AlwaysSuccess": lambda: behaviours.Success("ok"),
            "AlwaysFailure": lambda: behaviours.Failure("fail"),
        }
        return table[kind]()

    root = convert(tree)
    root.setup_with_descendants()
    return root.tick_once


def btcpp_builtin(tree: Node):
    import behaviortreepy

    from btsynth.bt.xml import write_xml
    factory = behaviortreepy.BehaviorTreeFactory()
    handle = factory.create_tree_from_text(write_xml(tree))
    return handle.tick_exactly_once


def best_rate(make_step, seconds: float, repeat: int) -> float:
    """The best of `repeat` measurements, each of a freshly built step."""
    return max(rate(make_step(), seconds) for _ in range(repeat))


def measure(size: int, seed: int, seconds: float, repeat: int = 1) -> dict[str, float]:
    rng = random.Random(seed * 7919 + size)
    tree = random_tree(rng, size, builtin_leaves=False)
    leaves = compile_scripted(tree).leaves
    plain = builtin_leaves(tree, random.Random(seed))
    steps = {
        "ours/script": lambda: ours_scripted(tree, Script(random.Random(seed), leaves)),
        "ours/world": lambda: ours_world(world_leaves(tree, random.Random(seed)),
                                         synthetic_task(random.Random(seed)),
                                         random.Random(seed)),
        "btcpp/script": lambda: btcpp_tree(tree, Script(random.Random(seed), leaves)),
        "py_trees": lambda: py_trees_tree(tree, Script(random.Random(seed), leaves)),
        "ours/builtin": lambda: ours_scripted(plain, Script(random.Random(seed), ())),
        "btcpp/builtin": lambda: btcpp_builtin(plain),
    }
    results = {name: best_rate(make, seconds, repeat) for name, make in steps.items()}
    return results


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="10,30,100,300,1000,2000")
    parser.add_argument("--seconds", type=float, default=0.3, help="per measurement")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--repeat", type=int, default=1, help="best of N measurements")
    args = parser.parse_args()
    columns = ("ours/script", "ours/world", "btcpp/script", "py_trees", "ours/builtin",
               "btcpp/builtin")
    header = f"{'nodes':>6} " + " ".join(f"{c:>13}" for c in columns)
    header += f" {'vs btcpp':>9} {'vs py_trees':>11} {'builtin':>8}"
    print("ticks per second")
    print(header)
    for size in (int(s) for s in args.sizes.split(",")):
        r = measure(size, args.seed, args.seconds, args.repeat)
        row = f"{size:>6} " + " ".join(f"{r[c]:>13,.0f}" for c in columns)
        row += (f" {r['ours/script'] / r['btcpp/script']:>8.2f}x"
                f" {r['ours/script'] / r['py_trees']:>10.2f}x"
                f" {r['ours/builtin'] / r['btcpp/builtin']:>7.2f}x")
        print(row, flush=True)


if __name__ == "__main__":
    main()
