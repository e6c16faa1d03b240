"""A tidy top-down layout of a behavior tree, shared by the SVG and PNG pictures.

Every subtree gets a horizontal extent as wide as its own box or the sum of its children's
extents, whichever is larger; children sit side by side inside it and a parent is centred
over its children. An Inverter directly over a condition is drawn as one "not ..." ellipse.
"""

from __future__ import annotations

from dataclasses import dataclass

from btsynth.bt.labels import is_negation, leaf_text, short_symbol
from btsynth.bt.nodes import Category, Node

CHAR_WIDTH = 7.0  # px per character at FONT_SIZE, a generous sans-serif estimate
FONT_SIZE = 12
BOX_HEIGHT = 30.0
PADDING = 14.0
H_GAP = 12.0
LEVEL_HEIGHT = 70.0
MARGIN = 20.0


@dataclass(frozen=True)
class Box:
    """One drawn node: centre (x, y), size, shape and label."""

    x: float
    y: float
    width: float
    height: float
    shape: str  # "control" | "decorator" | "condition" | "negation" | "action" | "builtin"
    label: str
    title: str  # a longer description (kind, ports, metadata)


@dataclass(frozen=True)
class Layout:
    boxes: tuple[Box, ...]  # pre-order
    edges: tuple[tuple[int, int], ...]  # (parent box, child box)
    width: float
    height: float


def _shape(node: Node) -> str:
    if is_negation(node):
        return "negation"
    if node.category is Category.CONDITION:
        return "condition"
    if node.category is Category.ACTION:
        return "builtin" if node.kind in ("AlwaysSuccess", "AlwaysFailure") else "action"
    if node.category is Category.CONTROL:
        return "control"
    return "decorator"


def _label(node: Node) -> str:
    if is_negation(node):
        return f"not {leaf_text(node.children[0])}"
    if node.is_leaf:
        return leaf_text(node)
    return short_symbol(node)


def _title(node: Node) -> str:
    parts = [node.kind]
    parts += [f"{k}={v}" for k, v in node.ports]
    if node.name:
        parts.append(f"name={node.name}")
    parts += [f"{k}={v}" for k, v in node.meta]
    return " ".join(parts)


def _box_width(label: str, shape: str) -> float:
    extra = 1.3 if shape in ("condition", "negation") else 1.0  # ellipses need more room
    return max(BOX_HEIGHT, len(label) * CHAR_WIDTH * extra + 2 * PADDING)


def _drawn_children(node: Node) -> tuple[Node, ...]:
    return () if is_negation(node) else node.children


@dataclass(frozen=True)
class _Measured:
    node: Node
    label: str
    shape: str
    width: float  # own box width
    extent: float  # subtree width
    children: tuple["_Measured", ...]


def _measure(node: Node) -> _Measured:
    shape, label = _shape(node), _label(node)
    width = _box_width(label, shape)
    kids = tuple(_measure(c) for c in _drawn_children(node))
    span = sum(k.extent for k in kids) + H_GAP * max(0, len(kids) - 1)
    return _Measured(node, label, shape, width, max(width, span), kids)


def layout(tree: Node) -> Layout:
    boxes: list[Box] = []
    edges: list[tuple[int, int]] = []
    depth = [0]

    def place(m: _Measured, left: float, level: int) -> tuple[int, float]:
        depth[0] = max(depth[0], level)
        index = len(boxes)
        boxes.append(None)  # type: ignore[arg-type]  # filled below, keeps pre-order
        span = sum(k.extent for k in m.children) + H_GAP * max(0, len(m.children) - 1)
        cursor = left + (m.extent - span) / 2
        centres = []
        for kid in m.children:
            child_index, centre = place(kid, cursor, level + 1)
            edges.append((index, child_index))
            centres.append(centre)
            cursor += kid.extent + H_GAP
        x = (centres[0] + centres[-1]) / 2 if centres else left + m.extent / 2
        x = min(max(x, left + m.width / 2), left + m.extent - m.width / 2)  # stay inside
        y = MARGIN + BOX_HEIGHT / 2 + level * LEVEL_HEIGHT
        boxes[index] = Box(x, y, m.width, BOX_HEIGHT, m.shape, m.label, _title(m.node))
        return index, x

    measured = _measure(tree)
    place(measured, MARGIN, 0)
    height = 2 * MARGIN + BOX_HEIGHT + depth[0] * LEVEL_HEIGHT
    return Layout(tuple(boxes), tuple(edges), measured.extent + 2 * MARGIN, height)
