"""Where the symbolic engine's start-state closure spends its time, stage by stage.

    python -m benchmarks.closure                     # household --from all, at most 60 s
    python -m benchmarks.closure --blocks 8          # blocksworld 8 blocks instead
    python -m benchmarks.closure --seconds 300 --top 20

`verify --from all` closes the initial state under every world move (skills, failure
outcomes, disturbances) by levels (`btsynth.verify.symbolic.model.closure`, docs/design.md
6.1). On the household domain and on blocksworld from 9 blocks that closure is what keeps
the symbolic engine past a minute. This runs the closure alone, as the engine sets it up,
within --seconds, and prints per stage (the groups whose topmost variable is at one level,
deepest first) the images it took, the seconds and the BDD size of the running set when
the stage ended, then the --top slowest stages: the ones an improvement has to remove.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from btsynth.domain.load import load_domain
from btsynth.errors import LimitReached
from btsynth.task.ground import GroundTask, ground
from btsynth.task.regime import regime_for
from btsynth.task.statespace import other_moves, skill_moves
from btsynth.verify.symbolic.engine import variable_order
from btsynth.verify.symbolic.model import check_deadline, closure, world_moves
from btsynth.verify.symbolic.worlds import Function, WorldVars
from tests.support.families import blocksworld, write_pair

ROOT = Path(__file__).resolve().parent.parent


@dataclass
class Stage:
    index: int
    level: str  # the atom at the stage's level
    images: int = 0
    seconds: float = 0.0
    nodes: int = 0  # the running set's BDD size before the stage's last image


@dataclass
class Closure:
    stages: list[Stage] = field(default_factory=list)
    total: int = 0  # stages in all
    finished: bool = False
    seconds: float = 0.0


def start_state_closure(task: GroundTask, seconds: float) -> Closure:
    """The closure `verify --from all` computes for its start states, timed stage by stage."""
    regime = regime_for(task.spec, "all")
    worlds = WorldVars(len(task.atoms), variable_order(task))
    groups = world_moves(worlds, skill_moves(task) + other_moves(
        task, regime.failures, regime.with_disturbances))
    deadline = time.monotonic() + seconds
    out = Closure()
    began = last = time.monotonic()

    def charge() -> None:
        """The time since the last image began, to the stage that image ran in."""
        nonlocal last
        now = time.monotonic()
        if out.stages:
            out.stages[-1].seconds += now - last
        last = now

    def stage(done: int, total: int, level: int, found: Function) -> None:
        charge()
        if not out.stages or out.stages[-1].index != done:
            out.stages.append(Stage(done, _atom_at(worlds, task, level)))
        out.stages[-1].images += 1
        out.stages[-1].nodes = len(found)
        out.total = total

    try:
        closure(worlds, worlds.world(task.initial), groups, False,
                check=lambda: check_deadline(deadline, "closing the start states"),
                stage=stage)
    except LimitReached:
        pass
    else:
        out.finished = True
    charge()
    out.seconds = time.monotonic() - began
    return out


def _atom_at(worlds: WorldVars, task: GroundTask, level: int) -> str:
    """The world atom at a BDD level (a stage of groups that touch nothing lies below them
    all)."""
    if level >= len(task.atoms):
        return "(nothing)"
    return str(task.atoms[worlds.x.index(worlds.bdd.var_at_level(level))])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--blocks", type=int, default=None, metavar="N",
                        help="blocksworld with N blocks instead of the household domain")
    parser.add_argument("--seconds", type=float, default=60.0, metavar="S")
    parser.add_argument("--top", type=int, default=10, metavar="K")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as scratch:
        if args.blocks is None:
            name, paths = "household", [str(ROOT / "domains" / "household.yaml")]
        else:
            name = f"blocksworld {args.blocks} blocks"
            pair = write_pair(blocksworld(args.blocks), Path(scratch) / "blocks")
            paths = [str(p) for p in pair]
        task = ground(load_domain(paths))
    run = start_state_closure(task, args.seconds)
    ended = "closed" if run.finished else f"stopped at --seconds {args.seconds:g}"
    reached = run.stages[-1].index + 1 if run.stages else 0
    print(f"{name}: {len(task.atoms)} atoms; start-state closure {ended} after "
          f"{run.seconds:.1f} s, in stage {reached} of {run.total}, "
          f"{sum(s.images for s in run.stages):,} images")
    print(f"{'stage':>6} {'level':<36} {'images':>7} {'seconds':>8} {'BDD nodes':>10}")
    slowest = sorted(run.stages, key=lambda s: -s.seconds)[:args.top]
    for s in sorted(slowest, key=lambda s: s.index):
        print(f"{s.index:>6} {s.level:<36} {s.images:>7,} {s.seconds:>8.2f} {s.nodes:>10,}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
