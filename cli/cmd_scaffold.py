"""`btsynth scaffold DOMAIN -o my_skills.py`: a skills module for `btsynth run` to fill in."""

from __future__ import annotations

import shlex

from btsynth.errors import EXIT_OK
from btsynth_cli.commands import SUMMARY


def register(sub) -> None:
    p = sub.add_parser("scaffold", help=SUMMARY["scaffold"],
                       description="Write a Python module with one class per skill (start / "
                                   "running / halt) and one function per predicate, for "
                                   "`btsynth run --skills`. Every stub delegates to the "
                                   "spec's symbolic world until you replace it by a call to "
                                   "your robot.",
                       epilog="The spec language is described in docs/spec.md; words used "
                              "here in docs/glossary.md.")
    p.add_argument("paths", nargs="+", metavar="DOMAIN",
                   help="a YAML spec, or a PDDL domain file and a problem file")
    p.add_argument("-o", "--output", metavar="FILE", default=None,
                   help="write the module here (default: print it)")
    p.set_defaults(run=run)


def run(args) -> int:
    from btsynth.app.scaffold import scaffold
    from btsynth.domain.load import load_domain
    from btsynth.io import check_output, write_atomic

    if args.output:
        check_output(args.output, tuple(args.paths))
    spec = load_domain(args.paths)
    skills = shlex.quote(args.output) if args.output else "my_skills.py"
    command = f"btsynth run {' '.join(map(shlex.quote, args.paths))} TREE.xml --skills {skills}"
    text = scaffold(spec, command)
    if args.output:
        write_atomic(args.output, text, inputs=tuple(args.paths))
        print(f"wrote {args.output}: {len(spec.skills)} skill(s), "
              f"{len(spec.predicates)} predicate(s)")
    else:
        print(text, end="")
    return EXIT_OK
