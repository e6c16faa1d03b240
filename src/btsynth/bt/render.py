"""Pictures of behavior trees: SVG written directly (deterministic bytes), PNG via matplotlib.

Controls are small boxes with their symbol (→ sequence, ? fallback, ⇉ parallel, R→ / R?
reactive, M→ with memory), decorators rounded yellow boxes with their name (or what they do:
"retry until it succeeds"), conditions ellipses, negated conditions dashed red ellipses
reading "not ...", actions filled boxes; in a wrapped picture, a parent continued in another
strip is drawn again dashed grey. A legend above the tree lists the symbols and shapes it
uses. Both formats draw the same
`layout` (top-down or left-right, see `btsynth.bt.layout`).

A PNG is drawn at `PNG_SCALE` pixels per layout unit, so labels are `FONT_SIZE * PNG_SCALE`
pixels high, unless that picture would exceed `MAX_PNG_MEGAPIXELS` (or Agg's per-side
limit): then it is scaled down to fit, and `render` says so in the notes it returns.
"""

from __future__ import annotations

import io
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from btsynth.bt.layout import AUTO, FONT_SIZE, Box, Layout, layout
from btsynth.bt.nodes import Node
from btsynth.errors import InputError
from btsynth.io import check_output, write_atomic

FONT = "DejaVu Sans, Arial, Helvetica, sans-serif"
STYLE = {  # shape -> (fill, stroke, dashed)
    "control": ("#f2f2f2", "#333333", False),
    "decorator": ("#fff6d5", "#8a6d00", False),
    "condition": ("#e3f4e1", "#2e7d32", False),
    "negation": ("#fde7e7", "#c62828", True),
    "action": ("#dbe9fb", "#1f4e9a", False),
    "builtin": ("#eeeeee", "#666666", False),
    "continued": ("#ffffff", "#999999", True),  # a parent drawn again in another strip
}
EDGE_COLOUR = "#555555"
LEGEND_COLOUR = "#444444"
PNG_SCALE = 1.0  # px per layout unit: labels FONT_SIZE px high
PNG_DPI = 100.0
MIN_LABEL_PX = 9.0  # below this a reduced PNG is called hard to read
MAX_PNG_MEGAPIXELS = 40.0
MAX_PNG_SIDE = 60000  # px; Agg's hard limit is 65536 per side


def _esc(text: str) -> str:
    return (text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
            .replace('"', "&quot;"))


def _f(value: float) -> str:
    return f"{value:.1f}"


# --- SVG ----------------------------------------------------------------------------------


def _svg_shape(box: Box) -> str:
    fill, stroke, dashed = STYLE[box.shape]
    paint = f'fill="{fill}" stroke="{stroke}" stroke-width="1.5"'
    if dashed:
        paint += ' stroke-dasharray="5,3"'
    if box.shape in ("condition", "negation"):
        return (f'<ellipse cx="{_f(box.x)}" cy="{_f(box.y)}" rx="{_f(box.width / 2)}" '
                f'ry="{_f(box.height / 2)}" {paint}/>')
    radius = {"decorator": 10, "control": 3}.get(box.shape, 0)
    return (f'<rect x="{_f(box.left)}" y="{_f(box.top)}" width="{_f(box.width)}" '
            f'height="{_f(box.height)}" rx="{radius}" {paint}/>')


def _svg_label(box: Box) -> str:
    weight = ' font-weight="bold"' if box.shape == "control" else ""
    return (f'<text x="{_f(box.x)}" y="{_f(box.y)}" text-anchor="middle" '
            f'dominant-baseline="central"{weight}>{_esc(box.label)}</text>')


def _svg_legend(lay: Layout) -> list[str]:
    if not lay.legend:
        return []
    out = ['<g class="legend">']
    for entry in lay.legend:
        sample = _svg_shape(entry.sample) + (_svg_label(entry.sample) if entry.sample.label
                                             else "")
        out.append(f'<g>{sample}<text x="{_f(entry.text_x)}" y="{_f(entry.sample.y)}" '
                   f'dominant-baseline="central" fill="{LEGEND_COLOUR}">'
                   f'{_esc(entry.text)}</text></g>')
    out.append("</g>")
    return out


def _svg_route(points: tuple[tuple[float, float], ...]) -> str:
    return '<polyline points="' + " ".join(f"{_f(x)},{_f(y)}" for x, y in points) + '"/>'


def svg_of_layout(lay: Layout) -> str:
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{_f(lay.width)}" '
           f'height="{_f(lay.height)}" viewBox="0 0 {_f(lay.width)} {_f(lay.height)}" '
           f'font-family="{FONT}" font-size="{FONT_SIZE}">',
           '<rect width="100%" height="100%" fill="white"/>']
    out += _svg_legend(lay)
    out.append(f'<g class="edges" fill="none" stroke="{EDGE_COLOUR}" stroke-width="1.2">')
    out += [_svg_route(route) for route in lay.routes]
    out.append("</g>")
    for box in lay.boxes + lay.continued:
        out.append(f'<g class="node"><title>{_esc(box.title)}</title>{_svg_shape(box)}'
                   f"{_svg_label(box)}</g>")
    out.append("</svg>")
    return "\n".join(out) + "\n"


def svg_text(tree: Node, orientation: str = AUTO) -> str:
    """The picture as SVG text; the same tree always gives the same bytes."""
    return svg_of_layout(layout(tree, orientation))


