"""YAML parsed into a tree of located nodes, with duplicate keys detected.

PyYAML's loaders keep the last of two equal mapping keys without a word; they also forget
where each value came from. Here the document is composed into PyYAML nodes and turned into
`YNode`s that keep their file position, and a repeated key is an InputError at its line.
Scalars keep their source text (`raw`): names such as `on` or `yes` stay names instead of
becoming YAML 1.1 booleans; `value` is the YAML-typed value, for numbers.

The document is read by libyaml's parser where PyYAML was built with it (`CSafeLoader`,
some thirty times faster), and by PyYAML's own parser where it was not, where libyaml refuses
the document (PyYAML words the error) and where the two disagree: a tab or a `?` (libyaml
accepts some that PyYAML refuses), a tag (`!x,` ends at the comma in libyaml only). Lines and
values are the same; only the column of an empty value in a flow mapping (`{x: , y: 1}`) can
differ by one.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import NamedTuple

import yaml

from btsynth.domain.model import Where
from btsynth.errors import InputError, excerpt
from btsynth.limits import MAX_YAML_NODES

SCALAR, SEQUENCE, MAPPING = "scalar", "sequence", "mapping"
MAX_NESTING = 100  # lists and mappings within each other; a spec needs about 6
MAX_NODES = MAX_YAML_NODES  # scalars, lists and mappings once aliases are expanded
_NULL_TAG = "tag:yaml.org,2002:null"
_LIBYAML = getattr(yaml, "CSafeLoader", None)  # PyYAML built with libyaml, or None


class YNode(NamedTuple):
    kind: str  # SCALAR | SEQUENCE | MAPPING
    where: Where
    raw: str = ""  # scalar: its text as written (after YAML unquoting)
    value: object = None  # scalar: the YAML-typed value (str, int, float, bool, None)
    items: tuple[YNode, ...] = ()  # sequence items
    entries: tuple[tuple[str, YNode, YNode], ...] = ()  # mapping: (key, key node, value)
    flow: bool = False  # written in flow style (`[a, b]`, `{a: b}`)
    end_line: int = 0
    end_column: int = 0
    quoted: bool = False

    @property
    def is_null(self) -> bool:
        return self.kind == SCALAR and self.value is None and not self.quoted

    def keys(self) -> tuple[str, ...]:
        return tuple(key for key, _, _ in self.entries)

    def get(self, key: str) -> YNode | None:
        for k, _, value in self.entries:
            if k == key:
                return value
        return None

    def at(self, key: str) -> YNode:
        """The value under `key`, which the caller has checked is present (`check_keys`)."""
        value = self.get(key)
        if value is None:
            raise KeyError(key)
        return value

    def key_node(self, key: str) -> YNode | None:
        for k, node, _ in self.entries:
            if k == key:
                return node
        return None

    def describe(self) -> str:
        """What this node is, for 'expected X, found Y' messages."""
        if self.kind == MAPPING:
            return "a mapping"
        if self.kind == SEQUENCE:
            return "a list"
        if self.is_null:
            return "nothing"
        return f"'{excerpt(self.raw)}'"


def parse_yaml(text: str, file: str) -> YNode | None:
    """The document's root node; None for a document with no content."""
    try:
        root = _compose_with_libyaml(text, file)
    except _PyYamlDecides:
        root = _compose(text, file)
    if root is None:
        return None
    return _convert(root, file, yaml.SafeLoader(""), ())


class _PyYamlDecides(Exception):
    """libyaml is not built in, refuses the document, or the document has a tab, a `?` or a
    tag, where the two parsers disagree: PyYAML's own parser reads it."""


def _compose_with_libyaml(text: str, file: str) -> yaml.Node | None:
    if _LIBYAML is None or "\t" in text or "?" in text:
        raise _PyYamlDecides
    try:
        events = list(yaml.parse(text, Loader=_LIBYAML))
        if any(getattr(event, "tag", None) for event in events):
            raise _PyYamlDecides
        _check_nesting(events, file)
        return yaml.compose(text, Loader=_LIBYAML)
    except yaml.YAMLError:
        raise _PyYamlDecides from None


def _compose(text: str, file: str) -> yaml.Node | None:
    """The document composed by PyYAML's own parser, a syntax error an InputError at its
    line."""
    try:
        _check_nesting(yaml.parse(text, Loader=yaml.SafeLoader), file)
        return yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        problem = error.problem or "malformed YAML"
        context = f" ({error.context})" if error.context else ""
        raise InputError(f"YAML syntax error: {problem}{context}", file,
                         mark.line + 1 if mark else None) from None
    except yaml.reader.ReaderError as error:  # a control character YAML does not allow
        raise InputError(f"expected printable text, found the control character"
                         f" #x{error.character:04x}", file,
                         text.count("\n", 0, error.position) + 1) from None
    except yaml.YAMLError as error:
        raise InputError(f"YAML error: {error}", file) from None


