"""Specs that validate must generate: a contingency whose trigger can never hold, a skill
without effects (planners refuse an action with no `:effect`)."""

from __future__ import annotations

import pytest

from btsynth.app.compare import CompareOptions, compare
from btsynth.domain.load import load_domain
from btsynth.errors import LimitReached
from btsynth.synth.generate import Request, generate, notes
from btsynth.synth.planner import method
from btsynth.task.ground import ground
from btsynth.verify.verifier import verify
from btsynth_cli.main import main
from tests.support.catalogue import DOMAINS_DIR
from tests.support.spec_examples import NO_EFFECT

NEVER_DRAINS = (DOMAINS_DIR / "pick_place.yaml").read_text().replace(
    "  - name: battery_drains\n    preconditions: [battery_ok]\n    effects: [not battery_ok]\n",
    "")


@pytest.fixture(scope="module")
def never_drains(tmp_path_factory):
    assert "name: battery_drains" not in NEVER_DRAINS
    path = tmp_path_factory.mktemp("spec") / "pick_place.yaml"
    path.write_text(NEVER_DRAINS)
    return ground(load_domain([str(path)]))


@pytest.mark.parametrize("method, robust", [("backchain", False), ("planner", False),
                                            ("backchain", True), ("planner", True)])
def test_a_contingency_that_never_triggers_gets_no_branch(never_drains, method, robust):
    task = never_drains
    assert [c.name for c in task.spec.contingencies] == ["recharge"]
    assert task.contingencies == ()  # battery_ok never becomes false
    result = generate(task, Request(method=method, robust=robust))
    assert not any(node.meta_value("_contingency") for node in result.tree.walk())
    if method == "backchain" or robust:
        assert verify(task, result.tree).converges
    assert notes(task) == ("contingency 'recharge' never triggers (its condition can never "
                           "hold): the tree has no branch for it",)


def test_compare_runs_on_a_contingency_that_never_triggers(never_drains):
    report = compare(never_drains, CompareOptions(runs=3))
    assert any(method.available for method in report.methods)


def test_generate_notes_the_contingency_on_stderr(tmp_path, capsys):
    spec = tmp_path / "spec.yaml"
    spec.write_text(NEVER_DRAINS)
    assert main(["generate", str(spec), "-o", str(tmp_path / "t.xml")]) == 0
    assert "note: contingency 'recharge' never triggers" in capsys.readouterr().err




def test_the_planner_method_accepts_a_skill_without_effects(tmp_path):
    path = tmp_path / "waiting.yaml"
    path.write_text(NO_EFFECT)
    task = ground(load_domain([str(path)]))
    result = generate(task, Request(method="planner"))
    assert verify(task, result.tree).converges
    assert "Wait" not in {node.kind for node in result.tree.walk()}


SWITCHES = """\
domain: switches
types: [switch]
objects: {{switch: [{switches}]}}
predicates: {{lit: {{s: switch}}}}
skills:
  TurnOn: {{parameters: {{s: switch}}, preconditions: [not lit(s)], effects: [lit(s)]}}
  TurnOff: {{parameters: {{s: switch}}, preconditions: [lit(s)], effects: [not lit(s)]}}
initial: []
goal: [lit(s1)]
"""


def test_covering_every_state_stops_early_and_names_only_settable_options(tmp_path,
                                                                         monkeypatch):
    """2^14 world states, a covering limit of 1,000: the enumeration stops when it passes
    the limit, and the message names options that `generate` has."""
    path = tmp_path / "switches.yaml"
    path.write_text(SWITCHES.format(switches=", ".join(f"s{i}" for i in range(1, 15))))
    task = ground(load_domain([str(path)]))
    monkeypatch.setattr(method, "MAX_COVERED_STATES", 1000)
    with pytest.raises(LimitReached) as caught:
        method.covered_states(task)
    message = str(caught.value)
    assert "more than 1,000 reachable world states" in message
    assert "max_configurations" not in message and "`complete`" in message
