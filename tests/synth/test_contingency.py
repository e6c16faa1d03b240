"""Contingencies to the left of the mission (method step 4)."""

from __future__ import annotations

import dataclasses
from functools import cache

from btsynth.bt.nodes import Status, control
from btsynth.domain.load import load_domain
from btsynth.domain.model import Atom, Literal
from btsynth.synth import idioms as build
from btsynth.synth.backchain.contingency import plan_recoveries, with_contingencies
from btsynth.synth.backchain.expander import synthesize
from btsynth.synth.backchain.reachability import Budget, mutexes
from btsynth.task.ground import ground
from btsynth.task.regime import Regime
from btsynth.verify.verifier import verify
from tests.support.catalogue import REPO

PICK_PLACE = str(REPO / "domains" / "pick_place.yaml")
DOORS = str(REPO / "domains" / "doors.yaml")


@cache
def task_of(path: str):
    return ground(load_domain([path]))


def test_contingencies_go_left_of_the_mission_in_spec_order():
    task = task_of(PICK_PLACE)
    spec = task.spec
    mission = build.condition(spec, Atom("object_at", ("box", "goal")))
    asked = []

    def recover(achieve):
        asked.append(achieve)
        return control("AlwaysFailure", name=f"recover {achieve[0]}")

    tree = with_contingencies(task, spec, mission, recover)
    assert asked == [(Literal(Atom("battery_ok")),)]
    assert tree.kind == "ReactiveSequence"
    assert tree.children[-1] == mission
    branch = tree.children[0]
    assert branch.kind == "ReactiveFallback" and branch.meta_value("_contingency") == "recharge"
    trigger, recovery = branch.children
    # SUCCESS (mission may go on) unless the trigger `not battery_ok` holds: one literal is
    # checked as its opposite, not as Inverter(Inverter(BatteryOk))
    assert trigger.kind == "BatteryOk" and trigger.name == "battery_ok"
    assert recovery.name == "recover battery_ok"


def test_no_contingencies_leaves_the_mission_alone():
    task = task_of(str(REPO / "tests" / "specs" / "sussman.yaml"))
    mission = control("AlwaysSuccess", name="m")
    assert with_contingencies(task, task.spec, mission, lambda a: 1 / 0) is mission


def test_recovery_steps_reach_the_achieve_literals_from_every_trigger_state():
    task = task_of(PICK_PLACE)
    (recharge,) = plan_recoveries(task, mutexes(task), Budget(100_000, None))
    assert recharge.name == "recharge"
    for robot_at in ("origin", "shelf", "goal", "charger"):
        away = task.bit(Atom("battery_ok")) | task.bit(Atom("robot_at", ("origin",)))
        state = task.initial & ~away
        state |= task.bit(Atom("robot_at", (robot_at,)))
        for _ in range(3):
            decision = recharge.decide(state)
            if decision is None:
                break
            state = task.skills[decision.skill].apply(state)
        assert task.holds(Atom("battery_ok"), state)


def _low_battery(task):
    return dataclasses.replace(task, initial=task.initial & ~task.bit(Atom("battery_ok")))


def test_mission_converges_after_a_recharge_first():
    task = task_of(PICK_PLACE)
    tree = synthesize(task).tree
    low = _low_battery(task)
    assert verify(low, tree, Regime("init", "none", "none")).converges
    assert verify(low, tree, Regime("init", "declared", "declared")).converges


def test_behaviortree_cpp_recharges_before_the_mission():
    import pytest
    pytest.importorskip("behaviortreepy")
    from btsynth.sim.btcpp import BtcppEngine

    task = _low_battery(task_of(PICK_PLACE))
    session = BtcppEngine(synthesize(task).tree, task, Regime("init", "none", "none")).session()
    world, events = task.initial, []
    for _ in range(200):
        status, world, happened, _ = session.tick(world, lambda weights: 0)
        events.extend(e for e in happened if e.endswith("started"))
        if status != Status.RUNNING:
            break
    assert status == Status.SUCCESS and task.goal_holds(world)
    assert events[:2] == ["MoveTo(origin, charger): started", "Charge: started"]


def test_doors_relocalize_contingency_converges_with_disturbances():
    task = task_of(DOORS)
    result = synthesize(task)
    assert result.tree.children[0].meta_value("_contingency") == "relocalize"
    assert verify(task, result.tree, Regime("init", "declared", "declared")).converges
