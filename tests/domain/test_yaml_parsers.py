"""A spec is read by libyaml's parser where PyYAML has it, by PyYAML's own parser otherwise
(btsynth.domain.yaml_tree): whichever reads a document, its nodes have the same kinds,
values and lines, and a document the two could read differently goes to PyYAML's."""

from __future__ import annotations

import pytest
import yaml
from hypothesis import given
from hypothesis import strategies as st

from btsynth.domain import yaml_tree
from btsynth.domain.yaml_tree import SCALAR, YNode
from btsynth.errors import InputError
from tests.support.catalogue import EXAMPLE_SPECS, HOUSEHOLD, SHIPPED_YAML, spec_path
from tests.support.mutations import FUZZ_SETTINGS, YAML_TOKENS, mutated_text

BASES = sorted({p.name: p.read_text(encoding="utf-8") for p in
                [*SHIPPED_YAML, *(spec_path(n) for n in EXAMPLE_SPECS)]}.items())
SCALE_BASES = [(HOUSEHOLD.name, HOUSEHOLD.read_text(encoding="utf-8"))]

pytestmark = pytest.mark.skipif(not hasattr(yaml, "CSafeLoader"),
                                reason="PyYAML is built without libyaml")


def _nodes(node: YNode | None, out: list) -> list:
    """Every node, depth first, as what the reader uses of it: kind, text, value, quoting,
    flow style, line (and a scalar's last line); columns are left out."""
    if node is None:
        return out
    end = node.end_line if node.kind == SCALAR else None
    out.append((node.kind, node.raw, repr(node.value), node.quoted, node.flow,
                node.where.line, end, len(node.items), len(node.entries)))
    for item in node.items:
        _nodes(item, out)
    for _, key, value in node.entries:
        _nodes(key, out)
        _nodes(value, out)
    return out


def _read(compose, text: str):
    """The document's nodes, or the InputError's text."""
    try:
        root = compose(text, "spec.yaml")
        if root is None:
            return []
        return _nodes(yaml_tree._convert(root, "spec.yaml", yaml.SafeLoader(""), ()), [])
    except InputError as error:
        return str(error)


@pytest.mark.parametrize("name, text", BASES + SCALE_BASES,
                         ids=[name for name, _ in BASES + SCALE_BASES])
def test_libyaml_reads_the_shipped_specs_as_pyyaml_does(name, text):
    assert _read(yaml_tree._compose_with_libyaml, text) == _read(yaml_tree._compose, text)


@pytest.mark.parametrize("text", ["a: b\t# tab\n", "a: [p(?, x)]\n", "a: [!x, y]\n",
                                  "a: [b\n"])
def test_pyyaml_decides_where_the_parsers_disagree_or_refuse(text):
    with pytest.raises(yaml_tree._PyYamlDecides):
        yaml_tree._compose_with_libyaml(text, "spec.yaml")


@FUZZ_SETTINGS
@given(st.data())
def test_mutated_specs_read_alike_by_either_parser(data):
    _, base = data.draw(st.sampled_from(BASES), label="base")
    text = data.draw(mutated_text(base, YAML_TOKENS), label="text")
    try:
        fast = _read(yaml_tree._compose_with_libyaml, text)
    except yaml_tree._PyYamlDecides:
        return
    assert fast == _read(yaml_tree._compose, text)
