"""`verify` against an independent oracle (tests/support/oracle.py) on random small cases.

Random specs (4-7 atoms, 3-6 skills, durations 0-2, failures with effects, disturbances),
trees from both generators (backward chaining, and the RLDC of a shortest plan), their
mutants and random trees, under every regime of start set, failures and disturbances: the
verdict, the kinds of violation, the region of attraction (and the start states considered)
and the worst-case ticks agree on every case. About 22 cases a seed (up to eight trees,
three regimes each): some 330 in the default run, some 2,300 more under `-m slow`. Every
counterexample found is re-enacted in BehaviorTree.CPP (`verify.replay`), which must see the
same root statuses and world states.
"""

from __future__ import annotations

import random

import pytest

from btsynth.task.regime import Regime
from btsynth.verify.replay import replay_counterexamples
from btsynth.verify.verifier import CONVERGES, verify
from tests.support.oracle import oracle_verify
from tests.support.random_cases import REGIMES, load_task, random_spec, trees_for

DEFAULT_SEEDS = range(15)
SLOW_SEEDS = range(15, 120)


def compare_seed(seed: int, tmp_path) -> int:
    """Compare every case of one seed, and re-enact its counterexamples in
    BehaviorTree.CPP; returns the number of cases."""
    rng = random.Random(seed)
    spec = random_spec(rng)
    task = load_task(spec, tmp_path, f"random{seed}")
    cases = 0
    for origin, tree in trees_for(task, spec, rng):
        for start, failures, disturbances in rng.sample(REGIMES, 3):
            regime = Regime(start, failures, disturbances)
            got = verify(task, tree, regime, max_configurations=200_000)
            want = oracle_verify(spec.oracle, tree, start, failures,
                                 disturbances == "declared")
            where = f"seed {seed}, {origin} tree, {regime.describe()}:\n{spec.yaml}\n{tree}"
            assert (got.verdict == CONVERGES) == want.converges, where
            assert {v.kind for v in got.violations} == want.kinds, where
            assert got.states_considered == want.states_considered, where
            assert got.region_of_attraction == want.region_of_attraction, where
            assert got.worst_case_ticks == want.worst_case_ticks, where
            if got.violations:
                replayed = replay_counterexamples(task, tree, got, "btcpp")
                assert [r.kind for r in replayed] == [v.kind for v in got.violations]
            cases += 1
    return cases


def test_default_cases_agree(tmp_path):
    cases = sum(compare_seed(seed, tmp_path) for seed in DEFAULT_SEEDS)
    assert cases >= 250


@pytest.mark.slow
@pytest.mark.parametrize("block", range(4))
def test_slow_cases_agree(tmp_path, block):
    seeds = SLOW_SEEDS[block::4]
    assert sum(compare_seed(seed, tmp_path) for seed in seeds) >= 400
