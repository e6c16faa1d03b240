"""`btsynth simulate DOMAIN TREE.xml`: seeded Monte-Carlo runs, tick by tick."""

from __future__ import annotations

import sys
import time

from btsynth.common import RunOutcome
from btsynth.errors import EXIT_NEGATIVE, EXIT_OK, InputError
from btsynth.limits import MAX_START_STATES, MAX_TICKS
from btsynth_cli.arguments import GLOSSARY, add_regime_options, positive_float
from btsynth_cli.cmd_verify import split_paths
from btsynth_cli.commands import SUMMARY
from btsynth_cli.progress import progress_display

BAR_FROM_RUNS = 200  # fewer runs finish before a bar would be worth drawing


def register(sub) -> None:
    from btsynth.sim.outcomes import DEFAULT_DISTURBANCE_PROBABILITY, DEFAULT_FAILURE_PROBABILITY

    p = sub.add_parser("simulate", help=SUMMARY["simulate"],
                       description="Tick the tree in the symbolic world with seeded random "
                                   "skill outcomes and disturbances.",
                       epilog=GLOSSARY)
    p.add_argument("paths", nargs="+", metavar="DOMAIN... TREE.xml",
                   help="a YAML spec (or a PDDL domain file and a problem file), then the tree")
    p.add_argument("--runs", type=int, default=100, metavar="N",
                   help="number of runs (default 100)")
    p.add_argument("--seed", type=int, default=0, metavar="S",
                   help="random seed: the same seed gives the same runs (default 0)")
    p.add_argument("--trace", action="store_true",
                   help="print every tick of every run (default: off)")
    p.add_argument("--engine", choices=("ours", "btcpp"), default="ours",
                   help="tick with btsynth's engine or with BehaviorTree.CPP (behaviortreepy) "
                        "(default ours)")
    p.add_argument("--max-ticks", type=int, default=MAX_TICKS, metavar="N",
                   help=f"a run still RUNNING after N ticks is a timeout "
                        f"(default {MAX_TICKS})")
    p.add_argument("--failure-probability", type=float, default=DEFAULT_FAILURE_PROBABILITY,
                   metavar="P", help="probability that an action fails, for failures the "
                                     "spec gives no probability (shared among them) "
                                     f"(default {DEFAULT_FAILURE_PROBABILITY:g})")
    p.add_argument("--disturbance-probability", type=float,
                   default=DEFAULT_DISTURBANCE_PROBABILITY, metavar="P",
                   help="per tick, per applicable disturbance without a spec probability "
                        f"(default {DEFAULT_DISTURBANCE_PROBABILITY:g})")
    add_regime_options(p, "start every run from the initial state (init) or from a random "
                          "world state reachable in the domain (all)")
    p.add_argument("--max-states", type=int, default=MAX_START_STATES, metavar="N",
                   help="with --from all: stop (exit 1) when more than N world states are "
                        f"reachable to draw start states from (default {MAX_START_STATES:,})")
    p.add_argument("--btlog", metavar="FILE", default=None,
                   help="re-enact the first failed run (else the first run) in "
                        "BehaviorTree.CPP and save it as a Groot2 replay file (default: none)")
    p.add_argument("--timeout", type=positive_float, metavar="S", default=None,
                   help="stop (exit 1, no report) after S seconds for the whole command: "
                        "reading, compiling the tree, drawing start states and every run "
                        "(default: no time limit)")
    p.set_defaults(run=run)


def format_report(report) -> str:
    runs = len(report.runs)
    lines = [f"engine: {report.engine}, seed {report.seed}, {runs} run(s), "
             f"at most {report.max_ticks} ticks each; {report.regime.describe()}"]
    for outcome in RunOutcome:
        n = report.count(outcome)
        if n or outcome == RunOutcome.SUCCESS:
            mean = report.mean_ticks(outcome)
            ticks = f", mean {mean:.1f} ticks" if mean is not None else ""
            lines.append(f"  {outcome}: {n} ({100.0 * n / runs:.1f}%){ticks}")
    return "\n".join(lines)


def format_run(run) -> str:
    lines = [f"run {run.index}: start [{run.start}]"]
    lines += [f"  {record.render()}" for record in run.trace]
    lines.append(f"  => {run.outcome} after {run.ticks} tick(s), final [{run.final}]")
    return "\n".join(lines)


def run(args) -> int:
    from btsynth.bt.xml import read_xml
    from btsynth.domain.load import load_domain
    from btsynth.io import check_output
    from btsynth.progress import Step
    from btsynth.sim.montecarlo import make_engine, out_of_time, simulate
    from btsynth.sim.outcomes import Probabilities
    from btsynth.task.ground import ground
    from btsynth.task.regime import regime_for

    started = time.monotonic()  # --timeout is the budget of the whole command
    deadline = None if args.timeout is None else started + args.timeout
    domain, tree_path = split_paths(args.paths)
    if args.btlog:
        check_output(args.btlog, tuple(args.paths))
    if args.runs < 1:
        raise InputError(f"--runs must be at least 1; found {args.runs}")
    spec = load_domain(domain)
    task = ground(spec, deadline)
    tree = read_xml(tree_path)
    regime = regime_for(spec, args.start, args.failures, args.disturbances)
    probabilities = Probabilities(args.failure_probability, args.disturbance_probability)
    engine = make_engine(args.engine, tree, task, regime, probabilities, source=tree_path,
                         deadline=deadline)
    # a bar for long batches on a terminal only: a line per run would drown the report
    quiet = args.runs < BAR_FROM_RUNS or not sys.stderr.isatty()
    with progress_display("simulate", quiet=quiet) as progress:
        report = simulate(engine, task, regime, runs=args.runs, seed=args.seed,
                          probabilities=probabilities, max_ticks=args.max_ticks,
                          trace=args.trace or bool(args.btlog),
                          progress=lambda done: progress(Step(done, args.runs, "runs")),
                          max_states=args.max_states, deadline=deadline)
    if args.btlog:  # re-enacting a run is one more phase of the budget
        out_of_time(deadline, len(report.runs), args.runs)
    if args.trace:
        for result in report.runs:
            print(format_run(result))
    print(format_report(report))
    if args.btlog:
        print(_record_run(report, tree, task, regime, args.btlog, tuple(args.paths)))
    return EXIT_OK if report.count(RunOutcome.SUCCESS) == len(report.runs) else EXIT_NEGATIVE


def _record_run(report, tree, task, regime, path: str, inputs) -> str:
    from btsynth.sim.btlog import record_replay
    from btsynth.sim.montecarlo import SUCCESS, recorded_steps

    failed = [r for r in report.runs if r.outcome != SUCCESS]
    chosen = failed[0] if failed else report.runs[0]
    record_replay(tree, task, regime, chosen.start_world, recorded_steps(chosen), path, inputs)
    return (f"Groot2 replay: run {chosen.index} ({chosen.outcome}) re-enacted in "
            f"BehaviorTree.CPP, in {path}")
