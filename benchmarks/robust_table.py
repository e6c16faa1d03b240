"""Robust synthesis (`generate --robust`): rounds, seconds and tree growth per shipped domain.

    python -m benchmarks.synthesis --robust [--robust-from init,all] [--json FILE]
    python -m benchmarks.robust_table [--from init,all] [--methods backchain,planner]

Columns: problem, method, start set, rounds (extension rounds after the method's ordinary
tree), seconds (synthesis and every verification), nodes of the ordinary tree -> nodes of the
robust one, region of attraction, unrecoverable states met; or the error that stopped it.
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass

from benchmarks.common import shipped
from btsynth.domain.load import load_domain
from btsynth.errors import BtsynthError
from btsynth.synth.generate import Request
from btsynth.synth.robust.loop import synthesize_robust
from btsynth.task.ground import ground

METHODS = ("backchain", "planner")


@dataclass(frozen=True)
class RobustRow:
    problem: str
    method: str
    start: str
    rounds: int | None
    seconds: float
    nodes_before: int | None
    nodes_after: int | None
    region: str
    unrecoverable: int | None
    note: str = ""


def measure_robust(name: str, paths: tuple[str, ...], method: str, start: str,
                   timeout: float | None) -> RobustRow:
    began = time.perf_counter()
    try:
        task = ground(load_domain(list(paths)))
        result = synthesize_robust(task, Request(method=method, robust=True, start=start,
                                                 timeout=timeout))
    except BtsynthError as error:
        first = str(error).splitlines()[0]
        return RobustRow(name, method, start, None, round(time.perf_counter() - began, 2),
                         None, None, "-", None, f"{type(error).__name__}: {first[:70]}")
    v = result.verification
    return RobustRow(name, method, start, len(result.rounds) - 1,
                     round(time.perf_counter() - began, 2), result.rounds[0].nodes,
                     result.rounds[-1].nodes, f"{v.region_of_attraction}/{v.states_considered}",
                     v.unrecoverable_states)


HEADER = (f"{'problem':26s} {'method':9s} {'from':4s} {'rounds':>6} {'s':>7} "
          f"{'nodes':>13} {'region':>11} {'unrec':>5}")


def line(row: RobustRow) -> str:
    if row.rounds is None:
        return (f"{row.problem:26s} {row.method:9s} {row.start:4s} {'-':>6} {row.seconds:7.2f} "
                f"{'-':>13} {'-':>11} {'-':>5}  {row.note}")
    nodes = f"{row.nodes_before}->{row.nodes_after}"
    return (f"{row.problem:26s} {row.method:9s} {row.start:4s} {row.rounds:6d} "
            f"{row.seconds:7.2f} {nodes:>13} {row.region:>11} {row.unrecoverable:5d}")


def robust_rows(problems, starts=("init",), methods=METHODS, timeout: float | None = None,
                echo=print) -> list[RobustRow]:
    """One row per (problem, start, method), printed as it is measured."""
    echo(HEADER)
    rows = []
    for name, paths in problems:
        for start in starts:
            for method in methods:
                row = measure_robust(name, paths, method, start, timeout)
                rows.append(row)
                echo(line(row))
    return rows


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--from", dest="starts", default="init")
    parser.add_argument("--methods", default=",".join(METHODS))
    parser.add_argument("--timeout", type=float, default=None)
    args = parser.parse_args(argv)
    robust_rows(shipped(), tuple(args.starts.split(",")), tuple(args.methods.split(",")),
                args.timeout, echo=lambda text: print(text, flush=True))
    return 0


if __name__ == "__main__":
    sys.exit(main())
