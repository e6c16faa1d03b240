<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence name="mission with contingencies">
      <ReactiveFallback name="contingency relocalize" _contingency="relocalize">
        <Localized name="localized"/>
        <KeepRunningUntilFailure name="keep stepping until the relocalize goal">
          <ReactiveFallback name="a step towards the relocalize goal">
            <ReactiveSequence name="Relocalize when not localized" _leads_to="localized">
              <Inverter name="not localized">
                <Localized name="localized"/>
              </Inverter>
              <Relocalize name="Relocalize" _skill="Relocalize"/>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
      <ReactiveFallback name="achieve robot_at(lab)" _achieves="robot_at(lab)">
        <RobotAt r="lab" name="robot_at(lab)"/>
        <ReactiveSequence name="robot_at(lab) by PassDoor(lab_door_a, hall_a, lab)">
          <Localized name="localized"/>
          <ReactiveFallback name="achieve door_open(lab_door_a)" _achieves="door_open(lab_door_a)">
            <DoorOpen d="lab_door_a" name="door_open(lab_door_a)"/>
            <ReactiveSequence name="door_open(lab_door_a) by OpenDoor(lab_door_a, hall_a)">
              <Inverter name="not door_open(lab_door_a)">
                <DoorOpen d="lab_door_a" name="door_open(lab_door_a)"/>
              </Inverter>
              <ReactiveFallback name="achieve not locked(lab_door_a)" _achieves="not locked(lab_door_a)">
                <Inverter name="not locked(lab_door_a)">
                  <Locked d="lab_door_a" name="locked(lab_door_a)"/>
                </Inverter>
                <ReactiveSequence name="not locked(lab_door_a) by RequestUnlock(lab_door_a, hall_a)">
                  <RobotAt r="hall_a" name="robot_at(hall_a)"/>
                  <Locked d="lab_door_a" name="locked(lab_door_a)"/>
                  <RequestUnlock d="lab_door_a" r="hall_a" name="RequestUnlock(lab_door_a, hall_a)" _skill="RequestUnlock"/>
                </ReactiveSequence>
              </ReactiveFallback>
              <ReactiveFallback name="achieve robot_at(hall_a)" _achieves="robot_at(hall_a)">
                <RobotAt r="hall_a" name="robot_at(hall_a)"/>
                <ReactiveSequence name="robot_at(hall_a) by PassDoor(office_door, office, hall_a)">
                  <RobotAt r="office" name="robot_at(office)"/>
                  <Localized name="localized"/>
                  <ReactiveFallback name="achieve door_open(office_door)" _achieves="door_open(office_door)">
                    <DoorOpen d="office_door" name="door_open(office_door)"/>
                    <ReactiveSequence name="door_open(office_door) by OpenDoor(office_door, office)">
                      <RobotAt r="office" name="robot_at(office)"/>
                      <Inverter name="not door_open(office_door)">
                        <DoorOpen d="office_door" name="door_open(office_door)"/>
                      </Inverter>
                      <ReactiveFallback name="achieve not locked(office_door)" _achieves="not locked(office_door)">
                        <Inverter name="not locked(office_door)">
                          <Locked d="office_door" name="locked(office_door)"/>
                        </Inverter>
                        <ReactiveSequence name="not locked(office_door) by RequestUnlock(office_door, office)">
                          <RobotAt r="office" name="robot_at(office)"/>
                          <Locked d="office_door" name="locked(office_door)"/>
                          <RequestUnlock d="office_door" r="office" name="RequestUnlock(office_door, office)" _skill="RequestUnlock"/>
                        </ReactiveSequence>
                      </ReactiveFallback>
                      <Inverter name="OpenDoor(office_door, office), retried on failure" _retry="OpenDoor(office_door, office)">
                        <KeepRunningUntilFailure name="retry OpenDoor(office_door, office) while it fails">
                          <Inverter name="OpenDoor(office_door, office) did not succeed">
                            <OpenDoor d="office_door" r="office" name="OpenDoor(office_door, office)" _skill="OpenDoor"/>
                          </Inverter>
                        </KeepRunningUntilFailure>
                      </Inverter>
                    </ReactiveSequence>
                  </ReactiveFallback>
                  <PassDoor d="office_door" from="office" to="hall_a" name="PassDoor(office_door, office, hall_a)" _skill="PassDoor"/>
                </ReactiveSequence>
                <ReactiveSequence name="robot_at(hall_a) by Drive(hall_b, hall_a)">
                  <RobotAt r="hall_b" name="robot_at(hall_b)"/>
                  <Localized name="localized"/>
                  <Drive from="hall_b" to="hall_a" name="Drive(hall_b, hall_a)" _skill="Drive"/>
                </ReactiveSequence>
              </ReactiveFallback>
              <Inverter name="OpenDoor(lab_door_a, hall_a), retried on failure" _retry="OpenDoor(lab_door_a, hall_a)">
                <KeepRunningUntilFailure name="retry OpenDoor(lab_door_a, hall_a) while it fails">
                  <Inverter name="OpenDoor(lab_door_a, hall_a) did not succeed">
                    <OpenDoor d="lab_door_a" r="hall_a" name="OpenDoor(lab_door_a, hall_a)" _skill="OpenDoor"/>
                  </Inverter>
                </KeepRunningUntilFailure>
              </Inverter>
            </ReactiveSequence>
          </ReactiveFallback>
          <ReactiveFallback name="achieve robot_at(hall_a)" _achieves="robot_at(hall_a)">
            <RobotAt r="hall_a" name="robot_at(hall_a)"/>
            <ReactiveSequence name="robot_at(hall_a) by PassDoor(office_door, office, hall_a)">
              <RobotAt r="office" name="robot_at(office)"/>
              <DoorOpen d="office_door" name="door_open(office_door)"/>
              <Localized name="localized"/>
              <PassDoor d="office_door" from="office" to="hall_a" name="PassDoor(office_door, office, hall_a)" _skill="PassDoor"/>
            </ReactiveSequence>
            <ReactiveSequence name="robot_at(hall_a) by Drive(hall_b, hall_a)">
              <RobotAt r="hall_b" name="robot_at(hall_b)"/>
              <Localized name="localized"/>
              <Drive from="hall_b" to="hall_a" name="Drive(hall_b, hall_a)" _skill="Drive"/>
            </ReactiveSequence>
          </ReactiveFallback>
          <PassDoor d="lab_door_a" from="hall_a" to="lab" name="PassDoor(lab_door_a, hall_a, lab)" _skill="PassDoor"/>
        </ReactiveSequence>
        <ReactiveSequence name="robot_at(lab) by PassDoor(lab_door_b, hall_b, lab)">
          <RobotAt r="hall_b" name="robot_at(hall_b)"/>
          <DoorOpen d="lab_door_b" name="door_open(lab_door_b)"/>
          <Localized name="localized"/>
          <PassDoor d="lab_door_b" from="hall_b" to="lab" name="PassDoor(lab_door_b, hall_b, lab)" _skill="PassDoor"/>
        </ReactiveSequence>
      </ReactiveFallback>
    </ReactiveSequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="DoorOpen">
      <input_port name="d" type="std::string"/>
    </Condition>
    <Action ID="Drive">
      <input_port name="from" type="std::string"/>
      <input_port name="to" type="std::string"/>
    </Action>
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
