"""The verifier's verdict against many seeded BehaviorTree.CPP runs on every shipped domain.

Trees come from backward chaining (fast). A run that ends in FAILURE in a recoverable state,
or in a false SUCCESS, is a witness that the tree does not converge; a tree proved to
converge must succeed in every run.
"""

from __future__ import annotations

import pytest

from btsynth.errors import NoTreeError
from btsynth.sim.montecarlo import (
    FAILED,
    FALSE_SUCCESS,
    SUCCESS,
    Probabilities,
    make_engine,
    simulate,
)
from btsynth.task.regime import regime_for
from btsynth.task.statespace import recoverable
from btsynth.verify.verifier import verify
from tests.support.catalogue import ALL_DOMAINS, domain_id, load_task

RUNS = 25


def backchained(task):
    from btsynth.synth.generate import Request, generate

    try:
        return generate(task, Request(method="backchain")).tree
    except NoTreeError:
        pytest.skip("no tree for this domain")


@pytest.mark.parametrize("paths", ALL_DOMAINS, ids=domain_id)
def test_verdict_agrees_with_btcpp_runs(paths):
    task = load_task(paths)
    tree = backchained(task)
    regime = regime_for(task.spec)
    result = verify(task, tree, regime)
    probabilities = Probabilities(0.2, 0.1)
    engine = make_engine("btcpp", tree, task, regime, probabilities)
    report = simulate(engine, task, regime, runs=RUNS, seed=11, probabilities=probabilities,
                      max_ticks=3000)
    if result.converges:
        assert report.count(SUCCESS) == RUNS, [r.outcome for r in report.runs]
    for run in report.runs:
        final = run.final_world
        witness = run.outcome == FALSE_SUCCESS or (
            run.outcome == FAILED and final in recoverable(task, (final,)))
        if witness:
            assert not result.converges, run


def test_the_agreement_above_is_held_to_every_run_succeeding():
    """Not vacuous: a shipped tree is proved to converge, so its runs must all succeed."""
    task = load_task(ALL_DOMAINS[0])
    assert verify(task, backchained(task), regime_for(task.spec)).converges


@pytest.mark.parametrize("paths", ALL_DOMAINS, ids=domain_id)
def test_engines_trace_identically_on_generated_trees(paths):
    task = load_task(paths)
    tree = backchained(task)
    regime = regime_for(task.spec)
    probabilities = Probabilities(0.3, 0.2)
    reports = [simulate(make_engine(name, tree, task, regime, probabilities), task, regime,
                        runs=5, seed=4, probabilities=probabilities, max_ticks=300, trace=True)
               for name in ("ours", "btcpp")]
    assert reports[0].runs == reports[1].runs
