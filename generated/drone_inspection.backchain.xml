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
              <Inverter name="Relocalize, retried on failure" _retry="Relocalize">
                <KeepRunningUntilFailure name="retry Relocalize while it fails">
                  <Inverter name="Relocalize did not succeed">
                    <Relocalize name="Relocalize" _skill="Relocalize"/>
                  </Inverter>
                </KeepRunningUntilFailure>
              </Inverter>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
      <ReactiveFallback name="contingency swap_battery" _contingency="swap_battery">
        <BatteryOk name="battery_ok"/>
        <KeepRunningUntilFailure name="keep stepping until the swap_battery goal">
          <ReactiveFallback name="a step towards the swap_battery goal">
            <ReactiveSequence name="SwapBattery(base) when not battery_ok, drone_at(base), landed" _leads_to="battery_ok">
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <DroneAt s="base" name="drone_at(base)"/>
              <Landed name="landed"/>
              <SwapBattery s="base" name="SwapBattery(base)" _skill="SwapBattery"/>
            </ReactiveSequence>
            <ReactiveSequence name="Land(base) when not battery_ok, drone_at(base), flying" _leads_to="not battery_ok, drone_at(base), landed">
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <DroneAt s="base" name="drone_at(base)"/>
              <Flying name="flying"/>
              <Land s="base" name="Land(base)" _skill="Land"/>
            </ReactiveSequence>
            <ReactiveSequence name="FlyTo(turbine_1, base) when not battery_ok, drone_at(turbine_1), flying, localized" _leads_to="not battery_ok, drone_at(base), flying">
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <DroneAt s="turbine_1" name="drone_at(turbine_1)"/>
              <Flying name="flying"/>
              <Localized name="localized"/>
              <FlyTo from="turbine_1" to="base" name="FlyTo(turbine_1, base)" _skill="FlyTo"/>
            </ReactiveSequence>
            <ReactiveSequence name="FlyTo(turbine_3, base) when not battery_ok, drone_at(turbine_3), flying, localized" _leads_to="not battery_ok, drone_at(base), flying">
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <DroneAt s="turbine_3" name="drone_at(turbine_3)"/>
              <Flying name="flying"/>
              <Localized name="localized"/>
              <FlyTo from="turbine_3" to="base" name="FlyTo(turbine_3, base)" _skill="FlyTo"/>
            </ReactiveSequence>
            <ReactiveSequence name="Relocalize when not battery_ok, drone_at(turbine_1), flying, not localized" _leads_to="not battery_ok, drone_at(turbine_1), flying, localized">
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <DroneAt s="turbine_1" name="drone_at(turbine_1)"/>
              <Flying name="flying"/>
              <Inverter name="not localized">
                <Localized name="localized"/>
              </Inverter>
              <Inverter name="Relocalize, retried on failure" _retry="Relocalize">
                <KeepRunningUntilFailure name="retry Relocalize while it fails">
                  <Inverter name="Relocalize did not succeed">
                    <Relocalize name="Relocalize" _skill="Relocalize"/>
                  </Inverter>
                </KeepRunningUntilFailure>
              </Inverter>
            </ReactiveSequence>
            <ReactiveSequence name="Relocalize when not battery_ok, drone_at(turbine_3), flying, not localized" _leads_to="not battery_ok, drone_at(turbine_3), flying, localized">
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <DroneAt s="turbine_3" name="drone_at(turbine_3)"/>
              <Flying name="flying"/>
              <Inverter name="not localized">
                <Localized name="localized"/>
              </Inverter>
              <Inverter name="Relocalize, retried on failure" _retry="Relocalize">
                <KeepRunningUntilFailure name="retry Relocalize while it fails">
                  <Inverter name="Relocalize did not succeed">
                    <Relocalize name="Relocalize" _skill="Relocalize"/>
                  </Inverter>
                </KeepRunningUntilFailure>
              </Inverter>
            </ReactiveSequence>
            <ReactiveSequence name="FlyTo(turbine_2, turbine_1) when not battery_ok, drone_at(turbine_2), flying, localized" _leads_to="not battery_ok, drone_at(turbine_1), flying, localized">
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <DroneAt s="turbine_2" name="drone_at(turbine_2)"/>
              <Flying name="flying"/>
              <Localized name="localized"/>
              <FlyTo from="turbine_2" to="turbine_1" name="FlyTo(turbine_2, turbine_1)" _skill="FlyTo"/>
            </ReactiveSequence>
            <ReactiveSequence name="Relocalize when not battery_ok, drone_at(turbine_2), flying, not localized" _leads_to="not battery_ok, drone_at(turbine_2), flying, localized">
              <Inverter name="not battery_ok">
                <BatteryOk name="battery_ok"/>
              </Inverter>
              <DroneAt s="turbine_2" name="drone_at(turbine_2)"/>
              <Flying name="flying"/>
              <Inverter name="not localized">
                <Localized name="localized"/>
              </Inverter>
              <Inverter name="Relocalize, retried on failure" _retry="Relocalize">
                <KeepRunningUntilFailure name="retry Relocalize while it fails">
                  <Inverter name="Relocalize did not succeed">
                    <Relocalize name="Relocalize" _skill="Relocalize"/>
                  </Inverter>
                </KeepRunningUntilFailure>
              </Inverter>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
      <ReactiveSequence name="goal" _goal="inspected(turbine_1), inspected(turbine_2), inspected(turbine_3), drone_at(base), landed">
        <ReactiveFallback name="achieve inspected(turbine_1)" _achieves="inspected(turbine_1)">
          <Inspected s="turbine_1" name="inspected(turbine_1)"/>
          <ReactiveSequence name="inspected(turbine_1) by Inspect(turbine_1)">
            <Localized name="localized"/>
            <BatteryOk name="battery_ok"/>
            <ReactiveFallback name="achieve flying" _achieves="flying">
              <Flying name="flying"/>
              <ReactiveSequence name="flying by TakeOff(base)">
                <DroneAt s="base" name="drone_at(base)"/>
                <Landed name="landed"/>
                <BatteryOk name="battery_ok"/>
                <TakeOff s="base" name="TakeOff(base)" _skill="TakeOff"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <ReactiveFallback name="achieve drone_at(turbine_1)" _achieves="drone_at(turbine_1)">
              <DroneAt s="turbine_1" name="drone_at(turbine_1)"/>
              <ReactiveSequence name="drone_at(turbine_1) by FlyTo(base, turbine_1)">
                <DroneAt s="base" name="drone_at(base)"/>
                <Flying name="flying"/>
                <Localized name="localized"/>
                <FlyTo from="base" to="turbine_1" name="FlyTo(base, turbine_1)" _skill="FlyTo"/>
              </ReactiveSequence>
              <ReactiveSequence name="drone_at(turbine_1) by FlyTo(turbine_2, turbine_1)">
                <DroneAt s="turbine_2" name="drone_at(turbine_2)"/>
                <Flying name="flying"/>
                <Localized name="localized"/>
                <FlyTo from="turbine_2" to="turbine_1" name="FlyTo(turbine_2, turbine_1)" _skill="FlyTo"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <Inverter name="Inspect(turbine_1), retried on failure" _retry="Inspect(turbine_1)">
              <KeepRunningUntilFailure name="retry Inspect(turbine_1) while it fails">
                <Inverter name="Inspect(turbine_1) did not succeed">
                  <Inspect s="turbine_1" name="Inspect(turbine_1)" _skill="Inspect"/>
                </Inverter>
              </KeepRunningUntilFailure>
            </Inverter>
          </ReactiveSequence>
        </ReactiveFallback>
        <ReactiveFallback name="achieve inspected(turbine_2)" _achieves="inspected(turbine_2)">
          <Inspected s="turbine_2" name="inspected(turbine_2)"/>
          <ReactiveSequence name="inspected(turbine_2) by Inspect(turbine_2)">
            <Localized name="localized"/>
            <BatteryOk name="battery_ok"/>
            <ReactiveFallback name="achieve flying" _achieves="flying">
              <Flying name="flying"/>
              <ReactiveSequence name="flying by TakeOff(base)">
                <DroneAt s="base" name="drone_at(base)"/>
                <Landed name="landed"/>
                <BatteryOk name="battery_ok"/>
                <TakeOff s="base" name="TakeOff(base)" _skill="TakeOff"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <ReactiveFallback name="achieve drone_at(turbine_2)" _achieves="drone_at(turbine_2)">
              <DroneAt s="turbine_2" name="drone_at(turbine_2)"/>
              <ReactiveSequence name="drone_at(turbine_2) by FlyTo(turbine_1, turbine_2)">
                <Flying name="flying"/>
                <Localized name="localized"/>
                <ReactiveFallback name="achieve drone_at(turbine_1)" _achieves="drone_at(turbine_1)">
                  <DroneAt s="turbine_1" name="drone_at(turbine_1)"/>
                  <ReactiveSequence name="drone_at(turbine_1) by FlyTo(base, turbine_1)">
                    <DroneAt s="base" name="drone_at(base)"/>
                    <Flying name="flying"/>
                    <Localized name="localized"/>
                    <FlyTo from="base" to="turbine_1" name="FlyTo(base, turbine_1)" _skill="FlyTo"/>
                  </ReactiveSequence>
                </ReactiveFallback>
                <FlyTo from="turbine_1" to="turbine_2" name="FlyTo(turbine_1, turbine_2)" _skill="FlyTo"/>
              </ReactiveSequence>
              <ReactiveSequence name="drone_at(turbine_2) by FlyTo(turbine_3, turbine_2)">
                <DroneAt s="turbine_3" name="drone_at(turbine_3)"/>
                <Flying name="flying"/>
                <Localized name="localized"/>
                <FlyTo from="turbine_3" to="turbine_2" name="FlyTo(turbine_3, turbine_2)" _skill="FlyTo"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <Inverter name="Inspect(turbine_2), retried on failure" _retry="Inspect(turbine_2)">
              <KeepRunningUntilFailure name="retry Inspect(turbine_2) while it fails">
                <Inverter name="Inspect(turbine_2) did not succeed">
                  <Inspect s="turbine_2" name="Inspect(turbine_2)" _skill="Inspect"/>
                </Inverter>
              </KeepRunningUntilFailure>
            </Inverter>
          </ReactiveSequence>
        </ReactiveFallback>
        <ReactiveFallback name="achieve inspected(turbine_3)" _achieves="inspected(turbine_3)">
          <Inspected s="turbine_3" name="inspected(turbine_3)"/>
          <ReactiveSequence name="inspected(turbine_3) by Inspect(turbine_3)">
            <Localized name="localized"/>
            <BatteryOk name="battery_ok"/>
            <ReactiveFallback name="achieve flying" _achieves="flying">
              <Flying name="flying"/>
              <ReactiveSequence name="flying by TakeOff(base)">
                <DroneAt s="base" name="drone_at(base)"/>
                <Landed name="landed"/>
                <BatteryOk name="battery_ok"/>
                <TakeOff s="base" name="TakeOff(base)" _skill="TakeOff"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <ReactiveFallback name="achieve drone_at(turbine_3)" _achieves="drone_at(turbine_3)">
              <DroneAt s="turbine_3" name="drone_at(turbine_3)"/>
              <ReactiveSequence name="drone_at(turbine_3) by FlyTo(turbine_2, turbine_3)">
                <DroneAt s="turbine_2" name="drone_at(turbine_2)"/>
                <Flying name="flying"/>
                <Localized name="localized"/>
                <FlyTo from="turbine_2" to="turbine_3" name="FlyTo(turbine_2, turbine_3)" _skill="FlyTo"/>
              </ReactiveSequence>
              <ReactiveSequence name="drone_at(turbine_3) by FlyTo(base, turbine_3)">
                <DroneAt s="base" name="drone_at(base)"/>
                <Flying name="flying"/>
                <Localized name="localized"/>
                <FlyTo from="base" to="turbine_3" name="FlyTo(base, turbine_3)" _skill="FlyTo"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <Inverter name="Inspect(turbine_3), retried on failure" _retry="Inspect(turbine_3)">
              <KeepRunningUntilFailure name="retry Inspect(turbine_3) while it fails">
                <Inverter name="Inspect(turbine_3) did not succeed">
                  <Inspect s="turbine_3" name="Inspect(turbine_3)" _skill="Inspect"/>
                </Inverter>
              </KeepRunningUntilFailure>
            </Inverter>
          </ReactiveSequence>
        </ReactiveFallback>
        <ReactiveFallback name="achieve drone_at(base)" _achieves="drone_at(base)">
          <DroneAt s="base" name="drone_at(base)"/>
          <ReactiveSequence name="drone_at(base) by FlyTo(turbine_3, base)">
            <DroneAt s="turbine_3" name="drone_at(turbine_3)"/>
            <Flying name="flying"/>
            <Localized name="localized"/>
            <FlyTo from="turbine_3" to="base" name="FlyTo(turbine_3, base)" _skill="FlyTo"/>
          </ReactiveSequence>
          <ReactiveSequence name="drone_at(base) by FlyTo(turbine_1, base)">
            <DroneAt s="turbine_1" name="drone_at(turbine_1)"/>
            <Flying name="flying"/>
            <Localized name="localized"/>
            <FlyTo from="turbine_1" to="base" name="FlyTo(turbine_1, base)" _skill="FlyTo"/>
          </ReactiveSequence>
        </ReactiveFallback>
        <ReactiveFallback name="achieve landed" _achieves="landed">
          <Landed name="landed"/>
          <ReactiveSequence name="landed by Land(base)">
            <DroneAt s="base" name="drone_at(base)"/>
            <Flying name="flying"/>
            <Land s="base" name="Land(base)" _skill="Land"/>
          </ReactiveSequence>
        </ReactiveFallback>
      </ReactiveSequence>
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
