"""Every kind of bad spec is an InputError at the exact `file:line`, never a traceback."""

from __future__ import annotations

import subprocess
import sys

import pytest

from btsynth.domain.load import load_domain
from btsynth.errors import InputError
from btsynth_cli.main import main
from tests.support.spec_examples import SMALL


def error_of(tmp_path, text: str | bytes, name: str = "bad.yaml") -> tuple[str, InputError]:
    path = tmp_path / name
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text)
    with pytest.raises(InputError) as caught:
        load_domain([str(path)])
    return str(path), caught.value


def assert_error(tmp_path, text, line, *fragments):
    path, error = error_of(tmp_path, text)
    assert (error.file, error.line) == (path, line), str(error)
    assert str(error).startswith(f"{path}:{line}: ")
    for fragment in fragments:
        assert fragment in error.message, error.message


def test_small_spec_is_valid(tmp_path):
    path = tmp_path / "ok.yaml"
    path.write_text(SMALL)
    assert load_domain([str(path)]).domain == "small"


def test_yaml_syntax_error(tmp_path):
    assert_error(tmp_path, SMALL.replace("goal: [at(b)]", "goal: [at(b)\nextra: 1"), 16,
                 "YAML syntax error")


def test_yaml_syntax_error_bad_indentation(tmp_path):
    assert_error(tmp_path, SMALL.replace("    effects: [at(y), not at(x)]",
                                         "   effects: [at(y), not at(x)]"), 13, "YAML syntax")


def test_duplicate_key(tmp_path):
    text = SMALL.replace("initial:", "  Go:\n    effects: [at(a)]\ninitial:")
    assert_error(tmp_path, text, 14, "duplicate key 'Go'", "first given at line 10")


def test_duplicate_parameter_name(tmp_path):
    assert_error(tmp_path, SMALL.replace("{x: room, y: room}", "{x: room, x: room}"), 11,
                 "duplicate key 'x'")


def test_unknown_predicate(tmp_path):
    assert_error(tmp_path, SMALL.replace("preconditions: [at(x)]", "preconditions: [att(x)]"),
                 12, "unknown predicate 'att'", "expected one of: at, has")


def test_unknown_object(tmp_path):
    assert_error(tmp_path, SMALL.replace("initial: [at(a), has(cup, a)]",
                                         "initial: [at(a),\n  has(mug, a)]"), 15,
                 "unknown object 'mug'")


def test_unknown_type(tmp_path):
    assert_error(tmp_path, SMALL.replace("{x: room, y: room}", "{x: room, y: rum}"), 11,
                 "unknown type 'rum'")


def test_unknown_type_of_objects(tmp_path):
    assert_error(tmp_path, SMALL.replace("  item: [cup]", "  thing: [cup]"), 5,
                 "unknown type 'thing'")


def test_unknown_parameter(tmp_path):
    assert_error(tmp_path, SMALL.replace("effects: [at(y), not at(x)]",
                                         "effects: [at(z), not at(x)]"), 13,
                 "unknown parameter or object 'z'", "a parameter (x, y) or an object")


def test_wrong_arity(tmp_path):
    assert_error(tmp_path, SMALL.replace("goal: [at(b)]", "goal: [at(a, b)]"), 15,
                 "wrong arity", "takes 1 argument(s)", "found 2")


def test_argument_of_wrong_type(tmp_path):
    assert_error(tmp_path, SMALL.replace("goal: [at(b)]", "goal: [at(cup)]"), 15,
                 "argument 'cup'", "type 'item'", "expected type 'room'")


def test_effect_adds_and_deletes_same_atom(tmp_path):
    assert_error(tmp_path, SMALL.replace("effects: [at(y), not at(x)]",
                                         "effects: [at(x), not at(x)]"), 10,
                 "both add and delete 'at(x)'")


def test_two_names_with_one_node_id(tmp_path):
    text = SMALL.replace("  has: {i: item, r: room}", "  has: {i: item, r: room}\n  go: {}")
    assert_error(tmp_path, text, 11, "skill 'Go' and predicate 'go'", "'Go'")


def test_node_id_of_a_builtin_is_refused(tmp_path):
    text = SMALL.replace("  has: {i: item, r: room}", "  has: {i: item, r: room}\n  sequence: {}")
    assert_error(tmp_path, text, 9, "built-in")


@pytest.mark.parametrize("value", ["-1", "1.5", "fast", "true", "1000001", "9" * 30,
                                   "9" * 4300])
def test_bad_duration(tmp_path, value):
    text = SMALL.replace("    preconditions: [at(x)]", f"    duration: {value}\n"
                                                      "    preconditions: [at(x)]")
    assert_error(tmp_path, text, 12, "expected a whole number between 0 and 1,000,000 for the "
                                     "duration of skill 'Go'")


@pytest.mark.parametrize("value", ["-0.5", "cheap", "[1]", ".inf", "-.inf", ".nan", "1e400",
                                   "1e10", "9" * 4300])
def test_bad_cost(tmp_path, value):
    """Infinite, NaN, overflowing and 4,300-digit costs are refused at their line (a
    4,300-digit integer is beyond Python's integer-string conversion limit)."""
    text = SMALL.replace("    preconditions: [at(x)]", f"    cost: {value}\n"
                                                      "    preconditions: [at(x)]")
    path, error = error_of(tmp_path, text)
    assert (error.file, error.line) == (path, 12), str(error)
    assert "expected a number between 0 and 1e+09 for the cost of skill 'Go'" in error.message
    assert len(error.message) < 200  # the value is quoted cut short, not pasted whole


