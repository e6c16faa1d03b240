"""`btsynth verify DOMAIN TREE.xml`: prove convergence or print a counterexample."""

from __future__ import annotations

import json
import time

from btsynth.common import Verdict
from btsynth.errors import EXIT_NEGATIVE, EXIT_OK, InputError
from btsynth.limits import MAX_CONFIGURATIONS
from btsynth_cli.arguments import (
    GLOSSARY,
    add_regime_options,
    add_task_argument,
    positive_float,
    text_stream,
    with_task,
)
from btsynth_cli.commands import SUMMARY
from btsynth_cli.progress import progress_display


def register(sub) -> None:
    p = sub.add_parser("verify", help=SUMMARY["verify"],
                       description="Explore every run of the tree in the symbolic world (all "
                                   "outcomes, all disturbances) and decide whether it "
                                   "converges to the goal: every fair run ends in SUCCESS "
                                   "with the goal holding. A loop that only a failure or a "
                                   "disturbance could end is a livelock. Worst-case ticks "
                                   "to goal: the ticks to goal after the last failure or "
                                   "disturbance (every skill succeeding).",
                       epilog=GLOSSARY)
    p.add_argument("paths", nargs="+", metavar="DOMAIN... TREE.xml",
                   help="a YAML spec (or a PDDL domain file and a problem file), then the tree")
    add_task_argument(p)
    add_regime_options(p, "start from the initial state (init), or from every world state "
                          "reachable in the domain (all)")
    p.add_argument("--json", metavar="FILE", default=None,
                   help="also write the result as JSON (worst_case_ticks: ticks to goal after "
                        "the last failure or disturbance; a livelock's loop_starts_at: the "
                        "step where the repeating ticks begin); `-`: to standard output, "
                        "and the text report to standard error (default: none)")
    p.add_argument("--replay", choices=("btcpp",), default=None,
                   help="re-enact every counterexample in BehaviorTree.CPP and check, tick "
                        "by tick, that root statuses and world states match; a difference "
                        "exits 3 (default: no replay)")
    p.add_argument("--graph", metavar="FILE.graphml", default=None,
                   help="also write the closed loop the verdict was computed on as GraphML "
                        "(default: none)")
    p.add_argument("--graph-max-nodes", type=int, metavar="N", default=None,
                   help="refuse --graph above N nodes: configurations and terminals "
                        "(default 20,000)")
    p.add_argument("--max-configurations", type=int, metavar="N", default=None,
                   help="stop (exit 1, no verdict) after exploring N configurations "
                        f"(default {MAX_CONFIGURATIONS:,})")
    p.add_argument("--timeout", type=positive_float, metavar="S", default=None,
                   help="stop (exit 1, no verdict) after S seconds (default: no time limit)")
    p.add_argument("--btlog", metavar="FILE", default=None,
                   help="re-enact the counterexample in BehaviorTree.CPP and save it as a "
                        "Groot2 replay file (default: none)")
    p.add_argument("--engine", choices=("explicit", "symbolic", "auto"), default="explicit",
                   help="explicit: one configuration at a time (default); symbolic: sets of "
                        "configurations as binary decision diagrams, for state spaces beyond "
                        "enumeration (--max-configurations does not bound it); auto: "
                        "explicit, then symbolic if the explicit search reaches its "
                        "configuration limit. The output says which one ran")
    p.set_defaults(run=run)


def split_paths(paths: list[str]) -> tuple[list[str], str]:
    """DOMAIN paths and the tree path from the positional arguments."""
    if len(paths) < 2:
        raise InputError(f"expected DOMAIN (one YAML, or a PDDL domain and problem) and then "
                         f"TREE.xml; found {len(paths)} path(s)")
    return paths[:-1], paths[-1]


VERDICTS = {
    Verdict.CONVERGES: "converges: every run from every recoverable start state ends in SUCCESS "
                 "with the goal holding",
    Verdict.DOES_NOT_CONVERGE: "does not converge: some run ends without the goal (see the "
                         "violations below)",
}


