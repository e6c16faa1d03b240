"""Every YAML example of docs/ and of the README: complete specs load, mistakes are refused
with exactly the message the documentation shows, fragments are well-formed YAML.

The markers (the first line of a fenced `yaml` block) are described in docs/spec.md:
`# spec: NAME.yaml` (a complete spec), `# mistake` or `# mistake in NAME.yaml` (the spec
`tiny.yaml`, or NAME.yaml, with the block's top-level sections in place of its own, refused
with the message of the next `text` block); any other block is a fragment.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import pytest

from btsynth.domain.load import load_domain
from btsynth.domain.yaml_tree import parse_yaml
from btsynth.errors import InputError

ROOT = Path(__file__).resolve().parents[2]
DOCUMENTS = sorted((ROOT / "docs").glob("*.md")) + [ROOT / "README.md"]
FENCE = re.compile(r"^```(\w*)\n(.*?)^```\n", re.S | re.M)
SPEC_MARK = re.compile(r"# spec: (\S+\.yaml)\n")
MISTAKE_MARK = re.compile(r"# mistake(?: in (\S+\.yaml))?\n")
TOP_KEY = re.compile(r"([A-Za-z_][\w-]*)\s*:")
BASE = "tiny.yaml"


@dataclass(frozen=True)
class Example:
    document: str
    line: int  # of the opening fence
    text: str
    expected: str  # a mistake's message (the next text block)

    @property
    def kind(self) -> str:
        if SPEC_MARK.match(self.text):
            return "spec"
        return "mistake" if MISTAKE_MARK.match(self.text) else "fragment"

    @property
    def id(self) -> str:
        return f"{self.document}:{self.line}"


def examples(path: Path) -> list[Example]:
    text = path.read_text()
    blocks = [(m.group(1), m.group(2), text.count("\n", 0, m.start()) + 1)
              for m in FENCE.finditer(text)]
    found = []
    for index, (language, body, line) in enumerate(blocks):
        if language != "yaml":
            continue
        following = blocks[index + 1] if index + 1 < len(blocks) else None
        expected = following[1].strip() if following and following[0] == "text" else ""
        found.append(Example(path.relative_to(ROOT).as_posix(), line, body, expected))
    return found


ALL = [e for path in DOCUMENTS for e in examples(path)]
SPECS = {SPEC_MARK.match(e.text).group(1): e for e in ALL if e.kind == "spec"}


def sections(text: str) -> list[tuple[str, str]]:
    """(top-level key, its lines) in order; comment lines before the first key dropped."""
    result: list[tuple[str, str]] = []
    for line in text.splitlines(keepends=True):
        key = TOP_KEY.match(line)
        if key:
            result.append((key.group(1), line))
        elif result:
            result[-1] = (result[-1][0], result[-1][1] + line)
    return result


def with_sections(base: str, change: str) -> str:
    """`base` with each top-level section of `change` in place of its own (or appended); a
    key `change` repeats replaces the base's section with all of its sections."""
    replaced: dict[str, str] = {}
    for key, body in sections(change):
        replaced[key] = replaced.get(key, "") + body
    out = [replaced.pop(key, body) for key, body in sections(base)]
    return "".join(out + list(replaced.values()))


def write_specs(directory: Path) -> None:
    """Every complete spec of the documents in `directory`, next to a `domains` link, so
    that `pddl:` paths such as `../domains/pddl/...` resolve."""
    docs = directory / "docs"
    docs.mkdir(exist_ok=True)
    if not (directory / "domains").exists():
        (directory / "domains").symlink_to(ROOT / "domains")
    for name, example in SPECS.items():
        (docs / name).write_text(example.text)


def test_the_documents_have_examples_of_every_kind():
    assert {e.kind for e in ALL} == {"spec", "mistake", "fragment"}
    assert BASE in SPECS


@pytest.mark.parametrize("example", [e for e in ALL if e.kind == "spec"], ids=lambda e: e.id)
def test_a_complete_spec_loads(example, tmp_path, monkeypatch):
    write_specs(tmp_path)
    monkeypatch.chdir(tmp_path / "docs")
    spec = load_domain([SPEC_MARK.match(example.text).group(1)])
    assert spec.skills and spec.goal


@pytest.mark.parametrize("example", [e for e in ALL if e.kind == "mistake"],
                         ids=lambda e: e.id)
def test_a_mistake_gets_the_documented_message(example, tmp_path, monkeypatch):
    assert example.expected, f"{example.id}: no text block with the message follows"
    write_specs(tmp_path)
    monkeypatch.chdir(tmp_path / "docs")
    base = MISTAKE_MARK.match(example.text).group(1) or BASE
    Path(base).write_text(with_sections(SPECS[base].text, example.text))
    with pytest.raises(InputError) as refused:
        load_domain([base])
    assert str(refused.value) == example.expected


@pytest.mark.parametrize("example", [e for e in ALL if e.kind == "fragment"],
                         ids=lambda e: e.id)
def test_a_fragment_is_well_formed_yaml(example):
    assert parse_yaml(example.text, example.document) is not None


def test_sections_replace_in_place_and_append():
    base = "# spec: x.yaml\na: 1\nb:\n  - 2\nc: 3\n"
    assert with_sections(base, "# mistake\nb: [9]\nd: 4\n") == "a: 1\nb: [9]\nc: 3\nd: 4\n"
    assert with_sections(base, "# mistake\nc: 1\nc: 2\n") == "a: 1\nb:\n  - 2\nc: 1\nc: 2\n"
