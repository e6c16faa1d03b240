"""`btsynth check`: the CI gate for a directory of checked-in trees (DESIGN §8).

A directory under check holds a manifest, `manifest.yaml`, that says where every file in it
comes from and how each tree must be verified:

```yaml
domains: ../domains            # root of the `domain:` paths, relative to this file
                               # (the command line's --domains overrides it)
trees:
  - tree: pick_place.backchain.xml        # a generated tree: regenerated and diffed
    domain: pick_place.yaml               # or [pddl/x/domain.pddl, pddl/x/problem.pddl]
    generate: {method: backchain}         # or {method: planner, planner: NAME, shape: rldc};
                                          # `complete: true` as `generate --complete`,
                                          # `robust: true` as `generate --robust`
    picture: pick_place.backchain.svg     # optional (.svg): `btsynth render` of the tree,
                                          #   rewritten by --update, diffed by check
    verify: {from: init, failures: declared, disturbances: declared}   # optional
  - tree: hand/my_tree.xml                # no `generate:`: hand-written, verified only
    domain: pick_place.yaml
    verify: {disturbances: none}
    weaker_because: "the plain tree cannot outrun a human who keeps taking the box"
reports:
  - report: pick_place.compare.md         # `btsynth compare` Markdown: rewritten by
    domain: pick_place.yaml               #   --update, never diffed (it holds timings)
    runs: 200                             # optional (default 200)
    seed: 1                               # optional (default 1)
```

An entry's `verify:` defaults to the regime its domain asks for (the domain's `verify:`
block; without one, from init with declared failures and declared disturbances); keys left
out of `verify:` take the domain's value. A regime weaker than the domain's in any respect
(fewer start states, fewer failures, fewer disturbances) is refused unless the entry says
why in `weaker_because:`, and `check` prints the weakening on the tree's line.

`check` goes through the trees in manifest order: it regenerates each generated tree and
diffs the XML byte for byte, compares the picture with the one rendered from the checked-in
tree, verifies the checked-in tree under the entry's regime, prints one line per tree, and
stops at the first tree with a problem (exit 1) with the unified diff and/or the
counterexample. `check --update` first rewrites every generated tree from its domain, every
picture from its tree, and every report, then checks. Hand-written trees are never rewritten.
Compare reports hold synthesis timings, so they are never diffed.
"""

from __future__ import annotations

import difflib
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import yaml

from btsynth.app.compare import Recipe, as_markdown, compare, synthesize
from btsynth.bt.render import svg_text
from btsynth.bt.xml import read_xml, write_xml
from btsynth.domain.load import load_domain
from btsynth.domain.source import read_text
from btsynth.errors import InputError, LimitReached, NoTreeError
from btsynth.io import check_output, write_atomic
from btsynth.task.ground import GroundTask, ground
from btsynth.task.regime import Regime, regime_for
from btsynth.verify.verifier import CONVERGES, Verification, verify

MANIFEST_NAME = "manifest.yaml"
DEFAULT_RUNS = 200
DEFAULT_SEED = 1

# How strong each regime setting is: a larger rank checks more runs.
START_RANK = {"init": 0, "all": 1}
FAILURES_RANK = {"none": 0, "declared": 1, "any": 2}
DISTURBANCES_RANK = {"none": 0, "declared": 1}
REGIME_RANKS = (("start", START_RANK), ("failures", FAILURES_RANK),
                ("disturbances", DISTURBANCES_RANK))
VERIFY_KEYS = {"from": "start", "failures": "failures", "disturbances": "disturbances"}

METHODS = ("backchain", "planner")
SHAPES = ("rldc", "sequence", "parallel")


