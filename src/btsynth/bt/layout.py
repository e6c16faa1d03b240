"""A compact tidy layout of a behavior tree, shared by the SVG and PNG pictures.

The tree is packed the Reingold–Tilford way: every subtree keeps its contour (the extent it
occupies on each level below its root), siblings are pushed together until their contours are
one gap apart, and a parent is centred over its first and last child. Packing from the left
alone crowds small subtrees to the left; the layout packs the children from both sides and
takes the mean of the two placements, which satisfies every spacing constraint the two satisfy
(they are linear), so it is as tight and symmetric.

Two orientations share this packing. `top-down`: levels are rows, siblings side by side. In
`left-right` the root is on the left and children are stacked downwards like an outline:
levels are columns as wide as their widest box, and the picture grows in height with the
number of leaves, which stays readable when scrolled. `auto` draws top-down unless that
picture would be wider than `AUTO_MAX_WIDTH` and more than `AUTO_ASPECT` times as wide as it
is tall. Edges are elbows (parent, half-way, child) in both orientations.

A left-right picture taller than `WRAP_HEIGHT` is wrapped like text in columns, so that it is
about as wide as it is tall: the node with the most children among those holding at least
half of the tree's leaves (an RLDC's chain of steps, a long fallback) has its children split
into groups of about equal height. The first group stays in the tree; each further group is
drawn in a column of its own to the right, under a dashed copy of that node ("continued").

An Inverter directly over a condition is drawn as one "not ..." ellipse; the retry pattern
`Inverter(KeepRunningUntilFailure(Inverter(A)))` as one decorator "retry until it succeeds"
over A; ForceSuccess and KeepRunningUntilFailure say what they do. A legend of the shapes and
symbols the tree uses sits in a band above the tree.
"""

from __future__ import annotations

from dataclasses import dataclass

from btsynth.bt.labels import (
    DECORATOR_LABELS,
    RETRY_LABEL,
    SYMBOLS,
    is_negation,
    leaf_text,
    retried,
    short_symbol,
)
from btsynth.bt.nodes import Category, Node

CHAR_WIDTH = 7.0  # px per character at FONT_SIZE, a generous sans-serif estimate
FONT_SIZE = 12
BOX_HEIGHT = 30.0
PADDING = 14.0
H_GAP = 12.0  # between neighbouring boxes across a level
V_GAP = 8.0  # between stacked boxes in a left-right column
LEVEL_HEIGHT = 64.0  # top-down: from one row to the next
COLUMN_GAP = 36.0  # left-right: between one column and the next
MARGIN = 20.0
LEGEND_GAP = 16.0  # between the legend band and the tree
LEGEND_SAMPLE = 34.0  # width of a legend's sample shape
LEGEND_MIN_WIDTH = 480.0  # a legend wraps at the tree's width, but never narrower than this

TOP_DOWN = "top-down"
LEFT_RIGHT = "left-right"
AUTO = "auto"
ORIENTATIONS = (AUTO, TOP_DOWN, LEFT_RIGHT)
AUTO_MAX_WIDTH = 2000.0  # px: a top-down picture wider than this and ...
AUTO_ASPECT = 2.5  # ... more than this many times as wide as tall is drawn left-right
WRAP_HEIGHT = 4000.0  # px: a left-right picture taller than this is wrapped into strips
STRIP_GAP = 40.0  # between two strips of a wrapped picture
CONTINUED = "continued"  # the shape of a parent drawn again at the top of a strip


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

    @property
    def left(self) -> float:
        return self.x - self.width / 2

    @property
    def right(self) -> float:
        return self.x + self.width / 2

    @property
    def top(self) -> float:
        return self.y - self.height / 2

    @property
    def bottom(self) -> float:
        return self.y + self.height / 2


@dataclass(frozen=True)
class LegendEntry:
    """A sample shape (with its symbol, if any) and what it means, to the sample's right."""

    sample: Box
    text: str
    text_x: float  # left end of the text; the text is vertically centred on sample.y


