"""unified-planning (and the planners behind it) is imported only by the commands that use
it: reading PDDL, `--method planner`, `export-pddl` (`btsynth.registry`)."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from tests.support.catalogue import REPO, spec_path


def _imported(args: list[str], cwd) -> set[str]:
    """The modules the command line imports, run as `python -m btsynth_cli ARGS`."""
    run = subprocess.run([sys.executable, "-m", "btsynth_cli", *args], capture_output=True,
                         text=True, cwd=cwd, env={**os.environ, "PYTHONPROFILEIMPORTTIME": "1"})
    assert run.returncode == 0, run.stderr[-2000:]
    return {line.rsplit("|", 1)[1].strip() for line in run.stderr.splitlines()
            if line.startswith("import time:") and line.count("|") == 2}


def test_help_does_not_import_unified_planning(tmp_path):
    modules = _imported(["--help"], tmp_path)
    assert "btsynth_cli.main" in modules
    assert "unified_planning" not in modules


def _loaded(args: list[str], cwd) -> set[str]:
    """Every module loaded once the command line has run (sys.modules: this also sees the
    modules `importlib.import_module` loads, which -X importtime does not list)."""
    script = ("import sys\nfrom btsynth_cli.main import main\n"
              f"code = main({args!r})\nprint()\nprint(code, *sorted(sys.modules))")
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         cwd=cwd)
    code, *modules = run.stdout.splitlines()[-1].split()  # after what the command printed
    assert code == "0", run.stderr[-2000:]
    return set(modules)


def test_help_imports_no_command(tmp_path):
    # the commands are listed from btsynth_cli.commands, by name and summary
    assert not {m for m in _loaded(["--help"], tmp_path) if m.startswith("btsynth_cli.cmd_")}


def test_help_imports_no_records_and_no_yaml(tmp_path):
    # `typing` (NamedTuple records), dataclasses and PyYAML are what a command's start-up
    # pays most for; the list of commands needs none of them
    modules = _loaded(["--help"], tmp_path) - _loaded_by_python(tmp_path)
    assert not modules & {"typing", "dataclasses", "inspect", "yaml"}


def test_a_command_imports_only_its_own_module(tmp_path):
    modules = _loaded(["generate", str(spec_path("two_rooms")), "-o", str(tmp_path / "t.xml")],
                      tmp_path)
    assert {m for m in modules if m.startswith("btsynth_cli.cmd_")} == {"btsynth_cli.cmd_generate"}
    assert "btsynth.synth.robust.loop" not in modules  # no --robust: no robust synthesis


@pytest.mark.parametrize("command", ["validate", "generate"])
def test_yaml_and_backchain_do_not_import_unified_planning(tmp_path, command):
    extra = ["--method", "backchain", "-o", str(tmp_path / "t.xml")] if command == "generate" \
        else []
    modules = _imported([command, str(spec_path("two_rooms")), *extra], tmp_path)
    assert "btsynth.domain.yaml_tree" in modules  # the YAML reader ran
    assert "unified_planning" not in modules


def test_explicit_verify_does_not_load_the_bdd_package(tmp_path):
    # dd (and networkx with it) loads only when the symbolic engine runs
    tree = tmp_path / "t.xml"
    _loaded(["generate", str(spec_path("two_rooms")), "-o", str(tree)], tmp_path)  # exit 0
    verify = ["verify", str(spec_path("two_rooms")), str(tree)]
    assert not {"dd", "networkx"} & _loaded(verify, tmp_path)
    assert "dd" in _loaded([*verify, "--engine", "symbolic"], tmp_path)


def test_reading_pddl_imports_unified_planning(tmp_path):
    pddl = REPO / "domains" / "pddl" / "blocksworld"
    modules = _imported(["validate", str(pddl / "domain.pddl"), str(pddl / "sussman.pddl")],
                        tmp_path)
    assert "unified_planning" in modules


# what backward chaining on a YAML spec does not use, by module name or package prefix
# (pathlib and tempfile: `btsynth.io` does without them, for start-up time; `typing` is
# used, for the NamedTuple records that cost less to define than dataclasses)
NOT_ON_THE_BACKCHAIN_PATH = ("pathlib", "tempfile", "unified_planning", "btsynth.app",
                             "btsynth.sim", "btsynth.verify", "btsynth.synth.planner",
                             "btsynth.synth.robust", "btsynth.domain.pddl_loader",
                             "btsynth.domain.up_bridge", "btsynth.bt.xml_read",
                             "btsynth.bt.render", "btsynth.progress", "btsynth_cli.progress")


def _loaded_by_python(cwd) -> set[str]:
    """What `python -c pass` loads before any command: in an editable install, setuptools'
    finder (and pathlib with it)."""
    run = subprocess.run([sys.executable, "-c", "import sys; print(*sorted(sys.modules))"],
                         capture_output=True, text=True, cwd=cwd, check=True)
    return set(run.stdout.split())


def test_backchain_generate_loads_only_what_it_uses(tmp_path):
    modules = _loaded(["generate", str(REPO / "domains" / "pick_place.yaml"),
                       "-o", str(tmp_path / "t.xml")], tmp_path)
    assert "btsynth.synth.backchain.expander" in modules  # the synthesis ran
    unused = {m for m in modules - _loaded_by_python(tmp_path)
              for name in NOT_ON_THE_BACKCHAIN_PATH if m == name or m.startswith(name + ".")}
    assert not unused
