"""Builders: node IDs, ports, names, PPA / RLDC shapes and collapse rules."""

from __future__ import annotations

import pytest

from btsynth.bt.nodes import Category
from btsynth.domain.model import Atom
from btsynth.synth import idioms as build
from tests.support.pick_place import lit, pick_place_spec

SPEC = pick_place_spec()


def test_condition_uses_node_id_ports_and_readable_name():
    node = build.condition(SPEC, Atom("object_at", ("box", "goal")))
    assert (node.kind, node.category) == ("ObjectAt", Category.CONDITION)
    assert node.ports == (("o", "box"), ("l", "goal"))
    assert node.name == "object_at(box, goal)"


def test_negative_literal_is_an_inverter_named_not():
    node = build.literal(SPEC, lit("not hand_empty"))
    assert node.kind == "Inverter" and node.name == "not hand_empty"
    assert node.children == (build.condition(SPEC, Atom("hand_empty")),)
    assert build.literal(SPEC, lit("hand_empty")) == build.condition(SPEC, Atom("hand_empty"))


def test_action_ports_name_and_provenance():
    node = build.action(SPEC, "MoveTo", ("origin", "goal"), meta=(("_step", "2"),))
    assert node.kind == "MoveTo" and node.category is Category.ACTION
    assert node.ports == (("from", "origin"), ("to", "goal"))
    assert node.name == "MoveTo(origin, goal)"
    assert node.meta == (("_skill", "MoveTo"), ("_step", "2"))


def test_wrong_arity_is_refused():
    with pytest.raises(ValueError, match="takes 2 arguments"):
        build.action(SPEC, "MoveTo", ("origin",))


def test_ppa_shape_and_lone_action_collapse():
    post = build.condition(SPEC, Atom("robot_at", ("goal",)))
    move = build.action(SPEC, "MoveTo", ("origin", "goal"))
    pre = build.condition(SPEC, Atom("robot_at", ("origin",)))
    tree = build.ppa(post, [([pre], move), ([], move)])
    assert tree.kind == "ReactiveFallback"
    assert tree.children[0] == post
    assert tree.children[1].kind == "ReactiveSequence"
    assert tree.children[1].children == (pre, move)
    assert tree.children[2] == move  # no ReactiveSequence around a lone action


def test_rldc_goal_first_then_steps_last_first():
    goal = [build.condition(SPEC, Atom("object_at", ("box", "goal")))]
    place = build.action(SPEC, "Place", ("box", "goal"))
    move = build.action(SPEC, "MoveTo", ("origin", "goal"))
    c2 = [build.condition(SPEC, Atom("robot_at", ("goal",))),
          build.condition(SPEC, Atom("holding", ("box",)))]
    c1 = [build.condition(SPEC, Atom("robot_at", ("origin",)))]
    tree = build.rldc(goal, [(c2, place), (c1, move)])
    assert tree.kind == "ReactiveFallback"
    assert [c.kind for c in tree.children] == ["ObjectAt", "ReactiveSequence", "ReactiveSequence"]
    assert tree.children[1].children[-1] == place
    assert tree.children[2].children == tuple(c1) + (move,)


def test_all_of_collapses_a_single_node():
    a = build.condition(SPEC, Atom("hand_empty"))
    b = build.condition(SPEC, Atom("holding", ("box",)))
    assert build.all_of([a]) is a
    both = build.all_of([a, b])
    assert both.kind == "ReactiveSequence" and both.children == (a, b)
    with pytest.raises(ValueError):
        build.all_of([])


def test_with_meta_replaces_existing_keys():
    node = build.with_meta(build.action(SPEC, "Pick", ("box", "origin")),
                           (("_skill", "X"), ("_goal", "holding(box)")))
    assert node.meta == (("_skill", "X"), ("_goal", "holding(box)"))
