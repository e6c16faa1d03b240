"""`btsynth validate DOMAIN...`: check a spec and print its summary."""

from __future__ import annotations

from btsynth.errors import EXIT_OK
from btsynth_cli.commands import SUMMARY


def register(sub) -> None:
    p = sub.add_parser("validate", help=SUMMARY["validate"],
                       description="Read a spec, ground it, and print what it holds: types, "
                                   "objects, predicates, skills, world states; a mistake is "
                                   "reported as file:line: what was expected, what was found.",
                       epilog="The spec language is described in docs/spec.md; words used in "
                              "the summary in docs/glossary.md.")
    p.add_argument("domain", nargs="+", metavar="DOMAIN",
                   help="a YAML spec, or a PDDL domain file followed by a problem file")
    p.set_defaults(run=run)


def run(args) -> int:
    from btsynth.domain.load import load_domain
    from btsynth.task.ground import ground
    from btsynth.task.summary import summary

    spec = load_domain(args.domain)
    print(summary(spec, ground(spec)), end="")
    return EXIT_OK
