"""Backward-chaining synthesis: time and tree size for every shipped domain and scaling family.

    python -m benchmarks.synthesis [--families blocksworld,gripper,logistics] [--max-size N]
                                   [--timeout S] [--repeat R] [--json FILE]

Columns: problem, how the tree was built (ppa / regression chain / complete regression),
milliseconds of wall clock and of CPU time of this process (each the best of --repeat runs,
grounding excluded; CPU time is steadier on a shared machine), tree nodes, tree depth,
whether the tree withstands the domain's declared failures and disturbances. Targets:
pick_place < 50 ms, blocksworld with 8 blocks < 1 s.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from dataclasses import asdict, dataclass
from pathlib import Path

from benchmarks.common import shipped
from benchmarks.robust_table import robust_rows
from btsynth.domain.load import load_domain
from btsynth.errors import BtsynthError
from btsynth.synth.backchain.expander import synthesize
from btsynth.task.ground import ground
from tests.support.families import BALLS_RANGE, BLOCKS_RANGE, FAMILIES, PACKAGES_RANGE, write_pair

SIZES = {"blocksworld": BLOCKS_RANGE, "gripper": BALLS_RANGE, "logistics": PACKAGES_RANGE}
SHORT = {"ppa": "ppa", "regression (chain from the initial state)": "regr-chain",
         "regression (complete)": "regr-complete"}


@dataclass(frozen=True)
class Row:
    problem: str
    tree: str
    ms: float | None
    cpu_ms: float | None
    nodes: int | None
    depth: int | None
    robust: str
    note: str = ""


def measure(name: str, paths: tuple[str, ...], timeout: float, repeat: int) -> Row:
    try:
        task = ground(load_domain(list(paths)))
        best = best_cpu = float("inf")
        for _ in range(max(1, repeat)):
            began, began_cpu = time.perf_counter(), time.process_time()
            result = synthesize(task, timeout=timeout)
            elapsed, cpu = time.perf_counter() - began, time.process_time() - began_cpu
            best, best_cpu = min(best, elapsed), min(best_cpu, cpu)
    except BtsynthError as error:
        return Row(name, type(error).__name__, None, None, None, None, "-", str(error)[:60])
    details = dict(result.details)
    return Row(name, SHORT.get(details["tree"], details["tree"]), round(best * 1000, 2),
               round(best_cpu * 1000, 2), int(details["nodes"]), int(details["depth"]),
               details["robust"])


def family_rows(families: list[str], max_size: int | None, timeout: float,
                repeat: int) -> list[Row]:
    rows = []
    with tempfile.TemporaryDirectory() as scratch:
        for family in families:
            for n in SIZES[family]:
                if max_size is not None and n > max_size:
                    break
                directory = Path(scratch) / f"{family}-{n}"
                paths = write_pair(FAMILIES[family](n, 0), directory)
                row = measure(f"{family}-{n}", tuple(map(str, paths)), timeout, repeat)
                rows.append(row)
                print(_line(row), flush=True)
                if row.ms is None:
                    break  # larger sizes of this family will not do better
    return rows


def _line(row: Row) -> str:
    ms = f"{row.ms:10.2f}" if row.ms is not None else f"{'-':>10}"
    cpu = f"{row.cpu_ms:10.2f}" if row.cpu_ms is not None else f"{'-':>10}"
    nodes = f"{row.nodes:7d}" if row.nodes is not None else f"{'-':>7}"
    depth = f"{row.depth:5d}" if row.depth is not None else f"{'-':>5}"
    return (f"{row.problem:28s} {row.tree:14s} {ms} {cpu} {nodes} {depth}  {row.robust:6s} "
            f"{row.note}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--families", default="blocksworld,gripper,logistics")
    parser.add_argument("--max-size", type=int, default=None)
    parser.add_argument("--timeout", type=float, default=30.0)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--json", type=Path, default=None, metavar="FILE")
    parser.add_argument("--robust", action="store_true",
                        help="also robust synthesis (generate --robust) on the shipped domains: "
                             "rounds, seconds, tree growth (benchmarks.robust_table)")
    parser.add_argument("--robust-from", default="init", metavar="init,all")
    args = parser.parse_args(argv)
    families = [f for f in args.families.split(",") if f]
    unknown = [f for f in families if f not in SIZES]
    if unknown:
        print(f"synthesis: unknown family {', '.join(unknown)}; known: {', '.join(SIZES)}",
              file=sys.stderr)
        return 2
    print(f"{'problem':28s} {'tree':14s} {'ms':>10} {'cpu ms':>10} {'nodes':>7} {'depth':>5}"
          "  robust")
    rows = []
    for name, paths in shipped():
        row = measure(name, paths, args.timeout, args.repeat)
        rows.append(row)
        print(_line(row), flush=True)
    rows += family_rows(families, args.max_size, args.timeout, args.repeat)
    if args.robust:
        print()
        robust = robust_rows(shipped(), tuple(args.robust_from.split(",")),
                             timeout=args.timeout, echo=lambda text: print(text, flush=True))
        rows += robust  # type: ignore[arg-type]
    if args.json is not None:
        args.json.write_text(json.dumps([asdict(r) for r in rows], indent=2) + "\n",
                             encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
