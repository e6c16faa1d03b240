"""PDDL domain + problem through unified-planning's reader: STRIPS, typing, negative
preconditions, equality, constants; everything else refused by name at its line."""

from __future__ import annotations

import pytest

from btsynth.domain.load import load_domain
from btsynth.domain.model import EQUALITY, Atom, Literal, TypeDecl
from btsynth.errors import InputError
from tests.support.catalogue import PDDL_PAIRS, domain_id
from tests.support.spec_examples import HALL_DOMAIN, HALL_PROBLEM


def pair(tmp_path, domain=HALL_DOMAIN, problem=HALL_PROBLEM):
    d, p = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    d.write_text(domain)
    p.write_text(problem)
    return str(d), str(p)


def error_of(tmp_path, domain=HALL_DOMAIN, problem=HALL_PROBLEM) -> InputError:
    with pytest.raises(InputError) as caught:
        load_domain(pair(tmp_path, domain, problem))
    return caught.value


def test_strips_with_typing_negation_equality_and_constants(tmp_path):
    spec = load_domain(pair(tmp_path))
    assert (spec.domain, spec.problem) == ("hall", "hall-1")
    assert TypeDecl("room", "place") in spec.types
    assert {(o.name, o.type) for o in spec.objects} == {("dock", "place"), ("r1", "room"),
                                                        ("r2", "room")}
    go = spec.skill("go")
    assert [p.name for p in go.parameters] == ["from", "to"]  # ?from -> from
    assert Literal(Atom(EQUALITY, ("from", "to")), positive=False) in go.preconditions
    assert spec.skill("shut").preconditions[0] == Literal(Atom("at", ("dock",)))
    assert go.where.line == 6 and spec.predicate("open").where.line == 5
    assert spec.initial == (Atom("at", ("dock",)), Atom("open", ("r1",)))
    assert spec.goal == (Literal(Atom("at", ("r2",))), Literal(Atom("open", ("r1",)), False))


def test_node_ids_from_pddl_names(tmp_path):
    spec = load_domain(pair(tmp_path, HALL_DOMAIN.replace("shut", "shut-door")))
    assert spec.skill("shut-door").node_id == "ShutDoor"


@pytest.mark.parametrize("paths", PDDL_PAIRS, ids=[domain_id(p) for p in PDDL_PAIRS])
def test_shipped_pddl_pairs_load(paths):
    spec = load_domain([str(p) for p in paths])
    assert spec.skills and spec.goal


@pytest.mark.parametrize("requirement,name", [
    (":numeric-fluents", "numeric fluents"), (":durative-actions", "durative actions"),
    (":derived-predicates", "derived predicates"),
    (":disjunctive-preconditions", "disjunctive preconditions"), (":adl", "ADL"),
    (":universal-preconditions", "universal quantifiers"), (":action-costs", "action costs")])
def test_unsupported_requirements_are_refused_by_name(tmp_path, requirement, name):
    domain = HALL_DOMAIN.replace(":equality)", f":equality\n    {requirement})")
    error = error_of(tmp_path, domain)
    assert error.line == 3 and error.file.endswith("domain.pddl")
    assert name in error.message and "not supported" in error.message


def test_unknown_requirement(tmp_path):
    error = error_of(tmp_path, HALL_DOMAIN.replace(":equality", ":equality :telepathy"))
    assert error.line == 2 and "unknown PDDL requirement ':telepathy'" in error.message


def test_undeclared_conditional_effect_is_refused_at_its_line(tmp_path):
    domain = HALL_DOMAIN.replace("    :effect (not (open ?r))))",
                            "    :effect (when (at dock) (not (open ?r)))))")
    error = error_of(tmp_path, domain)
    assert "conditional effects are not supported" in error.message
    assert error.line == 13


def test_declared_conditional_effect_is_still_refused_at_its_line(tmp_path):
    # `:conditional-effects` is accepted for forall deletes (tests/domain/test_quantified.py);
    # a `when` is still a conditional effect btsynth does not model
    domain = HALL_DOMAIN.replace(":equality)", ":equality :conditional-effects)").replace(
        "    :effect (not (open ?r))))", "    :effect (when (at dock) (not (open ?r)))))")
    error = error_of(tmp_path, domain)
    assert error.file.endswith("domain.pddl") and error.line == 13
    assert "conditional effects are not supported" in error.message


def test_undeclared_disjunction_is_refused(tmp_path):
    domain = HALL_DOMAIN.replace("(and (at dock) (open ?r))", "(or (at dock) (open ?r))")
    error = error_of(tmp_path, domain)
    assert "disjunctive preconditions" in error.message and error.line == 12


def test_numeric_fluents_are_refused(tmp_path):
    domain = HALL_DOMAIN.replace("  (:action go", "  (:functions (fuel))\n  (:action go")
    assert "numeric fluents" in error_of(tmp_path, domain).message


def test_syntax_error_in_domain_has_file_and_line(tmp_path):
    error = error_of(tmp_path, HALL_DOMAIN.replace("(open ?r - room))", "(open ?r - room)"))
    assert error.file.endswith("domain.pddl") and error.line == 5
    assert "PDDL syntax error: section ':predicates' is not closed" in error.message


def test_syntax_error_inside_a_section_has_its_line(tmp_path):
    broken = HALL_DOMAIN.replace(":parameters (?r - room)", ":parameters (?r - )")
    error = error_of(tmp_path, broken)
    assert error.file.endswith("domain.pddl") and error.line == 11
    assert "PDDL syntax error" in error.message


def test_syntax_error_in_problem_has_file_and_line(tmp_path):
    error = error_of(tmp_path, problem=HALL_PROBLEM.replace("(:init (at dock)", "(:init (at dock"))
    assert error.file.endswith("problem.pddl") and error.line == 3
    assert "':init' is not closed" in error.message


def test_undefined_type_has_a_line(tmp_path):
    error = error_of(tmp_path, HALL_DOMAIN.replace("(open ?r - room)", "(open ?r - rooom)"))
    assert error.file.endswith("domain.pddl") and error.line == 5
    assert "rooom" in error.message


def test_problem_for_another_domain(tmp_path):
    error = error_of(tmp_path, problem=HALL_PROBLEM.replace("(:domain hall)", "(:domain hull)"))
    assert error.line == 1 and "'hull'" in error.message


def test_a_pddl_domain_alone_is_refused(tmp_path):
    domain, _ = pair(tmp_path)
    with pytest.raises(InputError) as caught:
        load_domain([domain])
    assert "problem file" in caught.value.message


def test_parameter_shadowing_a_constant_is_refused(tmp_path):
    domain = HALL_DOMAIN.replace("(?r - room)", "(?dock - room)").replace(
        "(open ?r))\n    :effect (not (open ?r))", "(open ?dock))\n    :effect (not (open ?dock))")
    error = error_of(tmp_path, domain)
    assert "parameter and a constant both named 'dock'" in error.message and error.line == 10
