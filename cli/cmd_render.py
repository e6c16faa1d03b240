"""`btsynth render TREE.xml -o FILE.svg|.png`: a picture of a tree."""

from __future__ import annotations

from btsynth.bt.render import render
from btsynth.bt.xml import read_xml


def register(sub) -> None:
    p = sub.add_parser("render", help="draw a tree as SVG or PNG",
                       description="Draw a BehaviorTree.CPP v4 tree: → sequences, ? fallbacks, "
                                   "⇉ parallels, R→/R? reactive variants, conditions as "
                                   "ellipses, negations dashed, actions as boxes.")
    p.add_argument("tree", metavar="TREE.xml", help="a BehaviorTree.CPP v4 XML file")
    p.add_argument("-o", "--output", required=True, metavar="FILE",
                   help="the picture to write; .svg or .png")
    p.set_defaults(run=run)


def run(args) -> int:
    tree = read_xml(args.tree)
    render(tree, args.output, inputs=(args.tree,))
    return 0
