"""Start-up time of each command, as a ratio to `python -c pass`.

    python -m benchmarks.startup [--repeat 5]

Each command runs in a fresh interpreter on a small input (the two-room example spec and
its tree; `generate` also on the shipped pick-and-place domain), so the time is mostly
imports: the ratio shows what a command pays before its own
work. Figures are the best of --repeat wall-clock runs. Only the commands that read PDDL,
plan (`--method planner`) or export PDDL import unified-planning (`btsynth.registry`).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from benchmarks.common import REPO

SPEC = REPO / "tests" / "specs" / "two_rooms.yaml"
PICK_PLACE = REPO / "domains" / "pick_place.yaml"  # the start-up target's domain (README)
PDDL = REPO / "domains" / "pddl" / "blocksworld"


def commands(scratch: Path) -> list[tuple[str, list[str]]]:
    tree = scratch / "two_rooms.xml"
    return [
        ("--help", ["--help"]),
        ("generate (backchain)", ["generate", str(SPEC), "-o", str(tree)]),
        ("generate pick_place", ["generate", str(PICK_PLACE),
                                 "-o", str(scratch / "pick_place.xml")]),
        ("validate", ["validate", str(SPEC)]),
        ("show", ["show", str(tree)]),
        ("render (svg)", ["render", str(tree), "-o", str(scratch / "two_rooms.svg")]),
        ("verify", ["verify", str(SPEC), str(tree)]),
        ("simulate", ["simulate", str(SPEC), str(tree), "--runs", "1"]),
        ("validate (pddl)", ["validate", str(PDDL / "domain.pddl"), str(PDDL / "sussman.pddl")]),
        ("export-pddl", ["export-pddl", str(SPEC), "-o", str(scratch / "pddl")]),
        ("generate (planner)", ["generate", str(SPEC), "--method", "planner",
                                "-o", str(scratch / "planned.xml")]),
    ]


def best_seconds(argv: list[str], repeat: int) -> float:
    best = float("inf")
    for _ in range(repeat):
        began = time.perf_counter()
        subprocess.run(argv, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        best = min(best, time.perf_counter() - began)
    return best


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args(argv)
    baseline = best_seconds([sys.executable, "-c", "pass"], args.repeat)
    print(f"{'command':24s} {'seconds':>8} {'x python -c pass':>17}")
    print(f"{'python -c pass':24s} {baseline:8.3f} {1.0:17.1f}")
    with tempfile.TemporaryDirectory() as scratch:
        for label, command in commands(Path(scratch)):
            seconds = best_seconds([sys.executable, "-m", "btsynth_cli", *command], args.repeat)
            print(f"{label:24s} {seconds:8.3f} {seconds / baseline:17.1f}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
