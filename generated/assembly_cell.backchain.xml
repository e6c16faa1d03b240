<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence name="mission with contingencies">
      <ReactiveFallback name="contingency refill_base_feeder" _contingency="refill_base_feeder">
        <Stocked p="base" name="stocked(base)"/>
        <KeepRunningUntilFailure name="keep stepping until the refill_base_feeder goal">
          <ReactiveFallback name="a step towards the refill_base_feeder goal">
            <ReactiveSequence name="WaitForRefill(base) when not stocked(base)" _leads_to="stocked(base)">
              <Inverter name="not stocked(base)">
                <Stocked p="base" name="stocked(base)"/>
              </Inverter>
              <WaitForRefill p="base" name="WaitForRefill(base)" _skill="WaitForRefill"/>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
      <ReactiveFallback name="contingency refill_cover_feeder" _contingency="refill_cover_feeder">
        <Stocked p="cover" name="stocked(cover)"/>
        <KeepRunningUntilFailure name="keep stepping until the refill_cover_feeder goal">
          <ReactiveFallback name="a step towards the refill_cover_feeder goal">
            <ReactiveSequence name="WaitForRefill(cover) when not stocked(cover)" _leads_to="stocked(cover)">
              <Inverter name="not stocked(cover)">
                <Stocked p="cover" name="stocked(cover)"/>
              </Inverter>
              <WaitForRefill p="cover" name="WaitForRefill(cover)" _skill="WaitForRefill"/>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
      <ReactiveSequence name="goal" _goal="fastened(cover, base), mounted(gripper)">
        <ReactiveFallback name="achieve fastened(cover, base)" _achieves="fastened(cover, base)">
          <Fastened top="cover" bottom="base" name="fastened(cover, base)"/>
          <ReactiveSequence name="fastened(cover, base) by Fasten(cover, base)">
            <ReactiveFallback name="achieve on_top(cover, base)" _achieves="on_top(cover, base)">
              <OnTop top="cover" bottom="base" name="on_top(cover, base)"/>
              <ReactiveSequence name="on_top(cover, base) by PlaceOn(cover, base)">
                <ReactiveFallback name="achieve in_fixture(base)" _achieves="in_fixture(base)">
                  <InFixture p="base" name="in_fixture(base)"/>
                  <ReactiveSequence name="in_fixture(base) by PlaceInFixture(base)">
                    <ReactiveFallback name="achieve holding(base)" _achieves="holding(base)">
                      <Holding p="base" name="holding(base)"/>
                      <ReactiveSequence name="holding(base) by PickFromFeeder(base)">
                        <HandEmpty name="hand_empty"/>
                        <ToFetch p="base" name="to_fetch(base)"/>
                        <Stocked p="base" name="stocked(base)"/>
                        <ReactiveFallback name="achieve mounted(gripper)" _achieves="mounted(gripper)">
                          <Mounted t="gripper" name="mounted(gripper)"/>
                          <ReactiveSequence name="mounted(gripper) by Mount(gripper)">
                            <ReactiveFallback name="achieve no_tool" _achieves="no_tool">
                              <NoTool name="no_tool"/>
                              <ReactiveSequence name="no_tool by Unmount(screwdriver)">
                                <Mounted t="screwdriver" name="mounted(screwdriver)"/>
                                <HandEmpty name="hand_empty"/>
                                <Unmount t="screwdriver" name="Unmount(screwdriver)" _skill="Unmount"/>
                              </ReactiveSequence>
                            </ReactiveFallback>
                            <Inverter name="Mount(gripper), retried on failure" _retry="Mount(gripper)">
                              <KeepRunningUntilFailure name="retry Mount(gripper) while it fails">
                                <Inverter name="Mount(gripper) did not succeed">
                                  <Mount t="gripper" name="Mount(gripper)" _skill="Mount"/>
                                </Inverter>
                              </KeepRunningUntilFailure>
                            </Inverter>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <Inverter name="PickFromFeeder(base), retried on failure" _retry="PickFromFeeder(base)">
                          <KeepRunningUntilFailure name="retry PickFromFeeder(base) while it fails">
                            <Inverter name="PickFromFeeder(base) did not succeed">
                              <PickFromFeeder p="base" name="PickFromFeeder(base)" _skill="PickFromFeeder"/>
                            </Inverter>
                          </KeepRunningUntilFailure>
                        </Inverter>
                      </ReactiveSequence>
                      <ReactiveSequence name="holding(base) by PickFromTable(base)">
                        <Mounted t="gripper" name="mounted(gripper)"/>
                        <HandEmpty name="hand_empty"/>
                        <OnTable p="base" name="on_table(base)"/>
                        <Inverter name="PickFromTable(base), retried on failure" _retry="PickFromTable(base)">
                          <KeepRunningUntilFailure name="retry PickFromTable(base) while it fails">
                            <Inverter name="PickFromTable(base) did not succeed">
                              <PickFromTable p="base" name="PickFromTable(base)" _skill="PickFromTable"/>
                            </Inverter>
                          </KeepRunningUntilFailure>
                        </Inverter>
                      </ReactiveSequence>
                    </ReactiveFallback>
                    <PlaceInFixture p="base" name="PlaceInFixture(base)" _skill="PlaceInFixture"/>
                  </ReactiveSequence>
                </ReactiveFallback>
                <ReactiveFallback name="achieve holding(cover)" _achieves="holding(cover)">
                  <Holding p="cover" name="holding(cover)"/>
                  <ReactiveSequence name="holding(cover) by PickFromFeeder(cover)">
                    <Mounted t="gripper" name="mounted(gripper)"/>
                    <HandEmpty name="hand_empty"/>
                    <ToFetch p="cover" name="to_fetch(cover)"/>
                    <Stocked p="cover" name="stocked(cover)"/>
                    <Inverter name="PickFromFeeder(cover), retried on failure" _retry="PickFromFeeder(cover)">
                      <KeepRunningUntilFailure name="retry PickFromFeeder(cover) while it fails">
                        <Inverter name="PickFromFeeder(cover) did not succeed">
                          <PickFromFeeder p="cover" name="PickFromFeeder(cover)" _skill="PickFromFeeder"/>
                        </Inverter>
                      </KeepRunningUntilFailure>
                    </Inverter>
                  </ReactiveSequence>
                  <ReactiveSequence name="holding(cover) by PickFromTable(cover)">
                    <HandEmpty name="hand_empty"/>
                    <OnTable p="cover" name="on_table(cover)"/>
                    <ReactiveFallback name="achieve mounted(gripper)" _achieves="mounted(gripper)">
                      <Mounted t="gripper" name="mounted(gripper)"/>
                      <ReactiveSequence name="mounted(gripper) by Mount(gripper)">
                        <ReactiveFallback name="achieve no_tool" _achieves="no_tool">
                          <NoTool name="no_tool"/>
                          <ReactiveSequence name="no_tool by Unmount(screwdriver)">
                            <Mounted t="screwdriver" name="mounted(screwdriver)"/>
                            <HandEmpty name="hand_empty"/>
                            <Unmount t="screwdriver" name="Unmount(screwdriver)" _skill="Unmount"/>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <Inverter name="Mount(gripper), retried on failure" _retry="Mount(gripper)">
                          <KeepRunningUntilFailure name="retry Mount(gripper) while it fails">
                            <Inverter name="Mount(gripper) did not succeed">
                              <Mount t="gripper" name="Mount(gripper)" _skill="Mount"/>
                            </Inverter>
                          </KeepRunningUntilFailure>
                        </Inverter>
                      </ReactiveSequence>
                    </ReactiveFallback>
                    <Inverter name="PickFromTable(cover), retried on failure" _retry="PickFromTable(cover)">
                      <KeepRunningUntilFailure name="retry PickFromTable(cover) while it fails">
                        <Inverter name="PickFromTable(cover) did not succeed">
                          <PickFromTable p="cover" name="PickFromTable(cover)" _skill="PickFromTable"/>
                        </Inverter>
                      </KeepRunningUntilFailure>
                    </Inverter>
                  </ReactiveSequence>
                </ReactiveFallback>
                <Inverter name="PlaceOn(cover, base), retried on failure" _retry="PlaceOn(cover, base)">
                  <KeepRunningUntilFailure name="retry PlaceOn(cover, base) while it fails">
                    <Inverter name="PlaceOn(cover, base) did not succeed">
                      <PlaceOn top="cover" bottom="base" name="PlaceOn(cover, base)" _skill="PlaceOn"/>
                    </Inverter>
                  </KeepRunningUntilFailure>
                </Inverter>
              </ReactiveSequence>
            </ReactiveFallback>
            <ReactiveFallback name="achieve mounted(screwdriver)" _achieves="mounted(screwdriver)">
              <Mounted t="screwdriver" name="mounted(screwdriver)"/>
              <ReactiveSequence name="mounted(screwdriver) by Mount(screwdriver)">
                <ReactiveFallback name="achieve no_tool" _achieves="no_tool">
                  <NoTool name="no_tool"/>
                  <ReactiveSequence name="no_tool by Unmount(gripper)">
                    <Mounted t="gripper" name="mounted(gripper)"/>
                    <HandEmpty name="hand_empty"/>
                    <Unmount t="gripper" name="Unmount(gripper)" _skill="Unmount"/>
                  </ReactiveSequence>
                </ReactiveFallback>
                <Inverter name="Mount(screwdriver), retried on failure" _retry="Mount(screwdriver)">
                  <KeepRunningUntilFailure name="retry Mount(screwdriver) while it fails">
                    <Inverter name="Mount(screwdriver) did not succeed">
                      <Mount t="screwdriver" name="Mount(screwdriver)" _skill="Mount"/>
                    </Inverter>
                  </KeepRunningUntilFailure>
                </Inverter>
              </ReactiveSequence>
            </ReactiveFallback>
            <Inverter name="Fasten(cover, base), retried on failure" _retry="Fasten(cover, base)">
              <KeepRunningUntilFailure name="retry Fasten(cover, base) while it fails">
                <Inverter name="Fasten(cover, base) did not succeed">
                  <Fasten top="cover" bottom="base" name="Fasten(cover, base)" _skill="Fasten"/>
                </Inverter>
              </KeepRunningUntilFailure>
            </Inverter>
          </ReactiveSequence>
        </ReactiveFallback>
        <ReactiveFallback name="achieve mounted(gripper)" _achieves="mounted(gripper)">
          <Mounted t="gripper" name="mounted(gripper)"/>
          <ReactiveSequence name="mounted(gripper) by Mount(gripper)">
            <ReactiveFallback name="achieve no_tool" _achieves="no_tool">
              <NoTool name="no_tool"/>
              <ReactiveSequence name="no_tool by Unmount(screwdriver)">
                <Mounted t="screwdriver" name="mounted(screwdriver)"/>
                <HandEmpty name="hand_empty"/>
                <Unmount t="screwdriver" name="Unmount(screwdriver)" _skill="Unmount"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <Inverter name="Mount(gripper), retried on failure" _retry="Mount(gripper)">
              <KeepRunningUntilFailure name="retry Mount(gripper) while it fails">
                <Inverter name="Mount(gripper) did not succeed">
                  <Mount t="gripper" name="Mount(gripper)" _skill="Mount"/>
                </Inverter>
              </KeepRunningUntilFailure>
            </Inverter>
          </ReactiveSequence>
        </ReactiveFallback>
      </ReactiveSequence>
    </ReactiveSequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="Fasten">
      <input_port name="top" type="std::string"/>
      <input_port name="bottom" type="std::string"/>
    </Action>
    <Condition ID="Fastened">
      <input_port name="top" type="std::string"/>
      <input_port name="bottom" type="std::string"/>
    </Condition>
    <Condition ID="HandEmpty"/>
    <Condition ID="Holding">
      <input_port name="p" type="std::string"/>
    </Condition>
    <Condition ID="InFixture">
      <input_port name="p" type="std::string"/>
    </Condition>
    <Action ID="Mount">
      <input_port name="t" type="std::string"/>
    </Action>
    <Condition ID="Mounted">
      <input_port name="t" type="std::string"/>
    </Condition>
    <Condition ID="NoTool"/>
    <Condition ID="OnTable">
      <input_port name="p" type="std::string"/>
    </Condition>
    <Condition ID="OnTop">
      <input_port name="top" type="std::string"/>
      <input_port name="bottom" type="std::string"/>
    </Condition>
    <Action ID="PickFromFeeder">
      <input_port name="p" type="std::string"/>
    </Action>
    <Action ID="PickFromTable">
      <input_port name="p" type="std::string"/>
    </Action>
    <Action ID="PlaceInFixture">
      <input_port name="p" type="std::string"/>
    </Action>
    <Action ID="PlaceOn">
      <input_port name="top" type="std::string"/>
      <input_port name="bottom" type="std::string"/>
    </Action>
    <Condition ID="Stocked">
      <input_port name="p" type="std::string"/>
    </Condition>
    <Condition ID="ToFetch">
      <input_port name="p" type="std::string"/>
    </Condition>
    <Action ID="Unmount">
      <input_port name="t" type="std::string"/>
    </Action>
    <Action ID="WaitForRefill">
      <input_port name="p" type="std::string"/>
    </Action>
  </TreeNodesModel>
</root>
