"""`btsynth validate` (a real subprocess) on damaged spec files: exit 0 or 2, a located
message, never a traceback."""

from __future__ import annotations

import random
import shutil
import subprocess
import sys

import pytest

from tests.support.catalogue import PDDL_DIR, SHIPPED_YAML, pddl_pair

BTSYNTH = [sys.executable, "-m", "btsynth_cli"]


def damaged(text: str, seed: int) -> str:
    """`text` with a few seeded edits: a line dropped, a character replaced, a line cut."""
    rng = random.Random(seed)
    lines = text.split("\n")
    del lines[rng.randrange(len(lines))]
    i = rng.randrange(len(lines))
    if lines[i]:
        k = rng.randrange(len(lines[i]))
        lines[i] = lines[i][:k] + rng.choice("()[]{}:,-'\"#\t?xé") + lines[i][k + 1:]
    j = rng.randrange(len(lines))
    lines[j] = lines[j][:rng.randrange(len(lines[j]) + 1)]
    return "\n".join(lines)


def validate(*paths) -> subprocess.CompletedProcess:
    return subprocess.run(BTSYNTH + ["validate", *map(str, paths)], capture_output=True,
                          text=True, timeout=120)


def check(result: subprocess.CompletedProcess, files) -> None:
    assert result.returncode in (0, 2), result.stderr
    assert "Traceback" not in result.stderr, result.stderr
    if result.returncode == 2:
        assert any(result.stderr.startswith(f"{f}:") for f in map(str, files)), result.stderr


@pytest.mark.parametrize("seed", range(4))
def test_validate_on_a_damaged_yaml_spec(tmp_path, seed):
    shutil.copytree(PDDL_DIR, tmp_path / "pddl")  # for specs written over PDDL files
    source = SHIPPED_YAML[seed % len(SHIPPED_YAML)]
    path = tmp_path / source.name
    path.write_text(damaged(source.read_text(encoding="utf-8"), seed), encoding="utf-8")
    check(validate(path), [path])


@pytest.mark.parametrize("seed", range(2))
def test_validate_on_a_damaged_pddl_pair(tmp_path, seed):
    domain, problem = pddl_pair("blocksworld", "sussman")
    paths = [tmp_path / "domain.pddl", tmp_path / "problem.pddl"]
    for path, source in zip(paths, (domain, problem), strict=True):
        path.write_text(damaged(source.read_text(encoding="utf-8"), seed), encoding="utf-8")
    check(validate(*paths), paths)


def test_validate_on_binary_garbage(tmp_path):
    path = tmp_path / "garbage.yaml"
    path.write_bytes(bytes(range(256)) * 4)
    result = validate(path)
    check(result, [path])
    assert result.returncode == 2