@dataclass(frozen=True)
class Layout:
    boxes: tuple[Box, ...]  # pre-order
    edges: tuple[tuple[int, int], ...]  # (parent box, child box)
    width: float
    height: float
    orientation: str = TOP_DOWN
    routes: tuple[tuple[tuple[float, float], ...], ...] = ()  # one polyline per edge
    legend: tuple[LegendEntry, ...] = ()
    continued: tuple[Box, ...] = ()  # wrapped: parents drawn again in another strip
    strips: int = 1  # wrapped left-right: the number of strips side by side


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
    if retried(node) is not None:
        return RETRY_LABEL
    if node.kind in DECORATOR_LABELS and not node.ports:
        return DECORATOR_LABELS[node.kind]
    return short_symbol(node)


def _title(node: Node) -> str:
    parts = ["Inverter(KeepRunningUntilFailure(Inverter(...)))" if retried(node) is not None
             else node.kind]
    parts += [f"{k}={v}" for k, v in node.ports]
    if node.name:
        parts.append(f"name={node.name}")
    parts += [f"{k}={v}" for k, v in node.meta]
    return " ".join(parts)


def _box_width(label: str, shape: str) -> float:
    extra = 1.3 if shape in ("condition", "negation") else 1.0  # ellipses need more room
    return max(BOX_HEIGHT, len(label) * CHAR_WIDTH * extra + 2 * PADDING)


def _drawn_children(node: Node) -> tuple[Node, ...]:
    if is_negation(node):
        return ()
    target = retried(node)
    return (target,) if target is not None else node.children


@dataclass(frozen=True)
class _Measured:
    node: Node
    label: str
    shape: str
    width: float  # own box width
    children: tuple[_Measured, ...]


def _measure(node: Node) -> _Measured:
    shape, label = _shape(node), _label(node)
    kids = tuple(_measure(c) for c in _drawn_children(node))
    return _Measured(node, label, shape, _box_width(label, shape), kids)


# --- packing along the breadth axis (x top-down, y left-right) -------------------------------

Contour = tuple[tuple[float, float], ...]  # per level below a subtree's root: (low, high)


@dataclass(frozen=True)
class _Packed:
    """A subtree packed around its root at breadth 0: children's offsets and its contour."""

    offsets: tuple[float, ...]  # each child's root, relative to this root
    children: tuple[_Packed, ...]
    contour: Contour


def _shifted(contour: Contour, by: float) -> Contour:
    return tuple((low + by, high + by) for low, high in contour)


def _union(a: Contour, b: Contour) -> Contour:
    common = min(len(a), len(b))
    merged = tuple((min(a[i][0], b[i][0]), max(a[i][1], b[i][1])) for i in range(common))
    return merged + a[common:] + b[common:]


def _pack_from_left(contours: list[Contour], gap: float) -> list[float]:
    placed, positions = contours[0], [0.0]
    for contour in contours[1:]:
        shift = max(placed[i][1] + gap - contour[i][0]
                    for i in range(min(len(placed), len(contour))))
        positions.append(shift)
        placed = _union(placed, _shifted(contour, shift))
    return positions


def _pack_from_right(contours: list[Contour], gap: float) -> list[float]:
    placed, positions = contours[-1], [0.0]
    for contour in reversed(contours[:-1]):
        shift = min(placed[i][0] - gap - contour[i][1]
                    for i in range(min(len(placed), len(contour))))
        positions.append(shift)
        placed = _union(placed, _shifted(contour, shift))
    positions.reverse()
    return [p - positions[0] for p in positions]


def _pack(m: _Measured, breadth_of, gap: float) -> _Packed:
    half = breadth_of(m) / 2
    kids = tuple(_pack(k, breadth_of, gap) for k in m.children)
    if not kids:
        return _Packed((), (), ((-half, half),))
    contours = [k.contour for k in kids]
    left, right = _pack_from_left(contours, gap), _pack_from_right(contours, gap)
    positions = [(a + b) / 2 for a, b in zip(left, right, strict=True)]
    centre = (positions[0] + positions[-1]) / 2
    offsets = tuple(p - centre for p in positions)
    below: Contour = ()
    for offset, kid in zip(offsets, kids, strict=True):
        below = _union(below, _shifted(kid.contour, offset))
    return _Packed(offsets, kids, ((-half, half),) + below)


# --- placing boxes ------------------------------------------------------------------------