# --------------------------------------------------------------------------- the manifest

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
    """Reads the manifest's YAML node tree, reporting errors at file:line."""

    def __init__(self, file: str):
        self.file = file

    def fail(self, node: yaml.Node | None, message: str) -> InputError:
        line = node.start_mark.line + 1 if node is not None else None
        return InputError(message, self.file, line)

    def mapping(self, node: yaml.Node, what: str, allowed: tuple[str, ...],
                required: tuple[str, ...] = ()) -> dict[str, yaml.Node]:
        if not isinstance(node, yaml.MappingNode):
            raise self.fail(node, f"{what}: expected a mapping, found {_kind(node)}")
        items: dict[str, yaml.Node] = {}
        for key_node, value_node in node.value:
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

    def sequence(self, node: yaml.Node, what: str) -> list[yaml.Node]:
        if not isinstance(node, yaml.SequenceNode):
            raise self.fail(node, f"{what}: expected a list, found {_kind(node)}")
        return list(node.value)

    def scalar(self, node: yaml.Node, what: str) -> str:
        if not isinstance(node, yaml.ScalarNode) or node.value == "":
            raise self.fail(node, f"{what}: expected a non-empty string, found {_kind(node)}")
        return str(node.value)

    def choice(self, node: yaml.Node, what: str, options) -> str:
        value = self.scalar(node, what)
        if value not in options:
            raise self.fail(node, f"{what}: expected one of {', '.join(options)}, found '{value}'")
        return value

    def integer(self, node: yaml.Node, what: str, minimum: int) -> int:
        text = self.scalar(node, what)
        try:
            value = int(text)
        except ValueError:
            raise self.fail(node, f"{what}: expected an integer, found '{text}'") from None
        if value < minimum:
            raise self.fail(node, f"{what}: expected at least {minimum}, found {value}")
        return value

    def domain(self, node: yaml.Node) -> tuple[str, ...]:
        if isinstance(node, yaml.ScalarNode):
            return (self.scalar(node, "domain"),)
        paths = tuple(self.scalar(n, "domain") for n in self.sequence(node, "domain"))
        if len(paths) not in (1, 2):
            raise self.fail(node, "domain: expected a YAML spec or a PDDL domain and problem "
                                  f"(1 or 2 paths), found {len(paths)}")
        return paths


def _kind(node: yaml.Node | None) -> str:
    if isinstance(node, yaml.MappingNode):
        return "a mapping"
    if isinstance(node, yaml.SequenceNode):
        return "a list"
    if isinstance(node, yaml.ScalarNode):
        return f"'{node.value}'" if node.value != "" else "nothing"
    return "nothing"


def _read_recipe(reader: _Reader, node: yaml.Node) -> Recipe:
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


def _read_verify(reader: _Reader, node: yaml.Node) -> tuple[tuple[str, str], ...]:
    items = reader.mapping(node, "verify", tuple(VERIFY_KEYS))
    ranks = dict(REGIME_RANKS)
    return tuple((VERIFY_KEYS[key], reader.choice(value, f"verify.{key}",
                                                  tuple(ranks[VERIFY_KEYS[key]])))
                 for key, value in items.items())


def _read_tree(reader: _Reader, node: yaml.Node) -> TreeEntry:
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
        line=node.start_mark.line + 1)


def _read_picture(reader: _Reader, node: yaml.Node) -> str:
    name = reader.scalar(node, "picture")
    if not name.lower().endswith(".svg"):
        raise reader.fail(node, f"picture: expected an .svg file (SVG pictures are "
                                f"deterministic, so check can diff them), found '{name}'")
    return name


def _read_report(reader: _Reader, node: yaml.Node) -> ReportEntry:
    items = reader.mapping(node, "reports entry", ("report", "domain", "runs", "seed"),
                           ("report", "domain"))
    return ReportEntry(
        report=reader.scalar(items["report"], "report"),
        domain=reader.domain(items["domain"]),
        runs=reader.integer(items["runs"], "runs", 1) if "runs" in items else DEFAULT_RUNS,
        seed=reader.integer(items["seed"], "seed", 0) if "seed" in items else DEFAULT_SEED,
        line=node.start_mark.line + 1)


