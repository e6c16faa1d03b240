<?xml version="1.0" encoding="UTF-8"?>
<!-- Hand-written, not generated: the method's good-weather sequence for pick_place (step 2),
     with the grasp retried until it succeeds. `btsynth check` verifies it under the regime
     its manifest entry states; it is never regenerated. -->
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence name="fetch the box and bring it to the goal">
      <RetryUntilSuccessful num_attempts="-1" name="pick until the grasp holds">
        <Pick o="box" l="origin" name="Pick(box, origin)"/>
      </RetryUntilSuccessful>
      <MoveTo from="origin" to="goal" name="MoveTo(origin, goal)"/>
      <Place o="box" l="goal" name="Place(box, goal)"/>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="MoveTo">
      <input_port name="from" type="std::string"/>
      <input_port name="to" type="std::string"/>
    </Action>
    <Action ID="Pick">
      <input_port name="o" type="std::string"/>
      <input_port name="l" type="std::string"/>
    </Action>
    <Action ID="Place">
      <input_port name="o" type="std::string"/>
      <input_port name="l" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
