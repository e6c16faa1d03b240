"""Pictures of behavior trees: SVG written directly (deterministic bytes), PNG via matplotlib.

Controls are small boxes with their symbol (→ sequence, ? fallback, ⇉ parallel, R→ / R?
reactive, M→ with memory), decorators rounded boxes with their name, conditions ellipses,
negated conditions dashed red ellipses reading "not ...", actions filled boxes.
"""

from __future__ import annotations

import io
from pathlib import Path

from btsynth.bt.layout import FONT_SIZE, Box, Layout, layout
from btsynth.bt.nodes import Node
from btsynth.errors import InputError
from btsynth.io import write_atomic

FONT = "DejaVu Sans, Arial, Helvetica, sans-serif"
STYLE = {  # shape -> (fill, stroke, dashed)
    "control": ("#f2f2f2", "#333333", False),
    "decorator": ("#fff6d5", "#8a6d00", False),
    "condition": ("#e3f4e1", "#2e7d32", False),
    "negation": ("#fde7e7", "#c62828", True),
    "action": ("#dbe9fb", "#1f4e9a", False),
    "builtin": ("#eeeeee", "#666666", False),
}
MAX_PNG_PIXELS = 16000  # per side; Agg's hard limit is 65536


def _esc(text: str) -> str:
    return (text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
            .replace('"', "&quot;"))


def _f(value: float) -> str:
    return f"{value:.1f}"


def _svg_shape(box: Box) -> str:
    fill, stroke, dashed = STYLE[box.shape]
    paint = f'fill="{fill}" stroke="{stroke}" stroke-width="1.5"'
    if dashed:
        paint += ' stroke-dasharray="5,3"'
    left, top = box.x - box.width / 2, box.y - box.height / 2
    if box.shape in ("condition", "negation"):
        return (f'<ellipse cx="{_f(box.x)}" cy="{_f(box.y)}" rx="{_f(box.width / 2)}" '
                f'ry="{_f(box.height / 2)}" {paint}/>')
    radius = {"decorator": 10, "control": 3}.get(box.shape, 0)
    return (f'<rect x="{_f(left)}" y="{_f(top)}" width="{_f(box.width)}" '
            f'height="{_f(box.height)}" rx="{radius}" {paint}/>')


def svg_text(tree: Node) -> str:
    """The picture as SVG text; the same tree always gives the same bytes."""
    lay = layout(tree)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{_f(lay.width)}" '
           f'height="{_f(lay.height)}" viewBox="0 0 {_f(lay.width)} {_f(lay.height)}" '
           f'font-family="{FONT}" font-size="{FONT_SIZE}">',
           f'<rect width="100%" height="100%" fill="white"/>',
           '<g stroke="#555555" stroke-width="1.2">']
    for parent, child in lay.edges:
        a, b = lay.boxes[parent], lay.boxes[child]
        out.append(f'<line x1="{_f(a.x)}" y1="{_f(a.y + a.height / 2)}" '
                   f'x2="{_f(b.x)}" y2="{_f(b.y - b.height / 2)}"/>')
    out.append("</g>")
    for box in lay.boxes:
        weight = ' font-weight="bold"' if box.shape == "control" else ""
        out.append(f"<g><title>{_esc(box.title)}</title>{_svg_shape(box)}"
                   f'<text x="{_f(box.x)}" y="{_f(box.y)}" text-anchor="middle" '
                   f'dominant-baseline="central"{weight}>{_esc(box.label)}</text></g>')
    out.append("</svg>")
    return "\n".join(out) + "\n"


def png_bytes(tree: Node) -> bytes:
    """The same layout drawn with matplotlib (Agg), as PNG bytes."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.patches import Ellipse, FancyBboxPatch

    lay: Layout = layout(tree)
    dpi = 100.0
    scale = min(1.0, MAX_PNG_PIXELS / max(lay.width, lay.height))
    figure = Figure(figsize=(lay.width * scale / dpi, lay.height * scale / dpi), dpi=dpi)
    FigureCanvasAgg(figure)
    axes = figure.add_axes((0, 0, 1, 1))
    axes.set_xlim(0, lay.width)
    axes.set_ylim(lay.height, 0)
    axes.axis("off")
    font_points = FONT_SIZE * 0.75 * scale  # px -> pt at 100 dpi... scaled with the picture
    for parent, child in lay.edges:
        a, b = lay.boxes[parent], lay.boxes[child]
        axes.plot([a.x, b.x], [a.y + a.height / 2, b.y - b.height / 2], color="#555555",
                  linewidth=1.0 * scale, zorder=1)
    for box in lay.boxes:
        fill, stroke, dashed = STYLE[box.shape]
        style = dict(facecolor=fill, edgecolor=stroke, linewidth=1.2 * scale, zorder=2,
                     linestyle="--" if dashed else "-")
        if box.shape in ("condition", "negation"):
            patch = Ellipse((box.x, box.y), box.width, box.height, **style)
        else:
            pad = {"decorator": 8, "control": 2}.get(box.shape, 0.5)
            patch = FancyBboxPatch((box.x - box.width / 2 + pad, box.y - box.height / 2 + pad),
                                   box.width - 2 * pad, box.height - 2 * pad,
                                   boxstyle=f"round,pad={pad}", **style)
        axes.add_patch(patch)
        axes.text(box.x, box.y, box.label, ha="center", va="center", fontsize=font_points,
                  fontweight="bold" if box.shape == "control" else "normal", zorder=3)
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=dpi, facecolor="white",
                   metadata={"Software": None})
    return buffer.getvalue()


RENDERERS = {".svg": lambda tree: svg_text(tree), ".png": png_bytes}


def render(tree: Node, output: str, inputs: tuple[str, ...] = ()) -> None:
    """Write the picture to `output` (.svg or .png, by suffix), atomically."""
    suffix = Path(output).suffix.lower()
    renderer = RENDERERS.get(suffix)
    if renderer is None:
        raise InputError(f"output must end in .svg or .png, found {suffix or 'no suffix'!r}",
                         output)
    write_atomic(output, renderer(tree), inputs)
