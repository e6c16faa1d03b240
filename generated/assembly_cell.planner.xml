<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence name="mission with contingencies">
      <ReactiveFallback name="contingency refill_base_feeder" _contingency="refill_base_feeder">
        <Stocked p="base" name="stocked(base)"/>
        <KeepRunningUntilFailure>
          <ReactiveFallback>
            <ReactiveSequence>
              <Inverter name="not stocked(base)">
                <Stocked p="base" name="stocked(base)"/>
              </Inverter>
              <ForceSuccess>
                <WaitForRefill p="base" name="WaitForRefill(base)" _skill="WaitForRefill" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
      <ReactiveFallback name="contingency refill_cover_feeder" _contingency="refill_cover_feeder">
        <Stocked p="cover" name="stocked(cover)"/>
        <KeepRunningUntilFailure>
          <ReactiveFallback>
            <ReactiveSequence>
              <Inverter name="not stocked(cover)">
                <Stocked p="cover" name="stocked(cover)"/>
              </Inverter>
              <ForceSuccess>
                <WaitForRefill p="cover" name="WaitForRefill(cover)" _skill="WaitForRefill" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
      <ReactiveFallback>
        <ReactiveSequence>
          <Fastened top="cover" bottom="base" name="fastened(cover, base)"/>
          <Mounted t="gripper" name="mounted(gripper)"/>
        </ReactiveSequence>
        <KeepRunningUntilFailure>
          <ReactiveFallback>
            <ReactiveSequence>
              <Fastened top="cover" bottom="base" name="fastened(cover, base)"/>
              <NoTool name="no_tool"/>
              <ForceSuccess>
                <Mount t="gripper" name="Mount(gripper)" _skill="Mount" _step="11"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Fastened top="cover" bottom="base" name="fastened(cover, base)"/>
              <HandEmpty name="hand_empty"/>
              <Mounted t="screwdriver" name="mounted(screwdriver)"/>
              <ForceSuccess>
                <Unmount t="screwdriver" name="Unmount(screwdriver)" _skill="Unmount" _step="10"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <HandEmpty name="hand_empty"/>
              <Mounted t="screwdriver" name="mounted(screwdriver)"/>
              <OnTop top="cover" bottom="base" name="on_top(cover, base)"/>
              <ForceSuccess>
                <Fasten top="cover" bottom="base" name="Fasten(cover, base)" _skill="Fasten" _step="9"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <HandEmpty name="hand_empty"/>
              <NoTool name="no_tool"/>
              <OnTop top="cover" bottom="base" name="on_top(cover, base)"/>
              <ForceSuccess>
                <Mount t="screwdriver" name="Mount(screwdriver)" _skill="Mount" _step="8"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <HandEmpty name="hand_empty"/>
              <Mounted t="gripper" name="mounted(gripper)"/>
              <OnTop top="cover" bottom="base" name="on_top(cover, base)"/>
              <ForceSuccess>
                <Unmount t="gripper" name="Unmount(gripper)" _skill="Unmount" _step="7"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Holding p="cover" name="holding(cover)"/>
              <InFixture p="base" name="in_fixture(base)"/>
              <Mounted t="gripper" name="mounted(gripper)"/>
              <ForceSuccess>
                <PlaceOn top="cover" bottom="base" name="PlaceOn(cover, base)" _skill="PlaceOn" _step="6"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <HandEmpty name="hand_empty"/>
              <InFixture p="base" name="in_fixture(base)"/>
              <Mounted t="gripper" name="mounted(gripper)"/>
              <Stocked p="cover" name="stocked(cover)"/>
              <ToFetch p="cover" name="to_fetch(cover)"/>
              <ForceSuccess>
                <PickFromFeeder p="cover" name="PickFromFeeder(cover)" _skill="PickFromFeeder" _step="5"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <HandEmpty name="hand_empty"/>
              <InFixture p="base" name="in_fixture(base)"/>
              <Mounted t="gripper" name="mounted(gripper)"/>
              <OnTable p="cover" name="on_table(cover)"/>
              <ForceSuccess>
                <PickFromTable p="cover" name="PickFromTable(cover)" _skill="PickFromTable" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Holding p="base" name="holding(base)"/>
              <Mounted t="gripper" name="mounted(gripper)"/>
              <Stocked p="cover" name="stocked(cover)"/>
              <ToFetch p="cover" name="to_fetch(cover)"/>
              <ForceSuccess>
                <PlaceInFixture p="base" name="PlaceInFixture(base)" _skill="PlaceInFixture" _step="4"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <HandEmpty name="hand_empty"/>
              <InFixture p="base" name="in_fixture(base)"/>
              <NoTool name="no_tool"/>
              <OnTable p="cover" name="on_table(cover)"/>
              <ForceSuccess>
                <Mount t="gripper" name="Mount(gripper)" _skill="Mount" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <HandEmpty name="hand_empty"/>
              <Mounted t="gripper" name="mounted(gripper)"/>
              <Stocked p="base" name="stocked(base)"/>
              <Stocked p="cover" name="stocked(cover)"/>
              <ToFetch p="base" name="to_fetch(base)"/>
              <ToFetch p="cover" name="to_fetch(cover)"/>
              <ForceSuccess>
                <PickFromFeeder p="base" name="PickFromFeeder(base)" _skill="PickFromFeeder" _step="3"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <HandEmpty name="hand_empty"/>
              <InFixture p="base" name="in_fixture(base)"/>
              <Mounted t="screwdriver" name="mounted(screwdriver)"/>
              <OnTable p="cover" name="on_table(cover)"/>
              <ForceSuccess>
                <Unmount t="screwdriver" name="Unmount(screwdriver)" _skill="Unmount" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <HandEmpty name="hand_empty"/>
              <NoTool name="no_tool"/>
              <Stocked p="base" name="stocked(base)"/>
              <Stocked p="cover" name="stocked(cover)"/>
              <ToFetch p="base" name="to_fetch(base)"/>
              <ToFetch p="cover" name="to_fetch(cover)"/>
              <ForceSuccess>
                <Mount t="gripper" name="Mount(gripper)" _skill="Mount" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <HandEmpty name="hand_empty"/>
              <Mounted t="screwdriver" name="mounted(screwdriver)"/>
              <Stocked p="base" name="stocked(base)"/>
              <Stocked p="cover" name="stocked(cover)"/>
              <ToFetch p="base" name="to_fetch(base)"/>
              <ToFetch p="cover" name="to_fetch(cover)"/>
              <ForceSuccess>
                <Unmount t="screwdriver" name="Unmount(screwdriver)" _skill="Unmount" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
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