@dataclass(frozen=True)
class _Tree:
    """Boxes in pre-order and edges, before the legend is added."""

    boxes: tuple[Box, ...]
    edges: tuple[tuple[int, int], ...]
    routes: tuple[tuple[tuple[float, float], ...], ...]
    width: float
    height: float
    continued: tuple[Box, ...] = ()
    strips: int = 1


def _flatten(m: _Measured, packed: _Packed, breadth: float, level: int,
             place, out: list, edges: list) -> int:
    index = len(out)
    out.append(place(m, breadth, level))
    for kid_m, kid_p, offset in zip(m.children, packed.children, packed.offsets, strict=True):
        child = _flatten(kid_m, kid_p, breadth + offset, level + 1, place, out, edges)
        edges.append((index, child))
    return index


def _boxes(m: _Measured, breadth_of, gap: float, place) -> tuple[list[Box], list]:
    packed = _pack(m, breadth_of, gap)
    low = min(low for low, _ in packed.contour)
    boxes: list[Box] = []
    edges: list[tuple[int, int]] = []
    _flatten(m, packed, MARGIN - low, 0, place, boxes, edges)
    edges.sort()
    return boxes, edges


def _top_down(m: _Measured, top: float) -> _Tree:
    def place(node: _Measured, x: float, level: int) -> Box:
        y = top + BOX_HEIGHT / 2 + level * LEVEL_HEIGHT
        return Box(x, y, node.width, BOX_HEIGHT, node.shape, node.label, _title(node.node))

    boxes, edges = _boxes(m, lambda node: node.width, H_GAP, place)
    routes = []
    for parent, child in edges:
        a, b = boxes[parent], boxes[child]
        middle = (a.bottom + b.top) / 2
        routes.append(((a.x, a.bottom), (a.x, middle), (b.x, middle), (b.x, b.top)))
    width = max(b.right for b in boxes) + MARGIN
    height = max(b.bottom for b in boxes) + MARGIN
    return _Tree(tuple(boxes), tuple(edges), tuple(routes), width, height)


def _column_widths(m: _Measured, level: int, widths: list[float]) -> None:
    if level == len(widths):
        widths.append(0.0)
    widths[level] = max(widths[level], m.width)
    for kid in m.children:
        _column_widths(kid, level + 1, widths)


def _left_right(m: _Measured, top: float) -> _Tree:
    widths: list[float] = []
    _column_widths(m, 0, widths)
    lefts = [MARGIN]
    for w in widths[:-1]:
        lefts.append(lefts[-1] + w + COLUMN_GAP)

    def place(node: _Measured, y: float, level: int) -> Box:
        return Box(lefts[level] + node.width / 2, top - MARGIN + y, node.width, BOX_HEIGHT,
                   node.shape, node.label, _title(node.node))

    boxes, edges = _boxes(m, lambda node: BOX_HEIGHT, V_GAP, place)
    routes = []
    for parent, child in edges:
        a, b = boxes[parent], boxes[child]
        middle = b.left - COLUMN_GAP / 2
        routes.append(((a.right, a.y), (middle, a.y), (middle, b.y), (b.left, b.y)))
    width = max(b.right for b in boxes) + MARGIN
    height = max(b.bottom for b in boxes) + MARGIN
    return _Tree(tuple(boxes), tuple(edges), tuple(routes), width, height)


def _leaves(m: _Measured) -> int:
    return 1 if not m.children else sum(_leaves(k) for k in m.children)


def _split_node(m: _Measured, total: int, strips: int) -> _Measured | None:
    """The node whose children are split into columns: the most children among the nodes
    holding at least half of the tree's leaves (at least `strips` children)."""
    best: _Measured | None = None
    stack = [m]
    while stack:
        node = stack.pop()
        if 2 * _leaves(node) < total:
            continue
        if len(node.children) >= strips and (best is None
                                              or len(node.children) > len(best.children)):
            best = node
        stack.extend(node.children)
    return best


def _groups(children: tuple[_Measured, ...], first_rows: int, rows: int,
            strips: int) -> list[tuple[_Measured, ...]]:
    """Consecutive groups of `children`: the first of about `rows - first_rows` leaves (the
    rest of the tree shares its column), the others of about `rows` each."""
    groups: list[list[_Measured]] = [[]]
    filled = first_rows
    for index, child in enumerate(children):
        left = len(children) - index
        if groups[-1] and filled + _leaves(child) / 2 > rows and len(groups) < strips \
                and left >= strips - len(groups):
            groups.append([])
            filled = 0
        groups[-1].append(child)
        filled += _leaves(child)
    return [tuple(g) for g in groups]


