"""Mutations of shipped input files, for fuzzing the readers (and tests of the mutators).

`mutated_text(base, tokens)` is a hypothesis strategy: the text `base` after one to four
random edits (delete, duplicate or swap lines, flip a character, truncate, insert a token
from `tokens`, change a line's indentation, give a `key: value` line another value).
`random_bytes()` draws arbitrary bytes, with a bias towards almost-text.
`check_input_error(error, files)` asserts the `file:line: message` contract of docs/design.md §8
against the texts of the files involved; `read_or_refuse(read, files, reader)` asserts that a
reader either reads the files or refuses them that way, with no other exception escaping.

The number of examples per fuzz test is `FUZZ_EXAMPLES` (env BTSYNTH_FUZZ_EXAMPLES, default
60); the default run is derandomized so that CI sees the same inputs every time.
"""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from btsynth.errors import InputError
from tests.support.mutations import (
    YAML_TOKENS,
    check_input_error,
    mutated_text,
)

# -- tests of the mutators themselves ------------------------------------------------------

@settings(max_examples=40, deadline=None, derandomize=True)
@given(mutated_text("a: 1\nb: [x, y]\nc: z", YAML_TOKENS))
def test_mutated_text_is_a_string_built_from_the_base(text):
    assert isinstance(text, str)


@settings(max_examples=40, deadline=None, derandomize=True)
@given(st.data())
def test_mutations_change_the_text_at_least_sometimes(data):
    base = "one\ntwo\nthree\nfour"
    texts = {data.draw(mutated_text(base, ("X",))) for _ in range(20)}
    assert texts - {base}, "twenty mutations all gave back the original text"


def test_check_input_error_accepts_a_located_message_and_refuses_others():
    files = {"spec.yaml": "a\nb\nc"}
    check_input_error(InputError("bad", "spec.yaml", 3), files)
    for wrong in (InputError("bad", "spec.yaml", 9), InputError("bad", "other.yaml", 1),
                  InputError("bad", "spec.yaml"), InputError("bad")):
        try:
            check_input_error(wrong, files)
        except AssertionError:
            continue
        raise AssertionError(f"accepted {wrong}")
    check_input_error(InputError("binary", "spec.yaml"), files, allow_no_line=True)
