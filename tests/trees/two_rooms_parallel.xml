<?xml version="1.0" encoding="UTF-8"?>
<!-- Two arms try to open the door at once (the first success wins, the mission fails only
     when both fail), then the light, then through the door; any failure is retried by the
     outer loop (KeepRunningUntilFailure over ForceSuccess). Both OpenDoor actions complete
     in the same tick, each with its own outcome. -->
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback name="mission">
      <RobotAt r="room_b" name="robot_at(room_b)"/>
      <KeepRunningUntilFailure>
        <ForceSuccess>
          <Sequence>
            <Parallel success_count="1" failure_count="2" name="two arms">
              <Fallback>
                <DoorOpen name="door_open"/>
                <OpenDoor name="OpenDoor"/>
              </Fallback>
              <Fallback>
                <DoorOpen name="door_open"/>
                <OpenDoor name="OpenDoor"/>
              </Fallback>
            </Parallel>
            <Fallback>
              <LightOn name="light_on"/>
              <SwitchOnLight name="SwitchOnLight"/>
            </Fallback>
            <GoThrough from="room_a" to="room_b" name="GoThrough(room_a, room_b)"/>
          </Sequence>
        </ForceSuccess>
      </KeepRunningUntilFailure>
    </ReactiveFallback>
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