def load_manifest(directory: str | Path, domains_root: str | Path | None = None) -> Manifest:
    """Read `directory/manifest.yaml`; `domains_root` overrides its `domains:` key."""
    directory = Path(directory)
    file = directory / MANIFEST_NAME
    if not directory.is_dir():
        raise InputError("expected a directory of checked-in trees, found no directory",
                         str(directory))
    if not file.is_file():
        raise InputError(f"expected a manifest {MANIFEST_NAME} listing the trees to check "
                         f"(see `btsynth check --help`), found none", str(file))
    reader = _Reader(str(file))
    try:
        root = yaml.compose(read_text(str(file)))
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        raise InputError(f"not valid YAML: {getattr(error, 'problem', error)}", str(file),
                         mark.line + 1 if mark else None) from None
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


# --------------------------------------------------------------------------- outputs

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


# --------------------------------------------------------------------------- regimes

def entry_regime(entry: TreeEntry, spec, file: str) -> tuple[Regime, tuple[str, ...]]:
    """The entry's regime (its `verify:` keys over the domain's) and how it is weaker.

    A regime weaker than the domain's is refused unless the entry gives `weaker_because:`.
    """
    domain = regime_for(spec)
    regime = regime_for(spec, **dict(entry.verify))
    weaker = weakenings(regime, domain)
    if weaker and entry.weaker_because is None:
        raise InputError(f"tree {entry.tree}: verify regime is weaker than its domain asks for "
                         f"({'; '.join(weaker)}); say why in 'weaker_because:'", file, entry.line)
    return regime, weaker


def weakenings(regime: Regime, domain: Regime) -> tuple[str, ...]:
    """Each respect in which `regime` checks fewer runs than `domain`.

    E.g. 'disturbances none < declared'."""
    names = {attribute: key for key, attribute in VERIFY_KEYS.items()}
    return tuple(f"{names[key]} {getattr(regime, key)} < {getattr(domain, key)}"
                 for key, ranks in REGIME_RANKS
                 if ranks[getattr(regime, key)] < ranks[getattr(domain, key)])


# --------------------------------------------------------------------------- diffs

def unified_diff(checked_in: str, regenerated: str, name: str) -> str:
    """The unified diff from the checked-in file to the regenerated one; '' when identical."""
    if checked_in == regenerated:
        return ""
    lines = difflib.unified_diff(checked_in.splitlines(keepends=True),
                                 regenerated.splitlines(keepends=True),
                                 fromfile=f"{name} (checked in)",
                                 tofile=f"{name} (regenerated)")
    text = "".join(line if line.endswith("\n") else line + "\n\\ No newline at end of file\n"
                   for line in lines)
    return text or "(the files differ only in bytes that do not show as lines)\n"


# --------------------------------------------------------------------------- verification text

def verification_figures(result: Verification) -> str:
    """'reaches the goal from 1 of 1 start states, worst case 7 ticks' (ticks to goal after
    the last failure or disturbance; only a tree that converges has that figure)."""
    ticks = (f"worst case {result.worst_case_ticks} ticks" if result.worst_case_ticks is not None
             else "")
    figures = (f"reaches the goal from {result.region_of_attraction} of "
               f"{result.states_considered} start states")
    return f"{figures}, {ticks}" if ticks else figures


def counterexample_text(result: Verification) -> str:
    """The violations and the shortest counterexample run, one step per line."""
    lines = [v.explanation for v in result.violations]
    if result.counterexample:
        lines.append("shortest counterexample run:")
    loop = result.loop_starts_at
    for number, step in enumerate(result.counterexample, 1):
        if number - 1 == loop:
            lines.append(f"  -- loop: steps {number}-{len(result.counterexample)} repeat "
                         f"forever; every skill succeeded, no disturbance fired --")
        world = ", ".join(step.world) or "(nothing true)"
        if step.event == "disturbance":
            lines.append(f"  {number:3}. [{world}] disturbance {step.action} fires")
        else:
            ticked = f"tick {step.action}: {step.outcome}" if step.action else "tick"
            lines.append(f"  {number:3}. [{world}] {ticked} -> root {step.status}")
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------- checking

