"""The hand-built pick-and-place task of `tests.support.pick_place` is consistent."""

from __future__ import annotations

from btsynth.domain.model import Atom
from tests.support.pick_place import pick_place_task


def test_fixture_task_is_consistent():
    task = pick_place_task()
    assert task.describe(task.initial) == "robot_at(origin), object_at(box, origin), hand_empty"
    move = task.skill("MoveTo", ("origin", "goal"))
    assert move.applicable(task.initial)
    assert task.holds(Atom("robot_at", ("goal",)), move.apply(task.initial))
    assert task.bit(Atom("battery_ok")) is True
    assert task.skill("MoveTo", ("origin", "origin")) is None
