"""`btsynth compare DOMAIN [--json FILE] [--markdown FILE] [--plot FILE.png] [--runs N]
[--seed S]`."""

from __future__ import annotations

import json
import sys

from btsynth.app import compare as comparison
from btsynth.domain.load import load_domain
from btsynth.errors import EXIT_NEGATIVE, EXIT_OK, InputError
from btsynth.io import check_output, write_atomic
from btsynth.task.ground import ground


def register(sub) -> None:
    p = sub.add_parser(
        "compare",
        help="backward chaining, planner RLDC and the good-weather sequence side by side",
        description="Synthesize the backward-chained tree, the planner's RLDC and the "
                    "good-weather sequence for one domain; verify each under four regimes "
                    "(nominal, declared failures, declared disturbances, both) and simulate "
                    "it Monte-Carlo under both. Prints a table; progress goes to stderr.")
    p.add_argument("domain", nargs="+", metavar="DOMAIN",
                   help="a YAML spec, or a PDDL domain file followed by a problem file")
    p.add_argument("--json", metavar="FILE", help="write the report as JSON")
    p.add_argument("--markdown", metavar="FILE", help="write the report as Markdown")
    p.add_argument("--plot", metavar="FILE.png", help="write a bar chart (PNG)")
    p.add_argument("--runs", type=int, default=200, help="Monte-Carlo runs (default 200)")
    p.add_argument("--seed", type=int, default=1, help="Monte-Carlo seed (default 1)")
    p.add_argument("--from", dest="start", choices=("init", "all"), default="all",
                   help="start states of the region of attraction (default all: every "
                        "reachable world state); verdicts, worst-case ticks and Monte-Carlo "
                        "runs start where the domain's verify: block says (default init)")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p.set_defaults(run=run)


def _check_outputs(args) -> None:
    if len(args.domain) > 2:
        raise InputError(f"expected a YAML spec or a PDDL domain and problem, found "
                         f"{len(args.domain)} paths")
    if args.plot and not args.plot.lower().endswith(".png"):
        raise InputError(f"--plot: expected a .png file name, found {args.plot}")
    if args.runs < 1:
        raise InputError(f"--runs: expected at least 1 run, found {args.runs}")
    for path in (args.json, args.markdown, args.plot):
        if path:
            check_output(path, tuple(args.domain))


def run(args) -> int:
    _check_outputs(args)
    task = ground(load_domain(args.domain))

    def progress(message: str) -> None:
        if not args.quiet:
            print(f"compare: {message}", file=sys.stderr, flush=True)

    report = comparison.compare(task, runs=args.runs, seed=args.seed, start=args.start,
                                progress=progress)
    outputs = (
        (args.json, lambda: json.dumps(comparison.as_json(report), indent=2) + "\n"),
        (args.markdown, lambda: comparison.as_markdown(report)),
        (args.plot, lambda: comparison.plot_png(report)),
    )
    rendered = [(path, make()) for path, make in outputs if path]
    for path, data in rendered:
        write_atomic(path, data, inputs=tuple(args.domain))
    sys.stdout.write(comparison.as_text(report))
    if not any(method.available for method in report.methods):
        print("no method produced a tree", file=sys.stderr)
        return EXIT_NEGATIVE
    return EXIT_OK
