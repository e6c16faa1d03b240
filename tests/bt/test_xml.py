"""BehaviorTree.CPP v4 XML: exact writer bytes, round trips, hand-written trees, errors."""

from __future__ import annotations

import random

import pytest

from btsynth.bt.nodes import Category, Node, control
from btsynth.bt.randtree import random_tree
from btsynth.bt.xml import read_xml, read_xml_text, write_xml
from btsynth.domain.model import Atom
from btsynth.errors import InputError
from btsynth.synth import idioms as build
from tests.support.pick_place import PICK_PLACE_XML, lit, pick_place_spec

SPEC = pick_place_spec()


def small_tree() -> Node:
    post = build.condition(SPEC, Atom("robot_at", ("goal",)))
    move = build.action(SPEC, "MoveTo", ("origin", "goal"), meta=(("_goal", "robot_at(goal)"),))
    return build.ppa(post, [([build.condition(SPEC, Atom("robot_at", ("origin",))),
                              build.literal(SPEC, lit("not holding(box)"))], move)])


def test_writer_output_is_exactly_the_convention():
    assert write_xml(small_tree()) == PICK_PLACE_XML


def test_round_trip_both_ways():
    tree = small_tree()
    assert read_xml_text(write_xml(tree)) == tree
    assert write_xml(read_xml_text(PICK_PLACE_XML)) == PICK_PLACE_XML


@pytest.mark.parametrize("seed", range(40))
def test_random_trees_round_trip(seed):
    tree = random_tree(random.Random(seed), 5 + seed)
    text = write_xml(tree, "T")
    assert read_xml_text(text) == tree
    assert write_xml(read_xml_text(text), "T") == text


def test_special_characters_in_names_survive():
    tree = control("Sequence", Node("HandEmpty", Category.CONDITION, name='a "<&>"\nb'),
                   name="x&y", meta=(("_note", "tab\there"),))
    assert read_xml_text(write_xml(tree)) == tree


HAND_WRITTEN = """<?xml version="1.0"?>
<root main_tree_to_execute="Main" BTCPP_format="4">
  <!-- explicit form, any attribute order, a subtree -->
  <BehaviorTree ID="Main">
    <Fallback name="top">
      <Condition name="at goal" l="goal" ID="RobotAt"/>
      <SubTree ID="Go" _autoremap="false"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="Go">
    <Sequence>
      <Action to="goal" ID="MoveTo" from="origin"/>
      <RetryUntilSuccessful num_attempts="3"><HandEmpty/></RetryUntilSuccessful>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="RobotAt"><input_port name="l"/></Condition>
    <Condition ID="HandEmpty"/>
    <Action ID="MoveTo"><input_port name="from"/><input_port name="to"/></Action>
  </TreeNodesModel>
</root>
"""


def test_hand_written_explicit_form_and_subtrees():
    tree = read_xml_text(HAND_WRITTEN, "hand.xml")
    assert tree.kind == "Fallback" and tree.name == "top"
    at_goal, sub = tree.children
    assert (at_goal.kind, at_goal.ports, at_goal.name) == ("RobotAt", (("l", "goal"),), "at goal")
    assert sub.kind == "SubTree" and sub.ports == (("ID", "Go"),)
    assert sub.meta == (("_autoremap", "false"),)
    move, retry = sub.children[0].children
    assert move.ports == (("from", "origin"), ("to", "goal"))  # model order, not file order
    assert retry.ports == (("num_attempts", "3"),) and retry.children[0].kind == "HandEmpty"
    again = read_xml_text(write_xml(tree))
    assert again == tree


def test_read_xml_from_a_file(tmp_path):
    path = tmp_path / "t.xml"
    path.write_text(PICK_PLACE_XML)
    assert read_xml(path) == small_tree()
    with pytest.raises(InputError, match="no such file"):
        read_xml(tmp_path / "missing.xml")


def _doc(body: str, model: str = '<Condition ID="HandEmpty"/>', fmt: str = 'BTCPP_format="4"'):
    return (f'<root {fmt} main_tree_to_execute="M">\n<BehaviorTree ID="M">\n{body}\n'
            f'</BehaviorTree>\n<TreeNodesModel>{model}</TreeNodesModel>\n</root>\n')


@pytest.mark.parametrize("text, line, message", [
    (_doc("<Sequence>\n<HandEmpty/>\n<Sequence"), 6, "malformed XML"),
    (_doc("<Sequence>\n<Frobnicate/>\n</Sequence>"), 4, "unknown node Frobnicate"),
    (_doc('<Sequence>\n<RobotAt/>\n</Sequence>',
          '<Condition ID="RobotAt"><input_port name="l"/></Condition>'), 4, "missing port 'l'"),
    (_doc('<Sequence>\n<HandEmpty x="1"/>\n</Sequence>'), 4, "has no port 'x'"),
    (_doc("<Inverter>\n<HandEmpty/>\n<HandEmpty/>\n</Inverter>"), 3, "exactly one child"),
    (_doc("<Inverter/>"), 3, "exactly one child"),
    (_doc("<HandEmpty/>", fmt='BTCPP_format="3"'), 1, 'expected BTCPP_format="4"'),
    (_doc('<Parallel success_count="two">\n<HandEmpty/>\n</Parallel>'), 3, "must be an integer"),
    (_doc('<Sequence>\n<SubTree ID="Nope"/>\n</Sequence>'), 4, "no BehaviorTree with ID"),
    (_doc('<Retry>\n<HandEmpty/>\n</Retry>'), 3, "unknown node Retry"),
])
def test_errors_carry_file_and_line(text, line, message):
    with pytest.raises(InputError, match=message) as caught:
        read_xml_text(text, "tree.xml")
    assert caught.value.file == "tree.xml"
    assert caught.value.line == line
    assert str(caught.value).startswith(f"tree.xml:{line}: ")


def test_recursive_subtree_is_refused():
    text = ('<root BTCPP_format="4" main_tree_to_execute="A">'
            '<BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree>'
            '<BehaviorTree ID="B"><SubTree ID="A"/></BehaviorTree></root>')
    with pytest.raises(InputError, match="includes itself"):
        read_xml_text(text, "loop.xml")


def test_writer_refuses_one_kind_with_two_signatures():
    a = Node("RobotAt", Category.CONDITION, ports=(("l", "goal"),))
    b = Node("RobotAt", Category.CONDITION, ports=(("x", "goal"),))
    with pytest.raises(ValueError, match="two different signatures"):
        write_xml(control("Sequence", a, b))


def test_absurdly_deep_nesting_is_an_input_error():
    body = "<Inverter>" * 450 + "<HandEmpty/>" + "</Inverter>" * 450
    with pytest.raises(InputError, match="depth|deeper") as caught:
        read_xml_text(_doc(body), "deep.xml")
    assert caught.value.line == 3
