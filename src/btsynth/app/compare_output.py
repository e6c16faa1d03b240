"""What a `compare` report becomes: JSON, the terminal table, Markdown, the PNG chart, and
the recommendation ("which tree should I ship?": the smallest tree that converges under the
regime the domain declares, then the fewest worst-case ticks). Pure functions of a
`compare.CompareReport`.
"""

from __future__ import annotations

import io
import textwrap
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import partial
from typing import TypeVar

from btsynth.app.compare import (
    LIMIT,
    REGIMES,
    SIMULATION_REGIME,
    START_TEXT,
    ComparedRegime,
    CompareReport,
    MethodReport,
    RegimeResult,
    Settings,
    settings_text,
)
from btsynth.common import Failures, Start
from btsynth.verify.verifier import CONVERGES, DOES_NOT_CONVERGE

_T = TypeVar("_T")


# --------------------------------------------------------------------------- JSON

def as_json(report: CompareReport) -> dict:
    """{"domain": ..., "methods": {"backchain": {...}, "planner": {...}, "sequence": {...}}}."""
    recommendation = recommend(report)
    return {
        "domain": report.domain,
        "source": report.source,
        "mission_start": report.settings.mission_start,
        "region_start": report.settings.region_start,
        "runs": report.settings.runs,
        "seed": report.settings.seed,
        "regimes": {r.name: {"failures": r.regime.failures,
                             "disturbances": r.regime.disturbances} for r in REGIMES},
        "simulation_regime": SIMULATION_REGIME.name,
        "methods": {m.key: _method_json(m) for m in report.methods},
        "recommendation": {"method": recommendation.method, "reason": recommendation.text},
    }


def _per_regime(method: MethodReport, field: str) -> dict | None:
    if not method.available:
        return None
    return {r.regime: getattr(r, field) for r in method.regimes}


def _method_json(method: MethodReport) -> dict:
    figures = method.figures
    return {
        "title": method.title,
        "available": method.available,
        "reason": method.reason or None,
        "synthesis_seconds": method.synthesis_seconds,
        "nodes": figures.nodes if figures else None,
        "depth": figures.depth if figures else None,
        "conditions": figures.conditions if figures else None,
        "actions": figures.actions if figures else None,
        "verdicts": _per_regime(method, "verdict"),
        "region_of_attraction": _per_regime(method, "region_of_attraction"),
        "states_considered": _per_regime(method, "states_considered"),
        "worst_case_ticks": _per_regime(method, "worst_case_ticks"),
        "region_verdicts": _per_regime(method, "region_verdict"),
        "mean_ticks": method.mean_ticks,
        "success_rate": method.success_rate,
        "details": dict(method.details),
    }


# --------------------------------------------------------------------------- tables

def _verdict_cell(result: RegimeResult | None) -> str:
    if result is None:
        return "-"
    marks = {CONVERGES: "converges", DOES_NOT_CONVERGE: "NO", LIMIT: "limit"}
    return marks.get(result.verdict, result.verdict)


def _roa_cell(result: RegimeResult | None) -> str:
    if result is None or result.region_of_attraction is None:
        return "-"
    return f"{result.region_of_attraction}/{result.states_considered}"


def _ticks_cell(result: RegimeResult | None) -> str:
    if result is None or result.verdict == LIMIT:
        return "-"
    if result.verdict != CONVERGES:
        return "n/a"
    return str(result.worst_case_ticks) if result.worst_case_ticks is not None else "n/a"


def table_rows(report: CompareReport, timings: bool = True) -> list[list[str]]:
    """The comparison as rows of cells: a header row, then one row per figure."""
    methods = report.methods
    rows = [["", *(m.title for m in methods)]]

    def row(label: str, cell: Callable[[MethodReport], str]) -> None:
        rows.append([label, *(cell(m) if m.available else "-" for m in methods)])

    if any(not m.available for m in methods):
        rows.append(["tree", *("yes" if m.available else m.reason for m in methods)])
    if timings:
        row("synthesis seconds", lambda m: f"{m.synthesis_seconds:.3f}")
    row("nodes", lambda m: str(_known(m.figures).nodes))
    row("depth", lambda m: str(_known(m.figures).depth))
    row("conditions", lambda m: str(_known(m.figures).conditions))
    row("actions", lambda m: str(_known(m.figures).actions))
    mission, region = report.settings.mission_start, report.settings.region_start
    for regime in REGIMES:
        row(f"verdict ({regime.name}, from {mission})",
            partial(_regime_cell, _verdict_cell, regime.name))
    for regime in REGIMES:
        row(f"region of attraction ({regime.name}, from {region})",
            partial(_regime_cell, _roa_cell, regime.name))
    for regime in REGIMES:
        row(f"worst-case ticks ({regime.name}, from {mission})",
            partial(_regime_cell, _ticks_cell, regime.name))
    sim = SIMULATION_REGIME.name
    row(f"mean ticks to goal ({sim}, Monte-Carlo from {mission})",
        lambda m: f"{m.mean_ticks:.1f}" if m.mean_ticks is not None else "no success")
    row(f"success rate ({sim}, Monte-Carlo from {mission})",
        lambda m: f"{100 * _known(m.success_rate):.1f}%")
    return rows


