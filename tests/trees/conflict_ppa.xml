<?xml version="1.0" encoding="UTF-8"?>
<!-- Naive PPA backward chaining, preconditions of Place achieved left to right: the robot
     drives to the goal first, then back to pick the box (undoing robot_at(goal)), for ever. -->
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback name="PPA object_at(box, goal)">
      <ObjectAt o="box" l="goal" name="object_at(box, goal)"/>
      <ReactiveSequence>
        <ReactiveFallback name="PPA robot_at(goal)">
          <RobotAt l="goal" name="robot_at(goal)"/>
          <ReactiveSequence>
            <RobotAt l="origin" name="robot_at(origin)"/>
            <MoveTo from="origin" to="goal" name="MoveTo(origin, goal)"/>
          </ReactiveSequence>
        </ReactiveFallback>
        <ReactiveFallback name="PPA holding(box)">
          <Holding o="box" name="holding(box)"/>
          <ReactiveSequence>
            <ReactiveFallback name="PPA robot_at(origin)">
              <RobotAt l="origin" name="robot_at(origin)"/>
              <ReactiveSequence>
                <RobotAt l="goal" name="robot_at(goal)"/>
                <MoveTo from="goal" to="origin" name="MoveTo(goal, origin)"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <ObjectAt o="box" l="origin" name="object_at(box, origin)"/>
            <HandEmpty name="hand_empty"/>
            <Pick o="box" l="origin" name="Pick(box, origin)"/>
          </ReactiveSequence>
        </ReactiveFallback>
        <Place o="box" l="goal" name="Place(box, goal)"/>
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
