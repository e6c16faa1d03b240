<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence name="mission with contingencies">
      <ReactiveFallback name="contingency disinfect" _contingency="disinfect">
        <Disinfected name="disinfected"/>
        <KeepRunningUntilFailure>
          <ReactiveFallback>
            <ReactiveSequence>
              <Inverter name="not disinfected">
                <Disinfected name="disinfected"/>
              </Inverter>
              <ForceSuccess>
                <Disinfect name="Disinfect" _skill="Disinfect" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
      <ReactiveFallback>
        <ReactiveSequence>
          <Delivered m="insulin" name="delivered(insulin)"/>
          <Delivered m="antibiotics" name="delivered(antibiotics)"/>
        </ReactiveSequence>
        <KeepRunningUntilFailure>
          <ReactiveFallback>
            <ReactiveSequence>
              <Carrying m="antibiotics" name="carrying(antibiotics)"/>
              <Delivered m="insulin" name="delivered(insulin)"/>
              <Disinfected name="disinfected"/>
              <NursePresent name="nurse_present"/>
              <RobotAt p="ward" name="robot_at(ward)"/>
              <ForceSuccess>
                <HandOver m="antibiotics" name="HandOver(antibiotics)" _skill="HandOver" _step="11"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying m="antibiotics" name="carrying(antibiotics)"/>
              <Carrying m="insulin" name="carrying(insulin)"/>
              <Disinfected name="disinfected"/>
              <NursePresent name="nurse_present"/>
              <RobotAt p="ward" name="robot_at(ward)"/>
              <ForceSuccess>
                <HandOver m="insulin" name="HandOver(insulin)" _skill="HandOver" _step="10"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying m="antibiotics" name="carrying(antibiotics)"/>
              <Delivered m="insulin" name="delivered(insulin)"/>
              <Disinfected name="disinfected"/>
              <Inverter name="not nurse_present">
                <NursePresent name="nurse_present"/>
              </Inverter>
              <RobotAt p="ward" name="robot_at(ward)"/>
              <ForceSuccess>
                <PageNurse name="PageNurse" _skill="PageNurse" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying m="antibiotics" name="carrying(antibiotics)"/>
              <Carrying m="insulin" name="carrying(insulin)"/>
              <Disinfected name="disinfected"/>
              <Inverter name="not nurse_present">
                <NursePresent name="nurse_present"/>
              </Inverter>
              <RobotAt p="ward" name="robot_at(ward)"/>
              <ForceSuccess>
                <PageNurse name="PageNurse" _skill="PageNurse" _step="9"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying m="antibiotics" name="carrying(antibiotics)"/>
              <Carrying m="insulin" name="carrying(insulin)"/>
              <Disinfected name="disinfected"/>
              <Inverter name="not nurse_present">
                <NursePresent name="nurse_present"/>
              </Inverter>
              <RobotAt p="lobby_2" name="robot_at(lobby_2)"/>
              <ForceSuccess>
                <Drive from="lobby_2" to="ward" name="Drive(lobby_2, ward)" _skill="Drive" _step="8"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying m="antibiotics" name="carrying(antibiotics)"/>
              <Carrying m="insulin" name="carrying(insulin)"/>
              <Disinfected name="disinfected"/>
              <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
              <InElevator name="in_elevator"/>
              <Inverter name="not nurse_present">
                <NursePresent name="nurse_present"/>
              </Inverter>
              <ForceSuccess>
                <ExitElevator p="lobby_2" name="ExitElevator(lobby_2)" _skill="ExitElevator" _step="7"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying m="antibiotics" name="carrying(antibiotics)"/>
              <Carrying m="insulin" name="carrying(insulin)"/>
              <Disinfected name="disinfected"/>
              <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
              <InElevator name="in_elevator"/>
              <Inverter name="not nurse_present">
                <NursePresent name="nurse_present"/>
              </Inverter>
              <ForceSuccess>
                <RideElevator from="lobby_1" to="lobby_2" name="RideElevator(lobby_1, lobby_2)" _skill="RideElevator" _step="6"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying m="antibiotics" name="carrying(antibiotics)"/>
              <Carrying m="insulin" name="carrying(insulin)"/>
              <Disinfected name="disinfected"/>
              <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
              <Inverter name="not nurse_present">
                <NursePresent name="nurse_present"/>
              </Inverter>
              <RobotAt p="lobby_1" name="robot_at(lobby_1)"/>
              <ForceSuccess>
                <EnterElevator p="lobby_1" name="EnterElevator(lobby_1)" _skill="EnterElevator" _step="5"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying m="antibiotics" name="carrying(antibiotics)"/>
              <Carrying m="insulin" name="carrying(insulin)"/>
              <Disinfected name="disinfected"/>
              <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
              <Inverter name="not nurse_present">
                <NursePresent name="nurse_present"/>
              </Inverter>
              <RobotAt p="lobby_1" name="robot_at(lobby_1)"/>
              <ForceSuccess>
                <CallElevator here="lobby_1" there="lobby_2" name="CallElevator(lobby_1, lobby_2)" _skill="CallElevator" _step="4"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying m="antibiotics" name="carrying(antibiotics)"/>
              <Carrying m="insulin" name="carrying(insulin)"/>
              <Disinfected name="disinfected"/>
              <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
              <Inverter name="not nurse_present">
                <NursePresent name="nurse_present"/>
              </Inverter>
              <RobotAt p="pharmacy" name="robot_at(pharmacy)"/>
              <ForceSuccess>
                <Drive from="pharmacy" to="lobby_1" name="Drive(pharmacy, lobby_1)" _skill="Drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying m="antibiotics" name="carrying(antibiotics)"/>
              <Carrying m="insulin" name="carrying(insulin)"/>
              <Disinfected name="disinfected"/>
              <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
              <Inverter name="not nurse_present">
                <NursePresent name="nurse_present"/>
              </Inverter>
              <RobotAt p="pharmacy" name="robot_at(pharmacy)"/>
              <ForceSuccess>
                <Drive from="pharmacy" to="lobby_1" name="Drive(pharmacy, lobby_1)" _skill="Drive" _step="3"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying m="insulin" name="carrying(insulin)"/>
              <Disinfected name="disinfected"/>
              <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
              <MedAt m="antibiotics" p="pharmacy" name="med_at(antibiotics, pharmacy)"/>
              <Inverter name="not nurse_present">
                <NursePresent name="nurse_present"/>
              </Inverter>
              <RobotAt p="pharmacy" name="robot_at(pharmacy)"/>
              <ForceSuccess>
                <LoadMedication m="antibiotics" p="pharmacy" name="LoadMedication(antibiotics, pharmacy)" _skill="LoadMedication" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying m="insulin" name="carrying(insulin)"/>
              <Disinfected name="disinfected"/>
              <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
              <MedAt m="antibiotics" p="pharmacy" name="med_at(antibiotics, pharmacy)"/>
              <Inverter name="not nurse_present">
                <NursePresent name="nurse_present"/>
              </Inverter>
              <RobotAt p="pharmacy" name="robot_at(pharmacy)"/>
              <ForceSuccess>
                <LoadMedication m="antibiotics" p="pharmacy" name="LoadMedication(antibiotics, pharmacy)" _skill="LoadMedication" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Disinfected name="disinfected"/>
              <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
              <MedAt m="antibiotics" p="pharmacy" name="med_at(antibiotics, pharmacy)"/>
              <MedAt m="insulin" p="pharmacy" name="med_at(insulin, pharmacy)"/>
              <Inverter name="not nurse_present">
                <NursePresent name="nurse_present"/>
              </Inverter>
              <RobotAt p="pharmacy" name="robot_at(pharmacy)"/>
              <ForceSuccess>
                <LoadMedication m="insulin" p="pharmacy" name="LoadMedication(insulin, pharmacy)" _skill="LoadMedication" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Disinfected name="disinfected"/>
              <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
              <MedAt m="antibiotics" p="pharmacy" name="med_at(antibiotics, pharmacy)"/>
              <MedAt m="insulin" p="pharmacy" name="med_at(insulin, pharmacy)"/>
              <Inverter name="not nurse_present">
                <NursePresent name="nurse_present"/>
              </Inverter>
              <RobotAt p="pharmacy" name="robot_at(pharmacy)"/>
              <ForceSuccess>
                <LoadMedication m="insulin" p="pharmacy" name="LoadMedication(insulin, pharmacy)" _skill="LoadMedication" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
    </ReactiveSequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="CallElevator">
      <input_port name="here" type="std::string"/>
      <input_port name="there" type="std::string"/>
    </Action>
    <Condition ID="Carrying">
      <input_port name="m" type="std::string"/>
    </Condition>
    <Condition ID="Delivered">
      <input_port name="m" type="std::string"/>
    </Condition>
    <Action ID="Disinfect"/>
    <Condition ID="Disinfected"/>
    <Action ID="Drive">
      <input_port name="from" type="std::string"/>
      <input_port name="to" type="std::string"/>
    </Action>
    <Condition ID="ElevatorAt">
      <input_port name="p" type="std::string"/>
    </Condition>
    <Action ID="EnterElevator">
      <input_port name="p" type="std::string"/>
    </Action>
    <Action ID="ExitElevator">
      <input_port name="p" type="std::string"/>
    </Action>
    <Action ID="HandOver">
      <input_port name="m" type="std::string"/>
    </Action>
    <Condition ID="InElevator"/>
    <Action ID="LoadMedication">
      <input_port name="m" type="std::string"/>
      <input_port name="p" type="std::string"/>
    </Action>
    <Condition ID="MedAt">
      <input_port name="m" type="std::string"/>
      <input_port name="p" type="std::string"/>
    </Condition>
    <Condition ID="NursePresent"/>
    <Action ID="PageNurse"/>
    <Action ID="RideElevator">
      <input_port name="from" type="std::string"/>
      <input_port name="to" type="std::string"/>
    </Action>
    <Condition ID="RobotAt">
      <input_port name="p" type="std::string"/>
    </Condition>
  </TreeNodesModel>
</root>