def _with_children(m: _Measured, target: _Measured, children: tuple[_Measured, ...]
                   ) -> _Measured:
    """`m` with the children of its descendant `target` replaced."""
    if m is target:
        return _Measured(m.node, m.label, m.shape, m.width, children)
    return _Measured(m.node, m.label, m.shape, m.width,
                     tuple(_with_children(k, target, children) for k in m.children))


def _ids(m: _Measured, out: dict[int, int]) -> None:
    """Pre-order numbers of the measured nodes, by identity."""
    out[id(m)] = len(out)
    for kid in m.children:
        _ids(kid, out)


def _pre_order(m: _Measured, out: list[_Measured]) -> None:
    out.append(m)
    for kid in m.children:
        _pre_order(kid, out)


def _wrapped_left_right(m: _Measured, top: float) -> _Tree:
    """`_left_right`, wrapped into columns side by side when taller than WRAP_HEIGHT."""
    plain = _left_right(m, top)
    height = plain.height - top
    if height <= WRAP_HEIGHT:
        return plain
    strips = max(2, round((height / plain.width) ** 0.5))
    total = _leaves(m)
    split = _split_node(m, total, strips)
    if split is None:
        return plain
    rows = -(-total // strips)
    groups = _groups(split.children, total - _leaves(split), rows, strips)
    if len(groups) < 2:
        return plain
    order: dict[int, int] = {}
    _ids(m, order)
    parts = [_with_children(m, split, groups[0])]
    parts += [_Measured(split.node, split.label, CONTINUED, split.width, g) for g in groups[1:]]
    placed: dict[int, Box] = {}  # pre-order number -> box
    continued: list[Box] = []
    edges: list[tuple[int, int]] = []
    routes: dict[tuple[int, int], tuple[tuple[float, float], ...]] = {}
    x = 0.0
    for number, part in enumerate(parts):
        drawn = _left_right(part, top)
        keys = _numbers(part, m, split, order)
        for index, box in enumerate(drawn.boxes):
            moved = Box(box.x + x, box.y, box.width, box.height, box.shape, box.label,
                        f"continued: {box.title}" if number and index == 0 else box.title)
            if number and index == 0:
                continued.append(moved)
            else:
                placed[keys[index]] = moved
        for (parent, child), route in zip(drawn.edges, drawn.routes, strict=True):
            edge = (keys[parent], keys[child])
            edges.append(edge)
            routes[edge] = tuple((px + x, py) for px, py in route)
        x += drawn.width - MARGIN + STRIP_GAP
    numbers = sorted(placed)
    index_of = {n: i for i, n in enumerate(numbers)}
    boxes = tuple(placed[n] for n in numbers)
    edges.sort()
    width = max(b.right for b in boxes + tuple(continued)) + MARGIN
    bottom = max(b.bottom for b in boxes + tuple(continued)) + MARGIN
    return _Tree(boxes, tuple((index_of[a], index_of[b]) for a, b in edges),
                 tuple(routes[e] for e in edges), width, bottom, tuple(continued), len(parts))


def _numbers(part: _Measured, tree: _Measured, split: _Measured,
             order: dict[int, int]) -> list[int]:
    """The pre-order number in `tree` of each node of one column, in the column's pre-order:
    the split node's continued copy counts as the split node, and the ancestors rebuilt by
    `_with_children` as the originals at the same path."""
    nodes: list[tuple[_Measured, _Measured | None]] = []

    def walk(node: _Measured, original: _Measured | None) -> None:
        nodes.append((node, original))
        for index, kid in enumerate(node.children):
            same = original.children[index] if original is not None and \
                index < len(original.children) else None
            walk(kid, same)

    walk(part, tree if part.shape != CONTINUED else split)
    return [order[id(node)] if id(node) in order else order[id(original)]
            for node, original in nodes]


# --- legend -----------------------------------------------------------------------------

# (what a box is, what the legend says); the sample's label is its symbol or empty
_LEGEND_SYMBOLS = (
    ("Sequence", "sequence"), ("Fallback", "fallback"), ("Parallel", "parallel"),
    ("ReactiveSequence", "reactive sequence"), ("ReactiveFallback", "reactive fallback"),
    ("SequenceWithMemory", "sequence with memory"),
)
_LEGEND_SHAPES = (
    ("condition", "condition"), ("negation", "negated condition"), ("action", "action"),
    ("builtin", "built-in leaf"), ("decorator", "decorator"),
)


def _legend_items(tree: Node, wrapped: bool = False) -> tuple[tuple[str, str, str], ...]:
    """(shape, sample label, text) for every symbol and shape the picture uses, fixed order."""
    kinds = {n.kind for n in tree.walk()}
    shapes = {b.shape for b in _all_shapes(_measure(tree))}
    items = [("control", SYMBOLS[kind], text) for kind, text in _LEGEND_SYMBOLS if kind in kinds]
    items += [(shape, "", text) for shape, text in _LEGEND_SHAPES if shape in shapes]
    if wrapped:
        items.append((CONTINUED, "", "continued from another column"))
    return tuple(items)


def _all_shapes(m: _Measured):
    yield m
    for kid in m.children:
        yield from _all_shapes(kid)


def _legend(tree: Node, width: float,
            wrapped: bool = False) -> tuple[tuple[LegendEntry, ...], float]:
    """The legend entries laid out in rows from the top-left, and the band's height."""
    entries: list[LegendEntry] = []
    x, row = MARGIN, 0
    for shape, sample_label, text in _legend_items(tree, wrapped):
        span = LEGEND_SAMPLE + 6 + len(text) * CHAR_WIDTH + 18
        if x > MARGIN and x + span > max(width, LEGEND_MIN_WIDTH) - MARGIN:
            x, row = MARGIN, row + 1
        y = MARGIN + BOX_HEIGHT * 0.4 + row * BOX_HEIGHT * 0.9
        sample = Box(x + LEGEND_SAMPLE / 2, y, LEGEND_SAMPLE, BOX_HEIGHT * 0.7, shape,
                     sample_label, text)
        entries.append(LegendEntry(sample, text, x + LEGEND_SAMPLE + 6))
        x += span
    height = (row + 1) * BOX_HEIGHT * 0.9 if entries else 0.0
    return tuple(entries), height


def _legend_width(entries: tuple[LegendEntry, ...]) -> float:
    return max((e.text_x + len(e.text) * CHAR_WIDTH + MARGIN for e in entries), default=0.0)


# --- the layout ---------------------------------------------------------------------------

_PLACERS = {TOP_DOWN: _top_down, LEFT_RIGHT: _wrapped_left_right}


def prefers_left_right(width: float, height: float) -> bool:
    """The `auto` rule, on the size of the top-down picture."""
    return width > AUTO_MAX_WIDTH and width > AUTO_ASPECT * height


def choose_orientation(tree: Node, orientation: str = AUTO) -> str:
    """`top-down` or `left-right`: `orientation` itself, or for `auto` the rule above."""
    if orientation not in ORIENTATIONS:
        raise ValueError(f"orientation must be one of {', '.join(ORIENTATIONS)}, "
                         f"found {orientation!r}")
    if orientation != AUTO:
        return orientation
    plain = _top_down(_measure(tree), MARGIN)
    return LEFT_RIGHT if prefers_left_right(plain.width, plain.height) else TOP_DOWN


def layout(tree: Node, orientation: str = AUTO, legend: bool = True) -> Layout:
    """Boxes, edges and their elbow routes, in `orientation` (see the module docstring)."""
    chosen = choose_orientation(tree, orientation)
    measured = _measure(tree)

    def place(top: float) -> _Tree:
        return _PLACERS[chosen](measured, top)

    plain = place(MARGIN)
    entries, band = _legend(tree, plain.width, plain.strips > 1) if legend else ((), 0.0)
    drawn = place(MARGIN + band + LEGEND_GAP) if entries else plain
    width = max(drawn.width, _legend_width(entries))
    return Layout(drawn.boxes, drawn.edges, width, drawn.height, chosen, drawn.routes, entries,
                  drawn.continued, drawn.strips)
