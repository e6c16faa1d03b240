"""The YAML spec loader: the whole language of docs/design.md §3."""

from __future__ import annotations

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from btsynth.common import Regime
from btsynth.domain.load import load_domain
from btsynth.domain.model import EQUALITY, Atom, Literal, TypeDecl
from btsynth.domain.names import node_id_of
from btsynth.errors import InputError
from tests.support.spec_examples import DESIGN_EXAMPLE, SMALL


def write(tmp_path, text, name="spec.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def load(tmp_path, text):
    return load_domain([write(tmp_path, text)])


def test_design_example_loads_exactly_as_written(tmp_path):
    spec = load(tmp_path, DESIGN_EXAMPLE)
    assert spec.domain == "pick_and_place"
    assert [t.name for t in spec.types] == ["location", "object"]
    assert [(o.name, o.type) for o in spec.objects] == [
        ("origin", "location"), ("goal", "location"), ("charger", "location"), ("box", "object")]
    assert [p.node_id for p in spec.predicates] == [
        "RobotAt", "ObjectAt", "Holding", "HandEmpty", "BatteryOk"]
    move, pick = spec.skills
    assert (move.name, move.duration, move.cost) == ("MoveTo", 3, 2.0)
    assert [p.name for p in move.parameters] == ["from", "to"]
    assert move.effects == (Literal(Atom("robot_at", ("to",))),
                            Literal(Atom("robot_at", ("from",)), positive=False))
    assert pick.preconditions[1] == Literal(Atom("object_at", ("o", "l")))
    assert pick.preconditions[1].where.line == 21
    assert (pick.duration, pick.cost) == (1, 1.0)
    assert [(f.name, f.effects) for f in pick.failures] == [("grasp_missed", ())]
    assert spec.initial == tuple(sorted(spec.initial))
    assert Atom("object_at", ("box", "origin")) in spec.initial
    assert spec.goal == (Literal(Atom("object_at", ("box", "goal"))),)
    assert spec.contingencies[0].when == (Literal(Atom("battery_ok"), positive=False),)
    takes, drains = spec.disturbances
    assert takes.effects[1] == Literal(Atom("object_at", ("o", "origin")))  # object as constant
    assert drains.parameters == () and drains.preconditions == ()
    assert spec.verify is None


def test_flow_list_pieces_are_rejoined_with_their_column(tmp_path):
    spec = load(tmp_path, SMALL.replace("goal: [at(b)]", "goal: [has(cup,   b), at(b)]"))
    first, second = spec.goal
    assert first.atom == Atom("has", ("cup", "b"))
    assert (first.where.line, first.where.column) == (15, 8)
    assert (second.where.line, second.where.column) == (15, 23)


def test_block_list_and_comma_string_forms(tmp_path):
    text = SMALL.replace("goal: [at(b)]", "goal:\n  - has(cup, b)\n  - at(b)")
    text = text.replace("initial: [at(a), has(cup, a)]", "initial: 'at(a), has(cup, a)'")
    spec = load(tmp_path, text)
    assert [str(lit) for lit in spec.goal] == ["has(cup, b)", "at(b)"]
    assert spec.initial == (Atom("at", ("a",)), Atom("has", ("cup", "a")))
    assert [lit.where.line for lit in spec.goal] == [16, 17]


def test_comma_string_reports_the_column_of_each_atom(tmp_path):
    text = SMALL.replace("initial: [at(a), has(cup, a)]", "initial: at(a), hass(cup, a)")
    with pytest.raises(InputError) as caught:
        load(tmp_path, text)
    assert (caught.value.line, caught.value.column) == (14, 17)


def test_types_as_subtype_maps_and_objects_of_subtypes(tmp_path):
    text = SMALL.replace("types: [room, item]", "types: [room, item, {mug: item}]")
    text = text.replace("  item: [cup]", "  item: [cup]\n  mug: [m1]")
    spec = load(tmp_path, text)
    assert TypeDecl("mug", "item") in spec.types
    text2 = SMALL.replace("types: [room, item]", "types: {room: null, item: null, mug: item}")
    assert load(tmp_path, text2).types == (TypeDecl("room"), TypeDecl("item"),
                                           TypeDecl("mug", "item"))


def test_types_may_be_omitted(tmp_path):
    spec = load(tmp_path, SMALL.replace("types: [room, item]\n", ""))
    assert [t.name for t in spec.types] == ["room", "item"]


def test_node_ids_and_overrides(tmp_path):
    assert node_id_of("robot_at") == "RobotAt"
    assert node_id_of("pick-up") == "PickUp"
    assert node_id_of("move to") == "MoveTo"
    assert node_id_of("MoveTo") == "MoveTo"
    text = SMALL.replace("  at: {r: room}", "  at: {parameters: {r: room}, node_id: RobotIn}")
    text = text.replace("    effects: [at(y), not at(x)]",
                        "    effects: [at(y), not at(x)]\n    node_id: GoTo")
    spec = load(tmp_path, text)
    assert spec.predicate("at").node_id == "RobotIn"
    assert [p.name for p in spec.predicate("at").parameters] == ["r"]
    assert spec.skill("Go").node_id == "GoTo"


def test_yaml_11_booleans_stay_names(tmp_path):
    text = SMALL.replace("room: [a, b]", "room: [a, b, on, yes]")
    spec = load(tmp_path, text)
    assert [o.name for o in spec.objects][:4] == ["a", "b", "on", "yes"]


def test_equality_literals_in_preconditions(tmp_path):
    text = SMALL.replace("preconditions: [at(x)]", "preconditions: [at(x), not =(x, y)]")
    spec = load(tmp_path, text)
    assert spec.skill("Go").preconditions[1] == Literal(Atom(EQUALITY, ("x", "y")), False)


def test_verify_block_failures_probability_and_annotations(tmp_path):
    text = SMALL + """\
verify: {from: all, failures: any, disturbances: none}
disturbances:
  - name: cup_moves
    parameters: {r: room}
    effects: [has(cup, r)]
    probability: 0.25
"""
    text = text.replace("    effects: [at(y), not at(x)]", """\
    effects: [at(y), not at(x)]
    duration: 0
    cost: 2.5
    failures:
      - name: slipped
        effects: [not at(x)]
        probability: 0.1
      - blocked""")
    spec = load(tmp_path, text)
    assert spec.verify == Regime(start="all", failures="any", disturbances="none")
    go = spec.skill("Go")
    assert (go.duration, go.cost) == (0, 2.5)
    assert [(f.name, f.probability) for f in go.failures] == [("slipped", 0.1), ("blocked", None)]
    assert go.failures[0].effects == (Literal(Atom("at", ("x",)), False),)
    assert spec.disturbances[0].probability == 0.25


def test_pddl_files_with_yaml_on_top(tmp_path):
    (tmp_path / "d.pddl").write_text("""\
(define (domain rooms)
  (:requirements :strips :typing)
  (:types room)
  (:predicates (at ?r - room) (lit ?r - room))
  (:action go :parameters (?x - room ?y - room)
    :precondition (at ?x) :effect (and (at ?y) (not (at ?x))))
  (:action switch-on :parameters (?r - room)
    :precondition (at ?r) :effect (lit ?r)))
""")
    (tmp_path / "p.pddl").write_text("""\
(define (problem two) (:domain rooms) (:objects a b - room)
  (:init (at a)) (:goal (and (at b) (lit b))))
""")
    spec = load(tmp_path, """\
pddl: {domain: d.pddl, problem: p.pddl}
predicates:
  lit: {node_id: LightOn}
skills:
  go: {duration: 4, cost: 3, failures: [{name: door_stuck}]}
  switch-on: {node_id: Switch}
contingencies:
  - {name: relight, when: [not lit(a), at(a)], achieve: [lit(a)]}
disturbances:
  - {name: power_cut, parameters: {r: room}, preconditions: [lit(r)], effects: [not lit(r)]}
verify: {from: all}
""")
    assert spec.source.endswith("spec.yaml")
    assert spec.domain == "rooms" and spec.problem == "two"
    assert spec.predicate("lit").node_id == "LightOn"
    assert (spec.skill("go").duration, spec.skill("go").cost) == (4, 3.0)
    assert spec.skill("go").failures[0].name == "door_stuck"
    assert spec.skill("switch-on").node_id == "Switch"
    assert spec.contingencies[0].name == "relight"
    assert spec.disturbances[0].name == "power_cut"
    assert spec.verify.start == "all"


def test_pddl_overlay_refuses_unknown_action(tmp_path):
    (tmp_path / "d.pddl").write_text(
        "(define (domain r) (:predicates (p)) (:action a :parameters () :effect (p)))")
    (tmp_path / "p.pddl").write_text("(define (problem q) (:domain r) (:init) (:goal (p)))")
    path = write(tmp_path, "pddl: {domain: d.pddl, problem: p.pddl}\nskills:\n  b: {cost: 1}\n")
    with pytest.raises(InputError) as caught:
        load_domain([path])
    assert str(caught.value).startswith(f"{path}:3: unknown skill 'b'")


_ATOMS = st.one_of(
    st.builds(lambda r: ("at", (r,)), st.sampled_from(["a", "b"])),
    st.builds(lambda r: ("has", ("cup", r)), st.sampled_from(["a", "b"])))


@settings(max_examples=30, deadline=None)
@given(atoms=st.lists(st.tuples(_ATOMS, st.booleans()), min_size=1, max_size=5),
       form=st.sampled_from(["flow", "block", "string"]), spaces=st.sampled_from(["", " ", "  "]))
def test_every_list_form_reads_the_same_literals(tmp_path_factory, atoms, form, spaces):
    texts = [("" if positive else "not ") + f"{p}({f',{spaces}'.join(args)})"
             for (p, args), positive in atoms]
    if form == "flow":
        goal = "goal: [" + f",{spaces}".join(texts) + "]"
    elif form == "block":
        goal = "goal:\n" + "\n".join(f"  - {t}" for t in texts)
    else:
        goal = "goal: '" + f",{spaces}".join(texts) + "'"
    positives = {(p, args) for (p, args), positive in atoms if positive}
    # contradictory goals are an error of their own (tested elsewhere)
    assume(not any((p, args) in positives for (p, args), positive in atoms if not positive))
    spec = load(tmp_path_factory.mktemp("forms"), SMALL.replace("goal: [at(b)]", goal))
    expected = []
    for (p, args), positive in atoms:
        literal = Literal(Atom(p, args), positive)
        if literal not in expected:
            expected.append(literal)
    assert list(spec.goal) == expected
    assert all(lit.where.line >= 15 for lit in spec.goal)
