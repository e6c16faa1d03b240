"""One budget for every phase: compiling the tree, enumerating states for covering plans,
the verification and the search of every robust round stop at the deadline (LimitReached,
exit 1), instead of running outside it."""

from __future__ import annotations

import time

import pytest

from btsynth.bt.nodes import Category, Node, control, size
from btsynth.errors import LimitReached
from btsynth.sim.tick import compile_tree
from btsynth.synth import generate as gen
from btsynth.synth.planner import method as planner_method
from btsynth.synth.robust.loop import synthesize_robust
from btsynth.task.regime import Regime
from btsynth.task.statespace import recoverable
from btsynth.verify.verifier import verify
from tests.support.catalogue import load_task, spec_path

PASSED = -1.0  # seconds from now: a deadline already behind us


@pytest.fixture(scope="module")
def two_rooms():
    return load_task((spec_path("two_rooms"),))


def big_tree(leaves: int = 3000) -> Node:
    leaf = Node("RobotAt", Category.CONDITION, ports=(("r", "room_b"),))
    return control("Fallback", *(control("Inverter", leaf) for _ in range(leaves)))


def test_compiling_a_large_tree_stops_at_the_deadline(two_rooms):
    tree = big_tree()
    assert size(tree) > 4096
    with pytest.raises(LimitReached, match="ran out while compiling the tree"):
        compile_tree(tree, two_rooms, deadline=time.monotonic() + PASSED)
    compile_tree(tree, two_rooms, deadline=time.monotonic() + 3600)  # in time: compiles


def test_verify_counts_compiling_in_its_timeout(two_rooms):
    with pytest.raises(LimitReached, match="compiling"):
        verify(two_rooms, big_tree(), Regime(), timeout=1e-9)


def test_the_state_space_of_covering_plans_is_drawn_from_the_budget(two_rooms, monkeypatch):
    states = (two_rooms.initial,)
    with pytest.raises(LimitReached):
        recoverable(two_rooms, states, deadline=time.monotonic() + PASSED)
    spent = planner_method.Deadline(time.monotonic() + PASSED)
    with pytest.raises(LimitReached):
        planner_method._hopeful(two_rooms, states, spent)
    unlimited = planner_method.Deadline(None)
    # too many states to decide up front, with time left: the planner decides each one
    monkeypatch.setattr(planner_method, "MAX_COVERED_STATES", 1)
    assert planner_method._hopeful(two_rooms, states, unlimited) is None
    monkeypatch.undo()
    assert two_rooms.initial in planner_method._hopeful(two_rooms, states, unlimited)


def test_robust_rounds_draw_on_the_one_budget(two_rooms):
    """From all: the round's state space is enumerated within the budget (a verification
    that ends before its first check may still give its verdict)."""
    request = gen.Request(robust=True, start="all", timeout=1e-9)
    with pytest.raises(LimitReached):
        synthesize_robust(two_rooms, request)
    done = synthesize_robust(two_rooms, gen.Request(robust=True, start="all", timeout=3600))
    assert done.verification.converges


def test_a_symbolic_tick_of_a_large_tree_stops_at_the_deadline(two_rooms):
    """One symbolic tick of a tree tests every one of its conditions: thousands of splits,
    which stop at the deadline (it took a minute on a tree of 90,000 nodes)."""
    from btsynth.verify.symbolic.engine import variable_order
    from btsynth.verify.symbolic.tick import SymbolicTree
    from btsynth.verify.symbolic.worlds import WorldVars

    exe = compile_tree(big_tree(), two_rooms)
    worlds = WorldVars(len(two_rooms.atoms), variable_order(two_rooms))
    late = SymbolicTree(exe, worlds, deadline=time.monotonic() + PASSED)
    with pytest.raises(LimitReached, match="`timeout` ran out while ticking the tree "
                                           "symbolically"):
        late.branches(late.fresh)
    in_time = SymbolicTree(exe, worlds, deadline=time.monotonic() + 3600)
    assert in_time.branches(in_time.fresh)
