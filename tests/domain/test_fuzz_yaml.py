"""Fuzzing the YAML spec reader: every mutated shipped spec, and random bytes, either loads
and grounds, or is refused with an InputError `file:line: message` (docs/design.md §8)."""

from __future__ import annotations

import shutil

import pytest
from hypothesis import given
from hypothesis import strategies as st

from btsynth.domain.load import load_domain
from btsynth.errors import InputError
from btsynth.task.ground import ground
from tests.support.catalogue import EXAMPLE_SPECS, PDDL_DIR, SHIPPED_YAML, spec_path
from tests.support.mutations import (
    FUZZ_SETTINGS,
    YAML_TOKENS,
    check_input_error,
    mutated_text,
    random_bytes,
    read_or_refuse,
)

BASES = sorted({p.name: p.read_text(encoding="utf-8") for p in
                list(SHIPPED_YAML) + [spec_path(n) for n in EXAMPLE_SPECS]}.items())


@pytest.fixture(scope="module")
def fuzz_dir(tmp_path_factory):
    """A directory for the mutated files, with the shipped PDDL files where `pddl:` specs
    expect them."""
    directory = tmp_path_factory.mktemp("fuzz_yaml")
    shutil.copytree(PDDL_DIR, directory / "pddl")
    return directory


def load_or_refuse(path, content) -> None:
    """Load and ground `path`; an InputError must name a line of the file."""
    read_or_refuse(lambda: ground(load_domain([str(path)])), {str(path): content}, "YAML reader")


@FUZZ_SETTINGS
@given(st.data())
def test_mutated_yaml_specs_load_or_are_refused_with_a_line(fuzz_dir, data):
    name, base = data.draw(st.sampled_from(BASES), label="base")
    text = data.draw(mutated_text(base, YAML_TOKENS), label="text")
    path = fuzz_dir / name
    path.write_text(text, encoding="utf-8")
    load_or_refuse(path, text)


@FUZZ_SETTINGS
@given(random_bytes())
def test_random_bytes_as_a_yaml_spec_are_refused_with_a_line(fuzz_dir, data):
    path = fuzz_dir / "random.yaml"
    path.write_bytes(data)
    load_or_refuse(path, data)


@pytest.mark.parametrize("text, line", [
    ("domain: x\nskills: {}\n\x00\n", 3),
    ("domain: x\n\xff\n", 2),
    ("a: &a [*a]\n", 1),
    ("domain: [\n", 2),
    ("", 1),
    ("domain: x\nskills: " + "[" * 2000 + "]" * 2000 + "\n", 2),
    ("domain: x\nskills:\n" + "".join("  " * i + f"k{i}:\n" for i in range(1500)), 103),
    ("domain: x\nskills:\n  A: {parameters: {}, effects: [p]}\n\x07\n", 4),
])
def test_hostile_yaml_corner_cases_name_their_line(fuzz_dir, text, line):
    path = fuzz_dir / "corner.yaml"
    data = text.encode("latin-1") if "\xff" in text else text.encode("utf-8")
    path.write_bytes(data)
    with pytest.raises(InputError) as caught:
        ground(load_domain([str(path)]))
    check_input_error(caught.value, {str(path): data})
    assert caught.value.line == line, str(caught.value)
