<?xml version="1.0" encoding="UTF-8"?>
<!-- The plain RLDC for the plan Pick(box, origin), MoveTo(origin, goal), Place(box, goal),
     without KeepRunningUntilFailure: the first intermediate action that succeeds makes the
     ReactiveFallback, and so the root, return SUCCESS; the mission ends with the box still
     at the origin (a false success). -->
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback name="rldc">
      <ObjectAt o="box" l="goal" name="object_at(box, goal)"/>
      <ReactiveSequence>
        <RobotAt l="goal" name="robot_at(goal)"/>
        <Holding o="box" name="holding(box)"/>
        <Place o="box" l="goal" name="Place(box, goal)"/>
      </ReactiveSequence>
      <ReactiveSequence>
        <RobotAt l="origin" name="robot_at(origin)"/>
        <Holding o="box" name="holding(box)"/>
        <MoveTo from="origin" to="goal" name="MoveTo(origin, goal)"/>
      </ReactiveSequence>
      <ReactiveSequence>
        <RobotAt l="origin" name="robot_at(origin)"/>
        <ObjectAt o="box" l="origin" name="object_at(box, origin)"/>
        <HandEmpty name="hand_empty"/>
        <Pick o="box" l="origin" name="Pick(box, origin)"/>
      </ReactiveSequence>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="RobotAt"><input_port name="l" type="std::string"/></Condition>
    <Condition ID="ObjectAt"><input_port name="o" type="std::string"/><input_port name="l" type="std::string"/></Condition>
    <Condition ID="Holding"><input_port name="o" type="std::string"/></Condition>
    <Condition ID="HandEmpty"/>
    <Action ID="MoveTo"><input_port name="from" type="std::string"/><input_port name="to" type="std::string"/></Action>
    <Action ID="Pick"><input_port name="o" type="std::string"/><input_port name="l" type="std::string"/></Action>
    <Action ID="Place"><input_port name="o" type="std::string"/><input_port name="l" type="std::string"/></Action>
  </TreeNodesModel>
</root>
