<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence name="mission with contingencies">
      <ReactiveFallback name="contingency recharge" _contingency="recharge">
        <Charged name="charged"/>
        <KeepRunningUntilFailure name="keep stepping until the recharge goal">
          <ReactiveFallback name="a step towards the recharge goal">
            <ReactiveSequence name="recharge(charger) when not charged, robot-at(charger)" _leads_to="charged">
              <Inverter name="not charged">
                <Charged name="charged"/>
              </Inverter>
              <RobotAt r="charger" name="robot-at(charger)"/>
              <Recharge r="charger" name="recharge(charger)" _skill="recharge"/>
            </ReactiveSequence>
            <ReactiveSequence name="drive(mailroom, charger) when not charged, robot-at(mailroom)" _leads_to="not charged, robot-at(charger)">
              <Inverter name="not charged">
                <Charged name="charged"/>
              </Inverter>
              <RobotAt r="mailroom" name="robot-at(mailroom)"/>
              <Drive from="mailroom" to="charger" name="drive(mailroom, charger)" _skill="drive"/>
            </ReactiveSequence>
            <ReactiveSequence name="drive(office-a, charger) when not charged, robot-at(office-a)" _leads_to="not charged, robot-at(charger)">
              <Inverter name="not charged">
                <Charged name="charged"/>
              </Inverter>
              <RobotAt r="office-a" name="robot-at(office-a)"/>
              <Drive from="office-a" to="charger" name="drive(office-a, charger)" _skill="drive"/>
            </ReactiveSequence>
            <ReactiveSequence name="drive(office-b, mailroom) when not charged, robot-at(office-b)" _leads_to="not charged, robot-at(mailroom)">
              <Inverter name="not charged">
                <Charged name="charged"/>
              </Inverter>
              <RobotAt r="office-b" name="robot-at(office-b)"/>
              <Drive from="office-b" to="mailroom" name="drive(office-b, mailroom)" _skill="drive"/>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
      <ReactiveSequence name="goal" _goal="pkg-at(letter, office-a), pkg-at(parcel, office-b)">
        <ReactiveFallback name="achieve pkg-at(letter, office-a)" _achieves="pkg-at(letter, office-a)">
          <PkgAt p="letter" r="office-a" name="pkg-at(letter, office-a)"/>
          <ReactiveSequence name="pkg-at(letter, office-a) by drop(letter, office-a)">
            <Charged name="charged"/>
            <ReactiveFallback name="achieve carrying(letter)" _achieves="carrying(letter)">
              <Carrying p="letter" name="carrying(letter)"/>
              <ReactiveSequence name="carrying(letter) by pick-up(letter, mailroom)">
                <PkgAt p="letter" r="mailroom" name="pkg-at(letter, mailroom)"/>
                <HandFree name="hand-free"/>
                <Charged name="charged"/>
                <ReactiveFallback name="achieve robot-at(mailroom)" _achieves="robot-at(mailroom)">
                  <RobotAt r="mailroom" name="robot-at(mailroom)"/>
                  <ReactiveSequence name="robot-at(mailroom) by drive(charger, mailroom)">
                    <RobotAt r="charger" name="robot-at(charger)"/>
                    <Drive from="charger" to="mailroom" name="drive(charger, mailroom)" _skill="drive"/>
                  </ReactiveSequence>
                  <ReactiveSequence name="robot-at(mailroom) by drive(office-a, mailroom)">
                    <RobotAt r="office-a" name="robot-at(office-a)"/>
                    <Drive from="office-a" to="mailroom" name="drive(office-a, mailroom)" _skill="drive"/>
                  </ReactiveSequence>
                  <ReactiveSequence name="robot-at(mailroom) by drive(office-b, mailroom)">
                    <RobotAt r="office-b" name="robot-at(office-b)"/>
                    <Drive from="office-b" to="mailroom" name="drive(office-b, mailroom)" _skill="drive"/>
                  </ReactiveSequence>
                </ReactiveFallback>
                <Inverter name="pick-up(letter, mailroom), retried on failure" _retry="pick-up(letter, mailroom)">
                  <KeepRunningUntilFailure name="retry pick-up(letter, mailroom) while it fails">
                    <Inverter name="pick-up(letter, mailroom) did not succeed">
                      <PickUp p="letter" r="mailroom" name="pick-up(letter, mailroom)" _skill="pick-up"/>
                    </Inverter>
                  </KeepRunningUntilFailure>
                </Inverter>
              </ReactiveSequence>
              <ReactiveSequence name="carrying(letter) by pick-up(letter, charger)">
                <RobotAt r="charger" name="robot-at(charger)"/>
                <PkgAt p="letter" r="charger" name="pkg-at(letter, charger)"/>
                <HandFree name="hand-free"/>
                <Charged name="charged"/>
                <Inverter name="pick-up(letter, charger), retried on failure" _retry="pick-up(letter, charger)">
                  <KeepRunningUntilFailure name="retry pick-up(letter, charger) while it fails">
                    <Inverter name="pick-up(letter, charger) did not succeed">
                      <PickUp p="letter" r="charger" name="pick-up(letter, charger)" _skill="pick-up"/>
                    </Inverter>
                  </KeepRunningUntilFailure>
                </Inverter>
              </ReactiveSequence>
              <ReactiveSequence name="carrying(letter) by pick-up(letter, office-b)">
                <RobotAt r="office-b" name="robot-at(office-b)"/>
                <PkgAt p="letter" r="office-b" name="pkg-at(letter, office-b)"/>
                <HandFree name="hand-free"/>
                <Charged name="charged"/>
                <Inverter name="pick-up(letter, office-b), retried on failure" _retry="pick-up(letter, office-b)">
                  <KeepRunningUntilFailure name="retry pick-up(letter, office-b) while it fails">
                    <Inverter name="pick-up(letter, office-b) did not succeed">
                      <PickUp p="letter" r="office-b" name="pick-up(letter, office-b)" _skill="pick-up"/>
                    </Inverter>
                  </KeepRunningUntilFailure>
                </Inverter>
              </ReactiveSequence>
            </ReactiveFallback>
            <ReactiveFallback name="achieve robot-at(office-a)" _achieves="robot-at(office-a)">
              <RobotAt r="office-a" name="robot-at(office-a)"/>
              <ReactiveSequence name="robot-at(office-a) by drive(charger, office-a)">
                <RobotAt r="charger" name="robot-at(charger)"/>
                <Drive from="charger" to="office-a" name="drive(charger, office-a)" _skill="drive"/>
              </ReactiveSequence>
              <ReactiveSequence name="robot-at(office-a) by drive(mailroom, office-a)">
                <RobotAt r="mailroom" name="robot-at(mailroom)"/>
                <Drive from="mailroom" to="office-a" name="drive(mailroom, office-a)" _skill="drive"/>
              </ReactiveSequence>
              <ReactiveSequence name="robot-at(office-a) by drive(office-b, office-a)">
                <RobotAt r="office-b" name="robot-at(office-b)"/>
                <Drive from="office-b" to="office-a" name="drive(office-b, office-a)" _skill="drive"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <Drop p="letter" r="office-a" name="drop(letter, office-a)" _skill="drop"/>
          </ReactiveSequence>
        </ReactiveFallback>
        <ReactiveFallback name="achieve pkg-at(parcel, office-b)" _achieves="pkg-at(parcel, office-b)">
          <PkgAt p="parcel" r="office-b" name="pkg-at(parcel, office-b)"/>
          <ReactiveSequence name="pkg-at(parcel, office-b) by drop(parcel, office-b)">
            <Charged name="charged"/>
            <ReactiveFallback name="achieve carrying(parcel)" _achieves="carrying(parcel)">
              <Carrying p="parcel" name="carrying(parcel)"/>
              <ReactiveSequence name="carrying(parcel) by pick-up(parcel, mailroom)">
                <PkgAt p="parcel" r="mailroom" name="pkg-at(parcel, mailroom)"/>
                <HandFree name="hand-free"/>
                <Charged name="charged"/>
                <ReactiveFallback name="achieve robot-at(mailroom)" _achieves="robot-at(mailroom)">
                  <RobotAt r="mailroom" name="robot-at(mailroom)"/>
                  <ReactiveSequence name="robot-at(mailroom) by drive(charger, mailroom)">
                    <RobotAt r="charger" name="robot-at(charger)"/>
                    <Drive from="charger" to="mailroom" name="drive(charger, mailroom)" _skill="drive"/>
                  </ReactiveSequence>
                  <ReactiveSequence name="robot-at(mailroom) by drive(office-a, mailroom)">
                    <RobotAt r="office-a" name="robot-at(office-a)"/>
                    <Drive from="office-a" to="mailroom" name="drive(office-a, mailroom)" _skill="drive"/>
                  </ReactiveSequence>
                  <ReactiveSequence name="robot-at(mailroom) by drive(office-b, mailroom)">
                    <RobotAt r="office-b" name="robot-at(office-b)"/>
                    <Drive from="office-b" to="mailroom" name="drive(office-b, mailroom)" _skill="drive"/>
                  </ReactiveSequence>
                </ReactiveFallback>
                <Inverter name="pick-up(parcel, mailroom), retried on failure" _retry="pick-up(parcel, mailroom)">
                  <KeepRunningUntilFailure name="retry pick-up(parcel, mailroom) while it fails">
                    <Inverter name="pick-up(parcel, mailroom) did not succeed">
                      <PickUp p="parcel" r="mailroom" name="pick-up(parcel, mailroom)" _skill="pick-up"/>
                    </Inverter>
                  </KeepRunningUntilFailure>
                </Inverter>
              </ReactiveSequence>
              <ReactiveSequence name="carrying(parcel) by pick-up(parcel, charger)">
                <RobotAt r="charger" name="robot-at(charger)"/>
                <PkgAt p="parcel" r="charger" name="pkg-at(parcel, charger)"/>
                <HandFree name="hand-free"/>
                <Charged name="charged"/>
                <Inverter name="pick-up(parcel, charger), retried on failure" _retry="pick-up(parcel, charger)">
                  <KeepRunningUntilFailure name="retry pick-up(parcel, charger) while it fails">
                    <Inverter name="pick-up(parcel, charger) did not succeed">
                      <PickUp p="parcel" r="charger" name="pick-up(parcel, charger)" _skill="pick-up"/>
                    </Inverter>
                  </KeepRunningUntilFailure>
                </Inverter>
              </ReactiveSequence>
              <ReactiveSequence name="carrying(parcel) by pick-up(parcel, office-a)">
                <PkgAt p="parcel" r="office-a" name="pkg-at(parcel, office-a)"/>
                <HandFree name="hand-free"/>
                <Charged name="charged"/>
                <ReactiveFallback name="achieve robot-at(office-a)" _achieves="robot-at(office-a)">
                  <RobotAt r="office-a" name="robot-at(office-a)"/>
                  <ReactiveSequence name="robot-at(office-a) by drive(charger, office-a)">
                    <RobotAt r="charger" name="robot-at(charger)"/>
                    <Drive from="charger" to="office-a" name="drive(charger, office-a)" _skill="drive"/>
                  </ReactiveSequence>
                  <ReactiveSequence name="robot-at(office-a) by drive(mailroom, office-a)">
                    <RobotAt r="mailroom" name="robot-at(mailroom)"/>
                    <Drive from="mailroom" to="office-a" name="drive(mailroom, office-a)" _skill="drive"/>
                  </ReactiveSequence>
                  <ReactiveSequence name="robot-at(office-a) by drive(office-b, office-a)">
                    <RobotAt r="office-b" name="robot-at(office-b)"/>
                    <Drive from="office-b" to="office-a" name="drive(office-b, office-a)" _skill="drive"/>
                  </ReactiveSequence>
                </ReactiveFallback>
                <Inverter name="pick-up(parcel, office-a), retried on failure" _retry="pick-up(parcel, office-a)">
                  <KeepRunningUntilFailure name="retry pick-up(parcel, office-a) while it fails">
                    <Inverter name="pick-up(parcel, office-a) did not succeed">
                      <PickUp p="parcel" r="office-a" name="pick-up(parcel, office-a)" _skill="pick-up"/>
                    </Inverter>
                  </KeepRunningUntilFailure>
                </Inverter>
              </ReactiveSequence>
            </ReactiveFallback>
            <ReactiveFallback name="achieve robot-at(office-b)" _achieves="robot-at(office-b)">
              <RobotAt r="office-b" name="robot-at(office-b)"/>
              <ReactiveSequence name="robot-at(office-b) by drive(mailroom, office-b)">
                <ReactiveFallback name="achieve robot-at(mailroom)" _achieves="robot-at(mailroom)">
                  <RobotAt r="mailroom" name="robot-at(mailroom)"/>
                  <ReactiveSequence name="robot-at(mailroom) by drive(charger, mailroom)">
                    <RobotAt r="charger" name="robot-at(charger)"/>
                    <Drive from="charger" to="mailroom" name="drive(charger, mailroom)" _skill="drive"/>
                  </ReactiveSequence>
                  <ReactiveSequence name="robot-at(mailroom) by drive(office-a, mailroom)">
                    <RobotAt r="office-a" name="robot-at(office-a)"/>
                    <Drive from="office-a" to="mailroom" name="drive(office-a, mailroom)" _skill="drive"/>
                  </ReactiveSequence>
                </ReactiveFallback>
                <Drive from="mailroom" to="office-b" name="drive(mailroom, office-b)" _skill="drive"/>
              </ReactiveSequence>
              <ReactiveSequence name="robot-at(office-b) by drive(office-a, office-b)">
                <RobotAt r="office-a" name="robot-at(office-a)"/>
                <Drive from="office-a" to="office-b" name="drive(office-a, office-b)" _skill="drive"/>
              </ReactiveSequence>
            </ReactiveFallback>
            <Drop p="parcel" r="office-b" name="drop(parcel, office-b)" _skill="drop"/>
          </ReactiveSequence>
        </ReactiveFallback>
      </ReactiveSequence>
    </ReactiveSequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="Carrying">
      <input_port name="p" type="std::string"/>
    </Condition>
    <Condition ID="Charged"/>
    <Action ID="Drive">
      <input_port name="from" type="std::string"/>
      <input_port name="to" type="std::string"/>
    </Action>
    <Action ID="Drop">
      <input_port name="p" type="std::string"/>
      <input_port name="r" type="std::string"/>
    </Action>
    <Condition ID="HandFree"/>
    <Action ID="PickUp">
      <input_port name="p" type="std::string"/>
      <input_port name="r" type="std::string"/>
    </Action>
    <Condition ID="PkgAt">
      <input_port name="p" type="std::string"/>
      <input_port name="r" type="std::string"/>
    </Condition>
    <Action ID="Recharge">
      <input_port name="r" type="std::string"/>
    </Action>
    <Condition ID="RobotAt">
      <input_port name="r" type="std::string"/>
    </Condition>
  </TreeNodesModel>
</root>
