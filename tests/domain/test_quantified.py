"""Deletes over every object (`not at(r, _)`, PDDL `forall`) and `x != y` preconditions:
grounding equals the hand-expanded spec, PDDL round trips, every planner sees the same domain,
and misuse is an InputError at file:line."""

from __future__ import annotations

import pytest

from btsynth.domain.load import load_domain
from btsynth.domain.model import EQUALITY, Atom, Literal
from btsynth.domain.pddl_export import export_pddl
from btsynth.domain.up_bridge import to_problem
from btsynth.errors import InputError
from btsynth.task.ground import ground
from tests.support.catalogue import HOUSEHOLD

LIFTED = """\
domain: rooms
types: [room, robot]
objects: {room: [a, b, c], robot: [r]}
predicates:
  at: {x: robot, y: room}
  visited: {y: room}
skills:
  Go:
    parameters: {x: robot, from: room, to: room}
    preconditions: [at(x, from), from != to]
    effects: [not at(x, _), at(x, to), visited(to)]
    cost: 2
initial: [at(r, a)]
goal: [visited(c), at(r, b)]
"""

# the same domain written out: one skill per destination, each deleting every other room
EXPANDED = """\
domain: rooms
types: [room, robot]
objects: {room: [a, b, c], robot: [r]}
predicates:
  at: {x: robot, y: room}
  visited: {y: room}
skills:
  Go:
    parameters: {x: robot, from: room, to: room}
    preconditions: [at(x, from), not =(from, to)]
    effects: [not at(x, a), not at(x, b), not at(x, c), at(x, to), visited(to)]
    cost: 2
initial: [at(r, a)]
goal: [visited(c), at(r, b)]
"""


