"""Robust synthesis (`generate --robust`): trees the verifier proves convergent under the
domain's declared failures and disturbances, on every shipped domain and with both methods;
seeded BehaviorTree.CPP runs with failures and disturbances injected; `--from all` against a
brute force; unrecoverable states reported, not failed; uncoverable states named."""

from __future__ import annotations

from dataclasses import replace
from itertools import pairwise

import pytest

from btsynth.domain.load import load_domain
from btsynth.errors import LimitReached, NotCovered
from btsynth.sim.montecarlo import SUCCESS, make_engine, simulate
from btsynth.synth.generate import Request
from btsynth.synth.robust.loop import describe_result, describe_round, synthesize_robust
from btsynth.task.ground import ground
from btsynth.task.regime import Regime, regime_for
from btsynth.verify.verifier import verify
from tests.support.catalogue import (
    ALL_DOMAINS,
    domain_id,
    load_task,
    recoverable_states,
    spec_path,
    world_states,
)
from tests.support.spec_examples import FRAGILE, STRANDED

METHODS = ("backchain", "planner")


def _write(tmp_path, name: str, text: str):
    path = tmp_path / f"{name}.yaml"
    path.write_text(text)
    return path


@pytest.fixture(scope="module")
def robust_trees():
    """Robust trees by (domain id, method), each synthesized once for the whole module."""
    made = {}

    def get(paths, method):
        key = (domain_id(paths), method)
        if key not in made:
            task = load_task(paths)
            made[key] = (task, synthesize_robust(task, Request(method=method, robust=True)))
        return made[key]
    return get


# the planner's robust rounds on the two largest shipped domains take ~10 s each: CI runs them
SLOW_CASES = {("warehouse", "planner"), ("office_delivery", "planner")}
CASES = [pytest.param(paths, method, id=f"{domain_id(paths)}-{method}",
                      marks=[pytest.mark.slow] if (domain_id(paths), method) in SLOW_CASES
                      else [])
         for paths in ALL_DOMAINS for method in METHODS]


@pytest.mark.parametrize("paths, method", CASES)
def test_robust_tree_converges_under_the_declared_regime(robust_trees, paths, method):
    task, result = robust_trees(paths, method)
    regime = regime_for(task.spec)
    assert result.regime == regime
    proof = verify(task, result.synthesis.tree, regime)
    assert proof.converges, proof.violations[0].explanation
    assert result.verification.converges
    assert [r.verdict for r in result.rounds[:-1]] == ["does_not_converge"] * \
        (len(result.rounds) - 1)
    assert result.rounds[-1].nodes == sum(1 for _ in result.synthesis.tree.walk())
    for before, after in pairwise(result.rounds):
        assert before.added > 0 and before.uncovered_worlds
        assert after.nodes == before.nodes + before.nodes_added


@pytest.mark.parametrize("paths, method", CASES)
def test_robust_tree_succeeds_in_seeded_btcpp_runs_with_disturbances(robust_trees, paths,
                                                                     method):
    pytest.importorskip("behaviortreepy")
    task, result = robust_trees(paths, method)
    regime = regime_for(task.spec)
    report = simulate(make_engine("btcpp", result.synthesis.tree, task, regime), task, regime,
                      runs=12, seed=11, max_ticks=1500)
    outcomes = sorted({r.outcome for r in report.runs})
    assert outcomes == [SUCCESS], [(r.outcome, r.final) for r in report.runs
                                   if r.outcome != SUCCESS]


def test_planner_rounds_cover_the_states_one_plan_misses():
    """pick_place: the one-plan RLDC dead-ends after disturbances; rounds add plans until
    the verifier proves convergence, each round reported."""
    task = load_task(ALL_DOMAINS[[domain_id(p) for p in ALL_DOMAINS].index("pick_place")])
    lines = []
    result = synthesize_robust(task, Request(method="planner", robust=True),
                               on_round=lambda r: lines.append(describe_round(task, r)))
    assert len(result.rounds) >= 2
    first = result.rounds[0]
    assert first.verdict == "does_not_converge" and first.dead_ends and first.added >= 1
    assert lines[0].startswith("round 0: ") and "dead end" in lines[0] and "added" in lines[0]
    assert lines[-1].startswith(f"round {len(result.rounds) - 1}: ") and "converges" in lines[-1]
    assert result.growth > 0


