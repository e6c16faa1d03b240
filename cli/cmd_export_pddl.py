"""`btsynth export-pddl DOMAIN... -o DIR`: the spec as DIR/domain.pddl and DIR/problem.pddl."""

from __future__ import annotations

from btsynth.domain.load import load_domain
from btsynth.errors import EXIT_OK


def register(sub) -> None:
    p = sub.add_parser("export-pddl", help="write the spec as a PDDL domain and problem")
    p.add_argument("domain", nargs="+", metavar="DOMAIN",
                   help="a YAML spec, or a PDDL domain file followed by a problem file")
    p.add_argument("-o", "--output", required=True, metavar="DIR",
                   help="directory for domain.pddl and problem.pddl (created if missing)")
    p.set_defaults(run=run)


def run(args) -> int:
    from btsynth.domain.pddl_export import export_pddl  # unified-planning: only when asked

    spec = load_domain(args.domain)
    for path in export_pddl(spec, args.output, inputs=tuple(args.domain)):
        print(f"wrote {path}")
    return EXIT_OK