@dataclass(frozen=True)
class TreeCheck:
    """What `check` found for one manifest entry."""

    entry: TreeEntry
    regime: Regime
    weakened: tuple[str, ...]  # how the regime is weaker than the domain's (stated in the manifest)
    missing: bool = False  # the checked-in tree file does not exist
    diff: str = ""  # checked-in vs regenerated XML; "" when identical, or hand-written
    no_tree: str = ""  # why the generated tree can no longer be regenerated (no tree, a limit)
    unreadable: str = ""  # the reader's file:line message when the checked-in XML is bad input
    stale_picture: str = ""  # why the picture is not the checked-in tree's ("missing", "differs")
    verdict: str = ""  # the verifier's verdict on the checked-in tree
    figures: str = ""  # region of attraction, worst-case ticks
    counterexample: str = ""  # the shortest failing run, when it does not converge
    empty_region: bool = False  # converges only vacuously: the goal is unreachable from every start
    weakening_unneeded: bool = False  # weakened, yet it converges under the domain's regime too

    @property
    def ok(self) -> bool:
        return (not self.missing and not self.diff and not self.no_tree and not self.unreadable
                and not self.stale_picture and self.verdict == CONVERGES
                and not self.empty_region)

    def line(self) -> str:
        """The one line `check` prints for this tree."""
        kind = f"generated {self.entry.generate.describe()}" if self.entry.generate \
            else "hand-written"
        status = "ok" if self.ok else "FAIL"
        problems = []
        if self.missing:
            problems.append("file missing")
        if self.diff:
            problems.append("differs from the regenerated tree")
        if self.no_tree:
            problems.append("cannot be regenerated")
        if self.unreadable:
            problems.append("unreadable")
        if self.stale_picture:
            problems.append(f"picture {self.entry.picture} {self.stale_picture}")
        if self.verdict and self.verdict != CONVERGES:
            problems.append("does not converge")
        if self.empty_region:
            problems.append("the goal is unreachable from every start state")
        text = f"{status:4} {self.entry.tree} ({kind}; {self.regime.describe()})"
        if self.figures:
            text += f": {self.figures}"
        if problems:
            text += f": {', '.join(problems)}"
        if self.weakened:
            text += (f" [weaker than the domain asks: {'; '.join(self.weakened)} - "
                     f"{self.entry.weaker_because}]")
        if self.weakening_unneeded:
            text += " (note: it converges under the domain's regime too; drop the weakening)"
        return text


@dataclass(frozen=True)
class CheckResult:
    checked: tuple[TreeCheck, ...]  # in manifest order, up to the first tree with a problem
    total: int  # trees in the manifest

    @property
    def ok(self) -> bool:
        return all(c.ok for c in self.checked) and len(self.checked) == self.total

    @property
    def first_problem(self) -> TreeCheck | None:
        return next((c for c in self.checked if not c.ok), None)


def _load_tasks(manifest: Manifest, domains) -> dict[tuple[str, ...], GroundTask]:
    """Each distinct domain of the manifest, loaded and grounded once."""
    tasks: dict[tuple[str, ...], GroundTask] = {}
    for domain in domains:
        if domain not in tasks:
            tasks[domain] = ground(load_domain(list(manifest.domain_paths(domain))))
    return tasks


def regenerate_xml(task: GroundTask, recipe: Recipe) -> str:
    """The XML `btsynth generate` writes for this recipe."""
    return write_xml(synthesize(task, recipe).tree)


def _regenerate(task: GroundTask, entry: TreeEntry, checked_in: str) -> tuple[str, str]:
    """(unified diff, why no tree) for a generated entry; ('', '') for a hand-written one."""
    if entry.generate is None:
        return "", ""
    try:
        regenerated = regenerate_xml(task, entry.generate)
    except (NoTreeError, LimitReached) as error:
        return "", str(error)
    return unified_diff(checked_in, regenerated, entry.tree), ""


def _picture_problem(manifest: Manifest, entry: TreeEntry, tree) -> str:
    """'' when the entry's picture is `btsynth render` of its checked-in tree."""
    if entry.picture is None:
        return ""
    path = manifest.directory / entry.picture
    if not path.is_file():
        return "is missing"
    return "" if path.read_text(encoding="utf-8") == svg_text(tree) else \
        "differs from the checked-in tree's rendering"