@pytest.mark.parametrize("method", METHODS)
def test_from_all_region_of_attraction_is_every_recoverable_state(tmp_path, method):
    """--from all on a small domain with unrecoverable states: the region of attraction is
    exactly the recoverable states of a brute-force search, and the tree converges from each
    of them taken as the initial state."""
    task = ground(load_domain([str(_write(tmp_path, "fragile", FRAGILE))]))
    result = synthesize_robust(task, Request(method=method, robust=True, start="all"))
    everything = world_states(task)
    recoverable = recoverable_states(task, everything)
    assert 0 < len(recoverable) < len(everything)  # the domain does have unrecoverable states
    proof = result.verification
    assert proof.converges
    assert proof.states_considered == len(everything)
    assert proof.region_of_attraction == len(recoverable)
    for state in sorted(recoverable):
        from_there = replace(task, initial=state)
        assert verify(from_there, result.synthesis.tree, Regime("init")).converges
    for state in sorted(everything - recoverable):
        from_there = replace(task, initial=state)
        assert verify(from_there, result.synthesis.tree, Regime("init")).region_of_attraction == 0


@pytest.mark.parametrize("method", METHODS)
def test_from_all_on_a_shipped_domain(method):
    paths = ALL_DOMAINS[[domain_id(p) for p in ALL_DOMAINS].index("pick_place")]
    task = load_task(paths)
    result = synthesize_robust(task, Request(method=method, robust=True, start="all"))
    recoverable = recoverable_states(task, world_states(task))
    assert result.regime.start == "all"
    assert result.verification.region_of_attraction == len(recoverable)
    assert result.verification.states_considered == len(world_states(task))


@pytest.mark.parametrize("method", METHODS)
def test_a_disturbance_that_makes_the_goal_unreachable_is_reported_not_failed(tmp_path,
                                                                             method):
    task = ground(load_domain([str(_write(tmp_path, "fragile", FRAGILE))]))
    result = synthesize_robust(task, Request(method=method, robust=True))
    proof = result.verification
    assert proof.converges
    assert proof.unrecoverable_states >= 1
    text = describe_result(task, result)
    assert "unrecoverable" in text and "not counted against the tree" in text
    assert any("object_at(vase" not in e and "holding(vase)" not in e
               for e in proof.unrecoverable_examples)  # the vase is gone in those states


@pytest.mark.parametrize("method", METHODS)
def test_an_uncoverable_recoverable_state_is_named_with_the_reason(tmp_path, method):
    task = ground(load_domain([str(_write(tmp_path, "stranded", STRANDED))]))
    with pytest.raises(NotCovered) as caught:
        synthesize_robust(task, Request(method=method, robust=True))
    message = str(caught.value)
    assert "no progress" in message
    assert "(at_home)" in message  # battery low, door jammed: only at_home is true
    assert "recharge" in message or "battery_ok" in message
    assert caught.value.exit_code == 1


def test_round_limit_is_reported_with_the_uncovered_states():
    paths = ALL_DOMAINS[[domain_id(p) for p in ALL_DOMAINS].index("pick_place")]
    task = load_task(paths)
    with pytest.raises(LimitReached) as caught:
        synthesize_robust(task, Request(method="backchain", robust=True, start="all",
                                        max_rounds=0))
    message = str(caught.value)
    assert "limit reached: 0 rounds (`max_rounds`)" in message
    assert "recoverable state" in message and "robot_at(" in message


