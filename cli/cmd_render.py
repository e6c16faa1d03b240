"""`btsynth render TREE.xml -o FILE.svg|.png [--layout auto|top-down|left-right]`."""

from __future__ import annotations

import sys

from btsynth.bt.layout import AUTO, AUTO_ASPECT, AUTO_MAX_WIDTH, ORIENTATIONS
from btsynth.bt.render import render
from btsynth.bt.xml import read_xml
from btsynth.errors import EXIT_OK
from btsynth_cli.commands import SUMMARY


def register(sub) -> None:
    p = sub.add_parser("render", help=SUMMARY["render"],
                       description="Draw a BehaviorTree.CPP v4 tree: → sequences, ? fallbacks, "
                                   "⇉ parallels, R→/R? reactive variants, conditions as "
                                   "ellipses, negations dashed, actions as boxes.",
                       epilog="Words used in pictures are explained in docs/glossary.md.")
    p.add_argument("tree", metavar="TREE.xml", help="a BehaviorTree.CPP v4 XML file")
    p.add_argument("-o", "--output", required=True, metavar="FILE",
                   help="the picture to write; .svg or .png (required)")
    p.add_argument("--layout", choices=ORIENTATIONS, default=AUTO,
                   help=f"root at the top, or on the left with children stacked downwards; "
                        f"auto (default) draws left-right when the top-down picture would be "
                        f"wider than {AUTO_MAX_WIDTH:.0f} px and more than {AUTO_ASPECT:g} "
                        f"times as wide as tall")
    p.set_defaults(run=run)


def run(args) -> int:
    tree = read_xml(args.tree)
    for note in render(tree, args.output, inputs=(args.tree,), orientation=args.layout):
        print(f"btsynth: {note}", file=sys.stderr)
    return EXIT_OK
