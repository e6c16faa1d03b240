"""`btsynth check`: the CI gate for a directory of checked-in trees (docs/design.md §8).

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
counterexample. A tree whose explicit verification stops at its configuration limit is
verified by the symbolic engine instead (as `verify --engine auto`), and its line says so.
`check --update` first rewrites every generated tree from its domain, every
picture from its tree, and every report, then checks. Hand-written trees are never rewritten.
Compare reports hold synthesis timings, so they are never diffed.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable
from dataclasses import dataclass

from btsynth.app.compare import compare, synthesize
from btsynth.app.compare_output import as_markdown
from btsynth.app.manifest import (
    Manifest,
    TreeEntry,
    load_manifest,
    manifest_inputs,
)
from btsynth.bt.render import svg_text
from btsynth.bt.xml import read_xml, write_xml
from btsynth.common import LIMIT_REACHED
from btsynth.domain.load import load_domain
from btsynth.domain.yaml_skills import VERIFY_FIELDS
from btsynth.errors import InputError, LimitReached, NoTreeError
from btsynth.io import write_atomic
from btsynth.limits import MAX_CONFIGURATIONS
from btsynth.synth.request import Request
from btsynth.task.ground import GroundTask, ground
from btsynth.task.regime import Regime, regime_for
from btsynth.task.regime import weakenings as regime_weakenings
from btsynth.verify.symbolic.engines import verify_with
from btsynth.verify.text import run_text
from btsynth.verify.verifier import CONVERGES, Verification

# the manifest and the outputs --update may write: `btsynth.app.manifest`
__all__ = ["CheckResult", "Manifest", "TreeCheck", "load_manifest", "run_check", "update"]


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
    names = {attribute: key for key, attribute in VERIFY_FIELDS.items()}
    return tuple(f"{names[setting]} {weaker} < {stronger}"
                 for setting, weaker, stronger in regime_weakenings(regime, domain))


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
    lines += run_text(result.counterexample, result.loop_starts_at)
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
    engine: str = "explicit"  # symbolic: the explicit search stopped at its configuration limit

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
        engine = "; verified symbolically" if self.engine == "symbolic" else ""
        text = f"{status:4} {self.entry.tree} ({kind}; {self.regime.describe()}{engine})"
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


def regenerate_xml(task: GroundTask, request: Request) -> str:
    """The XML `btsynth generate` writes for this request."""
    return write_xml(synthesize(task, request).tree)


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


def check_tree(manifest: Manifest, entry: TreeEntry, task: GroundTask,
               max_configurations: int = MAX_CONFIGURATIONS) -> TreeCheck:
    """Regenerate (if generated) and diff one tree, then verify the checked-in file: by
    the explicit search, or by the symbolic engine when that search stops at
    `max_configurations` (`verify --engine auto`)."""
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
        ran = verify_with("auto", task, tree, regime, max_configurations)
    except LimitReached as error:
        return TreeCheck(entry, regime, weakened, diff=diff, no_tree=no_tree,
                         stale_picture=stale, verdict=LIMIT_REACHED, figures=str(error),
                         counterexample=f"verification stopped at a limit: {error}\n")
    result = ran.verification
    converges = result.verdict == CONVERGES
    return TreeCheck(entry, regime, weakened, diff=diff, no_tree=no_tree, stale_picture=stale,
                     verdict=result.verdict, figures=verification_figures(result),
                     counterexample="" if converges else counterexample_text(result),
                     empty_region=converges and result.region_of_attraction == 0,
                     weakening_unneeded=bool(weakened) and converges
                     and _converges_under_domain_regime(task, tree, max_configurations),
                     engine=ran.engine)


def _converges_under_domain_regime(task: GroundTask, tree, max_configurations: int) -> bool:
    try:
        return verify_with("auto", task, tree, regime_for(task.spec),
                           max_configurations).verification.verdict == CONVERGES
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
        result = compare(tasks[report.domain], report.options)
        _write(manifest, report.report, as_markdown(result), written)
    return tuple(written)


def _write(manifest: Manifest, name: str, data: str | bytes, written: list[str]) -> None:
    target = manifest.directory / name
    target.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(target, data, inputs=tuple(path for path, _, _ in manifest_inputs(manifest)))
    written.append(name)
