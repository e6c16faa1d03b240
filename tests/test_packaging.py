"""What `pip install .` (not editable) puts in site-packages: every package of the source
tree, so that a regular install runs what the editable one runs."""

from __future__ import annotations

import tomllib

from tests.support.catalogue import REPO


def _source_packages() -> set[str]:
    found = set()
    for root, name in ((REPO / "src" / "btsynth", "btsynth"), (REPO / "cli", "btsynth_cli")):
        for init in root.rglob("__init__.py"):
            found.add(".".join((name, *init.parent.relative_to(root).parts)))
    return found


def test_every_source_package_is_installed():
    project = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))
    assert sorted(project["tool"]["setuptools"]["packages"]) == sorted(_source_packages())
