"""Mutation fuzzing of the readers: damaged texts, and the check that a refusal names a line."""

from __future__ import annotations

import os
import re
from collections.abc import Callable

from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

from btsynth.errors import InputError

FUZZ_EXAMPLES = int(os.environ.get("BTSYNTH_FUZZ_EXAMPLES", "60"))


FUZZ_SETTINGS = settings(max_examples=FUZZ_EXAMPLES, deadline=None,
                         derandomize="BTSYNTH_FUZZ_EXAMPLES" not in os.environ,
                         suppress_health_check=[HealthCheck.too_slow,
                                                HealthCheck.data_too_large],
                         print_blob=True)


YAML_TOKENS = (":", ": ", "- ", "-", "[", "]", "{", "}", ",", "not ", "(", ")", "((", "&a ",
               "*a", "<<: *a", "!!python/object:os.system ", "!!binary ", "'", '"', "#", "\t",
               "~", "null", "1e999", "-1", "0", "true", "on", "robot_at(x)", "p(a, b", "?x",
               "skills:", "goal:", "parameters: {x: nowhere}", "effects: [q]", "\u00e9",
               "\ufeff", "---", "...", "|", ">", "%YAML 1.1", "? ", "\\", "\r", "\x0b")


PDDL_TOKENS = ("(", ")", ":action", ":parameters", ":precondition", ":effect", "?x",
               "- object", "- ", "and", "(and", "not", "(not", "=", "(=", "either",
               ":requirements :adl", ":requirements :strips", ":typing", ":types",
               ":constants", ":objects", ":init", ":goal", "(when", "(forall (?y)", "(or",
               "(exists", ":functions", "(increase", "(define", "(domain x)", "(:domain",
               "(problem", ";", "\u00e9", "-1", "1.5", "?", "\t", "\r", "#", "(:metric")


XML_TOKENS = ("<", ">", "</", "/>", "<Sequence>", "</Sequence>", "<Inverter>", "<Fallback/>",
              'ID="X"', 'ID=""', "&amp;", "&x;", "&#0;", "<!DOCTYPE root [<!ENTITY e 'x'>]>",
              "<![CDATA[x]]>", 'num_attempts="x"', 'success_count="-3"', "<SubTree ID=\"M\"/>",
              "<BehaviorTree ID=\"M\">", "<Action ID=\"Nope\"/>", "<Condition/>",
              "<TreeNodesModel>", "<input_port/>", 'name="', "\"", "'", "=", "<!--",
              "-->", "<?xml version='1.0'?>", "\u00e9", "\t", "_meta=\"1\"",
              "<include path=\"a\"/>")


# values a `key: value` line may get instead of its own (YAML's types, and near-misses)
VALUES = ("[]", "{}", "~", "-1", "0", "1.5", ".inf", ".nan", "1e400", "0x1F", '"x"', "''",
          "[a, b]", "{a: b}", "{a: [b]}", "[[a]]", "true", "robot_at(", "not", "not not p",
          "p(a,, b)", "p()", "9" * 30, "[p(a), not]", "{from: location, from: location}",
          "&x [*x]", "!!str 3", "|\n  text")


SAFE_CHARS = st.characters(blacklist_categories=("Cs",))


@st.composite
def _edit(draw, lines: list[str], tokens: tuple[str, ...]) -> list[str]:
    """One random edit of a list of lines (each without its newline)."""
    if not lines:
        lines = [""]
    kind = draw(st.sampled_from(("delete", "duplicate", "swap", "flip", "truncate", "insert",
                                 "indent", "dedent", "revalue")))
    i = draw(st.integers(0, len(lines) - 1))
    lines = list(lines)
    if kind == "delete" and len(lines) > 1:
        del lines[i]
    elif kind == "duplicate":
        lines.insert(i, lines[i])
    elif kind == "swap":
        j = draw(st.integers(0, len(lines) - 1))
        lines[i], lines[j] = lines[j], lines[i]
    elif kind == "flip" and lines[i]:
        k = draw(st.integers(0, len(lines[i]) - 1))
        lines[i] = lines[i][:k] + draw(SAFE_CHARS) + lines[i][k + 1:]
    elif kind == "truncate":
        k = draw(st.integers(0, len(lines[i])))
        lines = lines[:i] + [lines[i][:k]]
    elif kind == "insert":
        k = draw(st.integers(0, len(lines[i])))
        token = draw(st.sampled_from(tokens) | st.text(SAFE_CHARS, min_size=1, max_size=4))
        lines[i] = lines[i][:k] + token + lines[i][k:]
    elif kind == "indent":
        lines[i] = " " * draw(st.integers(1, 3)) + lines[i]
    elif kind == "dedent":
        lines[i] = lines[i].lstrip(" ")
    elif kind == "revalue" and ": " in lines[i]:
        lines[i] = lines[i][:lines[i].index(": ") + 2] + draw(st.sampled_from(VALUES))
    return lines


@st.composite
def mutated_text(draw, base: str, tokens: tuple[str, ...]) -> str:
    """`base` after one to four random edits."""
    lines = base.split("\n")
    for _ in range(draw(st.integers(1, 4))):
        lines = draw(_edit(lines, tokens))
    return "\n".join(lines)


def random_bytes() -> st.SearchStrategy[bytes]:
    """Arbitrary bytes, and text-like bytes (printable with the odd control or high byte)."""
    texty = st.lists(st.sampled_from(b"abc():-[]{}<>/=\"' \n\t\x00\xff\xc3\xa9"), max_size=80)
    return st.binary(max_size=200) | texty.map(bytes)


def line_count(data: str | bytes) -> int:
    """Lines a reader may name: the newlines plus one (an error at the end of the last line)."""
    return (data.count(b"\n") if isinstance(data, bytes) else data.count("\n")) + 1


def check_input_error(error: InputError, files: dict[str, str | bytes],
                      allow_no_line: bool = False) -> None:
    """`str(error)` is `FILE:LINE: message` for one of `files` (path -> content), with LINE
    a line of that file; `FILE: message` only when `allow_no_line`."""
    text = str(error)
    for path, content in sorted(files.items(), key=lambda kv: -len(kv[0])):
        match = re.fullmatch(re.escape(path) + r":(\d+): (.+)", text, re.DOTALL)
        if match:
            line = int(match.group(1))
            assert 1 <= line <= line_count(content), \
                f"line {line} outside {path} ({line_count(content)} lines): {text}"
            assert match.group(2).strip(), f"empty message: {text!r}"
            return
        if allow_no_line and re.fullmatch(re.escape(path) + r": (.+)", text, re.DOTALL):
            return
    raise AssertionError(f"not 'file:line: message' for any of {sorted(files)}: {text!r}")


def read_or_refuse(read: Callable[[], object], files: dict[str, str | bytes],
                   reader: str) -> None:
    """Call `read` (which reads `files`, path -> content): it returns, or raises an
    InputError that `check_input_error` accepts; any other exception fails the test and
    shows the input."""
    try:
        read()
    except InputError as error:
        check_input_error(error, files)
    except Exception as error:  # noqa: BLE001 - the point of the test: report the input
        shown = "".join(f"\n--- {path} ---\n{content!r}" for path, content in sorted(files.items()))
        raise AssertionError(f"{type(error).__name__} escaped the {reader}: {error}{shown}") \
            from error
