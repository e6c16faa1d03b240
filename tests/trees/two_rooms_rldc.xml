<?xml version="1.0" encoding="UTF-8"?>
<!-- RLDC for the plan OpenDoor, GoThrough(room_a, room_b), with the light contingency on
     the left. KeepRunningUntilFailure keeps the chain going after an intermediate success;
     Inverter(KeepRunningUntilFailure(Inverter(OpenDoor))) turns a slipped handle into RUNNING,
     so the door is tried again. -->
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback name="rldc">
      <RobotAt r="room_b" name="robot_at(room_b)"/>
      <KeepRunningUntilFailure>
        <ReactiveFallback name="steps">
          <ReactiveSequence name="contingency lights">
            <Inverter><LightOn name="light_on"/></Inverter>
            <SwitchOnLight name="SwitchOnLight"/>
          </ReactiveSequence>
          <ReactiveSequence>
            <DoorOpen name="door_open"/>
            <LightOn name="light_on"/>
            <RobotAt r="room_a" name="robot_at(room_a)"/>
            <GoThrough from="room_a" to="room_b" name="GoThrough(room_a, room_b)"/>
          </ReactiveSequence>
          <ReactiveSequence>
            <Inverter><DoorOpen name="door_open"/></Inverter>
            <LightOn name="light_on"/>
            <RobotAt r="room_a" name="robot_at(room_a)"/>
            <Inverter name="retry OpenDoor while it fails">
              <KeepRunningUntilFailure>
                <Inverter><OpenDoor name="OpenDoor"/></Inverter>
              </KeepRunningUntilFailure>
            </Inverter>
          </ReactiveSequence>
        </ReactiveFallback>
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
