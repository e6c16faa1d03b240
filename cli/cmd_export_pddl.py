"""`btsynth export-pddl DOMAIN... -o DIR`: the spec as DIR/domain.pddl and DIR/problem.pddl."""

from __future__ import annotations

from btsynth.domain.load import load_domain
from btsynth.domain.pddl_export import export_pddl
from btsynth.errors import EXIT_OK
from btsynth_cli.arguments import add_task_argument, with_task


def register(sub) -> None:
    p = sub.add_parser("export-pddl", help="write the spec as a PDDL domain and problem")
    p.add_argument("domain", nargs="+", metavar="DOMAIN",
                   help="a YAML spec, or a PDDL domain file followed by a problem file")
    add_task_argument(p)
    p.add_argument("-o", "--output", required=True, metavar="DIR",
                   help="directory for domain.pddl and problem.pddl (created if missing)")
    p.set_defaults(run=run)


def run(args) -> int:
    spec = with_task(load_domain(args.domain), args.task)
    for path in export_pddl(spec, args.output, inputs=tuple(args.domain)):
        print(f"wrote {path}")
    return EXIT_OK