def _check_nesting(events: Iterable[yaml.Event], file: str) -> None:
    """Refuse lists and mappings nested deeper than MAX_NESTING (PyYAML's composer, and the
    conversion below, recurse once per level), and a document whose aliases expand it to more
    than MAX_NODES nodes (a "billion laughs": each alias stands for a whole copy of its
    anchor). Counted on PyYAML's event stream, which does not recurse and does not expand
    aliases: each anchor's expanded size is known when it closes, so the count takes time
    proportional to the file."""
    depth = 0
    total = 0
    anchored: dict[str, int] = {}  # anchor -> expanded size of the node it names
    open_sizes: list[tuple[str | None, int]] = []  # (anchor, size so far) per open collection
    for event in events:
        size = 0
        if isinstance(event, (yaml.SequenceStartEvent, yaml.MappingStartEvent)):
            depth += 1
            if depth > MAX_NESTING:
                mark = event.start_mark
                raise InputError(f"expected lists and mappings nested at most {MAX_NESTING}"
                                 f" deep, found deeper nesting", file,
                                 mark.line + 1 if mark is not None else None)
            open_sizes.append((event.anchor, 1))
            total += 1
        elif isinstance(event, (yaml.SequenceEndEvent, yaml.MappingEndEvent)):
            depth -= 1
            anchor, size = open_sizes.pop()
            if anchor is not None:
                anchored[anchor] = size
        elif isinstance(event, yaml.ScalarEvent):
            size = 1
            total += 1
            if event.anchor is not None:
                anchored[event.anchor] = 1
        elif isinstance(event, yaml.AliasEvent):
            size = 0 if event.anchor is None else anchored.get(event.anchor, 0)
            total += size
        if open_sizes and size:
            anchor, inner = open_sizes[-1]
            open_sizes[-1] = (anchor, min(inner + size, MAX_NODES + 1))
        if total > MAX_NODES:
            what = "its aliases expand it to" if isinstance(event, yaml.AliasEvent) \
                else "it has"
            mark = event.start_mark
            raise InputError(f"expected a document of at most {MAX_NODES:,} YAML nodes, "
                             f"but {what} more (the size limit of a spec)", file,
                             mark.line + 1 if mark is not None else None)


def _where(node: yaml.Node, file: str) -> Where:
    return Where(file, node.start_mark.line + 1, node.start_mark.column + 1)


def _convert(node: yaml.Node, file: str, constructor: yaml.SafeLoader,
             open_nodes: tuple[int, ...]) -> YNode:
    where = _where(node, file)
    end = (node.end_mark.line + 1, node.end_mark.column + 1)
    if id(node) in open_nodes:
        raise InputError("a YAML alias refers to a node that contains it", file, where.line)
    inner = open_nodes + (id(node),)
    if isinstance(node, yaml.ScalarNode):
        return YNode(SCALAR, where, raw=node.value, value=_scalar_value(node, constructor),
                     end_line=end[0], end_column=end[1], quoted=node.style in ("'", '"'))
    if isinstance(node, yaml.SequenceNode):
        items = tuple(_convert(item, file, constructor, inner) for item in node.value)
        return YNode(SEQUENCE, where, items=items, flow=bool(node.flow_style),
                     end_line=end[0], end_column=end[1])
    if not isinstance(node, yaml.MappingNode):  # PyYAML composes only these three kinds
        raise TypeError(f"unexpected YAML node {node!r}")
    entries = []
    seen: dict[str, int] = {}
    for key_node, value_node in node.value:
        key = _convert(key_node, file, constructor, inner)
        if key.kind != SCALAR:
            raise InputError(f"expected a name as mapping key, found {key.describe()}",
                             file, key.where.line)
        if key.raw == "<<" and not key.quoted:
            raise InputError("YAML merge keys ('<<') are not supported; write the keys out",
                             file, key.where.line)
        if key.raw in seen:
            raise InputError(f"duplicate key '{key.raw}' (first given at line {seen[key.raw]})",
                             file, key.where.line)
        seen[key.raw] = key.where.line
        entries.append((key.raw, key, _convert(value_node, file, constructor, inner)))
    return YNode(MAPPING, where, entries=tuple(entries), flow=bool(node.flow_style),
                 end_line=end[0], end_column=end[1])


def _scalar_value(node: yaml.ScalarNode, constructor: yaml.SafeLoader) -> object:
    if node.style in ("'", '"'):
        return node.value
    if node.tag == _NULL_TAG:
        return None
    try:
        return constructor.construct_object(node)
    except (yaml.YAMLError, ValueError):  # ValueError: an integer of more than 4,300 digits
        return node.value
