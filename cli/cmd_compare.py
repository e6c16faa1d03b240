"""`btsynth compare DOMAIN [--json FILE] [--markdown FILE] [--plot FILE.png] [--runs N] ...`."""

from __future__ import annotations

import json
import sys

from btsynth.common import Start
from btsynth.errors import EXIT_NEGATIVE, EXIT_OK, InputError
from btsynth.limits import COMPARE_RUNS, COMPARE_SEED
from btsynth.task.regime import STARTS
from btsynth_cli.arguments import GLOSSARY, add_task_argument, text_stream, with_task
from btsynth_cli.commands import SUMMARY
from btsynth_cli.progress import progress_display

WIDTH = 100  # columns of the table unless --wide


def register(sub) -> None:
    p = sub.add_parser(
        "compare",
        help=SUMMARY["compare"],
        description="Synthesize five trees for one domain: backward chaining, the planner's "
                    "RLDC, the planner's RLDC made robust, backward chaining made robust from "
                    "every state, and the good-weather sequence. Verify each under four "
                    "regimes (nominal, declared failures, declared disturbances, both) and "
                    "simulate it Monte-Carlo under both. The output holds, per tree: its size "
                    "(nodes, depth, conditions, actions, synthesis seconds); whether it "
                    "converges, per regime; the worst-case ticks to the goal; the start states "
                    "from which it always reaches the goal (region of attraction); the "
                    "Monte-Carlo mean ticks and success rate. It ends with a recommendation "
                    "and its reason: the smallest tree that converges under the regime the "
                    "domain's verify: block declares, then the fewest worst-case ticks. "
                    "Progress goes to stderr.",
        epilog=GLOSSARY)
    p.add_argument("domain", nargs="+", metavar="DOMAIN",
                   help="a YAML spec, or a PDDL domain file followed by a problem file")
    add_task_argument(p)
    p.add_argument("--json", metavar="FILE",
                   help="also write the report as JSON; `-`: to standard output, and the "
                        "text report to standard error (default: none)")
    p.add_argument("--markdown", metavar="FILE",
                   help="also write the report as Markdown; `-`: to standard output, and "
                        "the text report to standard error (default: none)")
    p.add_argument("--plot", metavar="FILE.png",
                   help="also write a bar chart (PNG) (default: none)")
    p.add_argument("--runs", type=int, default=COMPARE_RUNS,
                   help=f"Monte-Carlo runs (default {COMPARE_RUNS})")
    p.add_argument("--seed", type=int, default=COMPARE_SEED,
                   help=f"Monte-Carlo seed (default {COMPARE_SEED})")
    p.add_argument("--from", dest="start", choices=STARTS, default=Start.ALL.value,
                   help="start states of the region of attraction (default all: every "
                        "reachable world state); verdicts, worst-case ticks and Monte-Carlo "
                        "runs start where the domain's verify: block says (default init)")
    p.add_argument("--wide", action="store_true",
                   help=f"one line per row however wide (default: at most "
                        f"{WIDTH} columns, the trees in several blocks if "
                        f"need be)")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr (default: off)")
    p.set_defaults(run=run)


def _check_outputs(args) -> None:
    if len(args.domain) > 2:
        raise InputError(f"expected a YAML spec or a PDDL domain and problem, found "
                         f"{len(args.domain)} paths")
    if args.plot and not args.plot.lower().endswith(".png"):
        raise InputError(f"--plot: expected a .png file name, found {args.plot}")
    if args.runs < 1:
        raise InputError(f"--runs: expected at least 1 run, found {args.runs}")
    from btsynth.io import check_output

    for path in (args.json, args.markdown, args.plot):
        if path:
            check_output(path, tuple(args.domain))
    text_stream(**{"--json": args.json, "--markdown": args.markdown})


def run(args) -> int:
    from btsynth.app import compare as comparison  # imported here: `--help` stays quick
    from btsynth.app import compare_output as output
    from btsynth.domain.load import load_domain
    from btsynth.io import write_atomic
    from btsynth.task.ground import ground

    _check_outputs(args)
    task = ground(with_task(load_domain(args.domain), args.task))

    with progress_display("compare", quiet=args.quiet) as progress:
        options = comparison.CompareOptions(args.runs, args.seed, args.start)
        report = comparison.compare(task, options, progress=progress)
    outputs = (
        (args.json, lambda: json.dumps(output.as_json(report), indent=2) + "\n"),
        (args.markdown, lambda: output.as_markdown(report)),
        (args.plot, lambda: output.plot_png(report)),
    )
    rendered = [(path, make()) for path, make in outputs if path]
    for path, data in rendered:
        write_atomic(path, data, inputs=tuple(args.domain))
    out = text_stream(**{"--json": args.json, "--markdown": args.markdown})
    out.write(output.as_text(report, width=None if args.wide else WIDTH))
    if not any(method.available for method in report.methods):
        print("no method produced a tree", file=sys.stderr)
        return EXIT_NEGATIVE
    return EXIT_OK
