"""Progress never depends on a failure or a disturbance (docs/design.md, "Verification").

A recoverable configuration whose nominal continuation (every completing action succeeds, no
disturbance fires) does not reach goal-SUCCESS is a livelock, whatever failure or disturbance
might have let the tree out of its loop: the run without any is fair. Each tree below only
ends through a failure or a disturbance, so it is a livelock under every regime.
"""

from __future__ import annotations

import itertools
import json

import pytest

from btsynth.bt.xml import read_xml
from btsynth.domain.load import load_domain
from btsynth.task.ground import ground
from btsynth.task.regime import Regime
from btsynth.verify.verifier import DOES_NOT_CONVERGE, LIVELOCK, verify

EXIT_ON_FAILURE = """\
domain: exit_on_failure
predicates:
  g: {}
skills:
  poll:
    preconditions: []
    effects: [not g]
    failures:
      - {name: timeout, effects: []}
  finish:
    preconditions: []
    effects: [g]
initial: []
goal: [g]
"""

EXIT_ON_FAILURE_TREE = """\
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <G/>
      <Fallback>
        <KeepRunningUntilFailure><Poll/></KeepRunningUntilFailure>
        <Finish/>
      </Fallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="G"/><Action ID="Poll"/><Action ID="Finish"/>
  </TreeNodesModel>
</root>
"""

# the goal is only ever reached through a failure's effect
LUCKY = """\
domain: lucky
predicates:
  g: {}
skills:
  try:
    preconditions: []
    effects: []
    failures:
      - {name: lucky, effects: [g]}
  finish:
    preconditions: []
    effects: [g]
initial: []
goal: [g]
"""

LUCKY_TREE = """\
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <G/>
      <Inverter><KeepRunningUntilFailure><Try/></KeepRunningUntilFailure></Inverter>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="G"/><Action ID="Try"/><Action ID="Finish"/>
  </TreeNodesModel>
</root>
"""

# no declared failure at all: only "failed, no effect" (failures any) would end the loop
NO_DECLARED_FAILURE = EXIT_ON_FAILURE.replace(
    "    failures:\n      - {name: timeout, effects: []}\n", "")

# waits for a disturbance to open the door, although the robot could open it itself
WAIT_FOR_DOOR = """\
domain: wait_for_door
predicates:
  g: {}
  door_open: {}
skills:
  go:
    preconditions: [door_open]
    effects: [g]
    duration: 1
  open:
    preconditions: [not door_open]
    effects: [door_open]
initial: []
goal: [g]
disturbances:
  - name: someone_opens_door
    preconditions: [not door_open]
    effects: [door_open]
"""

WAIT_FOR_DOOR_TREE = """\
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <G/>
      <Sequence>
        <ForceSuccess>
          <KeepRunningUntilFailure><Inverter><DoorOpen/></Inverter></KeepRunningUntilFailure>
        </ForceSuccess>
        <Go/>
      </Sequence>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="G"/><Condition ID="DoorOpen"/><Action ID="Go"/><Action ID="Open"/>
  </TreeNodesModel>
</root>
"""

CASES = {
    "exit_on_failure": (EXIT_ON_FAILURE, EXIT_ON_FAILURE_TREE),
    "goal_through_failure_effect": (LUCKY, LUCKY_TREE),
    "only_failures_any_exit": (NO_DECLARED_FAILURE, EXIT_ON_FAILURE_TREE),
    "wait_for_disturbance": (WAIT_FOR_DOOR, WAIT_FOR_DOOR_TREE),
}

REGIMES = [Regime(*r) for r in itertools.product(("init", "all"), ("none", "declared", "any"),
                                                 ("none", "declared"))]


def write_case(tmp_path, name: str) -> tuple[str, str]:
    spec_text, tree_text = CASES[name]
    spec, tree = tmp_path / f"{name}.yaml", tmp_path / f"{name}.xml"
    spec.write_text(spec_text)
    tree.write_text(tree_text)
    return str(spec), str(tree)


def load_case(tmp_path, name: str):
    spec, tree = write_case(tmp_path, name)
    return ground(load_domain([spec])), read_xml(tree)


@pytest.mark.parametrize("name", sorted(CASES))
@pytest.mark.parametrize("regime", REGIMES, ids=lambda r: r.describe().replace(" ", "_"))
def test_livelock_under_every_regime(tmp_path, name, regime):
    task, tree = load_case(tmp_path, name)
    result = verify(task, tree, regime)
    assert result.verdict == DOES_NOT_CONVERGE
    assert LIVELOCK in [v.kind for v in result.violations]
    assert result.worst_case_ticks is None
    assert result.region_of_attraction == 0 or regime.start == "all"
    # the start world itself (g false) is never in the region of attraction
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
    assert "verdict: does_not_converge" in text and "violation: livelock" in text
    assert "every skill succeeded" in text
    data = json.loads(out.read_text())
    livelock = data["violations"][0]
    assert livelock["kind"] == LIVELOCK and data["worst_case_ticks"] is None
    k = livelock["loop_starts_at"]
    assert isinstance(k, int) and 0 <= k < len(livelock["counterexample"])
    assert all(step["choices"] in ([], [0]) for step in livelock["counterexample"][k:])
