<?xml version="1.0" encoding="UTF-8"?>
<!-- Good weather: open the door, go through. No checks, no recovery. -->
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence name="good weather">
      <OpenDoor name="OpenDoor"/>
      <GoThrough from="room_a" to="room_b" name="GoThrough(room_a, room_b)"/>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="RobotAt"><input_port name="r" type="std::string"/></Condition>
    <Condition ID="DoorOpen"/>
    <Condition ID="LightOn"/>
    <Action ID="GoThrough"><input_port name="from" type="std::string"/><input_port name="to" type="std::string"/></Action>
    <Action ID="OpenDoor"/>
    <Action ID="SwitchOnLight"/>
  </TreeNodesModel>
</root>
