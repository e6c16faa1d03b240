"""`btsynth show`: the tree as indented text (→ ? ⇉ symbols, negations as `not`)."""

from __future__ import annotations

from btsynth.bt.labels import composite_text, is_negation, leaf_text
from btsynth.bt.nodes import Category, Node

INDENT = "  "


def _meta_text(node: Node) -> str:
    return "  {" + ", ".join(f"{k}={v}" for k, v in node.meta) + "}" if node.meta else ""


def _leaf_line(node: Node) -> str:
    text = leaf_text(node)
    if node.category is Category.CONDITION:
        return f"({text})"
    return f"[{text}]"


def _lines(node: Node, level: int, with_meta: bool, out: list[str]) -> None:
    pad = INDENT * level
    meta = _meta_text(node) if with_meta else ""
    if is_negation(node):
        condition = node.children[0]
        inner = _meta_text(condition) if with_meta else ""
        out.append(f"{pad}not {_leaf_line(condition)}{meta}{inner}")
        return
    if not node.children:
        out.append(f"{pad}{_leaf_line(node)}{meta}")
        return
    out.append(f"{pad}{composite_text(node)}{meta}")
    for child in node.children:
        _lines(child, level + 1, with_meta, out)


def show_text(tree: Node, with_meta: bool = False) -> str:
    """Indented text: `(condition)`, `[action]`, `not (condition)`, `R? ReactiveFallback`."""
    out: list[str] = []
    _lines(tree, 0, with_meta, out)
    return "\n".join(out) + "\n"
