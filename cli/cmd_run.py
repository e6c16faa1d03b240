"""`btsynth run DOMAIN TREE.xml --skills my_skills.py|sim`: execute a tree in BehaviorTree.CPP."""

from __future__ import annotations

import json
import sys
from collections import Counter

from btsynth.bt.nodes import Status
from btsynth.common import Disturbances, Failures, Start
from btsynth.errors import EXIT_NEGATIVE, EXIT_OK
from btsynth.task.regime import DISTURBANCES, FAILURES
from btsynth_cli.arguments import GLOSSARY, positive_float, positive_int
from btsynth_cli.cmd_verify import split_paths
from btsynth_cli.commands import SUMMARY

EXIT_INTERRUPTED = 130


def register(sub) -> None:
    p = sub.add_parser("run", help=SUMMARY["run"],
                       description="Tick the tree in BehaviorTree.CPP at a fixed rate, its "
                                   "conditions and actions calling a skills module (see "
                                   "`btsynth scaffold`) or the spec's symbolic world, and "
                                   "report where the world the conditions see drifts from "
                                   "what the spec predicts. Ctrl-C halts the tree and stops.",
                       epilog=GLOSSARY)
    p.add_argument("paths", nargs="+", metavar="DOMAIN... TREE.xml",
                   help="a YAML spec (or a PDDL domain file and a problem file), then the tree")
    p.add_argument("--skills", required=True, metavar="FILE.py|sim",
                   help="a skills module, or `sim` for the spec's symbolic world "
                        "(required)")
    p.add_argument("--rate", type=positive_float, default=10.0, metavar="HZ",
                   help="ticks per second (default 10)")
    p.add_argument("--max-ticks", type=positive_int, default=None, metavar="N",
                   help="halt the tree after N ticks (exit 1); default: until it completes")
    p.add_argument("--groot", type=positive_int, default=None, metavar="PORT",
                   help="publish the tree for Groot2's live monitor on PORT (and PORT+1) "
                        "(default: not published)")
    p.add_argument("--btlog", metavar="FILE", default=None,
                   help="record the run as a Groot2 replay file (.btlog) (default: none)")
    p.add_argument("--drift-log", metavar="FILE", default=None,
                   help="write spec drift as JSON lines to FILE (default: to stderr)")
    p.add_argument("--failures", choices=FAILURES, default=Failures.NONE.value,
                   help="skill failures in the symbolic world (`sim`, and the sim hook of a "
                        "skills module); default none")
    p.add_argument("--disturbances", choices=DISTURBANCES, default=Disturbances.NONE.value,
                   help="disturbances in the symbolic world; default none")
    p.add_argument("--seed", type=int, default=0, metavar="S",
                   help="seed of the symbolic world's failures and disturbances: the run "
                        "is the one `simulate --engine btcpp --runs 1 --seed S` gives (default 0)")
    p.set_defaults(run=run)


def run(args) -> int:
    from btsynth.bt.xml import read_xml
    from btsynth.domain.load import load_domain
    from btsynth.io import check_output, write_atomic
    from btsynth.sim.runtime import RunOptions, needed, run_tree, stop_on_interrupt
    from btsynth.sim.skills import SimWorld, load_module, module_binding, sim_binding
    from btsynth.sim.tick import compile_tree
    from btsynth.task.ground import ground
    from btsynth.task.regime import Regime

    domain, tree_path = split_paths(args.paths)
    inputs = tuple(args.paths) + ((args.skills,) if args.skills != "sim" else ())
    for output in (args.btlog, args.drift_log):
        if output:
            check_output(output, inputs)
    spec = load_domain(domain)
    task = ground(spec)
    tree = read_xml(tree_path)
    compile_tree(tree, task, Failures.NONE, tree_path)  # the tree fits the spec (file:line if not)
    world = SimWorld(task, Regime(Start.INIT, args.failures, args.disturbances), args.seed)
    if args.skills == "sim":
        binding = sim_binding(world)
    else:
        predicates, skills = needed(task, tree)
        binding = module_binding(load_module(args.skills), args.skills, spec, world,
                                 predicates, skills)
    lines: list[str] = []
    started = []

    def on_drift(drift) -> None:
        lines.append(json.dumps(drift.to_json(), sort_keys=True))
        if not args.drift_log:
            print(lines[-1], file=sys.stderr, flush=True)

    def on_ready() -> None:
        started.append(True)
        if args.groot:
            print(f"Groot2: the tree is published on port {args.groot} (connect the "
                  f"monitor to localhost:{args.groot})", file=sys.stderr, flush=True)

    options = RunOptions(args.rate, args.max_ticks, args.groot, args.btlog, inputs)
    try:
        with stop_on_interrupt() as stop:
            outcome = run_tree(tree, task, binding, options, on_drift, stop, on_ready)
    finally:
        if args.drift_log and started:
            write_atomic(args.drift_log, "".join(f"{line}\n" for line in lines), inputs)
    print(format_outcome(outcome, args.rate))
    if args.btlog:
        print(f"Groot2 replay: {args.btlog}")
    if outcome.interrupted:
        return EXIT_INTERRUPTED
    reached = outcome.status == Status.SUCCESS.name and outcome.goal_observed
    return EXIT_OK if reached else EXIT_NEGATIVE


def format_outcome(outcome, rate: float) -> str:
    ticks = f"{outcome.ticks} tick(s) at {rate:g} Hz"
    if outcome.interrupted:
        head = f"run: interrupted after {ticks}; the tree was halted"
    elif outcome.status == Status.RUNNING.name:
        head = f"run: still RUNNING after {ticks} (tick limit); the tree was halted"
    else:
        goal = "the goal holds" if outcome.goal_observed else "the goal does NOT hold"
        head = f"run: {outcome.status} after {ticks}; {goal} as the conditions report it"
    if not outcome.drifts:
        return head + "\nspec drift: none"
    counts = Counter((d.kind, d.skill, d.atom, d.expected) for d in outcome.drifts)
    lines = [head, f"spec drift: {len(outcome.drifts)}"]
    for (kind, skill, atom, expected), n in counts.items():
        value = atom if expected else f"not {atom}"
        what = (f"{skill} returned SUCCESS but {value} is not observed" if
                kind == "effect_not_observed" else
                f"{skill} was running while its precondition {value} did not hold")
        lines.append(f"  {what} ({n} time(s))")
    return "\n".join(lines)
