"""Atom lists in YAML: flow list, block list, or one comma-separated string (docs/design.md §3).

YAML splits a flow list at every comma, so `[object_at(o, l)]` arrives as the two items
`object_at(o` and `l)`; the pieces are rejoined here until their parentheses balance, and
each literal keeps the line and column where it starts.
"""

from __future__ import annotations

import re

from btsynth.domain.model import ANY, EQUALITY, Atom, Literal, Where
from btsynth.domain.yaml_tree import MAPPING, SCALAR, YNode
from btsynth.errors import InputError, excerpt

_LITERAL = re.compile(
    r"\s*(?P<not>not\s+)?"
    r"(?P<name>=|[A-Za-z][A-Za-z0-9_\-]*)\s*"
    r"(?:\((?P<args>[^()]*)\))?\s*")
_ARG = re.compile(r"[A-Za-z][A-Za-z0-9_\-]*")
_INEQUALITY = re.compile(r"\s*(?P<left>[A-Za-z][A-Za-z0-9_\-]*)\s*!=\s*"
                         r"(?P<right>[A-Za-z][A-Za-z0-9_\-]*)\s*")


def literal_texts(node: YNode | None, what: str) -> tuple[tuple[str, Where], ...]:
    """The literals written in `node` as (text, where), pieces rejoined."""
    if node is None or node.is_null:
        return ()
    if node.kind == SCALAR:
        return _split_string(node)
    if node.kind == MAPPING:
        raise InputError(f"expected a list of atoms for {what}, found a mapping",
                         node.where.file, node.where.line)
    pieces: list[tuple[str, Where]] = []
    for item in node.items:
        if item.kind == MAPPING:  # `[robot_at(l: location)]`: YAML reads `key: value`
            raise InputError(f"expected an atom such as 'robot_at(l)' in {what}, found a "
                             f"mapping (a ':' inside an atom makes YAML read 'key: value')",
                             item.where.file, item.where.line)
        if item.kind != SCALAR or item.is_null:
            raise InputError(f"expected an atom in {what}, found {item.describe()}",
                             item.where.file, item.where.line)
        pieces.append((item.raw, item.where))
    return _rejoin(pieces, what)


def _rejoin(pieces: list[tuple[str, Where]], what: str) -> tuple[tuple[str, Where], ...]:
    joined: list[tuple[str, Where]] = []
    current: list[str] = []
    if not pieces:
        return ()
    start = pieces[0][1]
    depth = 0
    for text, where in pieces:
        if not current:
            start = where
        current.append(text.strip())
        depth += text.count("(") - text.count(")")
        if depth < 0:
            raise InputError(f"unbalanced ')' in {what}: '{', '.join(current)}'",
                             where.file, where.line, where.column)
        if depth == 0:
            joined.append((", ".join(current), start))
            current = []
    if current:
        raise InputError(f"missing ')' in {what}: '{', '.join(current)}'",
                         start.file, start.line, start.column)
    return tuple(joined)


def _split_string(node: YNode) -> tuple[tuple[str, Where], ...]:
    """`"a(x, y), b"` -> its literals, split at the commas outside parentheses."""
    text = node.raw
    starts, depth = [0], 0
    for i, char in enumerate(text):
        depth += (char == "(") - (char == ")")
        if char == "," and depth == 0:
            starts.append(i + 1)
    ends = [s - 1 for s in starts[1:]] + [len(text)]
    one_line = node.where.line == node.end_line
    base = node.where.column + (1 if node.quoted else 0)
    pieces = []
    for begin, end in zip(starts, ends, strict=True):
        piece = text[begin:end]
        if not piece.strip():
            raise InputError(f"expected an atom between commas, found nothing in '{text}'",
                             node.where.file, node.where.line, node.where.column)
        offset = begin + len(piece) - len(piece.lstrip())
        column = base + offset if one_line else node.where.column
        pieces.append((piece.strip(), Where(node.where.file, node.where.line, column)))
    return tuple(pieces)


def parse_literal(text: str, where: Where) -> Literal:
    """`name(a, b)`, `name`, `not name(...)`, `=(x, y)`, `not =(x, y)`, `x != y` -> Literal.

    An argument may be `_` (every object of the predicate parameter's type); the vocabulary
    check allows it only where it means something (deletes)."""
    inequality = _INEQUALITY.fullmatch(text)
    if inequality is not None:
        return Literal(Atom(EQUALITY, (inequality.group("left"), inequality.group("right"))),
                       positive=False, where=where)
    if "!=" in text:
        raise InputError(f"expected 'x != y' with two parameter or object names, found"
                         f" '{text}'", where.file, where.line, where.column)
    match = _LITERAL.fullmatch(text)
    if match is None:
        raise InputError(f"expected an atom like 'name(arg, ...)' or 'not name(...)',"
                         f" found '{excerpt(text)}'", where.file, where.line, where.column)
    name, args_text = match.group("name"), match.group("args")
    args: tuple[str, ...] = ()
    if args_text is not None and args_text.strip():
        args = tuple(a.strip() for a in args_text.split(","))
        for arg in args:
            if arg != ANY and _ARG.fullmatch(arg) is None:
                raise InputError(f"expected a parameter or object name as argument of"
                                 f" '{name}', found '{excerpt(arg)}' in '{excerpt(text)}'",
                                 where.file, where.line, where.column)
    if name == EQUALITY and ANY in args:
        raise InputError(f"'_' is not allowed in an equality, found '{text}'",
                         where.file, where.line, where.column)
    if name == EQUALITY and len(args) != 2:
        raise InputError(f"expected two arguments to '=', found {len(args)} in '{text}'",
                         where.file, where.line, where.column)
    return Literal(Atom(name, args), positive=match.group("not") is None, where=where)


def parse_literals(node: YNode | None, what: str) -> tuple[Literal, ...]:
    return tuple(parse_literal(text, where) for text, where in literal_texts(node, what))
