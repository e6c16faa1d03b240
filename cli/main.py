"""`btsynth COMMAND ...`: the table of contents of the command line.

Each command lives in its own module with `register(subparsers)`; this file lists them, and
maps btsynth's one exception family to exit codes in one place.
"""

from __future__ import annotations

import argparse
import os
import sys
from typing import NoReturn

from btsynth import __version__
from btsynth.errors import EXIT_BAD_INPUT, EXIT_NEGATIVE, BtsynthError, InputError
from btsynth_cli import (
    cmd_check,
    cmd_compare,
    cmd_export_pddl,
    cmd_generate,
    cmd_render,
    cmd_run,
    cmd_scaffold,
    cmd_show,
    cmd_simulate,
    cmd_validate,
    cmd_verify,
)
from btsynth_cli.arguments import with_options

COMMANDS = (cmd_validate, cmd_generate, cmd_verify, cmd_simulate, cmd_compare, cmd_render,
            cmd_show, cmd_export_pddl, cmd_check, cmd_scaffold, cmd_run)


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # argparse's own errors: usage + exit 2
        self.print_usage(sys.stderr)
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        raise SystemExit(EXIT_BAD_INPUT)


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="btsynth", description="Behavior trees from robot skill specifications.",
                     epilog="`btsynth COMMAND --help` describes each command. The spec language "
                            "is described in docs/spec.md, the words btsynth prints in "
                            "docs/glossary.md.")
    parser.add_argument("--version", action="version", version=f"btsynth {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND",
                                parser_class=_Parser)
    for command in COMMANDS:
        command.register(sub)
    return parser


def _options_of(parser: argparse.ArgumentParser, command: str) -> frozenset[str]:
    """The option strings of one command (`--timeout`, ...)."""
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return frozenset(action.choices[command]._option_string_actions)
    return frozenset()


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as stop:  # --help (0) or a usage error (2): already printed
        return stop.code if isinstance(stop.code, int) else EXIT_BAD_INPUT
    try:
        code = args.run(args)
    except BtsynthError as error:
        # bad input reads `file:line: message`; everything else is prefixed with the program
        text = str(error) if isinstance(error, InputError) else f"btsynth: {error}"
        print(with_options(text, f"btsynth {args.command}",
                           _options_of(parser, args.command)), file=sys.stderr)
        return error.exit_code
    except MemoryError:
        limits = sorted({"--max-configurations", "--max-states", "--timeout"}
                        & _options_of(parser, args.command))
        print("btsynth: limit reached: out of memory; lower the problem size" +
              (f" or set a limit ({', '.join(limits)})" if limits else ""), file=sys.stderr)
        return EXIT_NEGATIVE
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # `btsynth show tree.xml | head`: the reader left; not an error
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    return code or 0


if __name__ == "__main__":
    sys.exit(main())
