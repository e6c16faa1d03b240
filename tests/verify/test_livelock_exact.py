"""Progress never depends on a failure or a disturbance (docs/design.md §6).

A recoverable configuration whose nominal continuation (every completing action succeeds, no
disturbance fires) does not reach goal-SUCCESS is a livelock, whatever failure or disturbance
might have let the tree out of its loop: the run without any is fair. Each tree below only
ends through a failure or a disturbance, so it is a livelock under every regime.
"""

from __future__ import annotations

import itertools
import json

import pytest

from btsynth.task.regime import Regime
from btsynth.verify.verifier import DOES_NOT_CONVERGE, LIVELOCK, verify
from tests.support.livelock_cases import CASES, load_case, write_case

REGIMES = [Regime(*r) for r in itertools.product(("init", "all"), ("none", "declared", "any"),
                                                 ("none", "declared"))]


@pytest.mark.parametrize("name", sorted(CASES))
@pytest.mark.parametrize("regime", REGIMES, ids=lambda r: r.describe().replace(" ", "_"))
def test_livelock_under_every_regime(tmp_path, name, regime):
    task, tree = load_case(tmp_path, name)
    result = verify(task, tree, regime)
    assert result.verdict == DOES_NOT_CONVERGE
    assert LIVELOCK in [v.kind for v in result.violations]
    assert result.worst_case_ticks is None
    # the initial world (g false) is never in the region of attraction
    assert result.region_of_attraction < result.states_considered
    assert result.region_of_attraction == 0 or regime.start == "all"
    livelock = next(v for v in result.violations if v.kind == LIVELOCK)
    loop = livelock.counterexample[livelock.loop_starts_at:]
    assert livelock.loop_starts_at is not None and loop
    assert all(s.event == "tick" and s.status == "RUNNING" for s in loop)
    assert all(not any(s.choices) for s in loop)  # every completing action succeeded
    assert loop[-1].world_after == livelock.counterexample[livelock.loop_starts_at].world


def test_reproducer_from_the_command_line(tmp_path, capsys):
    from btsynth_cli.main import main

    spec, tree = write_case(tmp_path, "exit_on_failure")
    out = tmp_path / "result.json"
    assert main(["verify", spec, tree, "--json", str(out)]) == 1
    text = capsys.readouterr().out
    assert "verdict: does not converge" in text and "violation: livelock" in text
    assert "every skill succeeded" in text
    data = json.loads(out.read_text())
    livelock = data["violations"][0]
    assert livelock["kind"] == LIVELOCK and data["worst_case_ticks"] is None
    k = livelock["loop_starts_at"]
    assert isinstance(k, int) and 0 <= k < len(livelock["counterexample"])
    assert all(step["choices"] in ([], [0]) for step in livelock["counterexample"][k:])
    # the shortest counterexample is the livelock's: the same lasso at the top level
    assert data["counterexample"] == livelock["counterexample"]
    assert data["loop_starts_at"] == k