def format_verification(result, engine: str | None = None) -> str:
    from btsynth.verify.text import run_text

    regime = result.regime
    lines = [f"verdict: {VERDICTS.get(result.verdict, result.verdict)}"]
    if engine is not None:
        lines.append(f"engine: {engine}")
    lines += [
             f"regime: start from {regime.start}, skill failures {regime.failures}, "
             f"disturbances {regime.disturbances}",
             f"start states from which the tree always reaches the goal: "
             f"{result.region_of_attraction} of {result.states_considered} (region of "
             f"attraction)",
             f"world states the runs can reach (R): {result.world_states}",
             f"configurations explored (a world state with the tree's memory): "
             f"{result.configurations} ({result.configurations_per_second:,.0f}/s)",
             f"unrecoverable world states met (the skills cannot reach the goal from them): "
             f"{result.unrecoverable_states}"]
    ticks = result.worst_case_ticks
    lines.append("worst-case ticks to goal after the last failure or disturbance: " + (
        str(ticks) if ticks is not None else "n/a (the tree does not converge)"))
    lines.append(f"time: {result.seconds:.3f} s")
    for violation in result.violations:
        lines.append(f"violation: {violation.kind} ({violation.count} found)")
        lines.append(f"  {violation.explanation}")
        lines.append(f"  shortest counterexample, {len(violation.counterexample)} step(s):")
        lines += run_text(violation.counterexample, violation.loop_starts_at)
    return "\n".join(lines)


def run(args) -> int:
    from btsynth.bt.xml import read_xml
    from btsynth.domain.load import load_domain
    from btsynth.io import check_output, write_atomic
    from btsynth.task.ground import ground
    from btsynth.task.regime import regime_for
    from btsynth.verify.graph_export import DEFAULT_MAX_GRAPH_NODES, closed_loop_graphml
    from btsynth.verify.symbolic.engines import EngineResult, verify_with
    from btsynth.verify.verifier import verify_closed_loop

    started = time.monotonic()  # --timeout is the budget of the whole command
    domain, tree_path = split_paths(args.paths)
    inputs = tuple(args.paths)
    limit = args.max_configurations if args.max_configurations is not None \
        else MAX_CONFIGURATIONS
    if limit < 1:
        raise InputError(f"--max-configurations must be at least 1; found {limit}")
    graph_limit = args.graph_max_nodes if args.graph_max_nodes is not None \
        else DEFAULT_MAX_GRAPH_NODES
    if graph_limit < 1:
        raise InputError(f"--graph-max-nodes must be at least 1; found {graph_limit}")
    if args.graph_max_nodes is not None and not args.graph:
        raise InputError("--graph-max-nodes applies to --graph FILE.graphml")
    if args.graph and args.engine == "symbolic":
        raise InputError("--graph writes the explicit engine's closed loop; it cannot be "
                         "combined with --engine symbolic")
    for output in (args.btlog, args.json, args.graph):
        if output:
            check_output(output, inputs)
    out = text_stream(**{"--json": args.json, "--graph": args.graph, "--btlog": args.btlog})
    spec = with_task(load_domain(domain), args.task)
    task = ground(spec, None if args.timeout is None else started + args.timeout)
    tree = read_xml(tree_path)
    regime = regime_for(spec, args.start, args.failures, args.disturbances)
    left = None if args.timeout is None else args.timeout - (time.monotonic() - started)
    with progress_display("verify") as progress:  # a large search reports on stderr
        if args.graph:  # the graph written is the explicit engine's closed loop
            explicit, loop = verify_closed_loop(task, tree, regime, max_configurations=limit,
                                                source=tree_path, timeout=left,
                                                progress=progress)
            ran = EngineResult(explicit, "explicit")
        else:
            loop = None
            ran = verify_with(args.engine, task, tree, regime, max_configurations=limit,
                              source=tree_path, timeout=left, progress=progress)
    result = ran.verification
    graphml = closed_loop_graphml(task, loop, graph_limit) if loop is not None else None
    if args.json:
        write_atomic(args.json, json.dumps(ran.to_json(), indent=2) + "\n", inputs=inputs)
    if graphml is not None:
        write_atomic(args.graph, graphml, inputs=inputs)
    print(format_verification(result, ran.engine), file=out)
    if args.replay:
        from btsynth.verify.replay import describe_replay, replay_counterexamples

        print(describe_replay(replay_counterexamples(task, tree, result, args.replay),
                              args.replay), file=out, flush=True)
    if args.btlog:
        print(_record_counterexample(result, tree, task, regime, args.btlog, inputs),
              file=out)
    return EXIT_OK if result.converges else EXIT_NEGATIVE


def _record_counterexample(result, tree, task, regime, path: str, inputs) -> str:
    from btsynth.sim.btlog import record_replay, world_of

    steps = result.counterexample
    if not steps:
        return f"Groot2 replay: no counterexample to record; {path} not written"
    record_replay(tree, task, regime, world_of(task, steps[0].world), steps, path, inputs)
    return f"Groot2 replay: the counterexample re-enacted in BehaviorTree.CPP, in {path}"
