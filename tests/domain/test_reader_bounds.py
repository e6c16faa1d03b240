"""Readers are bounded and check what later stages would trip over: YAML alias bombs, PDDL
size, type cycles, empty goals, problem-file features at their line, a broken domain before
a mismatched problem, effect-less skills exported as valid PDDL."""

from __future__ import annotations

import pytest

from btsynth.domain import pddl_loader
from btsynth.domain.load import load_domain
from btsynth.domain.pddl_export import export_pddl, pddl_texts
from btsynth.domain.yaml_tree import MAX_NODES
from btsynth.errors import InputError
from tests.support.spec_examples import HALL_DOMAIN, HALL_PROBLEM, NO_EFFECT


def error_of(tmp_path, domain: str = HALL_DOMAIN, problem: str = HALL_PROBLEM) -> InputError:
    (tmp_path / "domain.pddl").write_text(domain)
    (tmp_path / "problem.pddl").write_text(problem)
    with pytest.raises(InputError) as caught:
        load_domain([str(tmp_path / "domain.pddl"), str(tmp_path / "problem.pddl")])
    return caught.value

BILLION_LAUGHS = """\
domain: bomb
a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]
b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]
c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]
d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]
e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d]
f: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e]
g: &g [*f, *f, *f, *f, *f, *f, *f, *f, *f]
h: &h [*g, *g, *g, *g, *g, *g, *g, *g, *g]
i: &i [*h, *h, *h, *h, *h, *h, *h, *h, *h]
"""


def yaml_error(tmp_path, text: str) -> InputError:
    path = tmp_path / "spec.yaml"
    path.write_text(text)
    with pytest.raises(InputError) as caught:
        load_domain([str(path)])
    return caught.value


def test_a_billion_laughs_is_refused_at_the_alias_that_crosses_the_limit(tmp_path):
    error = yaml_error(tmp_path, BILLION_LAUGHS)
    assert error.file.endswith("spec.yaml") and error.line == 8  # g: 9**7 nodes
    assert f"at most {MAX_NODES:,} YAML nodes" in error.message
    assert "aliases expand it" in error.message


def test_a_few_aliases_are_fine(tmp_path):
    error = yaml_error(tmp_path, BILLION_LAUGHS.split("d:")[0])
    assert "YAML nodes" not in error.message  # refused for what it lacks, not for its size


def test_a_spec_given_an_xml_file_says_so_in_one_short_line(tmp_path):
    tree = "tests/trees/two_rooms_rldc.xml"
    with pytest.raises(InputError) as caught:
        load_domain([tree])
    assert caught.value.line == 1
    assert caught.value.message == ("expected a YAML spec, found XML (a behavior tree given "
                                    "where the domain goes?)")


def test_a_long_value_is_quoted_cut_short(tmp_path):
    spec = open("tests/specs/two_rooms.yaml").read()
    error = yaml_error(tmp_path, spec.replace("domain: two_rooms", "domain: 'a " + "x" * 10_000
                                              + "'"))
    assert error.line == 4 and "found 'a xxxxx" in error.message
    assert len(error.message) < 200 and error.message.endswith("...'")


# -- PDDL size -----------------------------------------------------------------------------

def test_too_many_objects_are_refused_before_parsing(tmp_path, monkeypatch):
    parsed = []
    monkeypatch.setattr(pddl_loader, "_parse", lambda *args: parsed.append(args))
    names = " ".join(f"r{i}" for i in range(pddl_loader.MAX_OBJECTS + 1))
    error = error_of(tmp_path, problem=HALL_PROBLEM.replace("r1 r2 - room", f"{names} - room"))
    assert error.file.endswith("problem.pddl") and error.line == 2
    assert "more than 5,000 objects (found 5,002)" in error.message  # dock is a constant
    assert "reading limit on PDDL objects" in error.message
    assert parsed == []


def test_too_many_initial_facts_are_refused_before_parsing(tmp_path, monkeypatch):
    monkeypatch.setattr(pddl_loader, "MAX_INIT_FACTS", 3)
    facts = " ".join("(open r1)" for _ in range(4))
    error = error_of(tmp_path, problem=HALL_PROBLEM.replace("(open r1))", f"{facts})"))
    assert error.line == 3 and "more than 3 initial facts" in error.message
    assert "reading limit on PDDL initial facts" in error.message


# -- spec checks ---------------------------------------------------------------------------

@pytest.mark.parametrize("types, line", [
    ("(:types place - room room - place)", 3),
    ("(:types place - object\n          room - hall hall - room)", 4),
    ("(:types place - place room - place)", 3),
])
def test_a_type_cycle_is_refused_before_unified_planning_recurses_on_it(tmp_path, types,
                                                                       line):
    error = error_of(tmp_path, HALL_DOMAIN.replace("(:types place - object room - place)", types))
    assert error.file.endswith("domain.pddl") and error.line == line
    assert "the type hierarchy has a cycle" in error.message


def test_an_empty_goal_is_refused_at_its_line(tmp_path):
    error = error_of(tmp_path, problem=HALL_PROBLEM.replace("(:goal (and (at r2) (not (open r1))))",
                                                       "(:goal (and))"))
    assert error.file.endswith("problem.pddl") and error.line == 4
    assert "expected at least one literal in the goal" in error.message


def test_timed_initial_literals_are_named_and_placed_in_the_problem(tmp_path):
    domain, problem = (text.replace("(at ", "(is_at ") for text in (HALL_DOMAIN, HALL_PROBLEM))
    error = error_of(tmp_path, domain, problem.replace("(open r1))", "(at 10 (open r1)))", 1))
    assert error.file.endswith("problem.pddl") and error.line == 3
    assert error.message.startswith("timed initial literals are not supported")


def test_a_broken_domain_is_reported_before_a_problem_for_another_domain(tmp_path):
    broken = HALL_DOMAIN.replace(":parameters (?r - room)", ":parameters (?r - )")
    error = error_of(tmp_path, broken, HALL_PROBLEM.replace("(:domain hall)", "(:domain hull)"))
    assert error.file.endswith("domain.pddl") and error.line == 11
    assert "PDDL syntax error" in error.message




def test_a_skill_without_effects_exports_a_valid_pddl_action(tmp_path):
    spec_file = tmp_path / "waiting.yaml"
    spec_file.write_text(NO_EFFECT)
    spec = load_domain([str(spec_file)])
    domain_text = pddl_texts(spec).domain
    assert " (:action wait\n  :parameters ()\n  :effect (and))" in domain_text
    (domain, problem), _ = export_pddl(spec, str(tmp_path / "out"))
    again = load_domain([domain, problem])  # our reader (unified-planning's) accepts it
    assert [s.name for s in again.skills] == ["wait", "finish"]
    assert again.skill("wait").effects == ()


def test_yaml_specs_have_the_same_object_and_initial_fact_limits(tmp_path, monkeypatch):
    from btsynth import limits

    spec = open("tests/specs/two_rooms.yaml").read()
    rooms = ", ".join(f"r{i}" for i in range(limits.MAX_OBJECTS - 1))  # and room_a, room_b
    error = yaml_error(tmp_path, spec.replace("room: [room_a, room_b]",
                                              f"room: [room_a, room_b, {rooms}]"))
    assert error.line == 7 and "more than 5,000 objects" in error.message
    monkeypatch.setattr(limits, "MAX_INITIAL_FACTS", 1)
    error = yaml_error(tmp_path, spec)
    assert "more than 1 initial facts: the reading limit" in error.message
