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
      <ReactiveFallback name="contingency swap_battery" _contingency="swap_battery">
        <BatteryOk name="battery_ok"/>
        <KeepRunningUntilFailure>
          <ReactiveFallback>
            <ReactiveSequence>
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <DroneAt s="base" name="drone_at(base)"/>
              <Landed name="landed"/>
              <ForceSuccess>
                <SwapBattery s="base" name="SwapBattery(base)" _skill="SwapBattery" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <DroneAt s="base" name="drone_at(base)"/>
              <Flying name="flying"/>
              <ForceSuccess>
                <Land s="base" name="Land(base)" _skill="Land" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <DroneAt s="turbine_1" name="drone_at(turbine_1)"/>
              <Flying name="flying"/>
              <Localized name="localized"/>
              <ForceSuccess>
                <FlyTo from="turbine_1" to="base" name="FlyTo(turbine_1, base)" _skill="FlyTo" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <DroneAt s="turbine_3" name="drone_at(turbine_3)"/>
              <Flying name="flying"/>
              <Localized name="localized"/>
              <ForceSuccess>
                <FlyTo from="turbine_3" to="base" name="FlyTo(turbine_3, base)" _skill="FlyTo" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <DroneAt s="turbine_2" name="drone_at(turbine_2)"/>
              <Flying name="flying"/>
              <Localized name="localized"/>
              <ForceSuccess>
                <FlyTo from="turbine_2" to="turbine_1" name="FlyTo(turbine_2, turbine_1)" _skill="FlyTo" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
      <ReactiveFallback>
        <ReactiveSequence>
          <Inspected s="turbine_1" name="inspected(turbine_1)"/>
          <Inspected s="turbine_2" name="inspected(turbine_2)"/>
          <Inspected s="turbine_3" name="inspected(turbine_3)"/>
          <DroneAt s="base" name="drone_at(base)"/>
          <Landed name="landed"/>
        </ReactiveSequence>
        <KeepRunningUntilFailure>
          <ReactiveFallback>
            <ReactiveSequence>
              <DroneAt s="base" name="drone_at(base)"/>
              <Flying name="flying"/>
              <Inspected s="turbine_1" name="inspected(turbine_1)"/>
              <Inspected s="turbine_2" name="inspected(turbine_2)"/>
              <Inspected s="turbine_3" name="inspected(turbine_3)"/>
              <ForceSuccess>
                <Land s="base" name="Land(base)" _skill="Land" _step="11"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <DroneAt s="turbine_3" name="drone_at(turbine_3)"/>
              <Flying name="flying"/>
              <Inspected s="turbine_1" name="inspected(turbine_1)"/>
              <Inspected s="turbine_2" name="inspected(turbine_2)"/>
              <Inspected s="turbine_3" name="inspected(turbine_3)"/>
              <Localized name="localized"/>
              <ForceSuccess>
                <FlyTo from="turbine_3" to="base" name="FlyTo(turbine_3, base)" _skill="FlyTo" _step="10"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <DroneAt s="turbine_2" name="drone_at(turbine_2)"/>
              <Flying name="flying"/>
              <Inspected s="turbine_1" name="inspected(turbine_1)"/>
              <Inspected s="turbine_2" name="inspected(turbine_2)"/>
              <Inspected s="turbine_3" name="inspected(turbine_3)"/>
              <Localized name="localized"/>
              <ForceSuccess>
                <FlyTo from="turbine_2" to="turbine_3" name="FlyTo(turbine_2, turbine_3)" _skill="FlyTo" _step="9"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <DroneAt s="turbine_2" name="drone_at(turbine_2)"/>
              <Flying name="flying"/>
              <Inspected s="turbine_1" name="inspected(turbine_1)"/>
              <Inspected s="turbine_3" name="inspected(turbine_3)"/>
              <Localized name="localized"/>
              <ForceSuccess>
                <Inspect s="turbine_2" name="Inspect(turbine_2)" _skill="Inspect" _step="8"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <DroneAt s="turbine_3" name="drone_at(turbine_3)"/>
              <Flying name="flying"/>
              <Inspected s="turbine_1" name="inspected(turbine_1)"/>
              <Inspected s="turbine_3" name="inspected(turbine_3)"/>
              <Localized name="localized"/>
              <ForceSuccess>
                <FlyTo from="turbine_3" to="turbine_2" name="FlyTo(turbine_3, turbine_2)" _skill="FlyTo" _step="7"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <DroneAt s="turbine_3" name="drone_at(turbine_3)"/>
              <Flying name="flying"/>
              <Inspected s="turbine_1" name="inspected(turbine_1)"/>
              <Localized name="localized"/>
              <ForceSuccess>
                <Inspect s="turbine_3" name="Inspect(turbine_3)" _skill="Inspect" _step="6"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <DroneAt s="base" name="drone_at(base)"/>
              <Flying name="flying"/>
              <Inspected s="turbine_1" name="inspected(turbine_1)"/>
              <Localized name="localized"/>
              <ForceSuccess>
                <FlyTo from="base" to="turbine_3" name="FlyTo(base, turbine_3)" _skill="FlyTo" _step="5"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <DroneAt s="turbine_1" name="drone_at(turbine_1)"/>
              <Flying name="flying"/>
              <Inspected s="turbine_1" name="inspected(turbine_1)"/>
              <Localized name="localized"/>
              <ForceSuccess>
                <FlyTo from="turbine_1" to="base" name="FlyTo(turbine_1, base)" _skill="FlyTo" _step="4"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <DroneAt s="turbine_1" name="drone_at(turbine_1)"/>
              <Flying name="flying"/>
              <Localized name="localized"/>
              <ForceSuccess>
                <Inspect s="turbine_1" name="Inspect(turbine_1)" _skill="Inspect" _step="3"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <DroneAt s="base" name="drone_at(base)"/>
              <Flying name="flying"/>
              <Localized name="localized"/>
              <ForceSuccess>
                <FlyTo from="base" to="turbine_1" name="FlyTo(base, turbine_1)" _skill="FlyTo" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <BatteryOk name="battery_ok"/>
              <DroneAt s="base" name="drone_at(base)"/>
              <Landed name="landed"/>
              <Localized name="localized"/>
              <ForceSuccess>
                <TakeOff s="base" name="TakeOff(base)" _skill="TakeOff" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
    </ReactiveSequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="BatteryOk"/>
    <Condition ID="DroneAt">
      <input_port name="s" type="std::string"/>
    </Condition>
    <Action ID="FlyTo">
      <input_port name="from" type="std::string"/>
      <input_port name="to" type="std::string"/>
    </Action>
    <Condition ID="Flying"/>
    <Action ID="Inspect">
      <input_port name="s" type="std::string"/>
    </Action>
    <Condition ID="Inspected">
      <input_port name="s" type="std::string"/>
    </Condition>
    <Action ID="Land">
      <input_port name="s" type="std::string"/>
    </Action>
    <Condition ID="Landed"/>
    <Condition ID="Localized"/>
    <Action ID="Relocalize"/>
    <Action ID="SwapBattery">
      <input_port name="s" type="std::string"/>
    </Action>
    <Action ID="TakeOff">
      <input_port name="s" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
