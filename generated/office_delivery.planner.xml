<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence name="mission with contingencies">
      <ReactiveFallback name="contingency recharge" _contingency="recharge">
        <Charged name="charged"/>
        <KeepRunningUntilFailure>
          <ReactiveFallback>
            <ReactiveSequence>
              <Inverter name="not charged">
                <Charged name="charged"/>
              </Inverter>
              <RobotAt r="charger" name="robot-at(charger)"/>
              <ForceSuccess>
                <Recharge r="charger" name="recharge(charger)" _skill="recharge" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Inverter name="not charged">
                <Charged name="charged"/>
              </Inverter>
              <RobotAt r="mailroom" name="robot-at(mailroom)"/>
              <ForceSuccess>
                <Drive from="mailroom" to="charger" name="drive(mailroom, charger)" _skill="drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Inverter name="not charged">
                <Charged name="charged"/>
              </Inverter>
              <RobotAt r="office-a" name="robot-at(office-a)"/>
              <ForceSuccess>
                <Drive from="office-a" to="charger" name="drive(office-a, charger)" _skill="drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Inverter name="not charged">
                <Charged name="charged"/>
              </Inverter>
              <RobotAt r="office-b" name="robot-at(office-b)"/>
              <ForceSuccess>
                <Drive from="office-b" to="mailroom" name="drive(office-b, mailroom)" _skill="drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
      <ReactiveFallback>
        <ReactiveSequence>
          <PkgAt p="letter" r="office-a" name="pkg-at(letter, office-a)"/>
          <PkgAt p="parcel" r="office-b" name="pkg-at(parcel, office-b)"/>
        </ReactiveSequence>
        <KeepRunningUntilFailure>
          <ReactiveFallback>
            <ReactiveSequence>
              <Carrying p="parcel" name="carrying(parcel)"/>
              <Charged name="charged"/>
              <PkgAt p="letter" r="office-a" name="pkg-at(letter, office-a)"/>
              <RobotAt r="office-b" name="robot-at(office-b)"/>
              <ForceSuccess>
                <Drop p="parcel" r="office-b" name="drop(parcel, office-b)" _skill="drop" _step="8"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying p="parcel" name="carrying(parcel)"/>
              <Charged name="charged"/>
              <PkgAt p="letter" r="office-a" name="pkg-at(letter, office-a)"/>
              <RobotAt r="mailroom" name="robot-at(mailroom)"/>
              <ForceSuccess>
                <Drive from="mailroom" to="office-b" name="drive(mailroom, office-b)" _skill="drive" _step="7"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying p="parcel" name="carrying(parcel)"/>
              <Charged name="charged"/>
              <PkgAt p="letter" r="office-a" name="pkg-at(letter, office-a)"/>
              <RobotAt r="office-a" name="robot-at(office-a)"/>
              <ForceSuccess>
                <Drive from="office-a" to="office-b" name="drive(office-a, office-b)" _skill="drive" _step="3"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Charged name="charged"/>
              <HandFree name="hand-free"/>
              <PkgAt p="letter" r="office-a" name="pkg-at(letter, office-a)"/>
              <PkgAt p="parcel" r="mailroom" name="pkg-at(parcel, mailroom)"/>
              <RobotAt r="mailroom" name="robot-at(mailroom)"/>
              <ForceSuccess>
                <PickUp p="parcel" r="mailroom" name="pick-up(parcel, mailroom)" _skill="pick-up" _step="6"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying p="parcel" name="carrying(parcel)"/>
              <Charged name="charged"/>
              <PkgAt p="letter" r="office-a" name="pkg-at(letter, office-a)"/>
              <RobotAt r="charger" name="robot-at(charger)"/>
              <ForceSuccess>
                <Drive from="charger" to="mailroom" name="drive(charger, mailroom)" _skill="drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying p="parcel" name="carrying(parcel)"/>
              <Charged name="charged"/>
              <PkgAt p="letter" r="office-a" name="pkg-at(letter, office-a)"/>
              <RobotAt r="charger" name="robot-at(charger)"/>
              <ForceSuccess>
                <Drive from="charger" to="office-a" name="drive(charger, office-a)" _skill="drive" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Charged name="charged"/>
              <HandFree name="hand-free"/>
              <PkgAt p="letter" r="office-a" name="pkg-at(letter, office-a)"/>
              <PkgAt p="parcel" r="office-a" name="pkg-at(parcel, office-a)"/>
              <RobotAt r="office-a" name="robot-at(office-a)"/>
              <ForceSuccess>
                <PickUp p="parcel" r="office-a" name="pick-up(parcel, office-a)" _skill="pick-up" _step="3"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Charged name="charged"/>
              <HandFree name="hand-free"/>
              <PkgAt p="letter" r="office-a" name="pkg-at(letter, office-a)"/>
              <PkgAt p="parcel" r="mailroom" name="pkg-at(parcel, mailroom)"/>
              <RobotAt r="office-a" name="robot-at(office-a)"/>
              <ForceSuccess>
                <Drive from="office-a" to="mailroom" name="drive(office-a, mailroom)" _skill="drive" _step="5"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Charged name="charged"/>
              <HandFree name="hand-free"/>
              <PkgAt p="letter" r="office-a" name="pkg-at(letter, office-a)"/>
              <PkgAt p="parcel" r="mailroom" name="pkg-at(parcel, mailroom)"/>
              <RobotAt r="charger" name="robot-at(charger)"/>
              <ForceSuccess>
                <Drive from="charger" to="mailroom" name="drive(charger, mailroom)" _skill="drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Charged name="charged"/>
              <HandFree name="hand-free"/>
              <PkgAt p="letter" r="office-a" name="pkg-at(letter, office-a)"/>
              <PkgAt p="parcel" r="charger" name="pkg-at(parcel, charger)"/>
              <RobotAt r="charger" name="robot-at(charger)"/>
              <ForceSuccess>
                <PickUp p="parcel" r="charger" name="pick-up(parcel, charger)" _skill="pick-up" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying p="letter" name="carrying(letter)"/>
              <Charged name="charged"/>
              <PkgAt p="parcel" r="office-a" name="pkg-at(parcel, office-a)"/>
              <RobotAt r="office-a" name="robot-at(office-a)"/>
              <ForceSuccess>
                <Drop p="letter" r="office-a" name="drop(letter, office-a)" _skill="drop" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Charged name="charged"/>
              <HandFree name="hand-free"/>
              <PkgAt p="letter" r="office-a" name="pkg-at(letter, office-a)"/>
              <PkgAt p="parcel" r="office-a" name="pkg-at(parcel, office-a)"/>
              <RobotAt r="charger" name="robot-at(charger)"/>
              <ForceSuccess>
                <Drive from="charger" to="office-a" name="drive(charger, office-a)" _skill="drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Charged name="charged"/>
              <HandFree name="hand-free"/>
              <PkgAt p="letter" r="office-a" name="pkg-at(letter, office-a)"/>
              <PkgAt p="parcel" r="office-a" name="pkg-at(parcel, office-a)"/>
              <RobotAt r="mailroom" name="robot-at(mailroom)"/>
              <ForceSuccess>
                <Drive from="mailroom" to="office-a" name="drive(mailroom, office-a)" _skill="drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying p="letter" name="carrying(letter)"/>
              <Charged name="charged"/>
              <PkgAt p="parcel" r="mailroom" name="pkg-at(parcel, mailroom)"/>
              <RobotAt r="office-a" name="robot-at(office-a)"/>
              <ForceSuccess>
                <Drop p="letter" r="office-a" name="drop(letter, office-a)" _skill="drop" _step="4"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying p="letter" name="carrying(letter)"/>
              <Charged name="charged"/>
              <PkgAt p="parcel" r="office-a" name="pkg-at(parcel, office-a)"/>
              <RobotAt r="charger" name="robot-at(charger)"/>
              <ForceSuccess>
                <Drive from="charger" to="office-a" name="drive(charger, office-a)" _skill="drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying p="letter" name="carrying(letter)"/>
              <Charged name="charged"/>
              <PkgAt p="parcel" r="office-a" name="pkg-at(parcel, office-a)"/>
              <RobotAt r="mailroom" name="robot-at(mailroom)"/>
              <ForceSuccess>
                <Drive from="mailroom" to="office-a" name="drive(mailroom, office-a)" _skill="drive" _step="3"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying p="letter" name="carrying(letter)"/>
              <Charged name="charged"/>
              <PkgAt p="parcel" r="mailroom" name="pkg-at(parcel, mailroom)"/>
              <RobotAt r="mailroom" name="robot-at(mailroom)"/>
              <ForceSuccess>
                <Drive from="mailroom" to="office-a" name="drive(mailroom, office-a)" _skill="drive" _step="3"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Charged name="charged"/>
              <HandFree name="hand-free"/>
              <PkgAt p="letter" r="charger" name="pkg-at(letter, charger)"/>
              <PkgAt p="parcel" r="office-a" name="pkg-at(parcel, office-a)"/>
              <RobotAt r="charger" name="robot-at(charger)"/>
              <ForceSuccess>
                <PickUp p="letter" r="charger" name="pick-up(letter, charger)" _skill="pick-up" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Charged name="charged"/>
              <HandFree name="hand-free"/>
              <PkgAt p="letter" r="mailroom" name="pkg-at(letter, mailroom)"/>
              <PkgAt p="parcel" r="office-a" name="pkg-at(parcel, office-a)"/>
              <RobotAt r="mailroom" name="robot-at(mailroom)"/>
              <ForceSuccess>
                <PickUp p="letter" r="mailroom" name="pick-up(letter, mailroom)" _skill="pick-up" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Charged name="charged"/>
              <HandFree name="hand-free"/>
              <PkgAt p="letter" r="mailroom" name="pkg-at(letter, mailroom)"/>
              <PkgAt p="parcel" r="mailroom" name="pkg-at(parcel, mailroom)"/>
              <RobotAt r="mailroom" name="robot-at(mailroom)"/>
              <ForceSuccess>
                <PickUp p="letter" r="mailroom" name="pick-up(letter, mailroom)" _skill="pick-up" _step="2"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Carrying p="letter" name="carrying(letter)"/>
              <Charged name="charged"/>
              <PkgAt p="parcel" r="mailroom" name="pkg-at(parcel, mailroom)"/>
              <RobotAt r="charger" name="robot-at(charger)"/>
              <ForceSuccess>
                <Drive from="charger" to="mailroom" name="drive(charger, mailroom)" _skill="drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Charged name="charged"/>
              <HandFree name="hand-free"/>
              <PkgAt p="letter" r="mailroom" name="pkg-at(letter, mailroom)"/>
              <PkgAt p="parcel" r="office-a" name="pkg-at(parcel, office-a)"/>
              <RobotAt r="charger" name="robot-at(charger)"/>
              <ForceSuccess>
                <Drive from="charger" to="mailroom" name="drive(charger, mailroom)" _skill="drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Charged name="charged"/>
              <HandFree name="hand-free"/>
              <PkgAt p="letter" r="mailroom" name="pkg-at(letter, mailroom)"/>
              <PkgAt p="parcel" r="mailroom" name="pkg-at(parcel, mailroom)"/>
              <RobotAt r="charger" name="robot-at(charger)"/>
              <ForceSuccess>
                <Drive from="charger" to="mailroom" name="drive(charger, mailroom)" _skill="drive" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
            <ReactiveSequence>
              <Charged name="charged"/>
              <HandFree name="hand-free"/>
              <PkgAt p="letter" r="charger" name="pkg-at(letter, charger)"/>
              <PkgAt p="parcel" r="mailroom" name="pkg-at(parcel, mailroom)"/>
              <RobotAt r="charger" name="robot-at(charger)"/>
              <ForceSuccess>
                <PickUp p="letter" r="charger" name="pick-up(letter, charger)" _skill="pick-up" _step="1"/>
              </ForceSuccess>
            </ReactiveSequence>
          </ReactiveFallback>
        </KeepRunningUntilFailure>
      </ReactiveFallback>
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
