"""`btsynth export-pddl DOMAIN... -o DIR`: the spec as DIR/domain.pddl and DIR/problem.pddl."""

from __future__ import annotations

import sys

from btsynth.errors import EXIT_OK
from btsynth_cli.arguments import add_task_argument, with_task
from btsynth_cli.commands import SUMMARY


def register(sub) -> None:
    p = sub.add_parser("export-pddl", help=SUMMARY["export-pddl"],
                       description="Write the spec as DIR/domain.pddl and DIR/problem.pddl. "
                                   "PDDL names are case-insensitive and some words are "
                                   "reserved: every name written differently from the spec "
                                   "(lower-cased, a type 'object' beside other root types "
                                   "renamed 'object_type', a reserved word suffixed) is listed "
                                   "on stderr.",
                       epilog="The spec language is described in docs/spec.md; words used "
                              "here in docs/glossary.md.")
    p.add_argument("domain", nargs="+", metavar="DOMAIN",
                   help="a YAML spec, or a PDDL domain file followed by a problem file")
    add_task_argument(p)
    p.add_argument("-o", "--output", required=True, metavar="DIR",
                   help="directory for domain.pddl and problem.pddl, created if missing "
                        "(required)")
    p.set_defaults(run=run)


def run(args) -> int:
    from btsynth.domain.load import load_domain
    from btsynth.domain.pddl_export import export_pddl  # unified-planning: only when asked

    spec = with_task(load_domain(args.domain), args.task)
    paths, renames = export_pddl(spec, args.output, inputs=tuple(args.domain))
    for rename in renames:
        print(f"export-pddl: {rename.describe()}", file=sys.stderr)
    for path in paths:
        print(f"wrote {path}")
    return EXIT_OK