def _regime_cell(cell: Callable[[RegimeResult | None], str], regime: str,
                 method: MethodReport) -> str:
    return cell(method.regime(regime))


def _known(value: _T | None) -> _T:
    """A figure of an available method (the table asks only those for theirs)."""
    if value is None:
        raise ValueError("a figure of an available method is missing")
    return value


def _heading(report: CompareReport) -> str:
    settings = report.settings
    return (f"{report.domain}: verdicts, worst-case ticks and {settings.runs} Monte-Carlo runs "
            f"(seed {settings.seed}; under {SIMULATION_REGIME.name}) from "
            f"{START_TEXT[settings.mission_start]}; region of attraction out of "
            f"{START_TEXT[settings.region_start]}")


# --------------------------------------------------------------------------- recommendation

@dataclass(frozen=True)
class Recommendation:
    method: str | None  # the key of the tree to ship; None when no tree qualifies
    text: str  # "recommended: ... because ..." (or why nothing is recommended)


def declared_regime(settings: Settings) -> ComparedRegime:
    """The compared regime the domain's verify: block asks for (failures `any` is judged as
    `declared`: compare verifies the declared failures only)."""
    declared = settings.declared
    failures = Failures.NONE if declared.failures == Failures.NONE else Failures.DECLARED
    for compared in REGIMES:
        if (compared.regime.failures, compared.regime.disturbances) == \
                (failures, declared.disturbances):
            return compared
    return SIMULATION_REGIME


def _ticks_key(result: RegimeResult) -> float:
    return float("inf") if result.worst_case_ticks is None else result.worst_case_ticks


def recommend(report: CompareReport) -> Recommendation:
    """The smallest tree that converges under the regime the domain declares, from where the
    domain's runs start; among equally small ones, the fewest worst-case ticks; then report
    order."""
    settings = report.settings
    regime = declared_regime(settings)
    wanted = (f"the regime {report.domain} declares "
              f"({regime.starting(settings.mission_start).describe()})")
    candidates = []
    for order, method in enumerate(report.methods):
        result = method.regime(regime.name)
        if method.available and result is not None and result.verdict == CONVERGES:
            candidates.append((_known(method.figures).nodes, _ticks_key(result), order, method,
                               result))
    if not candidates:
        return Recommendation(None, f"recommended: none: no tree converges under {wanted}; "
                                    "see the verdicts above")
    candidates.sort(key=lambda c: c[:3])
    nodes, ticks, _, best, result = candidates[0]
    reason = f"the smallest tree ({nodes} nodes) that converges under {wanted}"
    ties = [c for c in candidates[1:] if c[0] == nodes]
    if ties:
        reason += (f"; of the {len(ties) + 1} trees of that size, it needs the fewest "
                   f"worst-case ticks")
    reason += f"; worst-case ticks: {_ticks_word(result)}"
    text = f"recommended: {best.title}, because it is {reason}."
    wider = _wider_region(report, regime, best, [c[3] for c in candidates])
    if wider is not None:
        other, own = wider
        text += (f" If runs may start in any reachable world state: {other.title} reaches "
                 f"the goal from {_roa_cell(other.regime(regime.name))} of them ({best.title}: "
                 f"{own}).")
    return Recommendation(best.key, text)


def _wider_region(report: CompareReport, regime: ComparedRegime, best: MethodReport,
                  converging: list[MethodReport]) -> tuple[MethodReport, str] | None:
    """The converging tree that reaches the goal from the most start states of the region
    start (every reachable world state), when that is more than the recommended tree's."""
    if report.settings.region_start == report.settings.mission_start:
        return None

    def region(method: MethodReport) -> int:
        result = method.regime(regime.name)
        return -1 if result is None or result.region_of_attraction is None \
            else result.region_of_attraction

    widest = max(converging, key=region)  # the first of the widest, in report order
    if region(widest) <= region(best):
        return None
    return widest, _roa_cell(best.regime(regime.name))


def _ticks_word(result: RegimeResult) -> str:
    return str(result.worst_case_ticks) if result.worst_case_ticks is not None else "n/a"


