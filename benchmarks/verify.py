"""Verifier speed, explicit and symbolic engine: configurations per second and seconds.

Per domain and per size, the two engines on the same rows.

    python -m benchmarks.verify                 # shipped domains, blocksworld 4-7 --from all,
                                                # household, blocksworld 10-14 --from all
    python -m benchmarks.verify --blocks 4 5 6  # choose the blocksworld sizes
    python -m benchmarks.verify --repeat 3      # best of 3 runs per row
    python -m benchmarks.verify --large 10 12   # the large blocksworld sizes (symbolic only,
                                                # each within --large-timeout seconds)

Trees come from backward chaining (`btsynth generate --method backchain`), the fastest
generator, so that the table measures the verifier (compiling the tree included). `seconds`
is wall-clock, `cpu s` the CPU time of this process (steadier on a shared machine); the
verifier is single-threaded. Each run starts after a garbage collection, so that no run
pays for the garbage of the one before. A run that stops at a limit (configurations, time)
shows the verdict "limit". Targets: explicit >= 100,000 configurations/s on blocksworld
with 7 blocks from all states, and blocksworld with 6 blocks from all states in under
10 s; symbolic within 3x of explicit on blocksworld with 7 blocks from all states, and
blocksworld with 10 blocks from all states in at most 60 s. The household domain (when
domains/household.yaml exists) has rows of its own, each within --large-timeout seconds.
"""

from __future__ import annotations

import argparse
import gc
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from btsynth.domain.load import load_domain
from btsynth.errors import LimitReached
from btsynth.synth.generate import Request, generate
from btsynth.task.ground import ground
from btsynth.task.regime import regime_for
from btsynth.verify.symbolic.engine import verify_symbolic
from btsynth.verify.verifier import Verification, verify
from tests.support.catalogue import ALL_DOMAINS, domain_id
from tests.support.families import blocksworld, write_pair

ROOT = Path(__file__).resolve().parent.parent

ENGINES = ("explicit", "symbolic")


@dataclass(frozen=True)
class Row:
    name: str
    start: str
    engine: str
    verdict: str
    configurations: int
    world_states: int
    seconds: float  # wall clock
    cpu_seconds: float  # this process only (the machine may be shared)

    @property
    def rate(self) -> float:
        if not self.configurations:
            return 0.0
        return self.configurations / self.seconds if self.seconds > 0 else float("inf")

    @property
    def cpu_rate(self) -> float:
        if not self.configurations:
            return 0.0
        return self.configurations / self.cpu_seconds if self.cpu_seconds > 0 else float("inf")


def _run(engine: str, task, tree, regime, timeout: float | None) -> Verification:
    if engine == "explicit":
        return verify(task, tree, regime, timeout=timeout)
    return verify_symbolic(task, tree, regime, timeout=timeout)


def measure(name: str, paths: list[str], start: str, repeat: int,
            engines: tuple[str, ...] = ENGINES, timeout: float | None = None):
    """One row per engine, the best of `repeat` runs."""
    task = ground(load_domain(paths))
    tree = generate(task, Request(method="backchain")).tree
    regime = regime_for(task.spec, start)
    for engine in engines:
        best: tuple[Verification | None, float, float] | None = None
        for _ in range(max(1, repeat)):
            gc.collect()
            began, cpu = time.perf_counter(), time.process_time()
            try:
                result = _run(engine, task, tree, regime, timeout)
            except LimitReached:
                result = None
            seconds, cpu = time.perf_counter() - began, time.process_time() - cpu
            if best is None or seconds < best[1]:
                best = (result, seconds, cpu)
        assert best is not None  # at least one run
        result, seconds, cpu = best
        if result is None:
            yield Row(name, start, engine, "limit", 0, 0, seconds, cpu)
        else:
            yield Row(name, start, engine, result.verdict, result.configurations,
                      result.world_states, seconds, cpu)


def rows(blocks: list[int], large: list[int], large_timeout: float, repeat: int,
         directory: Path):
    for paths in ALL_DOMAINS:
        for start in ("init", "all"):
            yield from measure(domain_id(paths), [str(p) for p in paths], start, repeat)
    for n in blocks:
        domain, problem = write_pair(blocksworld(n), directory / f"blocks{n}")
        yield from measure(f"blocksworld {n} blocks", [str(domain), str(problem)], "all",
                           repeat)
    household = ROOT / "domains" / "household.yaml"
    if household.is_file():
        for start in ("init", "all"):
            yield from measure("household", [str(household)], start, 1,
                               timeout=large_timeout)
    stopped = False
    for n in large:
        name = f"blocksworld {n} blocks"
        if stopped:  # a smaller size ran out of time: this one would too
            yield Row(name, "all", "symbolic", "not run", 0, 0, 0.0, 0.0)
            continue
        domain, problem = write_pair(blocksworld(n), directory / f"blocks{n}")
        found = list(measure(name, [str(domain), str(problem)], "all", 1, ("symbolic",),
                             large_timeout))
        yield from found
        stopped = found[-1].verdict == "limit"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--blocks", type=int, nargs="*", default=[4, 5, 6, 7])
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--large", type=int, nargs=2, default=(10, 14), metavar=("FROM", "TO"),
                        help="blocksworld sizes FROM..TO from all states, symbolic only; "
                             "after a size runs out of time the larger ones are not run")
    parser.add_argument("--large-timeout", type=float, default=60.0, metavar="S")
    args = parser.parse_args(argv)
    large = list(range(args.large[0], args.large[1] + 1))
    header = f"{'domain':<24} {'from':<5} {'engine':<9} {'verdict':<18} {'configs':>14} " \
             f"{'states':>12} {'seconds':>8} {'cpu s':>7} {'configs/s':>12} {'per cpu s':>12}"
    print(header)
    print("-" * len(header))
    with tempfile.TemporaryDirectory() as tmp:
        for row in rows(args.blocks, large, args.large_timeout, args.repeat, Path(tmp)):
            print(f"{row.name:<24} {row.start:<5} {row.engine:<9} {row.verdict:<18} "
                  f"{row.configurations:>14} {row.world_states:>12} {row.seconds:>8.3f} "
                  f"{row.cpu_seconds:>7.3f} {row.rate:>12,.0f} {row.cpu_rate:>12,.0f}",
                  flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
