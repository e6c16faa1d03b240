"""The package is a pipeline of stage folders: every module imports, no module imports a
later stage, and there is no import circle (imports inside functions count too)."""

from __future__ import annotations

import ast
import importlib
from graphlib import TopologicalSorter

from tests.support.catalogue import REPO

# errors.py, io.py and the vocabulary modules at the top of the package are the base stage
STAGES = ("", "bt", "domain", "task", "sim", "verify", "synth", "app", "btsynth_cli")
FILES = {("btsynth", *p.relative_to(REPO / "src" / "btsynth").with_suffix("").parts): p
         for p in (REPO / "src" / "btsynth").rglob("*.py")}
FILES |= {("btsynth_cli", *p.relative_to(REPO / "cli").with_suffix("").parts): p
          for p in (REPO / "cli").rglob("*.py")}
MODULES = {".".join(k[:-1] if k[-1] == "__init__" else k): p for k, p in FILES.items()}


def _stage(module: str) -> int:
    """btsynth_cli.x -> the cli stage; btsynth.<folder>.x -> the folder's; else the base."""
    parts = module.split(".")
    if parts[0] == "btsynth_cli":
        return STAGES.index("btsynth_cli")
    return STAGES.index(parts[1] if len(parts) > 1 and parts[1] in STAGES else "")


def _imports(path) -> set[str]:
    """The package's own modules that the file at `path` imports, anywhere in its body."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom):
            assert node.level == 0, f"{path}: relative import"
            names |= {node.module, *(f"{node.module}.{a.name}" for a in node.names)}
        elif isinstance(node, ast.Import):
            names |= {a.name for a in node.names}
    return {name for name in names if name in MODULES}


GRAPH = {module: _imports(path) - {module} for module, path in MODULES.items()}


def test_every_module_imports():
    for module in sorted(m for m in MODULES if not m.endswith("__main__")):  # that one runs
        importlib.import_module(module)


def test_no_module_imports_a_later_stage():
    assert [f"{m} imports {t}" for m, ts in sorted(GRAPH.items()) for t in sorted(ts)
            if _stage(t) > _stage(m)] == []


def test_no_import_circle():
    TopologicalSorter(GRAPH).prepare()  # graphlib.CycleError names the modules of a circle
