"""Monte-Carlo simulation: seeded, reproducible, and the same runs in BehaviorTree.CPP."""

from __future__ import annotations

import time

import pytest

from btsynth.bt.xml import read_xml, read_xml_text
from btsynth.domain.load import load_domain
from btsynth.errors import InputError, LimitReached
from btsynth.sim.montecarlo import FAILED, SUCCESS, TIMEOUT, make_engine, simulate
from btsynth.sim.outcomes import Probabilities, draw_index, outcome_names, outcome_weights
from btsynth.task.ground import ground
from btsynth.task.regime import Regime, regime_for
from tests.support.catalogue import TREES_DIR, spec_path

TREES = TREES_DIR


def task_of(name: str):
    return ground(load_domain([str(spec_path(name))]))


def tree_of(name: str):
    return read_xml(str(TREES / f"{name}.xml"))


def run(spec: str, tree: str, engine: str = "ours", regime: Regime | None = None, **kw):
    task = task_of(spec)
    regime = regime or regime_for(task.spec)
    probabilities = kw.pop("probabilities", Probabilities(0.3, 0.2))
    return simulate(make_engine(engine, tree_of(tree), task, regime, probabilities), task,
                    regime, probabilities=probabilities, **kw)


TRACE_CASES = [("two_rooms", "two_rooms_rldc", None),
               ("two_rooms", "two_rooms_sequence", None),
               ("two_rooms", "two_rooms_rldc", Regime("all", "any", "declared")),
               ("conflict", "conflict_rldc", Regime("init", "any", "none")),
               ("conflict", "conflict_ppa", None),
               ("conflict", "conflict_false_success", None),
               ("two_rooms", "two_rooms_parallel", Regime("init", "any", "declared")),
               ("two_rooms", "two_rooms_parallel", Regime("all", "declared", "declared"))]


@pytest.mark.parametrize("spec, tree, regime", TRACE_CASES)
def test_btcpp_and_our_engine_give_identical_traces(spec, tree, regime):
    ours = run(spec, tree, "ours", regime, runs=15, seed=7, trace=True, max_ticks=60)
    btcpp = run(spec, tree, "btcpp", regime, runs=15, seed=7, trace=True, max_ticks=60)
    assert ours.runs == btcpp.runs
    assert any(r.trace for r in ours.runs)


def test_same_seed_same_runs():
    a = run("two_rooms", "two_rooms_rldc", runs=20, seed=3, trace=True)
    b = run("two_rooms", "two_rooms_rldc", runs=20, seed=3, trace=True)
    assert a.runs == b.runs


def test_converging_tree_always_succeeds():
    report = run("two_rooms", "two_rooms_rldc", runs=100, seed=1)
    assert report.count(SUCCESS) == 100
    assert report.success_rate == 1.0


def test_sequence_fails_when_the_handle_slips():
    report = run("two_rooms", "two_rooms_sequence", runs=100, seed=1,
                 probabilities=Probabilities(0.5, 0.0))
    assert report.count(FAILED) > 0
    assert report.count(SUCCESS) + report.count(FAILED) == 100


def test_livelock_times_out():
    report = run("conflict", "conflict_ppa", runs=3, seed=0, max_ticks=40)
    assert [r.outcome for r in report.runs] == [TIMEOUT] * 3
    assert all(r.ticks == 40 for r in report.runs)


def test_trace_shows_changes_and_running_actions():
    report = run("conflict", "conflict_rldc", runs=1, seed=0, trace=True)
    lines = [t.render() for t in report.runs[0].trace]
    assert "Pick(box, origin): started" in lines[0] and "running: Pick(box, origin)" in lines[0]
    assert "+holding(box)" in lines[1] and "-hand_empty" in lines[1]
    assert report.runs[0].trace[-1].status == "SUCCESS"


def test_outcome_weights_use_declared_probabilities_first():
    task = task_of("two_rooms")
    open_door = next(s for s in task.skills if s.skill == "OpenDoor")
    names = outcome_names(open_door, "any")
    assert names == ("success", "handle_slipped", "failed_no_effect")
    weights = outcome_weights(open_door, names, Probabilities(0.2, 0.0))
    assert weights == pytest.approx((0.8, 0.1, 0.1))
    assert outcome_names(open_door, "none") == ("success",)


def test_impossible_probabilities_are_input_errors():
    with pytest.raises(InputError, match="between 0 and 1"):
        Probabilities(1.5, 0.1)


def test_draw_index_follows_the_cumulative_weights():
    class Fixed:
        def __init__(self, value):
            self.value = value

        def random(self):
            return self.value

    assert draw_index(Fixed(0.05), (0.1, 0.9)) == 0
    assert draw_index(Fixed(0.5), (0.1, 0.9)) == 1
    assert draw_index(Fixed(0.95), (0.5, 0.3, 0.2)) == 2


def test_from_all_starts_from_reachable_states():
    report = run("conflict", "conflict_rldc", regime=Regime("all", "none", "none"), runs=30,
                 seed=2)
    assert len({r.start for r in report.runs}) > 1




FOREVER = """<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <RetryUntilSuccessful num_attempts="-1"><OpenDoor/></RetryUntilSuccessful>
  </BehaviorTree>
  <TreeNodesModel><Action ID="OpenDoor"/></TreeNodesModel>
</root>"""


def test_a_deadline_stops_the_runs_between_and_within_them():
    """Past the deadline, no run starts; a run that never ends (the door never opens) stops
    at the deadline, not after its millions of ticks; a deadline not reached changes nothing."""
    task = task_of("two_rooms")
    regime = Regime("init", "declared", "none")
    always_fails = Probabilities(1.0, 0.0)
    engine = make_engine("ours", read_xml_text(FOREVER), task, regime, always_fails)
    with pytest.raises(LimitReached, match="`timeout` ran out after 0 run\\(s\\) of 5$"):
        simulate(engine, task, regime, runs=5, probabilities=always_fails,
                 deadline=time.monotonic() - 1)
    began = time.monotonic()
    with pytest.raises(LimitReached, match="`timeout` ran out after 0 run\\(s\\)$") as caught:
        simulate(engine, task, regime, runs=1, probabilities=always_fails,
                 max_ticks=10**9, deadline=began + 0.2)
    assert caught.value.limit == "timeout"
    assert time.monotonic() - began < 0.2 + 0.5
    in_time = run("two_rooms", "two_rooms_rldc", runs=20, seed=3, trace=True,
                  deadline=time.monotonic() + 3600)
    assert in_time.runs == run("two_rooms", "two_rooms_rldc", runs=20, seed=3, trace=True).runs


def test_a_deadline_stops_drawing_start_states_from_all():
    with pytest.raises(LimitReached, match="`timeout` ran out after enumerating") as caught:
        run("conflict", "conflict_rldc", regime=Regime("all", "none", "none"), runs=3,
            deadline=time.monotonic() - 1)
    assert caught.value.limit == "timeout"
