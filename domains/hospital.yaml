# Hospital delivery: a delivery robot takes two medications from the pharmacy on the ground
# floor up to a ward on the second floor and hands them over to a nurse.
#
#   pharmacy -- lobby_1 ==elevator== lobby_2 -- ward
#
# The robot calls the elevator, rides it and drives to the ward, where it pages a nurse and
# hands the medication over (the hand-over fails while the nurse is busy).
# Bad weather: the elevator is busy when called (declared failure) or is called away by
# someone else while the robot waits (disturbance); the elevator car is crowded (Enter
# fails); the nurse walks away before the hand-over (disturbance); a visitor touches the
# robot (disturbance), and a contaminated robot must run its UV disinfection cycle before
# anything else (contingency `disinfect`); a hand-over needs a disinfected robot.
domain: hospital
types: [place, medication]
objects:
  place: [pharmacy, lobby_1, lobby_2, ward]
  medication: [insulin, antibiotics]
predicates:
  robot_at: {p: place}
  in_elevator: {}
  elevator_at: {p: place}
  med_at: {m: medication, p: place}
  carrying: {m: medication}
  delivered: {m: medication}
  nurse_present: {}
  disinfected: {}
  hallway: {from: place, to: place}        # static: same-floor route
  shaft: {from: place, to: place}          # static: the elevator connects these lobbies
skills:
  Drive:
    parameters: {from: place, to: place}
    preconditions: [robot_at(from), hallway(from, to)]
    effects: [robot_at(to), not robot_at(from)]
    duration: 2
    cost: 2
  CallElevator:
    parameters: {here: place, there: place}
    preconditions: [robot_at(here), elevator_at(there), shaft(there, here)]
    effects: [elevator_at(here), not elevator_at(there)]
    duration: 2
    cost: 1
    failures:
      - name: elevator_busy
        effects: []
  EnterElevator:
    parameters: {p: place}
    preconditions: [robot_at(p), elevator_at(p)]
    effects: [in_elevator, not robot_at(p)]
    duration: 1
    cost: 1
    failures:
      - name: car_crowded
        effects: []
  RideElevator:
    parameters: {from: place, to: place}
    preconditions: [in_elevator, elevator_at(from), shaft(from, to)]
    effects: [elevator_at(to), not elevator_at(from)]
    duration: 3
    cost: 2
  ExitElevator:
    parameters: {p: place}
    preconditions: [in_elevator, elevator_at(p)]
    effects: [robot_at(p), not in_elevator]
    duration: 1
    cost: 1
  LoadMedication:
    parameters: {m: medication, p: place}
    preconditions: [robot_at(p), med_at(m, p)]
    effects: [carrying(m), not med_at(m, p)]
    duration: 2
    cost: 1
  PageNurse:
    parameters: {}
    preconditions: [robot_at(ward), not nurse_present]
    effects: [nurse_present]
    duration: 3
    cost: 2
  HandOver:
    parameters: {m: medication}
    preconditions: [robot_at(ward), carrying(m), nurse_present, disinfected]
    effects: [delivered(m), not carrying(m)]
    duration: 2
    cost: 1
    failures:
      - name: nurse_busy
        effects: []
  Disinfect:
    parameters: {}
    preconditions: [not disinfected]
    effects: [disinfected]
    duration: 3
    cost: 2
initial: [robot_at(pharmacy), elevator_at(lobby_2), disinfected,
          med_at(insulin, pharmacy), med_at(antibiotics, pharmacy),
          hallway(pharmacy, lobby_1), hallway(lobby_1, pharmacy),
          hallway(lobby_2, ward), hallway(ward, lobby_2),
          shaft(lobby_1, lobby_2), shaft(lobby_2, lobby_1)]
goal: [delivered(insulin), delivered(antibiotics)]
contingencies:
  - name: disinfect
    when: [not disinfected]
    achieve: [disinfected]
disturbances:
  - name: elevator_called_away
    parameters: {from: place, to: place}
    preconditions: [elevator_at(from), shaft(from, to), not in_elevator]
    effects: [elevator_at(to), not elevator_at(from)]
  - name: nurse_walks_away
    preconditions: [nurse_present]
    effects: [not nurse_present]
  - name: visitor_touches_robot
    preconditions: [disinfected]
    effects: [not disinfected]
verify: {from: init, failures: declared, disturbances: declared}