# --- PNG ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class PngSize:
    """How big a layout is drawn: pixels per layout unit, the resulting size, and whether it
    had to be scaled below `PNG_SCALE` to respect the pixel limits."""

    scale: float
    width: int
    height: int
    reduced: bool

    @property
    def label_px(self) -> float:
        return FONT_SIZE * self.scale


def png_size(lay: Layout) -> PngSize:
    scale = PNG_SCALE
    limit = MAX_PNG_MEGAPIXELS * 1e6
    if lay.width * lay.height * scale * scale > limit:
        scale = math.sqrt(limit / (lay.width * lay.height))
    scale = min(scale, MAX_PNG_SIDE / max(lay.width, lay.height))
    return PngSize(scale, round(lay.width * scale), round(lay.height * scale),
                   scale < PNG_SCALE)


def png_notes(lay: Layout, size: PngSize) -> tuple[str, ...]:
    """What a user should know about the PNG: that it was scaled down, and by how much."""
    if not size.reduced:
        return ()
    full_w, full_h = round(lay.width * PNG_SCALE), round(lay.height * PNG_SCALE)
    hard = " (hard to read; the SVG keeps full detail)" if size.label_px < MIN_LABEL_PX \
        else ""
    return (f"picture of {full_w}x{full_h} px exceeds the PNG limit of "
            f"{MAX_PNG_MEGAPIXELS:g} megapixels; drawn at {size.width}x{size.height} px "
            f"(dpi {PNG_DPI * size.scale / PNG_SCALE:.0f} instead of {PNG_DPI:.0f}), labels "
            f"{size.label_px:.1f} px high{hard}",)


def _patch(box: Box, linewidth: float):
    from matplotlib.patches import Ellipse, FancyBboxPatch

    fill, stroke, dashed = STYLE[box.shape]
    style: dict[str, Any] = dict(facecolor=fill, edgecolor=stroke, linewidth=linewidth,
                                 zorder=2, linestyle="--" if dashed else "-")
    if box.shape in ("condition", "negation"):
        return Ellipse((box.x, box.y), box.width, box.height, **style)
    pad = {"decorator": 8, "control": 2}.get(box.shape, 0.5)
    pad = min(pad, box.height / 2 - 0.5)
    return FancyBboxPatch((box.left + pad, box.top + pad), box.width - 2 * pad,
                          box.height - 2 * pad, boxstyle=f"round,pad={pad}", **style)


def png_of_layout(lay: Layout, size: PngSize) -> bytes:
    """The layout drawn with matplotlib (Agg) at `size`, as PNG bytes."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.collections import LineCollection
    from matplotlib.figure import Figure

    figure = Figure(figsize=(size.width / PNG_DPI, size.height / PNG_DPI), dpi=PNG_DPI)
    FigureCanvasAgg(figure)
    axes = figure.add_axes((0, 0, 1, 1))
    axes.set_xlim(0, lay.width)
    axes.set_ylim(lay.height, 0)
    axes.axis("off")
    points = 72.0 / PNG_DPI * size.scale  # points per layout unit
    axes.add_collection(LineCollection([list(route) for route in lay.routes],
                                       colors=EDGE_COLOUR, linewidths=1.2 * points, zorder=1))
    for box in lay.boxes + lay.continued + tuple(entry.sample for entry in lay.legend):
        axes.add_patch(_patch(box, 1.5 * points))
        if box.label:
            axes.text(box.x, box.y, box.label, ha="center", va="center",
                      fontsize=FONT_SIZE * points, zorder=3, parse_math=False, usetex=False,
                      fontweight="bold" if box.shape == "control" else "normal")
    for entry in lay.legend:
        axes.text(entry.text_x, entry.sample.y, entry.text, ha="left", va="center",
                  fontsize=FONT_SIZE * points, color=LEGEND_COLOUR, zorder=3,
                  parse_math=False, usetex=False)  # names drawn as written, `$` included
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=PNG_DPI, facecolor="white",
                   metadata={"Software": None})
    return buffer.getvalue()


def png_bytes(tree: Node, orientation: str = AUTO) -> bytes:
    """The same picture as the SVG, as PNG bytes (see `png_size` for its size)."""
    lay = layout(tree, orientation)
    return png_of_layout(lay, png_size(lay))


# --- files --------------------------------------------------------------------------------


def _svg_file(lay: Layout) -> tuple[str, tuple[str, ...]]:
    return svg_of_layout(lay), ()


def _png_file(lay: Layout) -> tuple[bytes, tuple[str, ...]]:
    size = png_size(lay)
    return png_of_layout(lay, size), png_notes(lay, size)


Renderer = Callable[[Layout], tuple[str | bytes, tuple[str, ...]]]
RENDERERS: dict[str, Renderer] = {".svg": _svg_file, ".png": _png_file}


def render(tree: Node, output: str, inputs: tuple[str, ...] = (),
           orientation: str = AUTO) -> tuple[str, ...]:
    """Write the picture to `output` (.svg or .png, by suffix), atomically; return notes
    for the user (a PNG scaled down to respect the pixel limit says so)."""
    suffix = Path(output).suffix.lower()
    renderer = RENDERERS.get(suffix)
    if renderer is None:
        raise InputError(f"output must end in .svg or .png, found {suffix or 'no suffix'!r}",
                         output)
    check_output(output, inputs)  # before the work, not only at the write
    data, notes = renderer(layout(tree, orientation))
    write_atomic(output, data, inputs)
    return notes