def test_empty_file(tmp_path):
    assert_error(tmp_path, "# nothing here\n", 1, "empty file", "domain")


def test_top_level_not_a_mapping(tmp_path):
    assert_error(tmp_path, "- domain: x\n", 1, "expected a mapping", "found a list")


def test_missing_required_key(tmp_path):
    assert_error(tmp_path, SMALL.replace("goal: [at(b)]\n", ""), 1,
                 "missing required key 'goal'")


def test_unknown_key_lists_the_allowed_ones(tmp_path):
    assert_error(tmp_path, SMALL + "gaol: [at(a)]\n", 16, "unknown key 'gaol'",
                 "allowed keys: domain, types")


def test_unknown_key_in_a_skill(tmp_path):
    assert_error(tmp_path, SMALL.replace("    preconditions:", "    precondition:"), 12,
                 "unknown key 'precondition' in skill 'Go'", "preconditions")


def test_binary_file(tmp_path):
    assert_error(tmp_path, b"domain: x\n\x00\x01\x02", 2, "binary")


def test_not_utf8(tmp_path):
    assert_error(tmp_path, b"domain: x\ntypes: [caf\xe9]\n", 2, "UTF-8", "0xe9")


def test_missing_file(tmp_path):
    path = str(tmp_path / "absent.yaml")
    with pytest.raises(InputError) as caught:
        load_domain([path])
    assert str(caught.value) == f"{path}: no such file"


def test_unbalanced_parentheses(tmp_path):
    assert_error(tmp_path, SMALL.replace("goal: [at(b)]", "goal: [has(cup, b]"), 15,
                 "missing ')'")


def test_negative_atom_in_initial(tmp_path):
    assert_error(tmp_path, SMALL.replace("initial: [at(a), has(cup, a)]",
                                         "initial: [at(a), not has(cup, a)]"), 14,
                 "only true atoms")


def test_cli_reports_file_line_and_exit_2(tmp_path, capsys):
    path = tmp_path / "bad.yaml"
    path.write_text(SMALL.replace("goal: [at(b)]", "goal: [at(cup)]"))
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"{path}:15: argument 'cup'")
    assert "Traceback" not in err


def test_cli_subprocess_has_no_traceback(tmp_path):
    path = tmp_path / "dup.yaml"
    path.write_text(SMALL + "goal: [at(a)]\n")
    done = subprocess.run([sys.executable, "-m", "btsynth_cli", "validate", str(path)],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 2
    assert done.stderr.startswith(f"{path}:16: duplicate key 'goal'")
    assert "Traceback" not in done.stderr and done.stdout == ""


def test_contradictory_goal(tmp_path):
    assert_error(tmp_path, SMALL.replace("goal: [at(b)]", "goal: [at(b), not at(b)]"), 15,
                 "both 'at(b)' and 'not at(b)'")


def test_equality_outside_preconditions(tmp_path):
    assert_error(tmp_path, SMALL.replace("effects: [at(y), not at(x)]",
                                         "effects: [at(y), =(x, y)]"), 13,
                 "equality '=(x, y)' is only allowed in preconditions")


def test_bad_verify_value(tmp_path):
    assert_error(tmp_path, SMALL + "verify:\n  from: everywhere\n", 17,
                 "expected one of init, all for verify: from, found 'everywhere'")


WORLD = "domain: d\n{types}\n{objects}\n{predicates}\nskills: {{}}\ninitial: []\ngoal: [on(a)]\n"


@pytest.mark.parametrize("types, objects, predicates, line, expected", [
    ("types: [thing]", "objects: {thing: [a]}", "predicates:\n  - on(t: thing)", 5,
     "predicates: expected a mapping such as `robot_at: {l: location}`, found a list"),
    ("types: thing", "objects: {thing: [a]}", "predicates: {on: {t: thing}}", 2,
     "types: expected a list such as `[location, object]`, found 'thing'"),
    ("types: [thing]", "objects: [a]", "predicates: {on: {t: thing}}", 3,
     "objects: expected a mapping such as `{location: [kitchen, hall], object: [box]}`, "
     "found a list"),
    ("types: [thing]", "objects: {thing: [a]}", "predicates: {on: [thing]}", 4,
     "the parameters of predicate 'on': expected a mapping such as `{l: location}`, "
     "found a list"),
])
def test_a_wrong_world_form_shows_the_expected_one(tmp_path, types, objects, predicates, line,
                                                   expected):
    text = WORLD.format(types=types, objects=objects, predicates=predicates)
    assert_error(tmp_path, text, line, expected)


@pytest.mark.parametrize("types, line, message", [
    ("  room:\n  item: place\n  place: shelf\n  shelf: place\n", 5,
     "type 'place' is its own ancestor (place -> shelf -> place)"),
    ("  room:\n  item: item\n", 4, "type 'item' is its own ancestor (item -> item)"),
    ("  room:\n  item: place\n  place: nowhere\n", 5,
     "unknown parent type 'nowhere' of type 'place'"),
])
def test_a_type_tree_that_is_not_a_tree_is_refused_at_the_type(tmp_path, types, line, message):
    """Also when the cycle or the unknown parent is met on the way up from an earlier type."""
    assert_error(tmp_path, SMALL.replace("types: [room, item]\n", "types:\n" + types), line,
                 message)
