"""The symbolic engine against the explicit one and against the convergence rule read off
the explicit configuration graph (`tests.support.design_rule`): every catalogue domain with
its trees under every regime, and random small cases with every node kind."""

from __future__ import annotations

import pytest

from btsynth.bt.xml import read_xml
from btsynth.errors import NoTreeError
from btsynth.sim.tick import compile_tree
from btsynth.task.regime import Regime
from btsynth.verify.symbolic import engine as symbolic_engine
from btsynth.verify.symbolic.engine import verify_symbolic
from btsynth.verify.verifier import verify
from tests.support.catalogue import ALL_DOMAINS, REPO, domain_id, load_task
from tests.support.design_rule import expected, random_case

REGIMES = [Regime(start, failures, disturbances) for start in ("init", "all")
           for failures in ("none", "declared", "any") for disturbances in ("none", "declared")]
GENERATED = REPO / "generated"


def assert_agree(task, tree, regime) -> None:
    symbolic = verify_symbolic(task, tree, regime)
    explicit = verify(task, tree, regime)
    rule = expected(compile_tree(tree, task, regime.failures), task, regime)
    assert symbolic.converges == rule.converges
    assert tuple(v.kind for v in symbolic.violations) == rule.kinds
    assert symbolic.region_of_attraction == rule.region_of_attraction
    # figures that do not depend on the rule: the explicit engine's, exactly
    assert (symbolic.states_considered, symbolic.configurations, symbolic.world_states,
            symbolic.tick_edges) == (explicit.states_considered, explicit.configurations,
                                     explicit.world_states, explicit.tick_edges)
    assert symbolic.states_considered == rule.states_considered
    lengths = {v.kind: len(v.counterexample) for v in symbolic.violations}
    assert lengths.get("dead_end") == rule.dead_end_length
    assert lengths.get("false_success") == rule.false_success_length
    if "livelock" in lengths:
        assert lengths["livelock"] in rule.livelock_lengths
    if symbolic.converges:
        assert symbolic.worst_case_ticks == rule.worst_case_ticks
    for kind in ("dead_end", "false_success"):  # where the two engines share the rule
        explicit_lengths = {v.kind: len(v.counterexample) for v in explicit.violations}
        if kind in explicit_lengths:
            assert lengths.get(kind) == explicit_lengths[kind]


def _trees(paths) -> list:
    """The catalogue's trees for a domain: the generated ones (YAML domains), else a
    backward-chained tree."""
    if len(paths) == 1:
        return sorted(GENERATED.glob(f"{paths[0].stem}.*.xml")) + \
            sorted((GENERATED / "hand").glob(f"{paths[0].stem}.*.xml"))
    return [None]


CASES = [(paths, tree) for paths in ALL_DOMAINS for tree in _trees(paths)]


IDS = [f"{domain_id(p)}-{t.stem if t else 'backchain'}" for p, t in CASES]


def _task_and_tree(paths, tree_path):
    task = load_task(paths)
    if tree_path is None:
        from btsynth.synth.generate import Request, generate

        try:
            tree = generate(task, Request(method="backchain")).tree
        except NoTreeError:
            pytest.skip("no tree for this domain")
    else:
        tree = read_xml(str(tree_path))
    return task, tree


# the largest cases run only under -m slow (test_catalogue_agrees_under_every_regime)
HEAVY = {"blocksworld/two_towers-backchain", "warehouse-warehouse.planner"}
LIGHT = [pytest.param(i, id=IDS[i]) for i in range(len(CASES)) if IDS[i] not in HEAVY]


@pytest.mark.parametrize("case", LIGHT)
def test_catalogue_agrees(case):
    """The default run: each case under two of the regimes, in turn."""
    task, tree = _task_and_tree(*CASES[case])
    for regime in (REGIMES[case % len(REGIMES)], REGIMES[(case + 5) % len(REGIMES)]):
        assert_agree(task, tree, regime)


@pytest.mark.slow
@pytest.mark.parametrize("case", range(len(CASES)), ids=IDS)
def test_catalogue_agrees_under_every_regime(case):
    task, tree = _task_and_tree(*CASES[case])
    for regime in REGIMES:
        assert_agree(task, tree, regime)


SAMPLE = range(0, 500, 10)  # the default run: 50 of the 500 random cases


@pytest.mark.parametrize("seed", SAMPLE)
def test_random_case_agrees(seed):
    assert_agree(*random_case(seed))


@pytest.mark.slow
@pytest.mark.parametrize("block", range(10))
def test_random_cases_agree(block):
    for seed in range(block * 50, (block + 1) * 50):
        if seed not in SAMPLE:
            assert_agree(*random_case(seed))


# From the initial state the engine decides the few worlds it asks about one by one (the
# explicit search); the fixpoint over the world space it falls back to must agree as well.
INIT_REGIMES = [r for r in REGIMES if r.start == "init"]


@pytest.mark.parametrize("seed", range(0, 500, 50))
def test_random_case_agrees_with_recoverability_as_a_fixpoint(seed, monkeypatch):
    monkeypatch.setattr(symbolic_engine, "_FEW_WORLDS", -1)
    task, tree, regime = random_case(seed)
    assert_agree(task, tree, Regime("init", regime.failures, regime.disturbances))


@pytest.mark.slow
@pytest.mark.parametrize("case", range(len(CASES)), ids=IDS)
def test_catalogue_agrees_with_recoverability_as_a_fixpoint(case, monkeypatch):
    monkeypatch.setattr(symbolic_engine, "_FEW_WORLDS", -1)
    task, tree = _task_and_tree(*CASES[case])
    for regime in INIT_REGIMES:
        assert_agree(task, tree, regime)


# A small world space is enumerated world by world (`_ENUMERATED`); the symbolic closure a
# larger one is left to must agree as well.
@pytest.mark.parametrize("seed", range(5, 500, 50))
def test_random_case_agrees_with_the_world_space_closed_symbolically(seed, monkeypatch):
    monkeypatch.setattr(symbolic_engine, "_ENUMERATED", 0)
    monkeypatch.setattr(symbolic_engine, "_FEW_WORLDS", -1)
    assert_agree(*random_case(seed))


@pytest.mark.slow
@pytest.mark.parametrize("case", range(len(CASES)), ids=IDS)
def test_catalogue_agrees_with_the_world_space_closed_symbolically(case, monkeypatch):
    monkeypatch.setattr(symbolic_engine, "_ENUMERATED", 0)
    monkeypatch.setattr(symbolic_engine, "_FEW_WORLDS", -1)
    task, tree = _task_and_tree(*CASES[case])
    for regime in REGIMES:
        assert_agree(task, tree, regime)
