"""`btsynth check [DIR] [--domains DIR] [--update]`: the CI gate for checked-in trees."""

from __future__ import annotations

import argparse
import sys

from btsynth.errors import EXIT_BAD_INPUT, EXIT_NEGATIVE, EXIT_OK
from btsynth.progress import Step
from btsynth_cli.commands import SUMMARY
from btsynth_cli.progress import progress_display

MANIFEST_HELP = """\
DIR/manifest.yaml:
  domains: ../domains                   # root of the domain paths below
  trees:
    - tree: pick_place.backchain.xml    # generated: regenerated and diffed, then verified
      domain: pick_place.yaml           # or [pddl/x/domain.pddl, pddl/x/problem.pddl]
      generate: {method: backchain}     # or {method: planner, planner: NAME, shape: rldc}
      picture: pick_place.backchain.svg # optional: diffed against `btsynth render`
    - tree: hand/mine.xml               # no generate: hand-written, verified only
      domain: pick_place.yaml
      verify: {disturbances: none}      # default: the domain's verify: block
      weaker_because: "why"             # required when weaker than the domain's regime
  reports:                              # `compare --markdown`, rewritten by --update only
    - {report: pick_place.compare.md, domain: pick_place.yaml, runs: 200, seed: 1}

exit codes: 0 all identical and converging; 1 a diff, a stale picture, a tree that no longer
converges or can no longer be generated; 2 bad manifest, spec or XML; 3 a planner failed.

Words used in the output are explained in docs/glossary.md.
"""


def register(sub) -> None:
    p = sub.add_parser(
        "check",
        help=SUMMARY["check"],
        description="Read DIR/manifest.yaml, regenerate each generated tree from its domain "
                    "and diff the XML byte for byte, then verify every tree listed (generated "
                    "or hand-written) under the regime its entry states (default: the "
                    "domain's verify: block), symbolically when the explicit search passes "
                    "its configuration limit. One line per tree; stops at the first problem "
                    "with the unified diff or the counterexample, exit 1.",
        epilog=MANIFEST_HELP, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("directory", nargs="?", default="generated", metavar="DIR",
                   help="directory holding manifest.yaml and the trees (default generated/)")
    p.add_argument("--domains", metavar="DIR", default=None,
                   help="root of the manifest's domain paths (default: its `domains:` key)")
    p.add_argument("--update", action="store_true",
                   help="first rewrite every generated tree, picture and compare report "
                        "in DIR from its domain, then check (default: off)")
    p.set_defaults(run=run)


def _print_problem(outcome) -> None:
    if outcome.missing:
        print(f"\n{outcome.entry.tree}: the file is missing; `btsynth check --update` writes "
              f"generated trees, hand-written ones must be added by hand")
    if outcome.diff:
        print(f"\n{outcome.entry.tree}: the checked-in tree differs from the one regenerated "
              f"from its domain (run `btsynth check --update` if the change is intended):")
        sys.stdout.write(outcome.diff)
    if outcome.no_tree:
        print(f"\n{outcome.entry.tree}: no tree can be generated from its domain any more: "
              f"{outcome.no_tree}")
    if outcome.empty_region:
        print(f"\n{outcome.entry.tree}: converges only vacuously: the goal cannot be reached "
              f"from any start state ({outcome.regime.describe()})")
    if outcome.unreadable:
        print(f"\n{outcome.unreadable}")
    if outcome.stale_picture:
        print(f"\n{outcome.entry.picture}: {outcome.stale_picture}; `btsynth check --update` "
              f"renders it again")
    if outcome.counterexample:
        print(f"\n{outcome.entry.tree}: does not converge ({outcome.regime.describe()}):")
        sys.stdout.write(outcome.counterexample)


def run(args) -> int:
    from btsynth.app import check as gate  # imported here: `btsynth --help` stays quick

    manifest = gate.load_manifest(args.directory, args.domains)
    if args.update:
        total = (sum(1 for e in manifest.trees if e.generate is not None)
                 + sum(1 for e in manifest.trees if e.picture is not None)
                 + len(manifest.reports))  # at most: a picture of a missing tree is skipped
        with progress_display("check --update") as progress:
            steps = 0

            def updating(message: str) -> None:
                nonlocal steps
                progress(Step(min(steps, total - 1), total, message))
                steps += 1

            written = gate.update(manifest, updating)
            progress(Step(total, total, "done"))
        print(f"updated {len(written)} file(s) in {manifest.directory}")
    total = len(manifest.trees)
    with progress_display("check") as progress:
        progress(Step(0, total, f"checking {manifest.trees[0].tree}" if total else "done"))

        def checked(outcome) -> None:
            print(outcome.line(), flush=True)
            done = next(i for i, e in enumerate(manifest.trees, 1) if e is outcome.entry)
            following = manifest.trees[done].tree if done < total else ""
            progress(Step(done, total, f"checking {following}" if following else "done"))

        result = gate.run_check(manifest, checked)
    problem = result.first_problem
    if problem is None:
        print(f"{result.total} tree(s) checked: all identical to their regeneration and "
              f"converging")
        return EXIT_OK
    _print_problem(problem)
    unchecked = result.total - len(result.checked)
    print(f"\ncheck failed at {problem.entry.tree}"
          + (f"; {unchecked} later tree(s) not checked" if unchecked else ""))
    return EXIT_BAD_INPUT if problem.unreadable and not problem.diff else EXIT_NEGATIVE
