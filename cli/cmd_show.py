"""`btsynth show TREE.xml`: a tree as indented text."""

from __future__ import annotations

import sys

from btsynth.bt.show import show_text
from btsynth.bt.xml import read_xml
from btsynth.errors import EXIT_OK
from btsynth_cli.commands import SUMMARY


def register(sub) -> None:
    p = sub.add_parser("show", help=SUMMARY["show"],
                       description="Print a BehaviorTree.CPP v4 tree as indented text: "
                                   "(condition), [action], not (condition), → sequence, "
                                   "? fallback, ⇉ parallel, R→/R? reactive variants.",
                       epilog="Words used here are explained in docs/glossary.md.")
    p.add_argument("tree", metavar="TREE.xml", help="a BehaviorTree.CPP v4 XML file")
    p.add_argument("--meta", action="store_true",
                   help="also show the _ metadata (provenance) of each node (default: off)")
    p.set_defaults(run=run)


def run(args) -> int:
    tree = read_xml(args.tree)
    sys.stdout.write(show_text(tree, with_meta=args.meta))
    return EXIT_OK
