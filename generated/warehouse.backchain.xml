<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence name="mission with contingencies">
      <ReactiveFallback name="contingency recharge" _contingency="recharge">
        <BatteryOk name="battery_ok"/>
        <KeepRunningUntilFailure name="keep stepping until the recharge goal">
          <ReactiveFallback name="a step towards the recharge goal">
            <ReactiveSequence name="Recharge when not battery_ok, robot_at(dock)" _leads_to="battery_ok">
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <Recharge name="Recharge" _skill="Recharge"/>
            </ReactiveSequence>
            <ReactiveSequence name="Drive(packing, dock) when not battery_ok, robot_at(packing)" _leads_to="not battery_ok, robot_at(dock)">
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <Drive from="packing" to="dock" name="Drive(packing, dock)" _skill="Drive"/>
            </ReactiveSequence>
            <ReactiveSequence name="Drive(shelf_a, dock) when not battery_ok, robot_at(shelf_a)" _leads_to="not battery_ok, robot_at(dock)">
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
              <Drive from="shelf_a" to="dock" name="Drive(shelf_a, dock)" _skill="Drive"/>
            </ReactiveSequence>
            <ReactiveSequence name="Drive(shelf_b, packing) when not battery_ok, robot_at(shelf_b)" _leads_to="not battery_ok, robot_at(packing)">
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
              <Drive from="shelf_b" to="packing" name="Drive(shelf_b, packing)" _skill="Drive"/>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
      <ReactiveSequence name="goal" _goal="packed(gear), packed(motor), packed(sensor)">
        <ReactiveFallback name="achieve packed(gear)" _achieves="packed(gear)">
          <Packed i="gear" name="packed(gear)"/>
          <ReactiveSequence name="packed(gear) by Pack(gear, packing)">
            <BatteryOk name="battery_ok"/>
            <ReactiveFallback name="achieve item_at(gear, packing)" _achieves="item_at(gear, packing)">
              <ItemAt i="gear" l="packing" name="item_at(gear, packing)"/>
              <ReactiveSequence name="item_at(gear, packing) by Place(gear, packing)">
                <BatteryOk name="battery_ok"/>
                <ReactiveFallback name="achieve holding(gear)" _achieves="holding(gear)">
                  <Holding i="gear" name="holding(gear)"/>
                  <ReactiveSequence name="holding(gear) by Pick(gear, shelf_a)">
                    <ItemAt i="gear" l="shelf_a" name="item_at(gear, shelf_a)"/>
                    <GripperFree name="gripper_free"/>
                    <BatteryOk name="battery_ok"/>
                    <ReactiveFallback name="achieve robot_at(shelf_a)" _achieves="robot_at(shelf_a)">
                      <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
                      <ReactiveSequence name="robot_at(shelf_a) by Drive(dock, shelf_a)">
                        <RobotAt l="dock" name="robot_at(dock)"/>
                        <Drive from="dock" to="shelf_a" name="Drive(dock, shelf_a)" _skill="Drive"/>
                      </ReactiveSequence>
                      <ReactiveSequence name="robot_at(shelf_a) by Drive(packing, shelf_a)">
                        <RobotAt l="packing" name="robot_at(packing)"/>
                        <Drive from="packing" to="shelf_a" name="Drive(packing, shelf_a)" _skill="Drive"/>
                      </ReactiveSequence>
                      <ReactiveSequence name="robot_at(shelf_a) by Drive(shelf_b, shelf_a)">
                        <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
                        <Drive from="shelf_b" to="shelf_a" name="Drive(shelf_b, shelf_a)" _skill="Drive"/>
                      </ReactiveSequence>
                    </ReactiveFallback>
                    <Inverter name="Pick(gear, shelf_a), retried on failure" _retry="Pick(gear, shelf_a)">
                      <KeepRunningUntilFailure name="retry Pick(gear, shelf_a) while it fails">
                        <Inverter name="Pick(gear, shelf_a) did not succeed">
                          <Pick i="gear" l="shelf_a" name="Pick(gear, shelf_a)" _skill="Pick"/>
                        </Inverter>
                      </KeepRunningUntilFailure>
                    </Inverter>
                  </ReactiveSequence>
                  <ReactiveSequence name="holding(gear) by Pick(gear, dock)">
                    <RobotAt l="dock" name="robot_at(dock)"/>
                    <ItemAt i="gear" l="dock" name="item_at(gear, dock)"/>
                    <GripperFree name="gripper_free"/>
                    <BatteryOk name="battery_ok"/>
                    <Inverter name="Pick(gear, dock), retried on failure" _retry="Pick(gear, dock)">
                      <KeepRunningUntilFailure name="retry Pick(gear, dock) while it fails">
                        <Inverter name="Pick(gear, dock) did not succeed">
                          <Pick i="gear" l="dock" name="Pick(gear, dock)" _skill="Pick"/>
                        </Inverter>
                      </KeepRunningUntilFailure>
                    </Inverter>
                  </ReactiveSequence>
                  <ReactiveSequence name="holding(gear) by Pick(gear, shelf_b)">
                    <ItemAt i="gear" l="shelf_b" name="item_at(gear, shelf_b)"/>
                    <GripperFree name="gripper_free"/>
                    <BatteryOk name="battery_ok"/>
                    <ReactiveFallback name="achieve robot_at(shelf_b)" _achieves="robot_at(shelf_b)">
                      <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
                      <ReactiveSequence name="robot_at(shelf_b) by Drive(packing, shelf_b)">
                        <ReactiveFallback name="achieve robot_at(packing)" _achieves="robot_at(packing)">
                          <RobotAt l="packing" name="robot_at(packing)"/>
                          <ReactiveSequence name="robot_at(packing) by Drive(dock, packing)">
                            <RobotAt l="dock" name="robot_at(dock)"/>
                            <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive"/>
                          </ReactiveSequence>
                          <ReactiveSequence name="robot_at(packing) by Drive(shelf_a, packing)">
                            <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
                            <Drive from="shelf_a" to="packing" name="Drive(shelf_a, packing)" _skill="Drive"/>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <Drive from="packing" to="shelf_b" name="Drive(packing, shelf_b)" _skill="Drive"/>
                      </ReactiveSequence>
                      <ReactiveSequence name="robot_at(shelf_b) by Drive(shelf_a, shelf_b)">
                        <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
                        <Drive from="shelf_a" to="shelf_b" name="Drive(shelf_a, shelf_b)" _skill="Drive"/>
                      </ReactiveSequence>
                    </ReactiveFallback>
                    <Inverter name="Pick(gear, shelf_b), retried on failure" _retry="Pick(gear, shelf_b)">
                      <KeepRunningUntilFailure name="retry Pick(gear, shelf_b) while it fails">
                        <Inverter name="Pick(gear, shelf_b) did not succeed">
                          <Pick i="gear" l="shelf_b" name="Pick(gear, shelf_b)" _skill="Pick"/>
                        </Inverter>
                      </KeepRunningUntilFailure>
                    </Inverter>
                  </ReactiveSequence>
                </ReactiveFallback>
                <ReactiveFallback name="achieve robot_at(packing)" _achieves="robot_at(packing)">
                  <RobotAt l="packing" name="robot_at(packing)"/>
                  <ReactiveSequence name="robot_at(packing) by Drive(dock, packing)">
                    <RobotAt l="dock" name="robot_at(dock)"/>
                    <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive"/>
                  </ReactiveSequence>
                  <ReactiveSequence name="robot_at(packing) by Drive(shelf_a, packing)">
                    <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
                    <Drive from="shelf_a" to="packing" name="Drive(shelf_a, packing)" _skill="Drive"/>
                  </ReactiveSequence>
                  <ReactiveSequence name="robot_at(packing) by Drive(shelf_b, packing)">
                    <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
                    <Drive from="shelf_b" to="packing" name="Drive(shelf_b, packing)" _skill="Drive"/>
                  </ReactiveSequence>
                </ReactiveFallback>
                <Place i="gear" l="packing" name="Place(gear, packing)" _skill="Place"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <ReactiveFallback name="achieve robot_at(packing)" _achieves="robot_at(packing)">
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ReactiveSequence name="robot_at(packing) by Drive(dock, packing)">
                <RobotAt l="dock" name="robot_at(dock)"/>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive"/>
              </ReactiveSequence>
              <ReactiveSequence name="robot_at(packing) by Drive(shelf_a, packing)">
                <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
                <Drive from="shelf_a" to="packing" name="Drive(shelf_a, packing)" _skill="Drive"/>
              </ReactiveSequence>
              <ReactiveSequence name="robot_at(packing) by Drive(shelf_b, packing)">
                <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
                <Drive from="shelf_b" to="packing" name="Drive(shelf_b, packing)" _skill="Drive"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <Inverter name="Pack(gear, packing), retried on failure" _retry="Pack(gear, packing)">
              <KeepRunningUntilFailure name="retry Pack(gear, packing) while it fails">
                <Inverter name="Pack(gear, packing) did not succeed">
                  <Pack i="gear" l="packing" name="Pack(gear, packing)" _skill="Pack"/>
                </Inverter>
              </KeepRunningUntilFailure>
            </Inverter>
          </ReactiveSequence>
        </ReactiveFallback>
        <ReactiveFallback name="achieve packed(motor)" _achieves="packed(motor)">
          <Packed i="motor" name="packed(motor)"/>
          <ReactiveSequence name="packed(motor) by Pack(motor, packing)">
            <BatteryOk name="battery_ok"/>
            <ReactiveFallback name="achieve item_at(motor, packing)" _achieves="item_at(motor, packing)">
              <ItemAt i="motor" l="packing" name="item_at(motor, packing)"/>
              <ReactiveSequence name="item_at(motor, packing) by Place(motor, packing)">
                <BatteryOk name="battery_ok"/>
                <ReactiveFallback name="achieve holding(motor)" _achieves="holding(motor)">
                  <Holding i="motor" name="holding(motor)"/>
                  <ReactiveSequence name="holding(motor) by Pick(motor, shelf_a)">
                    <ItemAt i="motor" l="shelf_a" name="item_at(motor, shelf_a)"/>
                    <GripperFree name="gripper_free"/>
                    <BatteryOk name="battery_ok"/>
                    <ReactiveFallback name="achieve robot_at(shelf_a)" _achieves="robot_at(shelf_a)">
                      <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
                      <ReactiveSequence name="robot_at(shelf_a) by Drive(packing, shelf_a)">
                        <RobotAt l="packing" name="robot_at(packing)"/>
                        <Drive from="packing" to="shelf_a" name="Drive(packing, shelf_a)" _skill="Drive"/>
                      </ReactiveSequence>
                      <ReactiveSequence name="robot_at(shelf_a) by Drive(dock, shelf_a)">
                        <RobotAt l="dock" name="robot_at(dock)"/>
                        <Drive from="dock" to="shelf_a" name="Drive(dock, shelf_a)" _skill="Drive"/>
                      </ReactiveSequence>
                      <ReactiveSequence name="robot_at(shelf_a) by Drive(shelf_b, shelf_a)">
                        <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
                        <Drive from="shelf_b" to="shelf_a" name="Drive(shelf_b, shelf_a)" _skill="Drive"/>
                      </ReactiveSequence>
                    </ReactiveFallback>
                    <Inverter name="Pick(motor, shelf_a), retried on failure" _retry="Pick(motor, shelf_a)">
                      <KeepRunningUntilFailure name="retry Pick(motor, shelf_a) while it fails">
                        <Inverter name="Pick(motor, shelf_a) did not succeed">
                          <Pick i="motor" l="shelf_a" name="Pick(motor, shelf_a)" _skill="Pick"/>
                        </Inverter>
                      </KeepRunningUntilFailure>
                    </Inverter>
                  </ReactiveSequence>
                  <ReactiveSequence name="holding(motor) by Pick(motor, dock)">
                    <RobotAt l="dock" name="robot_at(dock)"/>
                    <ItemAt i="motor" l="dock" name="item_at(motor, dock)"/>
                    <GripperFree name="gripper_free"/>
                    <BatteryOk name="battery_ok"/>
                    <Inverter name="Pick(motor, dock), retried on failure" _retry="Pick(motor, dock)">
                      <KeepRunningUntilFailure name="retry Pick(motor, dock) while it fails">
                        <Inverter name="Pick(motor, dock) did not succeed">
                          <Pick i="motor" l="dock" name="Pick(motor, dock)" _skill="Pick"/>
                        </Inverter>
                      </KeepRunningUntilFailure>
                    </Inverter>
                  </ReactiveSequence>
                  <ReactiveSequence name="holding(motor) by Pick(motor, shelf_b)">
                    <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
                    <GripperFree name="gripper_free"/>
                    <BatteryOk name="battery_ok"/>
                    <ReactiveFallback name="achieve robot_at(shelf_b)" _achieves="robot_at(shelf_b)">
                      <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
                      <ReactiveSequence name="robot_at(shelf_b) by Drive(packing, shelf_b)">
                        <ReactiveFallback name="achieve robot_at(packing)" _achieves="robot_at(packing)">
                          <RobotAt l="packing" name="robot_at(packing)"/>
                          <ReactiveSequence name="robot_at(packing) by Drive(dock, packing)">
                            <RobotAt l="dock" name="robot_at(dock)"/>
                            <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive"/>
                          </ReactiveSequence>
                          <ReactiveSequence name="robot_at(packing) by Drive(shelf_a, packing)">
                            <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
                            <Drive from="shelf_a" to="packing" name="Drive(shelf_a, packing)" _skill="Drive"/>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <Drive from="packing" to="shelf_b" name="Drive(packing, shelf_b)" _skill="Drive"/>
                      </ReactiveSequence>
                      <ReactiveSequence name="robot_at(shelf_b) by Drive(shelf_a, shelf_b)">
                        <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
                        <Drive from="shelf_a" to="shelf_b" name="Drive(shelf_a, shelf_b)" _skill="Drive"/>
                      </ReactiveSequence>
                    </ReactiveFallback>
                    <Inverter name="Pick(motor, shelf_b), retried on failure" _retry="Pick(motor, shelf_b)">
                      <KeepRunningUntilFailure name="retry Pick(motor, shelf_b) while it fails">
                        <Inverter name="Pick(motor, shelf_b) did not succeed">
                          <Pick i="motor" l="shelf_b" name="Pick(motor, shelf_b)" _skill="Pick"/>
                        </Inverter>
                      </KeepRunningUntilFailure>
                    </Inverter>
                  </ReactiveSequence>
                </ReactiveFallback>
                <ReactiveFallback name="achieve robot_at(packing)" _achieves="robot_at(packing)">
                  <RobotAt l="packing" name="robot_at(packing)"/>
                  <ReactiveSequence name="robot_at(packing) by Drive(shelf_a, packing)">
                    <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
                    <Drive from="shelf_a" to="packing" name="Drive(shelf_a, packing)" _skill="Drive"/>
                  </ReactiveSequence>
                  <ReactiveSequence name="robot_at(packing) by Drive(dock, packing)">
                    <RobotAt l="dock" name="robot_at(dock)"/>
                    <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive"/>
                  </ReactiveSequence>
                  <ReactiveSequence name="robot_at(packing) by Drive(shelf_b, packing)">
                    <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
                    <Drive from="shelf_b" to="packing" name="Drive(shelf_b, packing)" _skill="Drive"/>
                  </ReactiveSequence>
                </ReactiveFallback>
                <Place i="motor" l="packing" name="Place(motor, packing)" _skill="Place"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <ReactiveFallback name="achieve robot_at(packing)" _achieves="robot_at(packing)">
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ReactiveSequence name="robot_at(packing) by Drive(dock, packing)">
                <RobotAt l="dock" name="robot_at(dock)"/>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive"/>
              </ReactiveSequence>
              <ReactiveSequence name="robot_at(packing) by Drive(shelf_a, packing)">
                <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
                <Drive from="shelf_a" to="packing" name="Drive(shelf_a, packing)" _skill="Drive"/>
              </ReactiveSequence>
              <ReactiveSequence name="robot_at(packing) by Drive(shelf_b, packing)">
                <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
                <Drive from="shelf_b" to="packing" name="Drive(shelf_b, packing)" _skill="Drive"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <Inverter name="Pack(motor, packing), retried on failure" _retry="Pack(motor, packing)">
              <KeepRunningUntilFailure name="retry Pack(motor, packing) while it fails">
                <Inverter name="Pack(motor, packing) did not succeed">
                  <Pack i="motor" l="packing" name="Pack(motor, packing)" _skill="Pack"/>
                </Inverter>
              </KeepRunningUntilFailure>
            </Inverter>
          </ReactiveSequence>
        </ReactiveFallback>
        <ReactiveFallback name="achieve packed(sensor)" _achieves="packed(sensor)">
          <Packed i="sensor" name="packed(sensor)"/>
          <ReactiveSequence name="packed(sensor) by Pack(sensor, packing)">
            <BatteryOk name="battery_ok"/>
            <ReactiveFallback name="achieve item_at(sensor, packing)" _achieves="item_at(sensor, packing)">
              <ItemAt i="sensor" l="packing" name="item_at(sensor, packing)"/>
              <ReactiveSequence name="item_at(sensor, packing) by Place(sensor, packing)">
                <BatteryOk name="battery_ok"/>
                <ReactiveFallback name="achieve holding(sensor)" _achieves="holding(sensor)">
                  <Holding i="sensor" name="holding(sensor)"/>
                  <ReactiveSequence name="holding(sensor) by Pick(sensor, shelf_b)">
                    <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
                    <GripperFree name="gripper_free"/>
                    <BatteryOk name="battery_ok"/>
                    <ReactiveFallback name="achieve robot_at(shelf_b)" _achieves="robot_at(shelf_b)">
                      <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
                      <ReactiveSequence name="robot_at(shelf_b) by Drive(packing, shelf_b)">
                        <ReactiveFallback name="achieve robot_at(packing)" _achieves="robot_at(packing)">
                          <RobotAt l="packing" name="robot_at(packing)"/>
                          <ReactiveSequence name="robot_at(packing) by Drive(dock, packing)">
                            <RobotAt l="dock" name="robot_at(dock)"/>
                            <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive"/>
                          </ReactiveSequence>
                          <ReactiveSequence name="robot_at(packing) by Drive(shelf_a, packing)">
                            <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
                            <Drive from="shelf_a" to="packing" name="Drive(shelf_a, packing)" _skill="Drive"/>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <Drive from="packing" to="shelf_b" name="Drive(packing, shelf_b)" _skill="Drive"/>
                      </ReactiveSequence>
                      <ReactiveSequence name="robot_at(shelf_b) by Drive(shelf_a, shelf_b)">
                        <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
                        <Drive from="shelf_a" to="shelf_b" name="Drive(shelf_a, shelf_b)" _skill="Drive"/>
                      </ReactiveSequence>
                    </ReactiveFallback>
                    <Inverter name="Pick(sensor, shelf_b), retried on failure" _retry="Pick(sensor, shelf_b)">
                      <KeepRunningUntilFailure name="retry Pick(sensor, shelf_b) while it fails">
                        <Inverter name="Pick(sensor, shelf_b) did not succeed">
                          <Pick i="sensor" l="shelf_b" name="Pick(sensor, shelf_b)" _skill="Pick"/>
                        </Inverter>
                      </KeepRunningUntilFailure>
                    </Inverter>
                  </ReactiveSequence>
                  <ReactiveSequence name="holding(sensor) by Pick(sensor, dock)">
                    <RobotAt l="dock" name="robot_at(dock)"/>
                    <ItemAt i="sensor" l="dock" name="item_at(sensor, dock)"/>
                    <GripperFree name="gripper_free"/>
                    <BatteryOk name="battery_ok"/>
                    <Inverter name="Pick(sensor, dock), retried on failure" _retry="Pick(sensor, dock)">
                      <KeepRunningUntilFailure name="retry Pick(sensor, dock) while it fails">
                        <Inverter name="Pick(sensor, dock) did not succeed">
                          <Pick i="sensor" l="dock" name="Pick(sensor, dock)" _skill="Pick"/>
                        </Inverter>
                      </KeepRunningUntilFailure>
                    </Inverter>
                  </ReactiveSequence>
                  <ReactiveSequence name="holding(sensor) by Pick(sensor, shelf_a)">
                    <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
                    <ItemAt i="sensor" l="shelf_a" name="item_at(sensor, shelf_a)"/>
                    <GripperFree name="gripper_free"/>
                    <BatteryOk name="battery_ok"/>
                    <Inverter name="Pick(sensor, shelf_a), retried on failure" _retry="Pick(sensor, shelf_a)">
                      <KeepRunningUntilFailure name="retry Pick(sensor, shelf_a) while it fails">
                        <Inverter name="Pick(sensor, shelf_a) did not succeed">
                          <Pick i="sensor" l="shelf_a" name="Pick(sensor, shelf_a)" _skill="Pick"/>
                        </Inverter>
                      </KeepRunningUntilFailure>
                    </Inverter>
                  </ReactiveSequence>
                </ReactiveFallback>
                <ReactiveFallback name="achieve robot_at(packing)" _achieves="robot_at(packing)">
                  <RobotAt l="packing" name="robot_at(packing)"/>
                  <ReactiveSequence name="robot_at(packing) by Drive(shelf_b, packing)">
                    <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
                    <Drive from="shelf_b" to="packing" name="Drive(shelf_b, packing)" _skill="Drive"/>
                  </ReactiveSequence>
                  <ReactiveSequence name="robot_at(packing) by Drive(shelf_a, packing)">
                    <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
                    <Drive from="shelf_a" to="packing" name="Drive(shelf_a, packing)" _skill="Drive"/>
                  </ReactiveSequence>
                  <ReactiveSequence name="robot_at(packing) by Drive(dock, packing)">
                    <RobotAt l="dock" name="robot_at(dock)"/>
                    <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive"/>
                  </ReactiveSequence>
                </ReactiveFallback>
                <Place i="sensor" l="packing" name="Place(sensor, packing)" _skill="Place"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <ReactiveFallback name="achieve robot_at(packing)" _achieves="robot_at(packing)">
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ReactiveSequence name="robot_at(packing) by Drive(dock, packing)">
                <RobotAt l="dock" name="robot_at(dock)"/>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive"/>
              </ReactiveSequence>
              <ReactiveSequence name="robot_at(packing) by Drive(shelf_a, packing)">
                <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
                <Drive from="shelf_a" to="packing" name="Drive(shelf_a, packing)" _skill="Drive"/>
              </ReactiveSequence>
              <ReactiveSequence name="robot_at(packing) by Drive(shelf_b, packing)">
                <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
                <Drive from="shelf_b" to="packing" name="Drive(shelf_b, packing)" _skill="Drive"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <Inverter name="Pack(sensor, packing), retried on failure" _retry="Pack(sensor, packing)">
              <KeepRunningUntilFailure name="retry Pack(sensor, packing) while it fails">
                <Inverter name="Pack(sensor, packing) did not succeed">
                  <Pack i="sensor" l="packing" name="Pack(sensor, packing)" _skill="Pack"/>
                </Inverter>
              </KeepRunningUntilFailure>
            </Inverter>
          </ReactiveSequence>
        </ReactiveFallback>
      </ReactiveSequence>
    </ReactiveSequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="BatteryOk"/>
    <Action ID="Drive">
      <input_port name="from" type="std::string"/>
      <input_port name="to" type="std::string"/>
    </Action>
    <Condition ID="GripperFree"/>
    <Condition ID="Holding">
      <input_port name="i" type="std::string"/>
    </Condition>
    <Condition ID="ItemAt">
      <input_port name="i" type="std::string"/>
      <input_port name="l" type="std::string"/>
    </Condition>
    <Action ID="Pack">
      <input_port name="i" type="std::string"/>
      <input_port name="l" type="std::string"/>
    </Action>
    <Condition ID="Packed">
      <input_port name="i" type="std::string"/>
    </Condition>
    <Action ID="Pick">
      <input_port name="i" type="std::string"/>
      <input_port name="l" type="std::string"/>
    </Action>
    <Action ID="Place">
      <input_port name="i" type="std::string"/>
      <input_port name="l" type="std::string"/>
    </Action>
    <Action ID="Recharge"/>
    <Condition ID="RobotAt">
      <input_port name="l" type="std::string"/>
    </Condition>
  </TreeNodesModel>
</root>
