"""Verifier speed: configurations per second and seconds, per domain and per size.

    python -m benchmarks.verify                 # shipped domains, blocksworld 4-7 --from all
    python -m benchmarks.verify --blocks 4 5 6  # choose the blocksworld sizes
    python -m benchmarks.verify --repeat 3      # best of 3 runs per row

Trees come from backward chaining (`btsynth generate --method backchain`), the fastest
generator, so that the table measures the verifier (compiling the tree included). `seconds`
is wall-clock, `cpu s` the CPU time of this process (steadier on a shared machine); the
verifier is single-threaded. Each run starts after a garbage collection, so that no run
pays for the garbage of the one before. Targets: >= 100,000 configurations/s on
blocksworld with 7 blocks from all states, and blocksworld with 6 blocks from all states in
under 10 s.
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
from btsynth.synth.generate import Request, generate
from btsynth.task.ground import ground
from btsynth.task.regime import regime_for
from btsynth.verify.verifier import verify
from tests.support.catalogue import ALL_DOMAINS, domain_id
from tests.support.families import blocksworld, write_pair


@dataclass(frozen=True)
class Row:
    name: str
    start: str
    verdict: str
    configurations: int
    world_states: int
    seconds: float  # wall clock
    cpu_seconds: float  # this process only (the machine may be shared)

    @property
    def rate(self) -> float:
        return self.configurations / self.seconds if self.seconds > 0 else float("inf")

    @property
    def cpu_rate(self) -> float:
        return self.configurations / self.cpu_seconds if self.cpu_seconds > 0 else float("inf")


def measure(name: str, paths: list[str], start: str, repeat: int) -> Row:
    task = ground(load_domain(paths))
    tree = generate(task, Request(method="backchain")).tree
    regime = regime_for(task.spec, start)
    best = None
    for _ in range(repeat):
        gc.collect()
        began, cpu = time.perf_counter(), time.process_time()
        result = verify(task, tree, regime)
        seconds, cpu = time.perf_counter() - began, time.process_time() - cpu
        if best is None or seconds < best[1]:
            best = (result, seconds, cpu)
    result, seconds, cpu = best
    return Row(name, start, result.verdict, result.configurations, result.world_states, seconds,
               cpu)


def rows(blocks: list[int], repeat: int, directory: Path):
    for paths in ALL_DOMAINS:
        for start in ("init", "all"):
            yield measure(domain_id(paths), [str(p) for p in paths], start, repeat)
    for n in blocks:
        domain, problem = write_pair(blocksworld(n), directory / f"blocks{n}")
        yield measure(f"blocksworld {n} blocks", [str(domain), str(problem)], "all", repeat)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--blocks", type=int, nargs="*", default=[4, 5, 6, 7])
    parser.add_argument("--repeat", type=int, default=1)
    args = parser.parse_args(argv)
    header = f"{'domain':<28} {'from':<5} {'verdict':<18} {'configs':>9} {'states':>8} " \
             f"{'seconds':>8} {'cpu s':>7} {'configs/s':>10} {'per cpu s':>10}"
    print(header)
    print("-" * len(header))
    total_configs, total_seconds, total_cpu = 0, 0.0, 0.0
    with tempfile.TemporaryDirectory() as tmp:
        for row in rows(args.blocks, args.repeat, Path(tmp)):
            total_configs += row.configurations
            total_seconds += row.seconds
            total_cpu += row.cpu_seconds
            print(f"{row.name:<28} {row.start:<5} {row.verdict:<18} {row.configurations:>9} "
                  f"{row.world_states:>8} {row.seconds:>8.3f} {row.cpu_seconds:>7.3f} "
                  f"{row.rate:>10,.0f} {row.cpu_rate:>10,.0f}", flush=True)
    print("-" * len(header))
    print(f"{'all rows':<53} {total_configs:>9} {'':>8} {total_seconds:>8.3f} "
          f"{total_cpu:>7.3f} {total_configs / total_seconds:>10,.0f} "
          f"{total_configs / total_cpu:>10,.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