def totals_note(report: CompareReport) -> str:
    """Why the number of start states differs between regimes and between the two starts."""
    counts: dict[int, list[str]] = {}
    for regime in REGIMES:
        for method in report.methods:
            result = method.regime(regime.name)
            if result is not None and result.states_considered is not None:
                counts.setdefault(result.states_considered, []).append(regime.name)
                break
    if not counts:
        return ""
    settings = report.settings
    region = "; ".join(f"{n} ({', '.join(names)})" for n, names in sorted(counts.items()))
    mission = "1 start state" if settings.mission_start == Start.INIT else \
        "every reachable state"
    note = (f"Start states: from {settings.mission_start}: {mission}"
            f"; from {settings.region_start}: {region}.")
    if len(counts) > 1:
        note += (" The totals differ between regimes because declared failures and "
                 "disturbances can reach world states that the skills alone do not.")
    return note


# --------------------------------------------------------------------------- the terminal

TEXT_WIDTH = 100  # columns of the terminal table, unless `wide`


def _sections(report: CompareReport) -> list[tuple[str, list[list[str]]]]:
    """The terminal table as (section title, rows of [label, cell per method])."""
    methods = report.methods
    settings = report.settings
    starts = START_TEXT

    def rows(*specs: tuple[str, Callable[[MethodReport], str]]) -> list[list[str]]:
        return [[label, *(cell(m) if m.available else "-" for m in methods)]
                for label, cell in specs]

    def per_regime(cell: Callable[[RegimeResult | None], str]) -> list[list[str]]:
        return rows(*((r.name, partial(_regime_cell, cell, r.name)) for r in REGIMES))

    return [
        ("tree", rows(("synthesis seconds", lambda m: f"{_known(m.synthesis_seconds):.3f}"),
                      ("nodes", lambda m: str(_known(m.figures).nodes)),
                      ("depth", lambda m: str(_known(m.figures).depth)),
                      ("conditions", lambda m: str(_known(m.figures).conditions)),
                      ("actions", lambda m: str(_known(m.figures).actions)))),
        (f"converges from {starts[settings.mission_start]}? (verdict, per regime)",
         per_regime(_verdict_cell)),
        (f"worst-case ticks to the goal from {starts[settings.mission_start]}, after the "
         f"last failure or disturbance",
         per_regime(_ticks_cell)),
        (f"start states from which the tree always reaches the goal, of "
         f"{starts[settings.region_start]} (region of attraction)", per_regime(_roa_cell)),
        (f"{settings.runs} Monte-Carlo runs from {starts[settings.mission_start]}, under "
         f"{SIMULATION_REGIME.name} (seed {settings.seed})",
         rows(("mean ticks to goal",
               lambda m: f"{m.mean_ticks:.1f}" if m.mean_ticks is not None else "no success"),
              ("success rate", lambda m: f"{100 * _known(m.success_rate):.1f}%"))),
    ]


def _column_lines(titles: list[str], cells: list[list[str]], wrap: bool) -> list[list[str]]:
    """Each column's title as lines: wrapped to the column's cells (at least 9 wide)."""
    if not wrap:
        return [[t] for t in titles]
    widths = [max([9, *(len(c) for c in column)]) for column in cells]
    return [textwrap.wrap(t, w, break_long_words=False) or [""]
            for t, w in zip(titles, widths, strict=True)]


def _table(sections: list[tuple[str, list[list[str]]]], titles: list[str],
           width: int | None) -> list[str]:
    """Aligned columns; at most `width` characters a line (the label column repeated over
    several blocks of columns if need be), or one block when `width` is None."""
    labels = ["  " + row[0] for _, section in sections for row in section]
    columns = [[row[i + 1] for _, section in sections for row in section]
               for i in range(len(titles))]
    heads = _column_lines(titles, columns, wrap=width is not None)
    widths = [max([*(len(c) for c in column), *(len(h) for h in head)])
              for column, head in zip(columns, heads, strict=True)]
    label_width = max(len(label) for label in labels)
    blocks: list[list[int]] = [[]]
    for index, column_width in enumerate(widths):
        used = label_width + sum(widths[i] + 2 for i in blocks[-1])
        if width is not None and blocks[-1] and used + 2 + column_width > width:
            blocks.append([])
        blocks[-1].append(index)
    lines: list[str] = []
    for block in blocks:
        if lines:
            lines.append("")
        height = max(len(heads[i]) for i in block)
        for level in range(height):
            lines.append((" " * label_width + "".join(
                "  " + (heads[i][level] if level < len(heads[i]) else "").ljust(widths[i])
                for i in block)).rstrip())
        lines.append("-" * label_width + "".join("  " + "-" * widths[i] for i in block))
        row_index = 0
        for title, section in sections:
            lines += textwrap.wrap(title, width) if width is not None else [title]
            for _ in section:
                lines.append((labels[row_index].ljust(label_width) + "".join(
                    "  " + columns[i][row_index].rjust(widths[i]) for i in block)).rstrip())
                row_index += 1
    return lines


