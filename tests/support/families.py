"""Scaling problem families, written as PDDL text (deterministic for a given size and seed).

Each generator returns a `PddlPair(domain_text, problem_text)`; `write_pair` stores one in a
directory as `domain.pddl` and `problem.pddl`. The domains are the ones shipped in
domains/pddl/ (read from there, so there is one copy of each domain).

    python -m tests.support.families blocksworld 6 --seed 1 -o out/    # writes out/domain.pddl ...
"""

from __future__ import annotations

import argparse
import random
import sys
from dataclasses import dataclass
from itertools import pairwise
from pathlib import Path

PDDL_DIR = Path(__file__).resolve().parent.parent.parent / "domains" / "pddl"

BLOCKS_RANGE = range(3, 13)
BLOCKS_LARGEST = 14  # the verifier's benchmark goes beyond BLOCKS_RANGE (from all states)
BALLS_RANGE = range(2, 21)
PACKAGES_RANGE = range(1, 13)


@dataclass(frozen=True)
class PddlPair:
    domain_text: str
    problem_text: str


def _domain_text(family: str) -> str:
    return (PDDL_DIR / family / "domain.pddl").read_text(encoding="utf-8")


def _check_size(what: str, n: int, allowed: range) -> None:
    if n not in allowed:
        raise ValueError(f"{what}: expected {allowed.start}..{allowed.stop - 1}, got {n}")


def _random_towers(blocks: list[str], rng: random.Random) -> list[list[str]]:
    """A random partition of the blocks into towers (bottom first)."""
    order = blocks[:]
    rng.shuffle(order)
    towers: list[list[str]] = []
    for block in order:
        choice = rng.randrange(len(towers) + 1)
        if choice == len(towers):
            towers.append([block])
        else:
            towers[choice].append(block)
    return towers


def _tower_atoms(towers: list[list[str]]) -> list[str]:
    atoms = []
    for tower in towers:
        atoms.append(f"(ontable {tower[0]})")
        atoms.extend(f"(on {upper} {lower})" for lower, upper in pairwise(tower))
        atoms.append(f"(clear {tower[-1]})")
    return atoms


def blocksworld(n_blocks: int, seed: int = 0) -> PddlPair:
    """n blocks in random towers, to be rearranged into other random towers."""
    _check_size("blocksworld blocks", n_blocks, range(BLOCKS_RANGE.start, BLOCKS_LARGEST + 1))
    rng = random.Random(f"blocksworld-{n_blocks}-{seed}")
    blocks = [f"b{i}" for i in range(1, n_blocks + 1)]
    initial = _random_towers(blocks, rng)
    goal = _random_towers(blocks, rng)
    while goal == initial:
        goal = _random_towers(blocks, rng)
    goal_atoms = [a for a in _tower_atoms(goal) if a.startswith("(on ")]
    problem = "\n".join([
        f"(define (problem blocksworld-{n_blocks}-seed{seed})",
        "  (:domain blocksworld)",
        f"  (:objects {' '.join(blocks)} - block)",
        f"  (:init {' '.join(sorted(_tower_atoms(initial)))} (handempty))",
        f"  (:goal (and {' '.join(sorted(goal_atoms))})))",
        "",
    ])
    return PddlPair(_domain_text("blocksworld"), problem)


def gripper(n_balls: int) -> PddlPair:
    """Carry n balls from room A to room B with two grippers."""
    _check_size("gripper balls", n_balls, BALLS_RANGE)
    balls = [f"ball{i}" for i in range(1, n_balls + 1)]
    problem = "\n".join([
        f"(define (problem gripper-{n_balls})",
        "  (:domain gripper)",
        f"  (:objects rooma roomb - room {' '.join(balls)} - ball left right - gripper)",
        "  (:init (at-robby rooma) (free left) (free right)",
        f"         {' '.join(f'(at {b} rooma)' for b in balls)})",
        f"  (:goal (and {' '.join(f'(at {b} roomb)' for b in balls)})))",
        "",
    ])
    return PddlPair(_domain_text("gripper"), problem)


def logistics(n_packages: int, seed: int = 0) -> PddlPair:
    """k packages between three cities (an office and an airport each, one truck per city,
    one airplane); every package starts and ends at a random place, never the same one."""
    _check_size("logistics packages", n_packages, PACKAGES_RANGE)
    rng = random.Random(f"logistics-{n_packages}-{seed}")
    cities = ["city1", "city2", "city3"]
    places = [(f"office{i}", f"city{i}") for i in (1, 2, 3)] + \
             [(f"airport{i}", f"city{i}") for i in (1, 2, 3)]
    names = [p for p, _ in places]
    packages = [f"pkg{i}" for i in range(1, n_packages + 1)]
    init = [f"(in-city {p} {c})" for p, c in places]
    init += [f"(at truck{i} office{i})" for i in (1, 2, 3)] + ["(at plane1 airport1)"]
    goal = []
    for pkg in packages:
        start, end = rng.sample(names, 2)
        init.append(f"(at {pkg} {start})")
        goal.append(f"(at {pkg} {end})")
    problem = "\n".join([
        f"(define (problem logistics-{n_packages}-seed{seed})",
        "  (:domain logistics)",
        f"  (:objects {' '.join(cities)} - city office1 office2 office3 - location",
        "            airport1 airport2 airport3 - airport truck1 truck2 truck3 - truck",
        f"            plane1 - airplane {' '.join(packages)} - package)",
        f"  (:init {' '.join(init)})",
        f"  (:goal (and {' '.join(goal)})))",
        "",
    ])
    return PddlPair(_domain_text("logistics"), problem)


FAMILIES = {
    "blocksworld": lambda n, seed: blocksworld(n, seed),
    "gripper": lambda n, seed: gripper(n),
    "logistics": lambda n, seed: logistics(n, seed),
}


def write_pair(pair: PddlPair, directory: Path) -> tuple[Path, Path]:
    """Write domain.pddl and problem.pddl into `directory`; return their paths."""
    directory.mkdir(parents=True, exist_ok=True)
    domain, problem = directory / "domain.pddl", directory / "problem.pddl"
    domain.write_text(pair.domain_text, encoding="utf-8")
    problem.write_text(pair.problem_text, encoding="utf-8")
    return domain, problem


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("family", choices=sorted(FAMILIES))
    parser.add_argument("size", type=int)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("-o", "--out", type=Path, required=True)
    args = parser.parse_args(argv)
    try:
        pair = FAMILIES[args.family](args.size, args.seed)
    except ValueError as error:
        print(f"families: {error}", file=sys.stderr)
        return 2
    for path in write_pair(pair, args.out):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
