<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence name="mission with contingencies">
      <ReactiveFallback name="contingency recharge" _contingency="recharge">
        <BatteryOk name="battery_ok"/>
        <KeepRunningUntilFailure>
          <ReactiveFallback>
            <ReactiveSequence>
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <RobotAt l="charger" name="robot_at(charger)"/>
              <ForceSuccess>
                <Charge name="Charge" _skill="Charge" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <RobotAt l="goal" name="robot_at(goal)"/>
              <ForceSuccess>
                <MoveTo from="goal" to="charger" name="MoveTo(goal, charger)" _skill="MoveTo" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <RobotAt l="origin" name="robot_at(origin)"/>
              <ForceSuccess>
                <MoveTo from="origin" to="charger" name="MoveTo(origin, charger)" _skill="MoveTo" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <RobotAt l="shelf" name="robot_at(shelf)"/>
              <ForceSuccess>
                <MoveTo from="shelf" to="charger" name="MoveTo(shelf, charger)" _skill="MoveTo" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
      <ReactiveFallback>
        <ObjectAt o="box" l="goal" name="object_at(box, goal)"/>
        <KeepRunningUntilFailure>
          <ReactiveFallback>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding o="box" name="holding(box)"/>
              <RobotAt l="goal" name="robot_at(goal)"/>
              <ForceSuccess>
                <Place o="box" l="goal" name="Place(box, goal)" _skill="Place" _step="3"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding o="box" name="holding(box)"/>
              <RobotAt l="origin" name="robot_at(origin)"/>
              <ForceSuccess>
                <MoveTo from="origin" to="goal" name="MoveTo(origin, goal)" _skill="MoveTo" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding o="box" name="holding(box)"/>
              <RobotAt l="charger" name="robot_at(charger)"/>
              <ForceSuccess>
                <MoveTo from="charger" to="goal" name="MoveTo(charger, goal)" _skill="MoveTo" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding o="box" name="holding(box)"/>
              <RobotAt l="shelf" name="robot_at(shelf)"/>
              <ForceSuccess>
                <MoveTo from="shelf" to="goal" name="MoveTo(shelf, goal)" _skill="MoveTo" _step="4"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <HandEmpty name="hand_empty"/>
              <ObjectAt o="box" l="origin" name="object_at(box, origin)"/>
              <RobotAt l="origin" name="robot_at(origin)"/>
              <ForceSuccess>
                <Pick o="box" l="origin" name="Pick(box, origin)" _skill="Pick" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <HandEmpty name="hand_empty"/>
              <ObjectAt o="box" l="charger" name="object_at(box, charger)"/>
              <RobotAt l="charger" name="robot_at(charger)"/>
              <ForceSuccess>
                <Pick o="box" l="charger" name="Pick(box, charger)" _skill="Pick" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <HandEmpty name="hand_empty"/>
              <ObjectAt o="box" l="shelf" name="object_at(box, shelf)"/>
              <RobotAt l="shelf" name="robot_at(shelf)"/>
              <ForceSuccess>
                <Pick o="box" l="shelf" name="Pick(box, shelf)" _skill="Pick" _step="3"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <HandEmpty name="hand_empty"/>
              <ObjectAt o="box" l="origin" name="object_at(box, origin)"/>
              <RobotAt l="goal" name="robot_at(goal)"/>
              <ForceSuccess>
                <MoveTo from="goal" to="origin" name="MoveTo(goal, origin)" _skill="MoveTo" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <HandEmpty name="hand_empty"/>
              <ObjectAt o="box" l="shelf" name="object_at(box, shelf)"/>
              <RobotAt l="goal" name="robot_at(goal)"/>
              <ForceSuccess>
                <MoveTo from="goal" to="shelf" name="MoveTo(goal, shelf)" _skill="MoveTo" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <HandEmpty name="hand_empty"/>
              <ObjectAt o="box" l="origin" name="object_at(box, origin)"/>
              <RobotAt l="charger" name="robot_at(charger)"/>
              <ForceSuccess>
                <MoveTo from="charger" to="goal" name="MoveTo(charger, goal)" _skill="MoveTo" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <HandEmpty name="hand_empty"/>
              <ObjectAt o="box" l="shelf" name="object_at(box, shelf)"/>
              <RobotAt l="charger" name="robot_at(charger)"/>
              <ForceSuccess>
                <MoveTo from="charger" to="goal" name="MoveTo(charger, goal)" _skill="MoveTo" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <HandEmpty name="hand_empty"/>
              <ObjectAt o="box" l="shelf" name="object_at(box, shelf)"/>
              <RobotAt l="origin" name="robot_at(origin)"/>
              <ForceSuccess>
                <MoveTo from="origin" to="goal" name="MoveTo(origin, goal)" _skill="MoveTo" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
    </ReactiveSequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="BatteryOk"/>
    <Action ID="Charge"/>
    <Condition ID="HandEmpty"/>
    <Condition ID="Holding">
      <input_port name="o" type="std::string"/>
    </Condition>
    <Action ID="MoveTo">
      <input_port name="from" type="std::string"/>
      <input_port name="to" type="std::string"/>
    </Action>
    <Condition ID="ObjectAt">
      <input_port name="o" type="std::string"/>
      <input_port name="l" type="std::string"/>
    </Condition>
    <Action ID="Pick">
      <input_port name="o" type="std::string"/>
      <input_port name="l" type="std::string"/>
    </Action>
    <Action ID="Place">
      <input_port name="o" type="std::string"/>
      <input_port name="l" type="std::string"/>
    </Action>
    <Condition ID="RobotAt">
      <input_port name="l" type="std::string"/>
    </Condition>
  </TreeNodesModel>
</root>