def test_regime_flags_override_the_spec_block():
    task = load_task((spec_path("two_rooms"),))
    result = synthesize_robust(task, Request(method="backchain", robust=True,
                                             failures="none", disturbances="none"))
    assert result.regime == Regime("init", "none", "none")
    assert verify(task, result.synthesis.tree, result.regime).converges


def _pick_place():
    return load_task(ALL_DOMAINS[[domain_id(p) for p in ALL_DOMAINS].index("pick_place")])


def test_situations_agree_with_the_verifier():
    """The one-plan RLDC of pick_place: every dead end the verifier reports is among the
    situations found, and the robust tree has none left."""
    from btsynth.synth.generate import generate
    from btsynth.synth.robust.uncovered import find_situations

    task, regime = _pick_place(), Regime()
    plain = generate(task, Request(method="planner")).tree
    proof = verify(task, plain, regime)
    situations = find_situations(task, plain, regime)
    assert not proof.converges and not situations.clean
    dead_end = next(v for v in proof.violations if v.kind == "dead_end")
    last = dead_end.counterexample[-1].world_after
    assert any(tuple(map(str, task.true_atoms(w))) == last for w in situations.dead_ends)
    assert situations.configurations == proof.configurations
    robust = synthesize_robust(task, Request(method="planner", robust=True)).synthesis.tree
    assert find_situations(task, robust, regime).clean


def test_backchain_extension_steps_are_unique_and_nearest_to_goal_first():
    from btsynth.synth.robust import backchain as rb
    from btsynth.synth.robust.uncovered import find_situations

    task, regime = _pick_place(), Regime("all")
    state = rb.begin(task, Request(method="backchain"), regime)
    grown = rb.extend(task, state, find_situations(task, rb.tree(task, state), regime)).state
    keys = [(s.step.condition, s.step.skill) for s in grown.steps]
    assert len(keys) == len(set(keys)) and grown.chains >= 1
    ranks = [s.rank for s in grown.steps]
    assert ranks == sorted(ranks) and ranks[0] == 1
    again = rb.extend(task, grown, find_situations(task, rb.tree(task, grown), regime))
    assert again.added == 0  # nothing left to cover: no chain is added twice


# The planner's universal plans for these take 20-90 s each (one planner call per uncovered
# state); benchmarks/robust_table.py measures them, the test suite keeps to the others.
PLANNER_FROM_ALL_BENCHMARK_ONLY = {"warehouse", "blocksworld/two_towers", "logistics/two_cities",
                                   "gripper/four_balls"}
FROM_ALL = [pytest.param(paths, "backchain", id=f"{domain_id(paths)}-backchain")
            for paths in ALL_DOMAINS] + \
    [pytest.param(paths, "planner", id=f"{domain_id(paths)}-planner", marks=pytest.mark.slow)
     for paths in ALL_DOMAINS if domain_id(paths) not in PLANNER_FROM_ALL_BENCHMARK_ONLY]


@pytest.mark.parametrize("paths, method", FROM_ALL)
def test_from_all_converges_on_every_shipped_domain(paths, method):
    """A universal plan as a behavior tree: the region of attraction is every recoverable
    reachable state (brute force), for every shipped domain."""
    task = load_task(paths)
    result = synthesize_robust(task, Request(method=method, robust=True, start="all"))
    everything = world_states(task)
    assert result.verification.converges
    assert result.verification.states_considered == len(everything)
    assert result.verification.region_of_attraction == len(recoverable_states(task, everything))


def test_generate_dispatches_robust_requests():
    """`generate(task, Request(..., robust=True))` (what compare and check call) is the
    robust loop's tree, with the rounds in its details."""
    from btsynth.synth.generate import generate, summary

    task = _pick_place()
    made = generate(task, Request(method="backchain", robust=True, start="all"))
    details = dict(made.details)
    assert details["robust"] == "yes" and details["rounds"] == "1"
    assert details["region_of_attraction"] == "40/40"
    assert "robust after 1 round(s)" in summary(made)
    assert verify(task, made.tree, Regime("all")).converges
