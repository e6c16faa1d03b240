<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence name="mission with contingencies">
      <ReactiveFallback name="contingency relocalize" _contingency="relocalize">
        <Localized name="localized"/>
        <KeepRunningUntilFailure>
          <ReactiveFallback>
            <ReactiveSequence>
              <Inverter name="not localized">
                <Localized name="localized"/>
              </Inverter>
              <ForceSuccess>
                <Relocalize name="Relocalize" _skill="Relocalize" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
      <ReactiveFallback>
        <RobotAt r="lab" name="robot_at(lab)"/>
        <KeepRunningUntilFailure>
          <ReactiveFallback>
            <ReactiveSequence>
              <DoorOpen d="lab_door_a" name="door_open(lab_door_a)"/>
              <Localized name="localized"/>
              <RobotAt r="hall_a" name="robot_at(hall_a)"/>
              <ForceSuccess>
                <PassDoor d="lab_door_a" from="hall_a" to="lab" name="PassDoor(lab_door_a, hall_a, lab)" _skill="PassDoor" _step="4"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Inverter name="not door_open(lab_door_a)">
                <DoorOpen d="lab_door_a" name="door_open(lab_door_a)"/>
              </Inverter>
              <Localized name="localized"/>
              <Inverter name="not locked(lab_door_a)">
                <Locked d="lab_door_a" name="locked(lab_door_a)"/>
              </Inverter>
              <RobotAt r="hall_a" name="robot_at(hall_a)"/>
              <ForceSuccess>
                <OpenDoor d="lab_door_a" r="hall_a" name="OpenDoor(lab_door_a, hall_a)" _skill="OpenDoor" _step="3"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Inverter name="not door_open(lab_door_a)">
                <DoorOpen d="lab_door_a" name="door_open(lab_door_a)"/>
              </Inverter>
              <DoorOpen d="office_door" name="door_open(office_door)"/>
              <Localized name="localized"/>
              <Inverter name="not locked(lab_door_a)">
                <Locked d="lab_door_a" name="locked(lab_door_a)"/>
              </Inverter>
              <RobotAt r="office" name="robot_at(office)"/>
              <ForceSuccess>
                <PassDoor d="office_door" from="office" to="hall_a" name="PassDoor(office_door, office, hall_a)" _skill="PassDoor" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Inverter name="not door_open(lab_door_a)">
                <DoorOpen d="lab_door_a" name="door_open(lab_door_a)"/>
              </Inverter>
              <Localized name="localized"/>
              <Locked d="lab_door_a" name="locked(lab_door_a)"/>
              <RobotAt r="hall_a" name="robot_at(hall_a)"/>
              <ForceSuccess>
                <RequestUnlock d="lab_door_a" r="hall_a" name="RequestUnlock(lab_door_a, hall_a)" _skill="RequestUnlock" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Inverter name="not door_open(lab_door_a)">
                <DoorOpen d="lab_door_a" name="door_open(lab_door_a)"/>
              </Inverter>
              <Inverter name="not door_open(office_door)">
                <DoorOpen d="office_door" name="door_open(office_door)"/>
              </Inverter>
              <Localized name="localized"/>
              <Inverter name="not locked(lab_door_a)">
                <Locked d="lab_door_a" name="locked(lab_door_a)"/>
              </Inverter>
              <Inverter name="not locked(office_door)">
                <Locked d="office_door" name="locked(office_door)"/>
              </Inverter>
              <RobotAt r="office" name="robot_at(office)"/>
              <ForceSuccess>
                <OpenDoor d="office_door" r="office" name="OpenDoor(office_door, office)" _skill="OpenDoor" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Inverter name="not door_open(lab_door_a)">
                <DoorOpen d="lab_door_a" name="door_open(lab_door_a)"/>
              </Inverter>
              <Inverter name="not door_open(office_door)">
                <DoorOpen d="office_door" name="door_open(office_door)"/>
              </Inverter>
              <Localized name="localized"/>
              <Inverter name="not locked(lab_door_a)">
                <Locked d="lab_door_a" name="locked(lab_door_a)"/>
              </Inverter>
              <Locked d="office_door" name="locked(office_door)"/>
              <RobotAt r="office" name="robot_at(office)"/>
              <ForceSuccess>
                <RequestUnlock d="office_door" r="office" name="RequestUnlock(office_door, office)" _skill="RequestUnlock" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
    </ReactiveSequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="DoorOpen">
      <input_port name="d" type="std::string"/>
    </Condition>
    <Condition ID="Localized"/>
    <Condition ID="Locked">
      <input_port name="d" type="std::string"/>
    </Condition>
    <Action ID="OpenDoor">
      <input_port name="d" type="std::string"/>
      <input_port name="r" type="std::string"/>
    </Action>
    <Action ID="PassDoor">
      <input_port name="d" type="std::string"/>
      <input_port name="from" type="std::string"/>
      <input_port name="to" type="std::string"/>
    </Action>
    <Action ID="Relocalize"/>
    <Action ID="RequestUnlock">
      <input_port name="d" type="std::string"/>
      <input_port name="r" type="std::string"/>
    </Action>
    <Condition ID="RobotAt">
      <input_port name="r" type="std::string"/>
    </Condition>
  </TreeNodesModel>
</root>
