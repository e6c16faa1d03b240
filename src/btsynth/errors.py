"""The one exception family of btsynth, and the exit code each member maps to.

Every error a user can cause or meet is one of these. The CLI catches `BtsynthError`
in one place and exits with `error.exit_code`; nothing else prints a traceback. Messages
name settings and limits in the library's own words, in backticks (`max_rounds`,
`timeout`); the CLI translates them to its options.
"""

from __future__ import annotations

EXIT_OK = 0
EXIT_NEGATIVE = 1  # the tree does not converge, or synthesis found no tree, or a limit was reached
EXIT_BAD_INPUT = 2
EXIT_TOOL_FAILED = 3


EXCERPT_CHARACTERS = 60  # of a value quoted in a message: a message stays one short line


def excerpt(text: str, limit: int = EXCERPT_CHARACTERS) -> str:
    """`text` for quoting in a message: its first line, cut at `limit` characters ('...'
    says it was cut), so an error never pastes a whole file."""
    first = text.strip().split("\n", 1)[0]
    cut = first if len(first) <= limit else first[:limit].rstrip()
    return cut + ("..." if cut != text.strip() else "")


class BtsynthError(Exception):
    """Base of every error btsynth reports to a user."""

    exit_code = EXIT_BAD_INPUT


class InputError(BtsynthError):
    """Bad input (spec, PDDL, XML, command line): reported as `file:line: message`."""

    exit_code = EXIT_BAD_INPUT

    def __init__(self, message: str, file: str | None = None, line: int | None = None,
                 column: int | None = None):
        self.message = message
        self.file = file
        self.line = line
        self.column = column
        super().__init__(str(self))

    def __str__(self) -> str:
        if self.file is None:
            return self.message
        if self.line is None:
            return f"{self.file}: {self.message}"
        return f"{self.file}:{self.line}: {self.message}"


class NoTreeError(BtsynthError):
    """Synthesis found no tree (the goal is unreachable, proven)."""

    exit_code = EXIT_NEGATIVE


class LimitReached(BtsynthError):
    """A search stopped at a limit (time, nodes, configurations) before it proved anything.

    `limit` is the limit's name in the library's words (`btsynth.limits`, or "timeout"); the
    message writes such names in backticks, e.g. "more than `max_nodes` 100", which the
    command line turns into the option that sets them."""

    exit_code = EXIT_NEGATIVE

    def __init__(self, message: str, limit: str | None = None):
        self.limit = limit
        super().__init__(message)


class ToolError(BtsynthError):
    """A planner or another external tool failed, crashed or timed out."""

    exit_code = EXIT_TOOL_FAILED


class NotCovered(NoTreeError):
    """Robust synthesis stopped with recoverable situations its tree does not converge from
    and that another round cannot cover (no progress); the message names them and says why.
    A NoTreeError: no robust tree was found (whoever handles NoTreeError handles this)."""

    exit_code = EXIT_NEGATIVE


class SkillError(BtsynthError):
    """A skill implementation raised, or answered something that is not a status, while a
    tree ran; the message names the tick and the skill or predicate."""

    exit_code = EXIT_NEGATIVE
