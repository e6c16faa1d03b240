"""Reading typed fields out of located YAML nodes; every mismatch names what was expected."""

from __future__ import annotations

from btsynth.domain.model import Parameter, Where
from btsynth.domain.names import check_name
from btsynth.domain.yaml_tree import MAPPING, SCALAR, SEQUENCE, YNode
from btsynth.errors import InputError, excerpt


def fail(node: YNode, message: str) -> InputError:
    return InputError(message, node.where.file, node.where.line, node.where.column)


def expect_mapping(node: YNode, what: str, example: str = "") -> YNode:
    """The node, if it is a mapping; `example` shows the expected form in the error."""
    if node.kind != MAPPING:
        form = f"a mapping such as `{example}`" if example else "a mapping"
        raise fail(node, f"{what}: expected {form}, found {node.describe()}" if example
                   else f"expected a mapping for {what}, found {node.describe()}")
    return node


def mapping_or_empty(node: YNode | None, what: str,
                     example: str = "") -> tuple[tuple[str, YNode, YNode], ...]:
    """Entries of a mapping; nothing for an absent or empty value."""
    if node is None or node.is_null:
        return ()
    return expect_mapping(node, what, example).entries


def expect_list(node: YNode, what: str, example: str = "") -> tuple[YNode, ...]:
    """The items of the node, if it is a list (an empty value is not one)."""
    if node.kind != SEQUENCE:
        raise fail(node, f"{what}: expected a list such as `{example}`, found {node.describe()}"
                   if example else f"expected a list for {what}, found {node.describe()}")
    return node.items


def list_or_empty(node: YNode | None, what: str, example: str = "") -> tuple[YNode, ...]:
    if node is None or node.is_null:
        return ()
    return expect_list(node, what, example)


def check_keys(node: YNode, allowed: tuple[str, ...], required: tuple[str, ...],
               what: str) -> None:
    for key, key_node, _ in node.entries:
        if key not in allowed:
            raise fail(key_node, f"unknown key '{key}' in {what}; allowed keys: "
                                 f"{', '.join(allowed)}")
    for key in required:
        if key not in node.keys():
            raise fail(node, f"missing required key '{key}' in {what}"
                             f" (required: {', '.join(required)})")


def text(node: YNode, what: str) -> str:
    if node.kind != SCALAR or node.is_null:
        raise fail(node, f"expected text for {what}, found {node.describe()}")
    return node.raw


def name(node: YNode, what: str) -> str:
    return check_name(text(node, what), what, node.where)


def names(node: YNode | None, what: str) -> tuple[tuple[str, Where], ...]:
    """A list of names: flow or block list, one comma-separated string, or one name."""
    if node is None or node.is_null:
        return ()
    if node.kind == SCALAR:
        parts = [p.strip() for p in node.raw.split(",")]
        return tuple((check_name(p, what, node.where), node.where) for p in parts)
    return tuple((name(item, what), item.where) for item in list_or_empty(node, what))


def integer(node: YNode, what: str, minimum: int, maximum: int | None) -> int:
    """A whole number in [minimum, maximum]; `maximum` None: no upper bound."""
    value = node.value
    if node.kind != SCALAR or isinstance(value, bool) or not isinstance(value, int) \
            or not minimum <= value <= (value if maximum is None else maximum):
        bounds = f"of at least {minimum:,}" if maximum is None else \
            f"between {minimum:,} and {maximum:,}"
        raise fail(node, f"expected a whole number {bounds} for {what}, "
                         f"found {node.describe()}")
    return value


def number(node: YNode, what: str, minimum: float, maximum: float) -> float:
    """A finite number in [minimum, maximum] (never .inf, .nan or a number too large for a
    float)."""
    value = node.value
    if (node.kind != SCALAR or isinstance(value, bool) or not isinstance(value, (int, float))
            or not minimum <= value <= maximum):  # NaN compares false: refused too
        raise fail(node, f"expected a number between {minimum:g} and {maximum:g} for {what}, "
                         f"found {node.describe()}")
    return float(value)


def choice(node: YNode, what: str, options: tuple[str, ...]) -> str:
    value = text(node, what)
    if value not in options:
        raise fail(node, f"expected one of {', '.join(options)} for {what}, "
                         f"found '{excerpt(value)}'")
    return value


def parameters(node: YNode | None, what: str, type_check) -> tuple[Parameter, ...]:
    """`{name: type, ...}` in order; `type_check(type, what, where)` validates each type."""
    result = []
    for key, key_node, value in mapping_or_empty(node, f"the parameters of {what}",
                                                 "{l: location}"):
        check_name(key, f"parameter of {what}", key_node.where)
        type_name = text(value, f"the type of parameter '{key}' of {what}")
        type_check(type_name, f"parameter '{key}' of {what}", value.where)
        result.append(Parameter(key, type_name))
    return tuple(result)
