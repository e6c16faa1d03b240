"""`btsynth COMMAND ...`: the entry point of the command line.

Each command lives in its own module with `register(subparsers)`; `commands.py` lists them.
Only the command asked for is imported and registered in full: the others are listed by
name and summary, so `btsynth --help` imports no command at all. This file also maps
btsynth's one exception family to exit codes in one place.
"""

from __future__ import annotations

import argparse
import os
import sys
from importlib import import_module

from btsynth import __version__
from btsynth.errors import EXIT_BAD_INPUT, EXIT_NEGATIVE, BtsynthError, InputError
from btsynth_cli.commands import COMMANDS, SUMMARY

TYPE_CHECKING = False  # the `typing` module is not imported for one annotation: --help is faster
if TYPE_CHECKING:
    from typing import NoReturn


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # argparse's own errors: usage + exit 2
        self.print_usage(sys.stderr)
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        raise SystemExit(EXIT_BAD_INPUT)


def build_parser(only: str | None = None, others: bool = True) -> argparse.ArgumentParser:
    """The parser of every command (`only` None), or of command `only` with the others
    listed by name and summary (`only` "" or not a command: none in full), or left out
    (`others` False)."""
    parser = _Parser(prog="btsynth", description="Behavior trees from robot skill specifications.",
                     epilog="`btsynth COMMAND --help` describes each command. The spec language "
                            "is described in docs/spec.md, the words btsynth prints in "
                            "docs/glossary.md.")
    parser.add_argument("--version", action="version", version=f"btsynth {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND",
                                parser_class=_Parser)
    for name, module, summary in COMMANDS:
        if only is None or name == only:
            import_module(f"btsynth_cli.{module}").register(sub)
        elif others:
            sub.add_parser(name, help=summary)
    return parser


def _command_of(argv: list[str]) -> str:
    """The command the arguments ask for: the first one that is not an option (btsynth's own
    options take no value), or ""."""
    return next((word for word in argv if not word.startswith("-")), "")


def _options_of(parser: argparse.ArgumentParser, command: str) -> frozenset[str]:
    """The option strings of one command (`--timeout`, ...)."""
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return frozenset(action.choices[command]._option_string_actions)
    return frozenset()


def main(argv: list[str] | None = None) -> int:
    words = sys.argv[1:] if argv is None else argv
    command = _command_of(words)
    # a command given first is parsed alone: only `btsynth --help` or a name that is not a
    # command prints the list of the others, and building it costs start-up time
    alone = command in SUMMARY and words[0] == command
    try:
        parser = build_parser(command, others=not alone)
        args = parser.parse_args(words)
    except SystemExit as stop:  # --help (0) or a usage error (2): already printed
        return stop.code if isinstance(stop.code, int) else EXIT_BAD_INPUT
    try:
        code = args.run(args)
    except BtsynthError as error:
        from btsynth_cli.arguments import with_options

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
