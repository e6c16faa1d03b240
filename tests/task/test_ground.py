"""Grounding: typed instantiation, equality and static folding, relaxed reachability,
masks, determinism."""

from __future__ import annotations

import dataclasses
import time

import pytest

from btsynth.domain.load import load_domain
from btsynth.domain.model import Atom, Literal, Where
from btsynth.errors import InputError, LimitReached
from btsynth.task.ground import ground
from tests.support.catalogue import ALL_DOMAINS, domain_id, load_task, world_states
from tests.support.spec_examples import DESIGN_EXAMPLE, PICK_AND_PLACE, SMALL, blocksworld_yaml


def spec_of(tmp_path, text, name="spec.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return load_domain([str(path)])


def names(task):
    return [s.name for s in task.skills]


def atoms_of(task, mask):
    return {a for i, a in enumerate(task.atoms) if mask >> i & 1}


def test_design_example(tmp_path):
    task = ground(spec_of(tmp_path, DESIGN_EXAMPLE))
    # nothing places the box at the goal: its goal atom can never become true
    assert task.goal_impossible and not task.goal_holds(task.initial)
    assert Atom("object_at", ("box", "goal")) not in task.atoms
    assert names(task)[:3] == ["MoveTo(charger, charger)", "MoveTo(charger, goal)",
                               "MoveTo(charger, origin)"]
    assert names(task)[-1] == "Pick(box, origin)"  # the box is never anywhere else
    assert len(task.skills) == 10 and task.stat("instantiated_skills") == 12
    takes = [d for d in task.disturbances if d.name == "human_takes_box"]
    assert [d.label for d in takes] == ["human_takes_box(box, origin)"]
    # l = origin aliases the two effects: the add wins, as in PDDL
    assert takes[0].delete == 0 and atoms_of(task, takes[0].add) == {
        Atom("object_at", ("box", "origin"))}
    assert [c.name for c in task.contingencies] == ["recharge"]


def test_complete_example_masks(tmp_path):
    task = ground(spec_of(tmp_path, PICK_AND_PLACE))
    assert not task.goal_impossible
    assert list(task.atoms) == sorted(task.atoms)
    move = task.skill("MoveTo", ("origin", "goal"))
    assert atoms_of(task, move.pre_pos) == {Atom("robot_at", ("origin",)), Atom("battery_ok")}
    assert atoms_of(task, move.add) == {Atom("robot_at", ("goal",))}
    assert atoms_of(task, move.delete) == {Atom("robot_at", ("origin",))}
    assert move.duration == 3 and move.cost == 2.0
    pick = task.skill("Pick", ("box", "origin"))
    assert [f.name for f in pick.failures] == ["grasp_missed"]
    assert pick.failures[0].add == pick.failures[0].delete == 0
    state = move.apply(task.initial)
    assert task.holds(Atom("robot_at", ("goal",)), state)
    assert not task.holds(Atom("robot_at", ("origin",)), state)
    assert atoms_of(task, task.goal_pos) == {Atom("object_at", ("box", "goal"))}
    charge = task.skill("Charge", ())
    assert charge is not None and charge.name == "Charge"
    recharge = task.contingencies[0]
    assert recharge.triggered(task.initial & ~task.bit(Atom("battery_ok")))
    assert not recharge.triggered(task.initial)


STATIC = SMALL.replace("  has: {i: item, r: room}", "  has: {i: item, r: room}\n"
                       "  door: {x: room, y: room}").replace(
    "preconditions: [at(x)]", "preconditions: [at(x), door(x, y)]").replace(
    "initial: [at(a), has(cup, a)]", "initial: [at(a), has(cup, a), door(a, b)]")


def test_static_atoms_are_folded(tmp_path):
    task = ground(spec_of(tmp_path, STATIC))
    # door(x, y) is static: true only for (a, b); every other Go is removed
    assert names(task) == ["Go(a, b)"]
    assert task.static_true == {Atom("door", ("a", "b")), Atom("has", ("cup", "a"))}
    assert task.atoms == (Atom("at", ("a",)), Atom("at", ("b",)))
    assert task.bit(Atom("door", ("a", "b"))) is True
    assert task.bit(Atom("door", ("b", "a"))) is False
    assert task.skills[0].pre_pos == task.bit(Atom("at", ("a",)))  # door folded away


def test_literals_mask(tmp_path):
    task = ground(spec_of(tmp_path, STATIC))
    at_a, at_b = task.bit(Atom("at", ("a",))), task.bit(Atom("at", ("b",)))
    door_ab, door_ba = Literal(Atom("door", ("a", "b"))), Literal(Atom("door", ("b", "a")))
    assert task.literals_mask([Literal(Atom("at", ("a",))), door_ab,
                               Literal(Atom("at", ("b",)), False)]) == (at_a, at_b)
    assert task.literals_mask([door_ba]) is None  # false forever
    assert task.literals_mask([Literal(door_ab.atom, False)]) is None  # true forever
    assert task.literals_mask([Literal(door_ba.atom, False)]) == (0, 0)
    assert task.literals_mask([Literal(Atom("at", ("a",))),
                               Literal(Atom("at", ("a",)), False)]) is None
    assert task.literals_mask([Literal(Atom("=", ("a", "a")))]) == (0, 0)
    assert task.literals_mask([Literal(Atom("=", ("a", "b")))]) is None


def test_equality_is_folded(tmp_path):
    text = SMALL.replace("preconditions: [at(x)]", "preconditions: [at(x), not =(x, y)]")
    task = ground(spec_of(tmp_path, text))
    assert names(task) == ["Go(a, b)", "Go(b, a)"]
    same = SMALL.replace("preconditions: [at(x)]", "preconditions: [at(x), =(x, y)]")
    assert names(ground(spec_of(tmp_path, same))) == ["Go(a, a)"]


def test_subtypes_and_shared_objects(tmp_path):
    text = SMALL.replace("types: [room, item]", "types: [room, item, {lab: room}]").replace(
        "  room: [a, b]", "  room: [a, b]\n  lab: [c]")
    task = ground(spec_of(tmp_path, text))
    assert {s.args for s in task.skills} == {(x, y) for x in "abc" for y in "abc"}


def test_reachability_prunes_what_can_never_happen(tmp_path):
    text = SMALL.replace("initial: [at(a), has(cup, a)]", "initial: [has(cup, a)]") + """\
disturbances:
  - name: teleport
    parameters: {r: room}
    preconditions: [has(cup, r)]
    effects: [at(r)]
"""
    task = ground(spec_of(tmp_path, text))
    # nobody is anywhere at first; the disturbance puts the robot where the cup is
    assert [d.label for d in task.disturbances] == ["teleport(a)"]
    assert "Go(a, b)" in names(task) and task.initial == 0
    without = ground(spec_of(tmp_path, text.split("disturbances:")[0], "plain.yaml"))
    assert without.skills == () and without.goal_impossible


def test_failure_outcomes_count_for_reachability(tmp_path):
    text = SMALL.replace("    effects: [at(y), not at(x)]", """\
    effects: [at(y), not at(x)]
    failures:
      - {name: dropped, effects: ["not has(cup, x)"]}""").replace(
        "goal: [at(b)]", "goal: [at(b), not has(cup, a)]")
    task = ground(spec_of(tmp_path, text))
    assert not task.goal_impossible
    go = task.skill("Go", ("a", "b"))
    assert atoms_of(task, go.failures[0].delete) == {Atom("has", ("cup", "a"))}


def test_contingency_that_never_triggers_is_dropped(tmp_path):
    text = SMALL.replace("  has: {i: item, r: room}", "  has: {i: item, r: room}\n  ok: {}") \
        .replace("initial: [at(a),", "initial: [ok, at(a),") \
        + "contingencies:\n  - {name: fix, when: [not ok], achieve: [ok]}\n"
    assert ground(spec_of(tmp_path, text)).contingencies == ()


def test_contingency_that_can_never_achieve_is_an_error(tmp_path):
    text = SMALL + "contingencies:\n  - {name: fix, when: [at(a)], achieve: [has(cup, b)]}\n"
    with pytest.raises(InputError) as caught:
        ground(spec_of(tmp_path, text))
    assert caught.value.line == 17 and "can never achieve has(cup, b)" in caught.value.message


def test_lifted_add_and_delete_of_one_atom_is_an_error_at_the_skill(tmp_path):
    spec = spec_of(tmp_path, SMALL)
    go = spec.skill("Go")
    bad = dataclasses.replace(go, effects=(Literal(Atom("at", ("y",))),
                                           Literal(Atom("at", ("y",)), False)))
    with pytest.raises(InputError) as caught:
        ground(dataclasses.replace(spec, skills=(bad,)))
    assert (caught.value.file, caught.value.line) == (go.where.file, 10)


def test_deterministic(tmp_path):
    first = ground(spec_of(tmp_path, PICK_AND_PLACE))
    second = ground(spec_of(tmp_path, PICK_AND_PLACE, "again.yaml"))
    assert first.atoms == second.atoms
    assert [(s.name, s.pre_pos, s.add, s.delete) for s in first.skills] == \
           [(s.name, s.pre_pos, s.add, s.delete) for s in second.skills]


def test_blocksworld_12_blocks(tmp_path):
    task = ground(spec_of(tmp_path, blocksworld_yaml(12)))
    n = 12
    assert len(task.atoms) == n * (n - 1) + 3 * n + 1
    assert len(task.skills) == 2 * n + 2 * n * (n - 1)
    assert task.skills[0].name == "pick_up(b0)"


@pytest.mark.parametrize("paths", ALL_DOMAINS, ids=[domain_id(p) for p in ALL_DOMAINS])
def test_every_fluent_is_changed_and_masks_stay_in_range(paths):
    task = load_task(paths)
    width = 1 << len(task.atoms)
    changed = 0
    for s in task.skills:
        assert not s.add & s.delete and not s.pre_pos & s.pre_neg
        assert max(s.pre_pos, s.pre_neg, s.add, s.delete) < width
        changed |= s.add | s.delete
        for f in s.failures:
            changed |= f.add | f.delete
    for d in task.disturbances:
        changed |= d.add | d.delete
    assert changed == width - 1  # an atom nothing changes would have been folded as static
    assert task.initial < width and not task.static_true & set(task.atoms)
    assert len(world_states(task)) >= 1


def test_where_is_kept_for_errors(tmp_path):
    spec = spec_of(tmp_path, SMALL)
    assert spec.skill("Go").where == Where(spec.source, 10, 3)


def test_grounding_draws_on_the_deadline(tmp_path):
    """40 blocks: 1,600 bindings of stack(x, y). With no time left, grounding stops
    (LimitReached, naming `timeout`) instead of instantiating them all."""
    spec = spec_of(tmp_path, blocksworld_yaml(40))
    with pytest.raises(LimitReached, match="`timeout` ran out while grounding skill") as caught:
        ground(spec, deadline=time.monotonic() - 1)
    assert caught.value.limit == "timeout"
