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
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Recharge name="Recharge" _skill="Recharge" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Drive from="packing" to="dock" name="Drive(packing, dock)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
              <ForceSuccess>
                <Drive from="shelf_a" to="dock" name="Drive(shelf_a, dock)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
              <ForceSuccess>
                <Drive from="shelf_b" to="packing" name="Drive(shelf_b, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
      <ReactiveFallback>
        <ReactiveSequence>
          <Packed i="gear" name="packed(gear)"/>
          <Packed i="motor" name="packed(motor)"/>
          <Packed i="sensor" name="packed(sensor)"/>
        </ReactiveSequence>
        <KeepRunningUntilFailure>
          <ReactiveFallback>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <ItemAt i="sensor" l="packing" name="item_at(sensor, packing)"/>
              <Packed i="gear" name="packed(gear)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Pack i="sensor" l="packing" name="Pack(sensor, packing)" _skill="Pack" _step="16"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="sensor" name="holding(sensor)"/>
              <Packed i="gear" name="packed(gear)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Place i="sensor" l="packing" name="Place(sensor, packing)" _skill="Place" _step="15"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <ItemAt i="sensor" l="packing" name="item_at(sensor, packing)"/>
              <Packed i="gear" name="packed(gear)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <ItemAt i="motor" l="packing" name="item_at(motor, packing)"/>
              <ItemAt i="sensor" l="packing" name="item_at(sensor, packing)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Pack i="motor" l="packing" name="Pack(motor, packing)" _skill="Pack" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="sensor" name="holding(sensor)"/>
              <ItemAt i="motor" l="packing" name="item_at(motor, packing)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Pack i="motor" l="packing" name="Pack(motor, packing)" _skill="Pack" _step="14"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="sensor" name="holding(sensor)"/>
              <Packed i="gear" name="packed(gear)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="sensor" name="holding(sensor)"/>
              <Packed i="gear" name="packed(gear)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
              <ForceSuccess>
                <Drive from="shelf_b" to="packing" name="Drive(shelf_b, packing)" _skill="Drive" _step="14"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <ItemAt i="motor" l="packing" name="item_at(motor, packing)"/>
              <ItemAt i="sensor" l="packing" name="item_at(sensor, packing)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="sensor" name="holding(sensor)"/>
              <ItemAt i="gear" l="packing" name="item_at(gear, packing)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Pack i="gear" l="packing" name="Pack(gear, packing)" _skill="Pack" _step="6"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="sensor" name="holding(sensor)"/>
              <ItemAt i="motor" l="packing" name="item_at(motor, packing)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
              <ForceSuccess>
                <Drive from="shelf_b" to="packing" name="Drive(shelf_b, packing)" _skill="Drive" _step="13"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="sensor" name="holding(sensor)"/>
              <ItemAt i="motor" l="packing" name="item_at(motor, packing)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
              <ForceSuccess>
                <Pick i="sensor" l="shelf_b" name="Pick(sensor, shelf_b)" _skill="Pick" _step="13"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="sensor" l="dock" name="item_at(sensor, dock)"/>
              <Packed i="gear" name="packed(gear)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Pick i="sensor" l="dock" name="Pick(sensor, dock)" _skill="Pick" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="sensor" name="holding(sensor)"/>
              <ItemAt i="gear" l="packing" name="item_at(gear, packing)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
              <ForceSuccess>
                <Drive from="shelf_b" to="packing" name="Drive(shelf_b, packing)" _skill="Drive" _step="5"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="motor" l="packing" name="item_at(motor, packing)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
              <ForceSuccess>
                <Pick i="sensor" l="shelf_b" name="Pick(sensor, shelf_b)" _skill="Pick" _step="12"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Drive from="packing" to="shelf_b" name="Drive(packing, shelf_b)" _skill="Drive" _step="12"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="motor" l="packing" name="item_at(motor, packing)"/>
              <ItemAt i="sensor" l="dock" name="item_at(sensor, dock)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Pick i="sensor" l="dock" name="Pick(sensor, dock)" _skill="Pick" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="packing" name="item_at(gear, packing)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
              <ForceSuccess>
                <Pick i="sensor" l="shelf_b" name="Pick(sensor, shelf_b)" _skill="Pick" _step="4"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="motor" l="packing" name="item_at(motor, packing)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Drive from="packing" to="shelf_b" name="Drive(packing, shelf_b)" _skill="Drive" _step="11"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="packing" name="item_at(gear, packing)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Pack i="gear" l="packing" name="Pack(gear, packing)" _skill="Pack" _step="11"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="motor" l="packing" name="item_at(motor, packing)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Pack i="motor" l="packing" name="Pack(motor, packing)" _skill="Pack" _step="8"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="packing" name="item_at(gear, packing)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Drive from="packing" to="shelf_b" name="Drive(packing, shelf_b)" _skill="Drive" _step="3"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="motor" name="holding(motor)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Place i="motor" l="packing" name="Place(motor, packing)" _skill="Place" _step="10"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="motor" l="packing" name="item_at(motor, packing)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="gear" name="holding(gear)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Place i="gear" l="packing" name="Place(gear, packing)" _skill="Place" _step="10"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="packing" name="item_at(gear, packing)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="motor" name="holding(motor)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
              <ForceSuccess>
                <Drive from="shelf_a" to="packing" name="Drive(shelf_a, packing)" _skill="Drive" _step="9"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="motor" name="holding(motor)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="gear" name="holding(gear)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
              <ForceSuccess>
                <Drive from="shelf_b" to="packing" name="Drive(shelf_b, packing)" _skill="Drive" _step="9"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="motor" name="holding(motor)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
              <ForceSuccess>
                <Drive from="shelf_b" to="packing" name="Drive(shelf_b, packing)" _skill="Drive" _step="6"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="gear" name="holding(gear)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="motor" l="shelf_a" name="item_at(motor, shelf_a)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
              <ForceSuccess>
                <Pick i="motor" l="shelf_a" name="Pick(motor, shelf_a)" _skill="Pick" _step="8"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_b" name="item_at(gear, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
              <ForceSuccess>
                <Pick i="gear" l="shelf_b" name="Pick(gear, shelf_b)" _skill="Pick" _step="8"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
              <ForceSuccess>
                <Pick i="motor" l="shelf_b" name="Pick(motor, shelf_b)" _skill="Pick" _step="5"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="motor" l="dock" name="item_at(motor, dock)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Pick i="motor" l="dock" name="Pick(motor, dock)" _skill="Pick" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="dock" name="item_at(gear, dock)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Pick i="gear" l="dock" name="Pick(gear, dock)" _skill="Pick" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="motor" l="shelf_a" name="item_at(motor, shelf_a)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Drive from="packing" to="shelf_a" name="Drive(packing, shelf_a)" _skill="Drive" _step="7"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_b" name="item_at(gear, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Drive from="packing" to="shelf_b" name="Drive(packing, shelf_b)" _skill="Drive" _step="7"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Drive from="packing" to="shelf_b" name="Drive(packing, shelf_b)" _skill="Drive" _step="4"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="packing" name="item_at(gear, packing)"/>
              <ItemAt i="motor" l="shelf_a" name="item_at(motor, shelf_a)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Pack i="gear" l="packing" name="Pack(gear, packing)" _skill="Pack" _step="6"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="motor" l="shelf_a" name="item_at(motor, shelf_a)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_b" name="item_at(gear, shelf_b)"/>
              <ItemAt i="motor" l="packing" name="item_at(motor, packing)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Pack i="motor" l="packing" name="Pack(motor, packing)" _skill="Pack" _step="6"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="packing" name="item_at(gear, packing)"/>
              <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Pack i="gear" l="packing" name="Pack(gear, packing)" _skill="Pack" _step="3"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="gear" name="packed(gear)"/>
              <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
              <ForceSuccess>
                <Drive from="shelf_a" to="packing" name="Drive(shelf_a, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_b" name="item_at(gear, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <Packed i="motor" name="packed(motor)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="gear" name="holding(gear)"/>
              <ItemAt i="motor" l="shelf_a" name="item_at(motor, shelf_a)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Place i="gear" l="packing" name="Place(gear, packing)" _skill="Place" _step="5"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="packing" name="item_at(gear, packing)"/>
              <ItemAt i="motor" l="shelf_a" name="item_at(motor, shelf_a)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="motor" name="holding(motor)"/>
              <ItemAt i="gear" l="shelf_b" name="item_at(gear, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Place i="motor" l="packing" name="Place(motor, packing)" _skill="Place" _step="5"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="gear" name="holding(gear)"/>
              <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Place i="gear" l="packing" name="Place(gear, packing)" _skill="Place" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="packing" name="item_at(gear, packing)"/>
              <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_b" name="item_at(gear, shelf_b)"/>
              <ItemAt i="motor" l="packing" name="item_at(motor, packing)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="gear" name="holding(gear)"/>
              <ItemAt i="motor" l="shelf_a" name="item_at(motor, shelf_a)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
              <ForceSuccess>
                <Drive from="shelf_a" to="packing" name="Drive(shelf_a, packing)" _skill="Drive" _step="4"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="gear" name="holding(gear)"/>
              <ItemAt i="motor" l="shelf_a" name="item_at(motor, shelf_a)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="motor" name="holding(motor)"/>
              <ItemAt i="gear" l="shelf_b" name="item_at(gear, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
              <ForceSuccess>
                <Drive from="shelf_a" to="packing" name="Drive(shelf_a, packing)" _skill="Drive" _step="4"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="gear" name="holding(gear)"/>
              <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="gear" name="holding(gear)"/>
              <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
              <ForceSuccess>
                <Drive from="shelf_a" to="packing" name="Drive(shelf_a, packing)" _skill="Drive" _step="4"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="gear" name="holding(gear)"/>
              <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
              <ForceSuccess>
                <Drive from="shelf_b" to="packing" name="Drive(shelf_b, packing)" _skill="Drive" _step="4"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <Holding i="motor" name="holding(motor)"/>
              <ItemAt i="gear" l="shelf_b" name="item_at(gear, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_a" name="item_at(gear, shelf_a)"/>
              <ItemAt i="motor" l="shelf_a" name="item_at(motor, shelf_a)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
              <ForceSuccess>
                <Pick i="gear" l="shelf_a" name="Pick(gear, shelf_a)" _skill="Pick" _step="3"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="dock" name="item_at(gear, dock)"/>
              <ItemAt i="motor" l="shelf_a" name="item_at(motor, shelf_a)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Pick i="gear" l="dock" name="Pick(gear, dock)" _skill="Pick" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_b" name="item_at(gear, shelf_b)"/>
              <ItemAt i="motor" l="shelf_a" name="item_at(motor, shelf_a)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
              <ForceSuccess>
                <Pick i="motor" l="shelf_a" name="Pick(motor, shelf_a)" _skill="Pick" _step="3"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="dock" name="item_at(gear, dock)"/>
              <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Pick i="gear" l="dock" name="Pick(gear, dock)" _skill="Pick" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_a" name="item_at(gear, shelf_a)"/>
              <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
              <ForceSuccess>
                <Pick i="gear" l="shelf_a" name="Pick(gear, shelf_a)" _skill="Pick" _step="3"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_b" name="item_at(gear, shelf_b)"/>
              <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="shelf_b" name="robot_at(shelf_b)"/>
              <ForceSuccess>
                <Pick i="gear" l="shelf_b" name="Pick(gear, shelf_b)" _skill="Pick" _step="3"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_b" name="item_at(gear, shelf_b)"/>
              <ItemAt i="motor" l="dock" name="item_at(motor, dock)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Pick i="motor" l="dock" name="Pick(motor, dock)" _skill="Pick" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_a" name="item_at(gear, shelf_a)"/>
              <ItemAt i="motor" l="shelf_a" name="item_at(motor, shelf_a)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Drive from="packing" to="shelf_a" name="Drive(packing, shelf_a)" _skill="Drive" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_b" name="item_at(gear, shelf_b)"/>
              <ItemAt i="motor" l="shelf_a" name="item_at(motor, shelf_a)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Drive from="packing" to="shelf_a" name="Drive(packing, shelf_a)" _skill="Drive" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_a" name="item_at(gear, shelf_a)"/>
              <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Drive from="packing" to="shelf_a" name="Drive(packing, shelf_a)" _skill="Drive" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_b" name="item_at(gear, shelf_b)"/>
              <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="packing" name="robot_at(packing)"/>
              <ForceSuccess>
                <Drive from="packing" to="shelf_b" name="Drive(packing, shelf_b)" _skill="Drive" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_a" name="item_at(gear, shelf_a)"/>
              <ItemAt i="motor" l="shelf_a" name="item_at(motor, shelf_a)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_b" name="item_at(gear, shelf_b)"/>
              <ItemAt i="motor" l="shelf_a" name="item_at(motor, shelf_a)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_a" name="item_at(gear, shelf_a)"/>
              <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_b" name="item_at(gear, shelf_b)"/>
              <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="dock" name="robot_at(dock)"/>
              <ForceSuccess>
                <Drive from="dock" to="packing" name="Drive(dock, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <GripperFree name="gripper_free"/>
              <ItemAt i="gear" l="shelf_b" name="item_at(gear, shelf_b)"/>
              <ItemAt i="motor" l="shelf_b" name="item_at(motor, shelf_b)"/>
              <ItemAt i="sensor" l="shelf_b" name="item_at(sensor, shelf_b)"/>
              <RobotAt l="shelf_a" name="robot_at(shelf_a)"/>
              <ForceSuccess>
                <Drive from="shelf_a" to="packing" name="Drive(shelf_a, packing)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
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
