"""`btsynth generate DOMAIN --method backchain|planner ... -o TREE.xml`."""

from __future__ import annotations

from btsynth.errors import EXIT_OK


def register(sub) -> None:
    p = sub.add_parser("generate", help="synthesize a behavior tree from a domain",
                       description="Synthesize a BehaviorTree.CPP v4 tree by backward chaining "
                                   "or from a PDDL planner's plan.")
    p.add_argument("domain", nargs="+", metavar="DOMAIN",
                   help="a YAML spec, or a PDDL domain file followed by a problem file")
    p.add_argument("--method", choices=("backchain", "planner"), default="backchain")
    p.add_argument("--planner", metavar="NAME", default=None,
                   help="unified-planning OneshotPlanner engine (default fast-downward)")
    p.add_argument("--shape", choices=("rldc", "sequence", "parallel"), default=None,
                   help="how the plan becomes a tree (planner method; default rldc)")
    p.add_argument("--timeout", type=float, metavar="S", default=None,
                   help="seconds allowed for synthesis (planner calls included)")
    p.add_argument("--complete", action="store_true",
                   help="backchain: complete search; planner: also plan from every reachable "
                        "state the plan does not cover")
    p.add_argument("-o", "--output", required=True, metavar="TREE.xml")
    p.set_defaults(run=run)


def run(args) -> int:
    from btsynth.bt.xml import write_xml
    from btsynth.ground import ground
    from btsynth.io import refuse_input_as_output, write_atomic
    from btsynth.spec.load import load_domain
    from btsynth.synth.generate import Request, generate, summary

    refuse_input_as_output(args.output, tuple(args.domain))
    spec = load_domain(args.domain)
    task = ground(spec)
    request = Request(method=args.method, engine=args.planner, shape=args.shape,
                      timeout=args.timeout, complete=args.complete)
    result = generate(task, request)
    write_atomic(args.output, write_xml(result.tree), inputs=tuple(args.domain))
    print(summary(result))
    return EXIT_OK
