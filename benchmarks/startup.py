"""Start-up time of each command, as a ratio to `python -c pass`.

    python -m benchmarks.startup [--repeat 5]

Each command runs in a fresh interpreter on a small input (the two-room example spec and
its tree; `generate` also on the shipped pick-and-place domain), so the time is mostly
imports: the ratio shows what a command pays before its own work. Figures are the best of
--repeat wall-clock runs, after one untimed run of each that leaves the modules' bytecode
in a scratch cache, as an installed package has it (PYTHONDONTWRITEBYTECODE in the
environment would otherwise make every run compile btsynth's sources again).

Two baselines are printed. `python -c pass` runs the venv's start-up files (.pth): in an
editable install (`pip install -e .`) those import setuptools' editable finder, which every
command pays too and which makes the ratios look smaller than in a regular install; the
first line says which install this is. `python -S -c pass` skips them all (and `site`), the
interpreter alone. Commands run as a user runs them, through the venv's `btsynth` script
(`python -m btsynth_cli` when there is none, which also pays for `runpy`). Only the
commands that read PDDL, plan (`--method planner`) or export PDDL import unified-planning
(`btsynth.registry`).
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from benchmarks.common import REPO

SPEC = REPO / "tests" / "specs" / "two_rooms.yaml"
PICK_PLACE = REPO / "domains" / "pick_place.yaml"  # the start-up target's domain (README)
PDDL = REPO / "domains" / "pddl" / "blocksworld"
# what `python -c pass` imports in an editable install and not in a regular one
EDITABLE_FINDER_CHECK = "import sys; print(any('__editable__' in m for m in sys.modules))"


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


def child_environment(scratch: Path) -> dict[str, str]:
    """The environment the commands run in: bytecode written to and read from a cache of
    their own."""
    env = {name: value for name, value in os.environ.items()
           if name != "PYTHONDONTWRITEBYTECODE"}
    env["PYTHONPYCACHEPREFIX"] = str(scratch / "pycache")
    return env


def best_seconds(argv: list[str], repeat: int, env: dict[str, str]) -> float:
    subprocess.run(argv, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                   env=env)  # untimed: writes the bytecode cache
    best = float("inf")
    for _ in range(repeat):
        began = time.perf_counter()
        subprocess.run(argv, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                       env=env)
        best = min(best, time.perf_counter() - began)
    return best


def editable_install(env: dict[str, str]) -> bool:
    """Whether `python -c pass` in this venv imports setuptools' editable finder."""
    run = subprocess.run([sys.executable, "-c", EDITABLE_FINDER_CHECK], check=True,
                         capture_output=True, text=True, env=env)
    return run.stdout.strip() == "True"


def entry_point() -> list[str]:
    """How a user starts btsynth: the venv's console script, else `python -m btsynth_cli`."""
    script = Path(sys.executable).with_name("btsynth")
    return [str(script)] if script.is_file() else [sys.executable, "-m", "btsynth_cli"]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as scratch:
        env = child_environment(Path(scratch))
        print("install: " + ("editable (every python of this venv, `-c pass` included, "
                             "imports setuptools' editable finder)" if editable_install(env)
                             else "regular (no editable finder at start-up)"))
        btsynth = entry_point()
        print("command line: " + " ".join(Path(word).name for word in btsynth))
        baseline = best_seconds([sys.executable, "-c", "pass"], args.repeat, env)
        bare = best_seconds([sys.executable, "-S", "-c", "pass"], args.repeat, env)
        print(f"{'command':24s} {'seconds':>8} {'x python -c pass':>17} {'x python -S':>12}")
        print(f"{'python -c pass':24s} {baseline:8.3f} {1.0:17.1f} {baseline / bare:12.1f}")
        print(f"{'python -S -c pass':24s} {bare:8.3f} {bare / baseline:17.1f} {1.0:12.1f}")
        for label, command in commands(Path(scratch)):
            seconds = best_seconds([*btsynth, *command],
                                   args.repeat, env)
            print(f"{label:24s} {seconds:8.3f} {seconds / baseline:17.1f} "
                  f"{seconds / bare:12.1f}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
