"""`btsynth generate DOMAIN --method backchain|planner ... -o TREE.xml`."""

from __future__ import annotations

import sys
import time

from btsynth.errors import EXIT_OK, InputError
from btsynth.limits import MAX_CONFIGURATIONS, MAX_ROUNDS, MAX_SEARCH_NODES, MAX_TREE_NODES
from btsynth.task.regime import DISTURBANCES, FAILURES, STARTS
from btsynth_cli.arguments import (
    GLOSSARY,
    add_task_argument,
    positive_float,
    positive_int,
    text_stream,
    with_task,
)
from btsynth_cli.commands import SUMMARY


def register(sub) -> None:
    p = sub.add_parser("generate", help=SUMMARY["generate"],
                       description="Synthesize a BehaviorTree.CPP v4 tree by backward chaining "
                                   "or from a PDDL planner's plan.",
                       epilog=GLOSSARY)
    p.add_argument("domain", nargs="+", metavar="DOMAIN",
                   help="a YAML spec, or a PDDL domain file followed by a problem file")
    add_task_argument(p)
    p.add_argument("--method", choices=("backchain", "planner"), default="backchain",
                   help="backchain: grow a PPA tree backwards from the goal; planner: turn a "
                        "PDDL planner's plan into a tree (default backchain)")
    p.add_argument("--planner", metavar="NAME", default=None,
                   help="planner method: the unified-planning OneshotPlanner engine, e.g. "
                        "pyperplan (default fast-downward)")
    p.add_argument("--shape", choices=("rldc", "sequence", "parallel"), default=None,
                   help="how the plan becomes a tree (planner method; default rldc)")
    p.add_argument("--timeout", type=positive_float, metavar="S", default=None,
                   help="seconds allowed for synthesis, planner calls included (default: no "
                        "time limit)")
    p.add_argument("--max-nodes", type=positive_int, metavar="N", default=MAX_TREE_NODES,
                   help=f"stop (exit 1) rather than build a tree of more than N nodes "
                        f"(default {MAX_TREE_NODES:,})")
    p.add_argument("--max-search-nodes", type=positive_int, metavar="N",
                   default=MAX_SEARCH_NODES,
                   help=f"backchain: stop (exit 1) after expanding N search nodes "
                        f"(default {MAX_SEARCH_NODES:,})")
    p.add_argument("--complete", action="store_true",
                   help="backchain: complete search; planner: also plan from every reachable "
                        "state the plan does not cover (default: off)")
    robust = p.add_argument_group(
        "robust synthesis", "verify the tree, cover every recoverable state it does not "
        "converge from, and repeat until the verifier proves it convergent")
    robust.add_argument("--robust", action="store_true",
                        help="counterexample-guided: verify, extend, verify again (default: "
                             "off)")
    robust.add_argument("--from", dest="start", choices=STARTS, default=None,
                        help="robust: converge from the initial state (init), or from every "
                             "recoverable world state (all) (default: the domain's verify: "
                             "block, else init)")
    robust.add_argument("--failures", choices=FAILURES, default=None,
                        help="robust: skill outcomes to withstand: none, declared (the spec's "
                             "failures), any (default: the domain's verify: block, else "
                             "declared)")
    robust.add_argument("--disturbances", choices=DISTURBANCES, default=None,
                        help="robust: disturbances to withstand (default: the domain's "
                             "verify: block, else declared)")
    robust.add_argument("--max-configurations", type=positive_int, metavar="N", default=None,
                        help=f"robust: configurations each verification may explore "
                             f"(default {MAX_CONFIGURATIONS:,})")
    robust.add_argument("--max-rounds", type=int, metavar="N", default=None,
                        help=f"robust: extension rounds allowed (default {MAX_ROUNDS})")
    p.add_argument("-o", "--output", required=True, metavar="TREE.xml",
                   help="the BehaviorTree.CPP v4 XML file to write; - writes it to standard "
                        "output (required)")
    p.set_defaults(run=run)


ROBUST_ONLY = (("--from", "start"), ("--failures", "failures"),
               ("--disturbances", "disturbances"), ("--max-rounds", "max_rounds"),
               ("--max-configurations", "max_configurations"))


def _check_robust_flags(args) -> None:
    if args.robust:
        return
    for flag, dest in ROBUST_ONLY:
        if getattr(args, dest, None) is not None:
            raise InputError(f"{flag} applies to generate --robust (found {flag} without "
                             "--robust)")


def _progress(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


def _seconds_left(timeout: float | None, started: float) -> float | None:
    """What reading and grounding the domain left of the command's budget (at least a
    millisecond: a spent budget is the synthesis' limit to report)."""
    return None if timeout is None else max(timeout - (time.monotonic() - started), 0.001)


def run(args) -> int:
    from btsynth.bt.xml_write import write_xml
    from btsynth.domain.load import load_domain
    from btsynth.io import check_output, write_atomic
    from btsynth.synth.generate import Request, generate, notes, summary
    from btsynth.task.ground import ground

    started = time.monotonic()  # --timeout is the budget of the whole command
    _check_robust_flags(args)
    check_output(args.output, tuple(args.domain))
    spec = with_task(load_domain(args.domain), args.task)
    task = ground(spec, None if args.timeout is None else started + args.timeout)
    request = Request(method=args.method, engine=args.planner, shape=args.shape,
                      timeout=_seconds_left(args.timeout, started), complete=args.complete,
                      robust=args.robust, start=args.start, failures=args.failures,
                      disturbances=args.disturbances, max_rounds=args.max_rounds,
                      max_nodes=args.max_nodes, max_search_nodes=args.max_search_nodes,
                      max_configurations=args.max_configurations or MAX_CONFIGURATIONS)
    result = generate(task, request, progress=_progress)
    for line in result.report:
        print(line, file=sys.stderr)
    write_atomic(args.output, write_xml(result.tree), inputs=tuple(args.domain))
    print(summary(result), file=text_stream(**{"-o": args.output}))
    for note in notes(task):
        print(f"btsynth: note: {note}", file=sys.stderr)
    return EXIT_OK