def check_tree(manifest: Manifest, entry: TreeEntry, task: GroundTask) -> TreeCheck:
    """Regenerate (if generated) and diff one tree, then verify the checked-in file."""
    regime, weakened = entry_regime(entry, task.spec, str(manifest.file))
    path = manifest.tree_path(entry)
    if not path.is_file():
        return TreeCheck(entry, regime, weakened, missing=True)
    checked_in = path.read_bytes().decode("utf-8", errors="replace")
    diff, no_tree = _regenerate(task, entry, checked_in)
    try:
        tree = read_xml(path)
    except InputError as error:
        return TreeCheck(entry, regime, weakened, diff=diff, no_tree=no_tree,
                         unreadable=str(error))
    stale = _picture_problem(manifest, entry, tree)
    try:
        result = verify(task, tree, regime)
    except LimitReached as error:
        return TreeCheck(entry, regime, weakened, diff=diff, no_tree=no_tree,
                         stale_picture=stale, verdict="limit_reached", figures=str(error),
                         counterexample=f"verification stopped at a limit: {error}\n")
    converges = result.verdict == CONVERGES
    return TreeCheck(entry, regime, weakened, diff=diff, no_tree=no_tree, stale_picture=stale,
                     verdict=result.verdict, figures=verification_figures(result),
                     counterexample="" if converges else counterexample_text(result),
                     empty_region=converges and result.region_of_attraction == 0,
                     weakening_unneeded=bool(weakened) and converges
                     and _converges_under_domain_regime(task, tree))


def _converges_under_domain_regime(task: GroundTask, tree) -> bool:
    try:
        return verify(task, tree, regime_for(task.spec)).verdict == CONVERGES
    except LimitReached:
        return False


def run_check(manifest: Manifest, on_tree: Callable[[TreeCheck], None] = lambda c: None
              ) -> CheckResult:
    """Check the manifest's trees in order; stop after the first one with a problem."""
    tasks = _load_tasks(manifest, (e.domain for e in manifest.trees))
    checked: list[TreeCheck] = []
    for entry in manifest.trees:
        outcome = check_tree(manifest, entry, tasks[entry.domain])
        checked.append(outcome)
        on_tree(outcome)
        if not outcome.ok:
            break
    return CheckResult(tuple(checked), len(manifest.trees))


# --------------------------------------------------------------------------- updating

def update(manifest: Manifest, progress: Callable[[str], None] = lambda m: None
           ) -> tuple[str, ...]:
    """Rewrite every generated file of the manifest from its source.

    Generated trees from their domains (as `btsynth generate`), pictures from their trees (as
    `btsynth render`, hand-written trees' pictures included), reports from their domains (as
    `btsynth compare --markdown`). Returns the files written, relative to the manifest's
    directory. Hand-written trees are never touched.
    """
    tasks = _load_tasks(manifest, [e.domain for e in manifest.trees]
                        + [r.domain for r in manifest.reports])
    written: list[str] = []
    for entry in manifest.trees:
        if entry.generate is not None:
            progress(f"generating {entry.tree} ({entry.generate.describe()})")
            _write(manifest, entry.tree, regenerate_xml(tasks[entry.domain], entry.generate),
                   written)
        if entry.picture is not None and manifest.tree_path(entry).is_file():
            progress(f"rendering {entry.picture}")
            _write(manifest, entry.picture, svg_text(read_xml(manifest.tree_path(entry))),
                   written)
    for report in manifest.reports:
        progress(f"comparing for {report.report}")
        result = compare(tasks[report.domain], runs=report.runs, seed=report.seed)
        _write(manifest, report.report, as_markdown(result), written)
    return tuple(written)


def _write(manifest: Manifest, name: str, data: str | bytes, written: list[str]) -> None:
    target = manifest.directory / name
    target.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(target, data, inputs=tuple(path for path, _, _ in manifest_inputs(manifest)))
    written.append(name)
