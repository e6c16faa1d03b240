"""Deterministic output (docs/design.md §7, §8): the same input gives byte-identical trees, PDDL and
JSON (timings aside) across runs and across Python hash seeds."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from tests.support.catalogue import ALL_DOMAINS, DOMAINS_DIR, domain_id

# the default run checks the running example; every other shipped domain (PDDL pairs, YAML
# over PDDL) is checked by the slow test below, which CI runs
DOMAINS = [(DOMAINS_DIR / "pick_place.yaml",)]

# every command of the run, in one process per hash seed (the seed is fixed per process)
SCRIPT = """
import sys
from btsynth_cli.main import main
domain, out = sys.argv[1:-1], sys.argv[-1]
runs = [["generate", *domain, "--method", "backchain", "-o", out + "/backchain.xml"],
        ["generate", *domain, "--method", "planner", "-o", out + "/planner.xml"],
        ["verify", *domain, out + "/backchain.xml", "--json", out + "/backchain.json"],
        ["verify", *domain, out + "/planner.xml", "--json", out + "/planner.json"],
        ["export-pddl", *domain, "-o", out + "/pddl"]]
for argv in runs:
    code = main(argv)
    if code not in (0, 1):
        sys.exit(f"{' '.join(argv)}: exit {code}")
"""


def without_timings(value):
    """JSON with every key that holds a timing (`seconds`, `..._per_second`) dropped."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if "second" not in k}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def outputs(domain, directory, hash_seed: str) -> dict[str, bytes]:
    directory.mkdir()
    env = dict(os.environ, PYTHONHASHSEED=hash_seed)
    result = subprocess.run([sys.executable, "-c", SCRIPT, *map(str, domain), str(directory)],
                            env=env, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    files = {}
    for path in sorted(directory.rglob("*")):
        if path.is_file():
            data = path.read_bytes()
            if path.suffix == ".json":
                data = json.dumps(without_timings(json.loads(data)), indent=1).encode()
            files[str(path.relative_to(directory))] = data
    return files


@pytest.mark.parametrize("domain", DOMAINS, ids=domain_id)
def test_outputs_are_identical_across_hash_seeds(tmp_path, domain):
    first = outputs(domain, tmp_path / "seed1", "1")
    second = outputs(domain, tmp_path / "seed2", "2")
    assert sorted(first) == ["backchain.json", "backchain.xml", "pddl/domain.pddl",
                             "pddl/problem.pddl", "planner.json", "planner.xml"]
    for name in first:
        assert first[name] == second[name], f"{name} differs between PYTHONHASHSEED=1 and =2"


@pytest.mark.slow
@pytest.mark.parametrize("domain", [d for d in ALL_DOMAINS if d not in DOMAINS], ids=domain_id)
def test_every_shipped_domain_is_deterministic_across_hash_seeds(tmp_path, domain):
    test_outputs_are_identical_across_hash_seeds(tmp_path, domain)


def test_json_timing_keys_are_the_only_ones_dropped():
    data = {"verdict": "converges", "seconds": 1.5, "configurations_per_second": 9,
            "counterexample": [{"seconds": 2, "world": ["a"]}]}
    assert without_timings(data) == {"verdict": "converges",
                                     "counterexample": [{"world": ["a"]}]}


@pytest.mark.slow
def test_pddl_constants_do_not_follow_the_hash_seed(tmp_path):
    """unified-planning's writer keeps a domain's constants in a set; assembly_cell has two
    constants of one type, whose order would change with PYTHONHASHSEED."""
    spec = DOMAINS_DIR / "assembly_cell.yaml"
    texts = set()
    for seed in ("1", "2", "3", "4"):
        out = tmp_path / seed
        env = dict(os.environ, PYTHONHASHSEED=seed)
        result = subprocess.run([sys.executable, "-m", "btsynth_cli", "export-pddl", str(spec),
                                 "-o", str(out)], env=env, capture_output=True, text=True,
                                timeout=120)
        assert result.returncode == 0, result.stderr
        texts.add((out / "domain.pddl").read_text())
    assert len(texts) == 1
    assert "gripper screwdriver - tool" in texts.pop()
