"""The CI gate's manifest: which trees and reports `btsynth check` checks, read with every
error at its file:line, and the outputs `--update` may write (never an input)."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from btsynth import registry
from btsynth.app.compare import CompareOptions
from btsynth.domain import yaml_fields as f
from btsynth.domain.source import read_text
from btsynth.domain.yaml_skills import read_verify_settings
from btsynth.domain.yaml_tree import SCALAR, YNode, parse_yaml
from btsynth.errors import InputError
from btsynth.io import check_output
from btsynth.synth.request import Request

MANIFEST_NAME = "manifest.yaml"

METHODS = tuple(registry.METHODS)
SHAPES = tuple(registry.SHAPES)


@dataclass(frozen=True)
class TreeEntry:
    tree: str  # path relative to the manifest's directory
    domain: tuple[str, ...]  # paths relative to the domains root (YAML, or PDDL domain+problem)
    generate: Request | None  # what `btsynth generate` is asked; None: a hand-written tree
    picture: str | None
    verify: tuple[tuple[str, str], ...]  # the entry's `verify:` block (read as a spec's is),
    # as (Regime field, value) for the fields it sets
    weaker_because: str | None
    line: int

    @property
    def hand_written(self) -> bool:
        return self.generate is None


@dataclass(frozen=True)
class ReportEntry:
    report: str
    domain: tuple[str, ...]
    options: CompareOptions  # the entry's runs and seed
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


# Read with the domain readers' field functions (`btsynth.domain.yaml_fields`), so that a
# manifest's errors read as a spec's do: "expected X for Y, found Z", "unknown key 'k' in Y;
# allowed keys: ...", "missing required key 'k' in Y (required: ...)", each at its line.

TOP_KEYS = ("domains", "trees", "reports")
TREE_KEYS = ("tree", "domain", "generate", "picture", "verify", "weaker_because")
GENERATE_KEYS = ("method", "planner", "shape", "complete", "robust")
REPORT_KEYS = ("report", "domain", "runs", "seed")
BOOLEANS = ("true", "false")


def _mapping(node: YNode, what: str, allowed: tuple[str, ...],
             required: tuple[str, ...] = ()) -> YNode:
    f.check_keys(f.expect_mapping(node, what), allowed, required, what)
    return node


def _optional(node: YNode, key: str, read):
    """`read` of the value under `key`; None when the key is absent."""
    value = node.get(key)
    return None if value is None else read(value)


def _filled(node: YNode, what: str, kind: str = "text") -> str:
    """Text that is not empty (`kind` says what it is, in the message)."""
    value = f.text(node, what)
    if not value:
        raise f.fail(node, f"expected {kind} for {what}, found {node.describe()}")
    return value


def _path(node: YNode, what: str) -> str:
    return _filled(node, what, "a file name")


def _domain(node: YNode) -> tuple[str, ...]:
    if node.kind == SCALAR:
        return (_path(node, "domain"),)
    paths = tuple(_path(n, "domain") for n in f.expect_list(node, "domain"))
    if len(paths) not in (1, 2):
        raise f.fail(node, f"expected a YAML spec or a PDDL domain and problem (1 or 2 paths) "
                           f"for domain, found {len(paths)} paths")
    return paths


def _read_request(node: YNode) -> Request:
    _mapping(node, "generate", GENERATE_KEYS, ("method",))
    method = f.choice(node.at("method"), "generate: method", METHODS)
    planner = _optional(node, "planner", lambda n: _filled(n, "generate: planner", "a name"))
    shape = _optional(node, "shape", lambda n: f.choice(n, "generate: shape", SHAPES))
    complete, robust = (f.choice(node.at(key), f"generate: {key}", BOOLEANS) == "true"
                        if key in node.keys() else False for key in ("complete", "robust"))
    if method == "backchain" and (planner or shape):
        raise f.fail(node, "'planner' and 'shape' in generate apply to method planner only")
    return Request(method, engine=planner, shape=shape, complete=complete, robust=robust)


def _read_tree(node: YNode) -> TreeEntry:
    _mapping(node, "an entry of trees", TREE_KEYS, ("tree", "domain"))
    return TreeEntry(
        tree=_path(node.at("tree"), "tree"),
        domain=_domain(node.at("domain")),
        generate=_optional(node, "generate", _read_request),
        picture=_optional(node, "picture", _read_picture),
        verify=_optional(node, "verify", lambda n: tuple(read_verify_settings(n).items())) or (),
        weaker_because=_optional(node, "weaker_because",
                                 lambda n: _filled(n, "weaker_because", "a reason")),
        line=node.where.line)


def _read_picture(node: YNode) -> str:
    name = _path(node, "picture")
    if not name.lower().endswith(".svg"):
        raise f.fail(node, f"expected an .svg file for picture (SVG pictures are "
                           f"deterministic, so check can diff them), found {node.describe()}")
    return name


def _read_report(node: YNode) -> ReportEntry:
    _mapping(node, "an entry of reports", REPORT_KEYS, ("report", "domain"))
    default = CompareOptions()
    runs = _optional(node, "runs", lambda n: f.integer(n, "runs", 1, None))
    seed = _optional(node, "seed", lambda n: f.integer(n, "seed", 0, None))
    return ReportEntry(
        report=_path(node.at("report"), "report"),
        domain=_domain(node.at("domain")),
        options=CompareOptions(runs=default.runs if runs is None else runs,
                               seed=default.seed if seed is None else seed),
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
    text = read_text(str(file))  # a FIFO, a device or a directory is refused here
    # the domain readers' parser: positions kept, duplicate keys, aliases and nesting bounded
    root = parse_yaml(text, str(file))
    if root is None:
        raise InputError("empty file: expected a mapping with a 'trees:' list", str(file), 1)
    _mapping(root, "the manifest (the top level of the file)", TOP_KEYS, ("trees",))
    trees = tuple(_read_tree(n) for n in f.expect_list(root.at("trees"), "trees"))
    reports = _optional(root, "reports", lambda n: tuple(
        _read_report(item) for item in f.expect_list(n, "reports"))) or ()
    if domains_root is not None:
        root_dir = Path(domains_root)
    else:
        domains = root.get("domains")
        root_dir = directory if domains is None else directory / _path(domains, "domains")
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
