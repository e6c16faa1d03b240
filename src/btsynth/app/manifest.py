"""The CI gate's manifest: which trees and reports `btsynth check` checks, read with every
error at its file:line, and the outputs `--update` may write (never an input)."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from btsynth import registry
from btsynth.app.compare import Recipe
from btsynth.domain.source import read_text
from btsynth.domain.yaml_tree import MAPPING, SCALAR, SEQUENCE, YNode, parse_yaml
from btsynth.errors import InputError
from btsynth.io import check_output
from btsynth.task.regime import SETTINGS

MANIFEST_NAME = "manifest.yaml"
DEFAULT_RUNS = 200
DEFAULT_SEED = 1

VERIFY_KEYS = {"from": "start", "failures": "failures", "disturbances": "disturbances"}


METHODS = tuple(registry.METHODS)
SHAPES = tuple(registry.SHAPES)


@dataclass(frozen=True)
class TreeEntry:
    tree: str  # path relative to the manifest's directory
    domain: tuple[str, ...]  # paths relative to the domains root (YAML, or PDDL domain+problem)
    generate: Recipe | None  # None: a hand-written tree
    picture: str | None
    verify: tuple[tuple[str, str], ...]  # the entry's own `verify:` keys, as Regime fields
    weaker_because: str | None
    line: int

    @property
    def hand_written(self) -> bool:
        return self.generate is None


@dataclass(frozen=True)
class ReportEntry:
    report: str
    domain: tuple[str, ...]
    runs: int
    seed: int
    line: int


@dataclass(frozen=True)
class Manifest:
    directory: Path
    file: Path
    domains_root: Path
    trees: tuple[TreeEntry, ...]
    reports: tuple[ReportEntry, ...]

    def tree_path(self, entry: TreeEntry) -> Path:
        return self.directory / entry.tree

    def domain_paths(self, domain: tuple[str, ...]) -> tuple[str, ...]:
        return tuple(str(self.domains_root / d) for d in domain)


class _Reader:
    """Reads the manifest's nodes (parsed as the domain readers parse a spec), reporting
    errors at file:line."""

    def __init__(self, file: str):
        self.file = file

    def fail(self, node: YNode | None, message: str) -> InputError:
        line = node.where.line if node is not None else None
        return InputError(message, self.file, line)

    def mapping(self, node: YNode, what: str, allowed: tuple[str, ...],
                required: tuple[str, ...] = ()) -> dict[str, YNode]:
        if node.kind != MAPPING:
            raise self.fail(node, f"{what}: expected a mapping, found {node.describe()}")
        items: dict[str, YNode] = {}
        for _, key_node, value_node in node.entries:
            key = self.scalar(key_node, f"a key of {what}")
            if key in items:
                raise self.fail(key_node, f"{what}: duplicate key '{key}'")
            if key not in allowed:
                raise self.fail(key_node, f"{what}: unknown key '{key}'; expected one of "
                                          f"{', '.join(allowed)}")
            items[key] = value_node
        for key in required:
            if key not in items:
                raise self.fail(node, f"{what}: missing key '{key}'")
        return items

    def sequence(self, node: YNode, what: str) -> list[YNode]:
        if node.kind != SEQUENCE:
            raise self.fail(node, f"{what}: expected a list, found {node.describe()}")
        return list(node.items)

    def scalar(self, node: YNode, what: str) -> str:
        if node.kind != SCALAR or node.raw == "":
            raise self.fail(node, f"{what}: expected a non-empty string, found "
                                  f"{node.describe()}")
        return node.raw

    def choice(self, node: YNode, what: str, options) -> str:
        value = self.scalar(node, what)
        if value not in options:
            raise self.fail(node, f"{what}: expected one of {', '.join(options)}, found '{value}'")
        return value

    def integer(self, node: YNode, what: str, minimum: int) -> int:
        text = self.scalar(node, what)
        try:
            value = int(text)
        except ValueError:
            raise self.fail(node, f"{what}: expected an integer, found '{text}'") from None
        if value < minimum:
            raise self.fail(node, f"{what}: expected at least {minimum}, found {value}")
        return value

    def domain(self, node: YNode) -> tuple[str, ...]:
        if node.kind == SCALAR:
            return (self.scalar(node, "domain"),)
        paths = tuple(self.scalar(n, "domain") for n in self.sequence(node, "domain"))
        if len(paths) not in (1, 2):
            raise self.fail(node, "domain: expected a YAML spec or a PDDL domain and problem "
                                  f"(1 or 2 paths), found {len(paths)}")
        return paths


def _read_recipe(reader: _Reader, node: YNode) -> Recipe:
    items = reader.mapping(node, "generate", ("method", "planner", "shape", "complete", "robust"),
                           ("method",))
    method = reader.choice(items["method"], "generate.method", METHODS)
    planner = reader.scalar(items["planner"], "generate.planner") if "planner" in items else None
    shape = reader.choice(items["shape"], "generate.shape", SHAPES) if "shape" in items else None
    complete, robust = (reader.choice(items[key], f"generate.{key}", ("true", "false")) == "true"
                        if key in items else False for key in ("complete", "robust"))
    if method == "backchain" and (planner or shape):
        raise reader.fail(node, "generate: 'planner' and 'shape' apply to method planner only")
    return Recipe(method, planner, shape, complete, robust)


def _read_verify(reader: _Reader, node: YNode) -> tuple[tuple[str, str], ...]:
    items = reader.mapping(node, "verify", tuple(VERIFY_KEYS))
    values = dict(SETTINGS)
    return tuple((VERIFY_KEYS[key], reader.choice(value, f"verify.{key}",
                                                  values[VERIFY_KEYS[key]]))
                 for key, value in items.items())


def _read_tree(reader: _Reader, node: YNode) -> TreeEntry:
    items = reader.mapping(node, "trees entry",
                           ("tree", "domain", "generate", "picture", "verify", "weaker_because"),
                           ("tree", "domain"))
    return TreeEntry(
        tree=reader.scalar(items["tree"], "tree"),
        domain=reader.domain(items["domain"]),
        generate=_read_recipe(reader, items["generate"]) if "generate" in items else None,
        picture=_read_picture(reader, items["picture"]) if "picture" in items else None,
        verify=_read_verify(reader, items["verify"]) if "verify" in items else (),
        weaker_because=(reader.scalar(items["weaker_because"], "weaker_because")
                        if "weaker_because" in items else None),
        line=node.where.line)


def _read_picture(reader: _Reader, node: YNode) -> str:
    name = reader.scalar(node, "picture")
    if not name.lower().endswith(".svg"):
        raise reader.fail(node, f"picture: expected an .svg file (SVG pictures are "
                                f"deterministic, so check can diff them), found '{name}'")
    return name


def _read_report(reader: _Reader, node: YNode) -> ReportEntry:
    items = reader.mapping(node, "reports entry", ("report", "domain", "runs", "seed"),
                           ("report", "domain"))
    return ReportEntry(
        report=reader.scalar(items["report"], "report"),
        domain=reader.domain(items["domain"]),
        runs=reader.integer(items["runs"], "runs", 1) if "runs" in items else DEFAULT_RUNS,
        seed=reader.integer(items["seed"], "seed", 0) if "seed" in items else DEFAULT_SEED,
        line=node.where.line)


def load_manifest(directory: str | Path, domains_root: str | Path | None = None) -> Manifest:
    """Read `directory/manifest.yaml`; `domains_root` overrides its `domains:` key."""
    directory = Path(directory)
    file = directory / MANIFEST_NAME
    if not directory.is_dir():
        raise InputError("expected a directory of checked-in trees, found no directory",
                         str(directory))
    if not file.exists():
        raise InputError(f"expected a manifest {MANIFEST_NAME} listing the trees to check "
                         f"(the help of `btsynth check` shows its format), found none", str(file))
    reader = _Reader(str(file))
    text = read_text(str(file))  # a FIFO, a device or a directory is refused here
    try:  # the domain readers' parser: positions kept, duplicate keys, aliases and
        root = parse_yaml(text, str(file))  # nesting bounded
    except InputError as error:
        raise InputError(f"not valid YAML: {error.message}", error.file, error.line,
                         error.column) from None
    if root is None:
        raise InputError("expected a manifest with a 'trees:' list, found an empty file",
                         str(file))
    items = reader.mapping(root, "manifest", ("domains", "trees", "reports"), ("trees",))
    trees = tuple(_read_tree(reader, n) for n in reader.sequence(items["trees"], "trees"))
    reports = tuple(_read_report(reader, n)
                    for n in reader.sequence(items["reports"], "reports")) \
        if "reports" in items else ()
    if domains_root is not None:
        root_dir = Path(domains_root)
    elif "domains" in items:
        root_dir = directory / reader.scalar(items["domains"], "domains")
    else:
        root_dir = directory
    if not root_dir.is_dir():
        raise InputError(f"domains root {root_dir} is not a directory", str(file))
    manifest = Manifest(directory, file, root_dir, trees, reports)
    check_outputs(manifest)
    return manifest


def manifest_inputs(manifest: Manifest) -> tuple[tuple[Path, str, int], ...]:
    """(path, what it is, manifest line) of every file the manifest reads and `--update`
    must never write: the manifest, every domain file, every hand-written tree."""
    inputs = [(manifest.file, "the manifest", 1)]
    entries: tuple[TreeEntry | ReportEntry, ...] = (*manifest.trees, *manifest.reports)
    for entry in entries:
        inputs += [(Path(p), "a domain file", entry.line)
                   for p in manifest.domain_paths(entry.domain)]
    inputs += [(manifest.tree_path(t), "a hand-written tree", t.line)
               for t in manifest.trees if t.hand_written]
    return tuple(inputs)


def manifest_outputs(manifest: Manifest) -> tuple[tuple[str, str, int], ...]:
    """(name in the directory, what it is, manifest line) of every file `--update` writes:
    generated trees, pictures, reports."""
    outputs = [(t.tree, "generated tree", t.line) for t in manifest.trees if t.generate]
    outputs += [(t.picture, "picture", t.line) for t in manifest.trees if t.picture]
    outputs += [(r.report, "report", r.line) for r in manifest.reports]
    return tuple(outputs)


def _identity(path: Path) -> tuple:
    """Equal for two paths that name the same file: through links, `..`, `./`."""
    try:
        status = path.stat()
    except OSError:
        return ("path", os.path.realpath(path))
    return ("file", status.st_dev, status.st_ino)


def _listed_twice(name: str, first: str, line: int) -> str:
    same = "" if first == name else f" as '{first}', the same file"
    return f"'{name}' is listed twice (first on line {line}{same})"


def check_outputs(manifest: Manifest) -> None:
    """Refuse, before any work, a manifest whose outputs could overwrite something it reads
    or each other: an output that is an input (the same file by any path), two entries
    naming the same output (a tree listed twice counts too), an output that cannot be
    written (a directory, a file name too long for the file system)."""
    file = str(manifest.file)
    inputs = {_identity(path): (path, what, line)
              for path, what, line in manifest_inputs(manifest)}
    seen: dict[tuple, tuple[str, int]] = {}
    for tree in manifest.trees:  # a tree, generated or not, is listed once
        key = _identity(manifest.tree_path(tree))
        if key in seen:
            raise InputError(_listed_twice(tree.tree, *seen[key]), file, tree.line)
        seen[key] = (tree.tree, tree.line)
    written: dict[tuple, tuple[str, int]] = {}
    for name, what, line in manifest_outputs(manifest):
        path = manifest.directory / name
        key = _identity(path)
        if key in inputs:
            source, source_what, _ = inputs[key]
            raise InputError(f"{what} '{name}' is also an input ({source_what}, {source}); "
                             f"refusing a manifest that would overwrite it", file, line)
        if key in written or (what != "generated tree" and key in seen):
            raise InputError(_listed_twice(name, *(written.get(key) or seen[key])), file, line)
        written[key] = (name, line)
        try:
            check_output(path)
        except InputError as error:
            raise InputError(f"{what} '{name}': {error.message}", file, line) from None