def as_text(report: CompareReport, width: int | None = TEXT_WIDTH) -> str:
    """The terminal report: the table (at most `width` columns; None: one line per row,
    however wide), notes, and the recommendation with its reason."""
    titles = [m.title for m in report.methods]

    def wrapped(text: str) -> list[str]:
        return textwrap.wrap(text, width) if width is not None else [text]

    lines = wrapped(f"{report.domain}: which tree should I ship? {len(titles)} trees, each "
                    f"verified under {len(REGIMES)} regimes: " + "; ".join(
                        f"{r.name} = {settings_text(r.regime)}" for r in REGIMES) + ".")
    lines.append("")
    lines += _table(_sections(report), titles, width)
    lines.append("")
    notes = [totals_note(report)]
    notes += [f"no tree from {m.title}: {m.reason}" for m in report.methods if not m.available]
    for note in notes:
        if note:
            lines += wrapped(note)
    lines += [""] + wrapped(recommend(report).text)
    return "\n".join(lines) + "\n"


def as_markdown(report: CompareReport) -> str:
    """The comparison as a Markdown document (it holds synthesis timings)."""
    rows = table_rows(report)

    def line(cells: Sequence[str]) -> str:
        return "| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |"

    out = [f"# Comparison: {report.domain}", "", _heading(report) + ".", "",
           line(rows[0]), "|" + "---|" + "---:|" * (len(rows[0]) - 1)]
    out += [line(r) for r in rows[1:]]
    out += ["", "Regimes: " + "; ".join(
        f"**{r.name}** = {settings_text(r.regime)}" for r in REGIMES)
        + ".", "",
        "Region of attraction: world states from which the tree converges, out of the "
        "states considered. Worst-case ticks: ticks to goal after the last failure or "
        "disturbance (the longest run to the goal with every skill succeeding, from any "
        "configuration the tree can reach).", ""]
    note = totals_note(report)
    if note:
        out += [note, ""]
    out += [f"**{recommend(report).text}**", ""]
    return "\n".join(out)


# --------------------------------------------------------------------------- the picture

def plot_png(report: CompareReport) -> bytes:
    """A grouped bar chart: region of attraction per regime, success rate, and tree size."""
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib import pyplot

    methods = report.methods
    width = 0.8 / len(methods)
    figure, (roa_axes, size_axes) = pyplot.subplots(1, 2, figsize=(12, 4.5),
                                                    gridspec_kw={"width_ratios": [3, 2]})
    try:
        groups = [r.name for r in REGIMES] + ["Monte-Carlo\nsuccess"]
        for index, method in enumerate(methods):
            offsets = [g + (index - (len(methods) - 1) / 2) * width for g in range(len(groups))]
            values = _roa_percentages(method) + [_percent(method.success_rate)]
            bars = roa_axes.bar(offsets, [v or 0 for v in values], width, label=method.title)
            for bar, value in zip(bars, values, strict=True):
                label = "no tree" if not method.available else (
                    "-" if value is None else f"{value:.0f}")
                roa_axes.annotate(label,
                                  (bar.get_x() + bar.get_width() / 2, bar.get_height()),
                                  ha="center", va="bottom", fontsize=7)
        roa_axes.set_xticks(range(len(groups)), groups)
        roa_axes.set_ylim(0, 110)
        roa_axes.set_ylabel("% of world states considered / of runs")
        roa_axes.set_title("Region of attraction per regime "
                           f"(from {report.settings.region_start}), and Monte-Carlo success")

        measures = ("nodes", "conditions", "actions", "depth")
        for index, method in enumerate(methods):
            offsets = [g + (index - (len(methods) - 1) / 2) * width for g in range(len(measures))]
            values = [getattr(method.figures, m) if method.figures else 0 for m in measures]
            size_axes.bar(offsets, values, width, label=method.title)
        size_axes.set_xticks(range(len(measures)), measures)
        size_axes.set_title("Tree size")
        figure.suptitle(f"{report.domain}: which tree should I ship?")
        handles, labels = roa_axes.get_legend_handles_labels()
        figure.legend(handles, labels, loc="lower center", ncol=len(methods), frameon=False)
        figure.tight_layout(rect=(0, 0.07, 1, 1))
        buffer = io.BytesIO()
        figure.savefig(buffer, format="png", dpi=100, metadata={"Software": None})
        return buffer.getvalue()
    finally:
        pyplot.close(figure)


def _percent(fraction: float | None) -> float | None:
    return None if fraction is None else 100.0 * fraction


def _roa_percentages(method: MethodReport) -> list[float | None]:
    values: list[float | None] = []
    for regime in REGIMES:
        result = method.regime(regime.name)
        if result is None or not result.states_considered:
            values.append(None)
        else:
            values.append(100.0 * (result.region_of_attraction or 0) / result.states_considered)
    return values
