"""Trees that only a failure or a disturbance could end, with their specs: each is a livelock
under every regime (docs/design.md §6). `write_case` writes one as files."""

from __future__ import annotations

from btsynth.bt.xml import read_xml
from btsynth.domain.load import load_domain
from btsynth.task.ground import ground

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


def write_case(tmp_path, name: str) -> tuple[str, str]:
    spec_text, tree_text = CASES[name]
    spec, tree = tmp_path / f"{name}.yaml", tmp_path / f"{name}.xml"
    spec.write_text(spec_text)
    tree.write_text(tree_text)
    return str(spec), str(tree)


def load_case(tmp_path, name: str):
    spec, tree = write_case(tmp_path, name)
    return ground(load_domain([spec])), read_xml(tree)
