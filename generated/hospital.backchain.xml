<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence name="mission with contingencies">
      <ReactiveFallback name="contingency disinfect" _contingency="disinfect">
        <Disinfected name="disinfected"/>
        <KeepRunningUntilFailure name="keep stepping until the disinfect goal">
          <ReactiveFallback name="a step towards the disinfect goal">
            <ReactiveSequence name="Disinfect when not disinfected" _leads_to="disinfected">
              <Inverter name="not disinfected">
                <Disinfected name="disinfected"/>
              </Inverter>
              <Disinfect name="Disinfect" _skill="Disinfect"/>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
      <ReactiveSequence name="goal" _goal="delivered(insulin), delivered(antibiotics)">
        <ReactiveFallback name="achieve delivered(insulin)" _achieves="delivered(insulin)">
          <Delivered m="insulin" name="delivered(insulin)"/>
          <ReactiveSequence name="delivered(insulin) by HandOver(insulin)">
            <Disinfected name="disinfected"/>
            <ReactiveFallback name="achieve nurse_present" _achieves="nurse_present">
              <NursePresent name="nurse_present"/>
              <ReactiveSequence name="nurse_present by PageNurse">
                <Inverter name="not nurse_present">
                  <NursePresent name="nurse_present"/>
                </Inverter>
                <ReactiveFallback name="achieve robot_at(ward)" _achieves="robot_at(ward)">
                  <RobotAt p="ward" name="robot_at(ward)"/>
                  <ReactiveSequence name="robot_at(ward) by Drive(lobby_2, ward)">
                    <ReactiveFallback name="achieve robot_at(lobby_2)" _achieves="robot_at(lobby_2)">
                      <RobotAt p="lobby_2" name="robot_at(lobby_2)"/>
                      <ReactiveSequence name="robot_at(lobby_2) by ExitElevator(lobby_2)">
                        <ReactiveFallback name="achieve in_elevator" _achieves="in_elevator">
                          <InElevator name="in_elevator"/>
                          <ReactiveSequence name="in_elevator by EnterElevator(lobby_1)">
                            <ReactiveFallback name="achieve elevator_at(lobby_1)" _achieves="elevator_at(lobby_1)">
                              <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
                              <ReactiveSequence name="elevator_at(lobby_1) by CallElevator(lobby_1, lobby_2)">
                                <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
                                <ReactiveFallback name="achieve robot_at(lobby_1)" _achieves="robot_at(lobby_1)">
                                  <RobotAt p="lobby_1" name="robot_at(lobby_1)"/>
                                  <ReactiveSequence name="robot_at(lobby_1) by Drive(pharmacy, lobby_1)">
                                    <RobotAt p="pharmacy" name="robot_at(pharmacy)"/>
                                    <Drive from="pharmacy" to="lobby_1" name="Drive(pharmacy, lobby_1)" _skill="Drive"/>
                                  </ReactiveSequence>
                                </ReactiveFallback>
                                <Inverter name="CallElevator(lobby_1, lobby_2), retried on failure" _retry="CallElevator(lobby_1, lobby_2)">
                                  <KeepRunningUntilFailure name="retry CallElevator(lobby_1, lobby_2) while it fails">
                                    <Inverter name="CallElevator(lobby_1, lobby_2) did not succeed">
                                      <CallElevator here="lobby_1" there="lobby_2" name="CallElevator(lobby_1, lobby_2)" _skill="CallElevator"/>
                                    </Inverter>
                                  </KeepRunningUntilFailure>
                                </Inverter>
                              </ReactiveSequence>
                            </ReactiveFallback>
                            <ReactiveFallback name="achieve robot_at(lobby_1)" _achieves="robot_at(lobby_1)">
                              <RobotAt p="lobby_1" name="robot_at(lobby_1)"/>
                              <ReactiveSequence name="robot_at(lobby_1) by Drive(pharmacy, lobby_1)">
                                <RobotAt p="pharmacy" name="robot_at(pharmacy)"/>
                                <Drive from="pharmacy" to="lobby_1" name="Drive(pharmacy, lobby_1)" _skill="Drive"/>
                              </ReactiveSequence>
                            </ReactiveFallback>
                            <Inverter name="EnterElevator(lobby_1), retried on failure" _retry="EnterElevator(lobby_1)">
                              <KeepRunningUntilFailure name="retry EnterElevator(lobby_1) while it fails">
                                <Inverter name="EnterElevator(lobby_1) did not succeed">
                                  <EnterElevator p="lobby_1" name="EnterElevator(lobby_1)" _skill="EnterElevator"/>
                                </Inverter>
                              </KeepRunningUntilFailure>
                            </Inverter>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <ReactiveFallback name="achieve elevator_at(lobby_2)" _achieves="elevator_at(lobby_2)">
                          <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
                          <ReactiveSequence name="elevator_at(lobby_2) by RideElevator(lobby_1, lobby_2)">
                            <InElevator name="in_elevator"/>
                            <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
                            <RideElevator from="lobby_1" to="lobby_2" name="RideElevator(lobby_1, lobby_2)" _skill="RideElevator"/>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <ExitElevator p="lobby_2" name="ExitElevator(lobby_2)" _skill="ExitElevator"/>
                      </ReactiveSequence>
                    </ReactiveFallback>
                    <Drive from="lobby_2" to="ward" name="Drive(lobby_2, ward)" _skill="Drive"/>
                  </ReactiveSequence>
                </ReactiveFallback>
                <PageNurse name="PageNurse" _skill="PageNurse"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <ReactiveFallback name="achieve carrying(insulin)" _achieves="carrying(insulin)">
              <Carrying m="insulin" name="carrying(insulin)"/>
              <ReactiveSequence name="carrying(insulin) by LoadMedication(insulin, pharmacy)">
                <MedAt m="insulin" p="pharmacy" name="med_at(insulin, pharmacy)"/>
                <ReactiveFallback name="achieve robot_at(pharmacy)" _achieves="robot_at(pharmacy)">
                  <RobotAt p="pharmacy" name="robot_at(pharmacy)"/>
                  <ReactiveSequence name="robot_at(pharmacy) by Drive(lobby_1, pharmacy)">
                    <ReactiveFallback name="achieve robot_at(lobby_1)" _achieves="robot_at(lobby_1)">
                      <RobotAt p="lobby_1" name="robot_at(lobby_1)"/>
                      <ReactiveSequence name="robot_at(lobby_1) by ExitElevator(lobby_1)">
                        <ReactiveFallback name="achieve in_elevator" _achieves="in_elevator">
                          <InElevator name="in_elevator"/>
                          <ReactiveSequence name="in_elevator by EnterElevator(lobby_2)">
                            <ReactiveFallback name="achieve elevator_at(lobby_2)" _achieves="elevator_at(lobby_2)">
                              <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
                              <ReactiveSequence name="elevator_at(lobby_2) by CallElevator(lobby_2, lobby_1)">
                                <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
                                <ReactiveFallback name="achieve robot_at(lobby_2)" _achieves="robot_at(lobby_2)">
                                  <RobotAt p="lobby_2" name="robot_at(lobby_2)"/>
                                  <ReactiveSequence name="robot_at(lobby_2) by Drive(ward, lobby_2)">
                                    <RobotAt p="ward" name="robot_at(ward)"/>
                                    <Drive from="ward" to="lobby_2" name="Drive(ward, lobby_2)" _skill="Drive"/>
                                  </ReactiveSequence>
                                </ReactiveFallback>
                                <Inverter name="CallElevator(lobby_2, lobby_1), retried on failure" _retry="CallElevator(lobby_2, lobby_1)">
                                  <KeepRunningUntilFailure name="retry CallElevator(lobby_2, lobby_1) while it fails">
                                    <Inverter name="CallElevator(lobby_2, lobby_1) did not succeed">
                                      <CallElevator here="lobby_2" there="lobby_1" name="CallElevator(lobby_2, lobby_1)" _skill="CallElevator"/>
                                    </Inverter>
                                  </KeepRunningUntilFailure>
                                </Inverter>
                              </ReactiveSequence>
                            </ReactiveFallback>
                            <ReactiveFallback name="achieve robot_at(lobby_2)" _achieves="robot_at(lobby_2)">
                              <RobotAt p="lobby_2" name="robot_at(lobby_2)"/>
                              <ReactiveSequence name="robot_at(lobby_2) by Drive(ward, lobby_2)">
                                <RobotAt p="ward" name="robot_at(ward)"/>
                                <Drive from="ward" to="lobby_2" name="Drive(ward, lobby_2)" _skill="Drive"/>
                              </ReactiveSequence>
                            </ReactiveFallback>
                            <Inverter name="EnterElevator(lobby_2), retried on failure" _retry="EnterElevator(lobby_2)">
                              <KeepRunningUntilFailure name="retry EnterElevator(lobby_2) while it fails">
                                <Inverter name="EnterElevator(lobby_2) did not succeed">
                                  <EnterElevator p="lobby_2" name="EnterElevator(lobby_2)" _skill="EnterElevator"/>
                                </Inverter>
                              </KeepRunningUntilFailure>
                            </Inverter>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <ReactiveFallback name="achieve elevator_at(lobby_1)" _achieves="elevator_at(lobby_1)">
                          <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
                          <ReactiveSequence name="elevator_at(lobby_1) by RideElevator(lobby_2, lobby_1)">
                            <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
                            <ReactiveFallback name="achieve in_elevator" _achieves="in_elevator">
                              <InElevator name="in_elevator"/>
                              <ReactiveSequence name="in_elevator by EnterElevator(lobby_2)">
                                <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
                                <ReactiveFallback name="achieve robot_at(lobby_2)" _achieves="robot_at(lobby_2)">
                                  <RobotAt p="lobby_2" name="robot_at(lobby_2)"/>
                                  <ReactiveSequence name="robot_at(lobby_2) by Drive(ward, lobby_2)">
                                    <RobotAt p="ward" name="robot_at(ward)"/>
                                    <Drive from="ward" to="lobby_2" name="Drive(ward, lobby_2)" _skill="Drive"/>
                                  </ReactiveSequence>
                                </ReactiveFallback>
                                <Inverter name="EnterElevator(lobby_2), retried on failure" _retry="EnterElevator(lobby_2)">
                                  <KeepRunningUntilFailure name="retry EnterElevator(lobby_2) while it fails">
                                    <Inverter name="EnterElevator(lobby_2) did not succeed">
                                      <EnterElevator p="lobby_2" name="EnterElevator(lobby_2)" _skill="EnterElevator"/>
                                    </Inverter>
                                  </KeepRunningUntilFailure>
                                </Inverter>
                              </ReactiveSequence>
                            </ReactiveFallback>
                            <RideElevator from="lobby_2" to="lobby_1" name="RideElevator(lobby_2, lobby_1)" _skill="RideElevator"/>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <ExitElevator p="lobby_1" name="ExitElevator(lobby_1)" _skill="ExitElevator"/>
                      </ReactiveSequence>
                    </ReactiveFallback>
                    <Drive from="lobby_1" to="pharmacy" name="Drive(lobby_1, pharmacy)" _skill="Drive"/>
                  </ReactiveSequence>
                </ReactiveFallback>
                <LoadMedication m="insulin" p="pharmacy" name="LoadMedication(insulin, pharmacy)" _skill="LoadMedication"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <ReactiveFallback name="achieve robot_at(ward)" _achieves="robot_at(ward)">
              <RobotAt p="ward" name="robot_at(ward)"/>
              <ReactiveSequence name="robot_at(ward) by Drive(lobby_2, ward)">
                <ReactiveFallback name="achieve robot_at(lobby_2)" _achieves="robot_at(lobby_2)">
                  <RobotAt p="lobby_2" name="robot_at(lobby_2)"/>
                  <ReactiveSequence name="robot_at(lobby_2) by ExitElevator(lobby_2)">
                    <ReactiveFallback name="achieve in_elevator" _achieves="in_elevator">
                      <InElevator name="in_elevator"/>
                      <ReactiveSequence name="in_elevator by EnterElevator(lobby_1)">
                        <ReactiveFallback name="achieve elevator_at(lobby_1)" _achieves="elevator_at(lobby_1)">
                          <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
                          <ReactiveSequence name="elevator_at(lobby_1) by CallElevator(lobby_1, lobby_2)">
                            <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
                            <ReactiveFallback name="achieve robot_at(lobby_1)" _achieves="robot_at(lobby_1)">
                              <RobotAt p="lobby_1" name="robot_at(lobby_1)"/>
                              <ReactiveSequence name="robot_at(lobby_1) by Drive(pharmacy, lobby_1)">
                                <RobotAt p="pharmacy" name="robot_at(pharmacy)"/>
                                <Drive from="pharmacy" to="lobby_1" name="Drive(pharmacy, lobby_1)" _skill="Drive"/>
                              </ReactiveSequence>
                            </ReactiveFallback>
                            <Inverter name="CallElevator(lobby_1, lobby_2), retried on failure" _retry="CallElevator(lobby_1, lobby_2)">
                              <KeepRunningUntilFailure name="retry CallElevator(lobby_1, lobby_2) while it fails">
                                <Inverter name="CallElevator(lobby_1, lobby_2) did not succeed">
                                  <CallElevator here="lobby_1" there="lobby_2" name="CallElevator(lobby_1, lobby_2)" _skill="CallElevator"/>
                                </Inverter>
                              </KeepRunningUntilFailure>
                            </Inverter>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <ReactiveFallback name="achieve robot_at(lobby_1)" _achieves="robot_at(lobby_1)">
                          <RobotAt p="lobby_1" name="robot_at(lobby_1)"/>
                          <ReactiveSequence name="robot_at(lobby_1) by Drive(pharmacy, lobby_1)">
                            <RobotAt p="pharmacy" name="robot_at(pharmacy)"/>
                            <Drive from="pharmacy" to="lobby_1" name="Drive(pharmacy, lobby_1)" _skill="Drive"/>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <Inverter name="EnterElevator(lobby_1), retried on failure" _retry="EnterElevator(lobby_1)">
                          <KeepRunningUntilFailure name="retry EnterElevator(lobby_1) while it fails">
                            <Inverter name="EnterElevator(lobby_1) did not succeed">
                              <EnterElevator p="lobby_1" name="EnterElevator(lobby_1)" _skill="EnterElevator"/>
                            </Inverter>
                          </KeepRunningUntilFailure>
                        </Inverter>
                      </ReactiveSequence>
                    </ReactiveFallback>
                    <ReactiveFallback name="achieve elevator_at(lobby_2)" _achieves="elevator_at(lobby_2)">
                      <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
                      <ReactiveSequence name="elevator_at(lobby_2) by RideElevator(lobby_1, lobby_2)">
                        <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
                        <ReactiveFallback name="achieve in_elevator" _achieves="in_elevator">
                          <InElevator name="in_elevator"/>
                          <ReactiveSequence name="in_elevator by EnterElevator(lobby_1)">
                            <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
                            <ReactiveFallback name="achieve robot_at(lobby_1)" _achieves="robot_at(lobby_1)">
                              <RobotAt p="lobby_1" name="robot_at(lobby_1)"/>
                              <ReactiveSequence name="robot_at(lobby_1) by Drive(pharmacy, lobby_1)">
                                <RobotAt p="pharmacy" name="robot_at(pharmacy)"/>
                                <Drive from="pharmacy" to="lobby_1" name="Drive(pharmacy, lobby_1)" _skill="Drive"/>
                              </ReactiveSequence>
                            </ReactiveFallback>
                            <Inverter name="EnterElevator(lobby_1), retried on failure" _retry="EnterElevator(lobby_1)">
                              <KeepRunningUntilFailure name="retry EnterElevator(lobby_1) while it fails">
                                <Inverter name="EnterElevator(lobby_1) did not succeed">
                                  <EnterElevator p="lobby_1" name="EnterElevator(lobby_1)" _skill="EnterElevator"/>
                                </Inverter>
                              </KeepRunningUntilFailure>
                            </Inverter>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <RideElevator from="lobby_1" to="lobby_2" name="RideElevator(lobby_1, lobby_2)" _skill="RideElevator"/>
                      </ReactiveSequence>
                    </ReactiveFallback>
                    <ExitElevator p="lobby_2" name="ExitElevator(lobby_2)" _skill="ExitElevator"/>
                  </ReactiveSequence>
                </ReactiveFallback>
                <Drive from="lobby_2" to="ward" name="Drive(lobby_2, ward)" _skill="Drive"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <Inverter name="HandOver(insulin), retried on failure" _retry="HandOver(insulin)">
              <KeepRunningUntilFailure name="retry HandOver(insulin) while it fails">
                <Inverter name="HandOver(insulin) did not succeed">
                  <HandOver m="insulin" name="HandOver(insulin)" _skill="HandOver"/>
                </Inverter>
              </KeepRunningUntilFailure>
            </Inverter>
          </ReactiveSequence>
        </ReactiveFallback>
        <ReactiveFallback name="achieve delivered(antibiotics)" _achieves="delivered(antibiotics)">
          <Delivered m="antibiotics" name="delivered(antibiotics)"/>
          <ReactiveSequence name="delivered(antibiotics) by HandOver(antibiotics)">
            <Disinfected name="disinfected"/>
            <ReactiveFallback name="achieve nurse_present" _achieves="nurse_present">
              <NursePresent name="nurse_present"/>
              <ReactiveSequence name="nurse_present by PageNurse">
                <Inverter name="not nurse_present">
                  <NursePresent name="nurse_present"/>
                </Inverter>
                <ReactiveFallback name="achieve robot_at(ward)" _achieves="robot_at(ward)">
                  <RobotAt p="ward" name="robot_at(ward)"/>
                  <ReactiveSequence name="robot_at(ward) by Drive(lobby_2, ward)">
                    <ReactiveFallback name="achieve robot_at(lobby_2)" _achieves="robot_at(lobby_2)">
                      <RobotAt p="lobby_2" name="robot_at(lobby_2)"/>
                      <ReactiveSequence name="robot_at(lobby_2) by ExitElevator(lobby_2)">
                        <ReactiveFallback name="achieve in_elevator" _achieves="in_elevator">
                          <InElevator name="in_elevator"/>
                          <ReactiveSequence name="in_elevator by EnterElevator(lobby_1)">
                            <ReactiveFallback name="achieve elevator_at(lobby_1)" _achieves="elevator_at(lobby_1)">
                              <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
                              <ReactiveSequence name="elevator_at(lobby_1) by CallElevator(lobby_1, lobby_2)">
                                <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
                                <ReactiveFallback name="achieve robot_at(lobby_1)" _achieves="robot_at(lobby_1)">
                                  <RobotAt p="lobby_1" name="robot_at(lobby_1)"/>
                                  <ReactiveSequence name="robot_at(lobby_1) by Drive(pharmacy, lobby_1)">
                                    <RobotAt p="pharmacy" name="robot_at(pharmacy)"/>
                                    <Drive from="pharmacy" to="lobby_1" name="Drive(pharmacy, lobby_1)" _skill="Drive"/>
                                  </ReactiveSequence>
                                </ReactiveFallback>
                                <Inverter name="CallElevator(lobby_1, lobby_2), retried on failure" _retry="CallElevator(lobby_1, lobby_2)">
                                  <KeepRunningUntilFailure name="retry CallElevator(lobby_1, lobby_2) while it fails">
                                    <Inverter name="CallElevator(lobby_1, lobby_2) did not succeed">
                                      <CallElevator here="lobby_1" there="lobby_2" name="CallElevator(lobby_1, lobby_2)" _skill="CallElevator"/>
                                    </Inverter>
                                  </KeepRunningUntilFailure>
                                </Inverter>
                              </ReactiveSequence>
                            </ReactiveFallback>
                            <ReactiveFallback name="achieve robot_at(lobby_1)" _achieves="robot_at(lobby_1)">
                              <RobotAt p="lobby_1" name="robot_at(lobby_1)"/>
                              <ReactiveSequence name="robot_at(lobby_1) by Drive(pharmacy, lobby_1)">
                                <RobotAt p="pharmacy" name="robot_at(pharmacy)"/>
                                <Drive from="pharmacy" to="lobby_1" name="Drive(pharmacy, lobby_1)" _skill="Drive"/>
                              </ReactiveSequence>
                            </ReactiveFallback>
                            <Inverter name="EnterElevator(lobby_1), retried on failure" _retry="EnterElevator(lobby_1)">
                              <KeepRunningUntilFailure name="retry EnterElevator(lobby_1) while it fails">
                                <Inverter name="EnterElevator(lobby_1) did not succeed">
                                  <EnterElevator p="lobby_1" name="EnterElevator(lobby_1)" _skill="EnterElevator"/>
                                </Inverter>
                              </KeepRunningUntilFailure>
                            </Inverter>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <ReactiveFallback name="achieve elevator_at(lobby_2)" _achieves="elevator_at(lobby_2)">
                          <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
                          <ReactiveSequence name="elevator_at(lobby_2) by RideElevator(lobby_1, lobby_2)">
                            <InElevator name="in_elevator"/>
                            <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
                            <RideElevator from="lobby_1" to="lobby_2" name="RideElevator(lobby_1, lobby_2)" _skill="RideElevator"/>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <ExitElevator p="lobby_2" name="ExitElevator(lobby_2)" _skill="ExitElevator"/>
                      </ReactiveSequence>
                    </ReactiveFallback>
                    <Drive from="lobby_2" to="ward" name="Drive(lobby_2, ward)" _skill="Drive"/>
                  </ReactiveSequence>
                </ReactiveFallback>
                <PageNurse name="PageNurse" _skill="PageNurse"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <ReactiveFallback name="achieve carrying(antibiotics)" _achieves="carrying(antibiotics)">
              <Carrying m="antibiotics" name="carrying(antibiotics)"/>
              <ReactiveSequence name="carrying(antibiotics) by LoadMedication(antibiotics, pharmacy)">
                <MedAt m="antibiotics" p="pharmacy" name="med_at(antibiotics, pharmacy)"/>
                <ReactiveFallback name="achieve robot_at(pharmacy)" _achieves="robot_at(pharmacy)">
                  <RobotAt p="pharmacy" name="robot_at(pharmacy)"/>
                  <ReactiveSequence name="robot_at(pharmacy) by Drive(lobby_1, pharmacy)">
                    <ReactiveFallback name="achieve robot_at(lobby_1)" _achieves="robot_at(lobby_1)">
                      <RobotAt p="lobby_1" name="robot_at(lobby_1)"/>
                      <ReactiveSequence name="robot_at(lobby_1) by ExitElevator(lobby_1)">
                        <ReactiveFallback name="achieve in_elevator" _achieves="in_elevator">
                          <InElevator name="in_elevator"/>
                          <ReactiveSequence name="in_elevator by EnterElevator(lobby_2)">
                            <ReactiveFallback name="achieve elevator_at(lobby_2)" _achieves="elevator_at(lobby_2)">
                              <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
                              <ReactiveSequence name="elevator_at(lobby_2) by CallElevator(lobby_2, lobby_1)">
                                <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
                                <ReactiveFallback name="achieve robot_at(lobby_2)" _achieves="robot_at(lobby_2)">
                                  <RobotAt p="lobby_2" name="robot_at(lobby_2)"/>
                                  <ReactiveSequence name="robot_at(lobby_2) by Drive(ward, lobby_2)">
                                    <RobotAt p="ward" name="robot_at(ward)"/>
                                    <Drive from="ward" to="lobby_2" name="Drive(ward, lobby_2)" _skill="Drive"/>
                                  </ReactiveSequence>
                                </ReactiveFallback>
                                <Inverter name="CallElevator(lobby_2, lobby_1), retried on failure" _retry="CallElevator(lobby_2, lobby_1)">
                                  <KeepRunningUntilFailure name="retry CallElevator(lobby_2, lobby_1) while it fails">
                                    <Inverter name="CallElevator(lobby_2, lobby_1) did not succeed">
                                      <CallElevator here="lobby_2" there="lobby_1" name="CallElevator(lobby_2, lobby_1)" _skill="CallElevator"/>
                                    </Inverter>
                                  </KeepRunningUntilFailure>
                                </Inverter>
                              </ReactiveSequence>
                            </ReactiveFallback>
                            <ReactiveFallback name="achieve robot_at(lobby_2)" _achieves="robot_at(lobby_2)">
                              <RobotAt p="lobby_2" name="robot_at(lobby_2)"/>
                              <ReactiveSequence name="robot_at(lobby_2) by Drive(ward, lobby_2)">
                                <RobotAt p="ward" name="robot_at(ward)"/>
                                <Drive from="ward" to="lobby_2" name="Drive(ward, lobby_2)" _skill="Drive"/>
                              </ReactiveSequence>
                            </ReactiveFallback>
                            <Inverter name="EnterElevator(lobby_2), retried on failure" _retry="EnterElevator(lobby_2)">
                              <KeepRunningUntilFailure name="retry EnterElevator(lobby_2) while it fails">
                                <Inverter name="EnterElevator(lobby_2) did not succeed">
                                  <EnterElevator p="lobby_2" name="EnterElevator(lobby_2)" _skill="EnterElevator"/>
                                </Inverter>
                              </KeepRunningUntilFailure>
                            </Inverter>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <ReactiveFallback name="achieve elevator_at(lobby_1)" _achieves="elevator_at(lobby_1)">
                          <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
                          <ReactiveSequence name="elevator_at(lobby_1) by RideElevator(lobby_2, lobby_1)">
                            <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
                            <ReactiveFallback name="achieve in_elevator" _achieves="in_elevator">
                              <InElevator name="in_elevator"/>
                              <ReactiveSequence name="in_elevator by EnterElevator(lobby_2)">
                                <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
                                <ReactiveFallback name="achieve robot_at(lobby_2)" _achieves="robot_at(lobby_2)">
                                  <RobotAt p="lobby_2" name="robot_at(lobby_2)"/>
                                  <ReactiveSequence name="robot_at(lobby_2) by Drive(ward, lobby_2)">
                                    <RobotAt p="ward" name="robot_at(ward)"/>
                                    <Drive from="ward" to="lobby_2" name="Drive(ward, lobby_2)" _skill="Drive"/>
                                  </ReactiveSequence>
                                </ReactiveFallback>
                                <Inverter name="EnterElevator(lobby_2), retried on failure" _retry="EnterElevator(lobby_2)">
                                  <KeepRunningUntilFailure name="retry EnterElevator(lobby_2) while it fails">
                                    <Inverter name="EnterElevator(lobby_2) did not succeed">
                                      <EnterElevator p="lobby_2" name="EnterElevator(lobby_2)" _skill="EnterElevator"/>
                                    </Inverter>
                                  </KeepRunningUntilFailure>
                                </Inverter>
                              </ReactiveSequence>
                            </ReactiveFallback>
                            <RideElevator from="lobby_2" to="lobby_1" name="RideElevator(lobby_2, lobby_1)" _skill="RideElevator"/>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <ExitElevator p="lobby_1" name="ExitElevator(lobby_1)" _skill="ExitElevator"/>
                      </ReactiveSequence>
                    </ReactiveFallback>
                    <Drive from="lobby_1" to="pharmacy" name="Drive(lobby_1, pharmacy)" _skill="Drive"/>
                  </ReactiveSequence>
                </ReactiveFallback>
                <LoadMedication m="antibiotics" p="pharmacy" name="LoadMedication(antibiotics, pharmacy)" _skill="LoadMedication"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <ReactiveFallback name="achieve robot_at(ward)" _achieves="robot_at(ward)">
              <RobotAt p="ward" name="robot_at(ward)"/>
              <ReactiveSequence name="robot_at(ward) by Drive(lobby_2, ward)">
                <ReactiveFallback name="achieve robot_at(lobby_2)" _achieves="robot_at(lobby_2)">
                  <RobotAt p="lobby_2" name="robot_at(lobby_2)"/>
                  <ReactiveSequence name="robot_at(lobby_2) by ExitElevator(lobby_2)">
                    <ReactiveFallback name="achieve in_elevator" _achieves="in_elevator">
                      <InElevator name="in_elevator"/>
                      <ReactiveSequence name="in_elevator by EnterElevator(lobby_1)">
                        <ReactiveFallback name="achieve elevator_at(lobby_1)" _achieves="elevator_at(lobby_1)">
                          <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
                          <ReactiveSequence name="elevator_at(lobby_1) by CallElevator(lobby_1, lobby_2)">
                            <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
                            <ReactiveFallback name="achieve robot_at(lobby_1)" _achieves="robot_at(lobby_1)">
                              <RobotAt p="lobby_1" name="robot_at(lobby_1)"/>
                              <ReactiveSequence name="robot_at(lobby_1) by Drive(pharmacy, lobby_1)">
                                <RobotAt p="pharmacy" name="robot_at(pharmacy)"/>
                                <Drive from="pharmacy" to="lobby_1" name="Drive(pharmacy, lobby_1)" _skill="Drive"/>
                              </ReactiveSequence>
                            </ReactiveFallback>
                            <Inverter name="CallElevator(lobby_1, lobby_2), retried on failure" _retry="CallElevator(lobby_1, lobby_2)">
                              <KeepRunningUntilFailure name="retry CallElevator(lobby_1, lobby_2) while it fails">
                                <Inverter name="CallElevator(lobby_1, lobby_2) did not succeed">
                                  <CallElevator here="lobby_1" there="lobby_2" name="CallElevator(lobby_1, lobby_2)" _skill="CallElevator"/>
                                </Inverter>
                              </KeepRunningUntilFailure>
                            </Inverter>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <ReactiveFallback name="achieve robot_at(lobby_1)" _achieves="robot_at(lobby_1)">
                          <RobotAt p="lobby_1" name="robot_at(lobby_1)"/>
                          <ReactiveSequence name="robot_at(lobby_1) by Drive(pharmacy, lobby_1)">
                            <RobotAt p="pharmacy" name="robot_at(pharmacy)"/>
                            <Drive from="pharmacy" to="lobby_1" name="Drive(pharmacy, lobby_1)" _skill="Drive"/>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <Inverter name="EnterElevator(lobby_1), retried on failure" _retry="EnterElevator(lobby_1)">
                          <KeepRunningUntilFailure name="retry EnterElevator(lobby_1) while it fails">
                            <Inverter name="EnterElevator(lobby_1) did not succeed">
                              <EnterElevator p="lobby_1" name="EnterElevator(lobby_1)" _skill="EnterElevator"/>
                            </Inverter>
                          </KeepRunningUntilFailure>
                        </Inverter>
                      </ReactiveSequence>
                    </ReactiveFallback>
                    <ReactiveFallback name="achieve elevator_at(lobby_2)" _achieves="elevator_at(lobby_2)">
                      <ElevatorAt p="lobby_2" name="elevator_at(lobby_2)"/>
                      <ReactiveSequence name="elevator_at(lobby_2) by RideElevator(lobby_1, lobby_2)">
                        <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
                        <ReactiveFallback name="achieve in_elevator" _achieves="in_elevator">
                          <InElevator name="in_elevator"/>
                          <ReactiveSequence name="in_elevator by EnterElevator(lobby_1)">
                            <ElevatorAt p="lobby_1" name="elevator_at(lobby_1)"/>
                            <ReactiveFallback name="achieve robot_at(lobby_1)" _achieves="robot_at(lobby_1)">
                              <RobotAt p="lobby_1" name="robot_at(lobby_1)"/>
                              <ReactiveSequence name="robot_at(lobby_1) by Drive(pharmacy, lobby_1)">
                                <RobotAt p="pharmacy" name="robot_at(pharmacy)"/>
                                <Drive from="pharmacy" to="lobby_1" name="Drive(pharmacy, lobby_1)" _skill="Drive"/>
                              </ReactiveSequence>
                            </ReactiveFallback>
                            <Inverter name="EnterElevator(lobby_1), retried on failure" _retry="EnterElevator(lobby_1)">
                              <KeepRunningUntilFailure name="retry EnterElevator(lobby_1) while it fails">
                                <Inverter name="EnterElevator(lobby_1) did not succeed">
                                  <EnterElevator p="lobby_1" name="EnterElevator(lobby_1)" _skill="EnterElevator"/>
                                </Inverter>
                              </KeepRunningUntilFailure>
                            </Inverter>
                          </ReactiveSequence>
                        </ReactiveFallback>
                        <RideElevator from="lobby_1" to="lobby_2" name="RideElevator(lobby_1, lobby_2)" _skill="RideElevator"/>
                      </ReactiveSequence>
                    </ReactiveFallback>
                    <ExitElevator p="lobby_2" name="ExitElevator(lobby_2)" _skill="ExitElevator"/>
                  </ReactiveSequence>
                </ReactiveFallback>
                <Drive from="lobby_2" to="ward" name="Drive(lobby_2, ward)" _skill="Drive"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <Inverter name="HandOver(antibiotics), retried on failure" _retry="HandOver(antibiotics)">
              <KeepRunningUntilFailure name="retry HandOver(antibiotics) while it fails">
                <Inverter name="HandOver(antibiotics) did not succeed">
                  <HandOver m="antibiotics" name="HandOver(antibiotics)" _skill="HandOver"/>
                </Inverter>
              </KeepRunningUntilFailure>
            </Inverter>
          </ReactiveSequence>
        </ReactiveFallback>
      </ReactiveSequence>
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
