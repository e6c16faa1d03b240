"""The README's bash blocks: every btsynth command in them parses; the install line (its venv
and pip steps left out: the test runs in the environment that runs the tests) and the tour
run as written, in a temporary directory holding the repository's `domains/` and a copy of
`generated/`."""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from btsynth_cli.main import build_parser

ROOT = Path(__file__).resolve().parents[2]
BASH = re.compile(r"^```bash\n(.*?)^```\n", re.S | re.M)
SETUP = ("python3 -m venv", "pip install", "source .venv/bin/activate")


TOUR_SECTIONS = ("## Two commands", "## A short tour")


def commands(sections: tuple[str, ...] | None = None) -> list[str]:
    """The shell commands of the README's bash blocks (of `sections` only, if given), in
    order; setup steps and the test command left out."""
    text = (ROOT / "README.md").read_text()
    parts = re.split(r"^(?=## )", text, flags=re.M)
    chosen = [p for p in parts if sections is None or p.startswith(sections)]
    found = []
    for block in (b for part in chosen for b in BASH.findall(part)):
        for line in block.replace("\\\n", " ").splitlines():
            for part in line.split(" && "):
                part = part.strip()
                if part and not any(step in part for step in SETUP) and "pytest" not in part:
                    found.append(part.replace(".venv/bin/", ""))
    return found


def argv(command: str) -> list[str]:
    """The btsynth arguments of a command line (its comment and `|| true` dropped)."""
    words = shlex.split(command, comments=True)
    if "||" in words:
        words = words[:words.index("||")]
    assert words[0] == "btsynth", command
    return words[1:]


def test_the_tour_is_there_and_activates_the_venv_first():
    text = (ROOT / "README.md").read_text()
    tour = text[text.index("## A short tour"):]
    assert BASH.search(tour).group(1).splitlines()[0] == "source .venv/bin/activate"
    assert len(commands(TOUR_SECTIONS)) >= 14


@pytest.mark.parametrize("command", commands())
def test_each_command_parses_and_names_existing_domains(command):
    words = argv(command)
    build_parser().parse_args(words)
    for word in words:
        if word.startswith(("domains/", "generated/")):
            assert (ROOT / word).exists(), f"{command}: {word} does not exist"


@pytest.mark.slow
def test_the_tour_runs_as_written(tmp_path):
    (tmp_path / "domains").symlink_to(ROOT / "domains")
    shutil.copytree(ROOT / "generated", tmp_path / "generated")
    script = "set -euo pipefail\n" + "\n".join(commands(TOUR_SECTIONS)) + "\n"
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}"
                                f"{os.environ.get('PATH', '')}")
    result = subprocess.run(["bash", "-c", script], cwd=tmp_path, env=env,
                            capture_output=True, text=True, timeout=1200)
    assert result.returncode == 0, result.stderr[-3000:]
    for output in ("pick_place.xml", "rldc.xml", "rldc.svg", "cmp.png", "pddl/domain.pddl",
                   "doors.xml"):
        assert (tmp_path / output).is_file(), output
    assert "Traceback" not in result.stderr
    assert "recommended:" in result.stdout
