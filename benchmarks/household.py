"""The household task list: backward-chaining time, tree size, cost against an optimal plan.

    python -m benchmarks.household [--domain domains/household.yaml] [--tasks 1-120]
                                   [--planner fast-downward-opt] [--planner-timeout S]
                                   [--no-planner] [--json FILE]

The domain is loaded and grounded once; what backward chaining learns about its world
whatever the goal (relaxed costs and relaxed plans from the initial state) is computed once
too and reported as "preparation". The world's h2 mutexes are computed only if some task
needs them (each goal's chain search prunes with the h2 pairs of its own relevant skills,
inside its synthesis time); the summary says whether any did, and what they cost when
computed afterwards for reference. Per task: in-process synthesis time, tree nodes, the
nominal cost (the skills the tree runs from the initial state when every skill succeeds,
ticked by our engine), and the cost of an optimal plan from a unified-planning engine with an
admissible heuristic (Fast Downward, A* with LM-cut: `fast-downward-opt`), with the skills'
costs as the metric. Prints every task, then medians, p95 and the cost ratios.
Targets: every task solved; synthesis median <= 10 ms, p95 <= 100 ms; nominal cost equal to
the optimal on >= 95 % of tasks, never above 1.25x.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

from btsynth.domain.load import load_domain
from btsynth.domain.tasks import select_task
from btsynth.errors import BtsynthError
from btsynth.synth.backchain.analysis import WorldAnalysis
from btsynth.synth.backchain.expander import synthesize
from btsynth.task.ground import GroundTask, ground, retarget
from btsynth.task.regime import Regime
from tests.support.optimal import optimal_cost
from tests.support.runs import nominal_run

REPO = Path(__file__).resolve().parent.parent
NOMINAL = Regime("init", "none", "none")


@dataclass(frozen=True)
class Row:
    task: int
    name: str
    goal: str
    ms: float | None
    cpu_ms: float | None
    nodes: int | None
    nominal_cost: float | None
    optimal_cost: float | None
    note: str = ""


def nominal_cost(tree, task: GroundTask) -> float | None:
    """Cost of the skills our engine runs from the initial state in good weather; None when
    the run does not end in SUCCESS with the goal holding."""
    outcome, cost = nominal_run("ours", tree, task)
    return cost if outcome == "success" else None


def _task_range(text: str, count: int) -> range:
    first, _, last = text.partition("-")
    return range(int(first), int(last or first) + 1) if text else range(1, count + 1)


def _percentile(values: list[float], share: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, max(0, round(share * len(ordered)) - 1))]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--domain", default=str(REPO / "domains" / "household.yaml"))
    parser.add_argument("--tasks", default="", metavar="FIRST-LAST")
    parser.add_argument("--planner", default="fast-downward-opt")
    parser.add_argument("--planner-timeout", type=float, default=120.0, metavar="S")
    parser.add_argument("--no-planner", action="store_true", help="skip the optimal planner")
    parser.add_argument("--timeout", type=float, default=30.0, help="synthesis seconds per task")
    parser.add_argument("--json", type=Path, default=None, metavar="FILE")
    args = parser.parse_args(argv)

    began = time.perf_counter()
    spec = load_domain([args.domain])
    world = ground(spec)
    loaded = time.perf_counter() - began
    began = time.perf_counter()
    analysis = WorldAnalysis(world)
    analysis.relaxed_plan_estimate(world.initial)  # relaxed costs and plans, once, here
    prepared = time.perf_counter() - began
    print(f"{spec.domain}: {len(spec.objects)} objects, {len(spec.skills)} lifted skills, "
          f"{len(world.skills)} ground skills, {len(world.atoms)} fluent atoms, "
          f"{len(spec.tasks)} tasks")
    print(f"load and ground {loaded * 1000:.0f} ms; preparation (relaxed costs and plans "
          f"from the initial state) {prepared * 1000:.0f} ms, once for every task")
    print(f"{'task':>4} {'ms':>9} {'nodes':>6} {'nominal':>8} {'optimal':>8}  goal")
    rows = []
    for number in _task_range(args.tasks, len(spec.tasks)):
        task_spec = select_task(spec, number)
        task = retarget(world, task_spec)
        goal = ", ".join(str(literal) for literal in task_spec.goal)
        name = spec.tasks[number - 1].name
        try:
            began, began_cpu = time.perf_counter(), time.process_time()
            result = synthesize(task, analysis=analysis, timeout=args.timeout)
            ms = (time.perf_counter() - began) * 1000
            cpu_ms: float | None = (time.process_time() - began_cpu) * 1000
            nominal = nominal_cost(result.tree, task)
            nodes, note = int(dict(result.details)["nodes"]), ""
        except BtsynthError as error:
            ms, cpu_ms, nominal, nodes = None, None, None, None
            note = f"{type(error).__name__}: {error}"[:80]
        optimal = None if args.no_planner else \
            optimal_cost(task_spec, args.planner, args.planner_timeout)
        row = Row(number, name, goal, ms, cpu_ms, nodes, nominal, optimal, note)
        rows.append(row)
        print(_line(row), flush=True)
    _summary(rows, args.no_planner)
    needed = "some task needed them" if analysis.knows_mutexes else "no task needed them"
    began = time.perf_counter()
    WorldAnalysis(world).mutexes  # noqa: B018 (timed for reference)
    print(f"world h2 mutexes: {needed}; computing them takes "
          f"{(time.perf_counter() - began) * 1000:.0f} ms")
    if args.json is not None:
        args.json.write_text(json.dumps([asdict(r) for r in rows], indent=2) + "\n",
                             encoding="utf-8")
    return 0


def _text(value, digits: int = 0) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def _line(row: Row) -> str:
    return (f"{row.task:4d} {_text(row.ms, 1):>9} {_text(row.nodes):>6} "
            f"{_text(row.nominal_cost, 1):>8} {_text(row.optimal_cost, 1):>8}  {row.goal}"
            + (f"  [{row.note}]" if row.note else ""))


def _summary(rows: list[Row], no_planner: bool) -> None:
    solved = [r for r in rows if r.nominal_cost is not None]
    print(f"\nsolved {len(solved)}/{len(rows)} (the tree reaches the goal from the initial "
          "state)")
    for what, times in (("synthesis", [r.ms for r in rows if r.ms is not None]),
                        ("synthesis CPU time", [r.cpu_ms for r in rows if r.cpu_ms is not None])):
        if times:
            print(f"{what}: median {statistics.median(times):.1f} ms, p95 "
                  f"{_percentile(times, 0.95):.1f} ms, max {max(times):.1f} ms")
    nodes = [r.nodes for r in rows if r.nodes is not None]
    if nodes:
        print(f"tree nodes: median {statistics.median(nodes):.0f}, max {max(nodes)}")
    if no_planner:
        return
    compared = [r for r in solved if r.optimal_cost]
    if not compared:
        print("no optimal plan to compare with")
        return
    ratios = [r.nominal_cost / r.optimal_cost for r in compared]  # type: ignore[operator]
    equal = sum(1 for ratio in ratios if ratio <= 1 + 1e-9)
    print(f"nominal cost / optimal cost over {len(compared)} tasks: equal on {equal} "
          f"({100 * equal / len(compared):.0f} %), mean {statistics.mean(ratios):.3f}, "
          f"max {max(ratios):.3f}")


if __name__ == "__main__":
    sys.exit(main())
