<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence name="mission with contingencies">
      <ReactiveFallback name="contingency recharge" _contingency="recharge">
        <BatteryOk name="battery_ok"/>
        <KeepRunningUntilFailure name="keep stepping until the recharge goal">
          <ReactiveFallback name="a step towards the recharge goal">
            <ReactiveSequence name="Charge when not battery_ok, robot_at(charger)" _leads_to="battery_ok">
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <RobotAt l="charger" name="robot_at(charger)"/>
              <Charge name="Charge" _skill="Charge"/>
            </ReactiveSequence>
            <ReactiveSequence name="MoveTo(goal, charger) when not battery_ok, robot_at(goal)" _leads_to="not battery_ok, robot_at(charger)">
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <RobotAt l="goal" name="robot_at(goal)"/>
              <MoveTo from="goal" to="charger" name="MoveTo(goal, charger)" _skill="MoveTo"/>
            </ReactiveSequence>
            <ReactiveSequence name="MoveTo(origin, charger) when not battery_ok, robot_at(origin)" _leads_to="not battery_ok, robot_at(charger)">
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <RobotAt l="origin" name="robot_at(origin)"/>
              <MoveTo from="origin" to="charger" name="MoveTo(origin, charger)" _skill="MoveTo"/>
            </ReactiveSequence>
            <ReactiveSequence name="MoveTo(shelf, charger) when not battery_ok, robot_at(shelf)" _leads_to="not battery_ok, robot_at(charger)">
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <RobotAt l="shelf" name="robot_at(shelf)"/>
              <MoveTo from="shelf" to="charger" name="MoveTo(shelf, charger)" _skill="MoveTo"/>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
      <ReactiveFallback name="achieve object_at(box, goal)" _achieves="object_at(box, goal)">
        <ObjectAt o="box" l="goal" name="object_at(box, goal)"/>
        <ReactiveSequence name="object_at(box, goal) by Place(box, goal)">
          <BatteryOk name="battery_ok"/>
          <ReactiveFallback name="achieve holding(box)" _achieves="holding(box)">
            <Holding o="box" name="holding(box)"/>
            <ReactiveSequence name="holding(box) by Pick(box, origin)">
              <ObjectAt o="box" l="origin" name="object_at(box, origin)"/>
              <HandEmpty name="hand_empty"/>
              <BatteryOk name="battery_ok"/>
              <ReactiveFallback name="achieve robot_at(origin)" _achieves="robot_at(origin)">
                <RobotAt l="origin" name="robot_at(origin)"/>
                <ReactiveSequence name="robot_at(origin) by MoveTo(charger, origin)">
                  <RobotAt l="charger" name="robot_at(charger)"/>
                  <MoveTo from="charger" to="origin" name="MoveTo(charger, origin)" _skill="MoveTo"/>
                </ReactiveSequence>
                <ReactiveSequence name="robot_at(origin) by MoveTo(goal, origin)">
                  <RobotAt l="goal" name="robot_at(goal)"/>
                  <MoveTo from="goal" to="origin" name="MoveTo(goal, origin)" _skill="MoveTo"/>
                </ReactiveSequence>
                <ReactiveSequence name="robot_at(origin) by MoveTo(shelf, origin)">
                  <RobotAt l="shelf" name="robot_at(shelf)"/>
                  <MoveTo from="shelf" to="origin" name="MoveTo(shelf, origin)" _skill="MoveTo"/>
                </ReactiveSequence>
              </ReactiveFallback>
              <Inverter name="Pick(box, origin), retried on failure" _retry="Pick(box, origin)">
                <KeepRunningUntilFailure name="retry Pick(box, origin) while it fails">
                  <Inverter name="Pick(box, origin) did not succeed">
                    <Pick o="box" l="origin" name="Pick(box, origin)" _skill="Pick"/>
                  </Inverter>
                </KeepRunningUntilFailure>
              </Inverter>
            </ReactiveSequence>
            <ReactiveSequence name="holding(box) by Pick(box, charger)">
              <RobotAt l="charger" name="robot_at(charger)"/>
              <ObjectAt o="box" l="charger" name="object_at(box, charger)"/>
              <HandEmpty name="hand_empty"/>
              <BatteryOk name="battery_ok"/>
              <Inverter name="Pick(box, charger), retried on failure" _retry="Pick(box, charger)">
                <KeepRunningUntilFailure name="retry Pick(box, charger) while it fails">
                  <Inverter name="Pick(box, charger) did not succeed">
                    <Pick o="box" l="charger" name="Pick(box, charger)" _skill="Pick"/>
                  </Inverter>
                </KeepRunningUntilFailure>
              </Inverter>
            </ReactiveSequence>
            <ReactiveSequence name="holding(box) by Pick(box, shelf)">
              <ObjectAt o="box" l="shelf" name="object_at(box, shelf)"/>
              <HandEmpty name="hand_empty"/>
              <BatteryOk name="battery_ok"/>
              <ReactiveFallback name="achieve robot_at(shelf)" _achieves="robot_at(shelf)">
                <RobotAt l="shelf" name="robot_at(shelf)"/>
                <ReactiveSequence name="robot_at(shelf) by MoveTo(origin, shelf)">
                  <RobotAt l="origin" name="robot_at(origin)"/>
                  <MoveTo from="origin" to="shelf" name="MoveTo(origin, shelf)" _skill="MoveTo"/>
                </ReactiveSequence>
                <ReactiveSequence name="robot_at(shelf) by MoveTo(charger, shelf)">
                  <RobotAt l="charger" name="robot_at(charger)"/>
                  <MoveTo from="charger" to="shelf" name="MoveTo(charger, shelf)" _skill="MoveTo"/>
                </ReactiveSequence>
                <ReactiveSequence name="robot_at(shelf) by MoveTo(goal, shelf)">
                  <RobotAt l="goal" name="robot_at(goal)"/>
                  <MoveTo from="goal" to="shelf" name="MoveTo(goal, shelf)" _skill="MoveTo"/>
                </ReactiveSequence>
              </ReactiveFallback>
              <Inverter name="Pick(box, shelf), retried on failure" _retry="Pick(box, shelf)">
                <KeepRunningUntilFailure name="retry Pick(box, shelf) while it fails">
                  <Inverter name="Pick(box, shelf) did not succeed">
                    <Pick o="box" l="shelf" name="Pick(box, shelf)" _skill="Pick"/>
                  </Inverter>
                </KeepRunningUntilFailure>
              </Inverter>
            </ReactiveSequence>
          </ReactiveFallback>
          <ReactiveFallback name="achieve robot_at(goal)" _achieves="robot_at(goal)">
            <RobotAt l="goal" name="robot_at(goal)"/>
            <ReactiveSequence name="robot_at(goal) by MoveTo(origin, goal)">
              <RobotAt l="origin" name="robot_at(origin)"/>
              <MoveTo from="origin" to="goal" name="MoveTo(origin, goal)" _skill="MoveTo"/>
            </ReactiveSequence>
            <ReactiveSequence name="robot_at(goal) by MoveTo(charger, goal)">
              <RobotAt l="charger" name="robot_at(charger)"/>
              <MoveTo from="charger" to="goal" name="MoveTo(charger, goal)" _skill="MoveTo"/>
            </ReactiveSequence>
            <ReactiveSequence name="robot_at(goal) by MoveTo(shelf, goal)">
              <RobotAt l="shelf" name="robot_at(shelf)"/>
              <MoveTo from="shelf" to="goal" name="MoveTo(shelf, goal)" _skill="MoveTo"/>
            </ReactiveSequence>
          </ReactiveFallback>
          <Place o="box" l="goal" name="Place(box, goal)" _skill="Place"/>
        </ReactiveSequence>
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