def spec_of(tmp_path, text: str, name: str = "spec.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return load_domain([str(path)])


def ground_view(task, with_costs: bool = True):
    """A ground task as plain data, skill names compared case-blind (PDDL lower-cases).
    Costs are not part of PDDL (they stay in the spec)."""
    return (task.atoms, task.initial, task.goal_pos, task.goal_neg,
            tuple((s.skill.lower(), s.args, s.pre_pos, s.pre_neg, s.add, s.delete,
                   s.cost if with_costs else None) for s in task.skills))


def test_inequality_reads_as_negated_equality(tmp_path):
    spec = spec_of(tmp_path, LIFTED)
    assert spec.skill("Go").preconditions[1] == Literal(Atom(EQUALITY, ("from", "to")), False)
    assert str(spec.skill("Go").preconditions[1]) == "from != to"


def test_grounding_equals_the_hand_expanded_spec(tmp_path):
    lifted = ground(spec_of(tmp_path, LIFTED, "lifted.yaml"))
    expanded = ground(spec_of(tmp_path, EXPANDED, "expanded.yaml"))
    assert ground_view(lifted) == ground_view(expanded)
    go_ab = lifted.skill("Go", ("r", "a", "b"))
    assert go_ab is not None and lifted.skill("Go", ("r", "a", "a")) is None  # from != to
    # the add wins over the delete of the same atom: at(r, b) is added, at(r, a) deleted
    assert lifted.holds(Atom("at", ("r", "b")), go_ab.apply(lifted.initial))
    assert not lifted.holds(Atom("at", ("r", "a")), go_ab.apply(lifted.initial))


def test_export_pddl_writes_forall_and_reads_it_back(tmp_path):
    spec = spec_of(tmp_path, LIFTED)
    (domain, problem), _ = export_pddl(spec, str(tmp_path / "pddl"))
    text = (tmp_path / "pddl" / "domain.pddl").read_text()
    assert "(forall (" in text and "(not (= ?from ?to))" in text
    # PDDL puts forall effects under :conditional-effects
    assert " (:requirements :strips :typing :negative-preconditions :equality" \
        " :conditional-effects)\n" in text
    back = load_domain([domain, problem])
    assert [str(e) for e in back.skill("go").effects if not e.positive] == ["not at(x, _)"]
    assert ground_view(ground(back), False) == ground_view(ground(spec), False)


def test_unified_planning_sees_the_quantified_delete(tmp_path):
    problem = to_problem(spec_of(tmp_path, LIFTED))
    effects = problem.action("Go").effects
    quantified = [e for e in effects if e.is_forall()]
    assert len(quantified) == 1 and quantified[0].value.is_false()
    assert "FORALL_EFFECTS" in problem.kind.features


@pytest.mark.parametrize("engine", ["fast-downward", "pyperplan"])
def test_every_planner_solves_the_lifted_domain(tmp_path, engine):
    from btsynth.synth.planner.up_planner import plan

    task = ground(spec_of(tmp_path, LIFTED))
    found = plan(task, engine=engine, timeout=60)
    state = task.initial
    for step in found.steps:
        assert step.applicable(state)
        state = step.apply(state)
    assert task.goal_holds(state)


@pytest.mark.parametrize("old, new, line, fragment", [
    ("effects: [not at(x, _), at(x, to)", "effects: [not at(x, _), at(x, _)", 11,
     "found the add 'at(x, _)'"),
    ("preconditions: [at(x, from), from != to]", "preconditions: [at(x, _), from != to]", 10,
     "only allowed in deletes"),
    ("goal: [visited(c), at(r, b)]", "goal: [visited(_), at(r, b)]", 14,
     "only allowed in deletes"),
    ("from != to]", "from != to != c]", 10, "expected 'x != y'"),
    ("from != to]", "from != _]", 10, "expected 'x != y'"),
    ("from != to]", "from != room9]", 10, "unknown parameter or object 'room9'"),
])
def test_misuse_is_reported_at_its_line(tmp_path, old, new, line, fragment):
    assert old in LIFTED
    path = tmp_path / "bad.yaml"
    path.write_text(LIFTED.replace(old, new))
    with pytest.raises(InputError) as caught:
        load_domain([str(path)])
    assert (caught.value.file, caught.value.line) == (str(path), line), str(caught.value)
    assert fragment in caught.value.message


PDDL_DOMAIN = """\
(define (domain rooms)
 (:requirements :strips :typing :negative-preconditions :equality)
 (:types room robot)
 (:predicates (at ?x - robot ?y - room) (visited ?y - room))
 (:action go
  :parameters (?x - robot ?from - room ?to - room)
  :precondition (and (at ?x ?from) (not (= ?from ?to)))
  :effect (and EFFECT (at ?x ?to) (visited ?to))))
"""
PDDL_PROBLEM = """\
(define (problem p) (:domain rooms)
 (:objects a b c - room r - robot)
 (:init (at r a))
 (:goal (and (visited c) (at r b))))
"""


@pytest.mark.parametrize("effect, fragment", [
    ("(forall (?y - room) (at ?x ?y))", "only deletes may be quantified"),
    ("(forall (?y - hall) (not (at ?x ?y)))", "only a variable of the predicate's own type"),
])
def test_pddl_forall_misuse_is_refused_with_its_line(tmp_path, effect, fragment):
    domain, problem = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    domain.write_text(PDDL_DOMAIN.replace("EFFECT", effect)
                      .replace("(:types room robot)", "(:types hall - room room robot - object)"))
    problem.write_text(PDDL_PROBLEM)
    with pytest.raises(InputError) as caught:
        load_domain([str(domain), str(problem)])
    assert (caught.value.file, caught.value.line) == (str(domain), 5), str(caught.value)
    assert fragment in caught.value.message


@pytest.mark.parametrize("requirements", [":equality", ":equality :conditional-effects"])
def test_pddl_forall_delete_reads_as_the_yaml_form(tmp_path, requirements):
    domain, problem = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    domain.write_text(PDDL_DOMAIN.replace("EFFECT", "(forall (?y - room) (not (at ?x ?y)))")
                      .replace(":equality", requirements))
    problem.write_text(PDDL_PROBLEM)
    from_pddl = ground(load_domain([str(domain), str(problem)]))
    from_yaml = ground(spec_of(tmp_path, LIFTED))
    assert ground_view(from_pddl, False) == ground_view(from_yaml, False)


def test_pddl_when_effect_is_refused_at_its_line_with_conditional_effects(tmp_path):
    domain, problem = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    domain.write_text(PDDL_DOMAIN.replace("EFFECT", "(when (visited ?to) (not (visited ?from)))")
                      .replace(":equality", ":equality :conditional-effects"))
    problem.write_text(PDDL_PROBLEM)
    with pytest.raises(InputError) as caught:
        load_domain([str(domain), str(problem)])
    assert (caught.value.file, caught.value.line) == (str(domain), 8), str(caught.value)
    assert "conditional effects are not supported" in caught.value.message


@pytest.mark.slow
def test_household_round_trips_through_export_pddl(tmp_path):
    spec = load_domain([str(HOUSEHOLD)])
    (domain, problem), _ = export_pddl(spec, str(tmp_path / "pddl"))
    assert ":conditional-effects" in (tmp_path / "pddl" / "domain.pddl").read_text()
    back = ground(load_domain([domain, problem]))
    assert ground_view(back, False) == ground_view(ground(spec), False)
