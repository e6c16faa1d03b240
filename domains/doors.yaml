# Doors: a mobile robot drives from its office to the lab through a building with doors.
#
#   office --office_door-- hall_a --lab_door_a-- lab
#                            |                    |
#                         corridor           lab_door_b
#                            |                    |
#                          hall_b ----------------+
#
# A closed door can be opened (OpenDoor), but opening may fail: the door is jammed (try
# again) or turns out to be locked (declared failure that records `locked`). A locked door
# can be unlocked on request by facility management (RequestUnlock: slow and expensive), or
# the robot takes the other route into the lab. People close doors behind the robot
# (disturbance), and a crowd in the hall can make the robot lose its localisation
# (disturbance; contingency `relocalize`: spin in place until localised again).
domain: doors
types: [room, door]
objects:
  room: [office, hall_a, hall_b, lab]
  door: [office_door, lab_door_a, lab_door_b]
predicates:
  robot_at: {r: room}
  door_open: {d: door}
  locked: {d: door}
  localized: {}
  corridor: {from: room, to: room}                 # static: open passage
  door_between: {d: door, from: room, to: room}    # static: passage through door d
  door_side: {d: door, r: room}                    # static: door d can be reached from r
skills:
  Drive:
    parameters: {from: room, to: room}
    preconditions: [robot_at(from), corridor(from, to), localized]
    effects: [robot_at(to), not robot_at(from)]
    duration: 3
    cost: 3
  PassDoor:
    parameters: {d: door, from: room, to: room}
    preconditions: [robot_at(from), door_between(d, from, to), door_open(d), localized]
    effects: [robot_at(to), not robot_at(from)]
    duration: 2
    cost: 1
  OpenDoor:
    parameters: {d: door, r: room}
    preconditions: [robot_at(r), door_side(d, r), not door_open(d), not locked(d)]
    effects: [door_open(d)]
    duration: 2
    cost: 1
    failures:
      - name: door_jammed            # the handle did not turn; nothing changed
        effects: []
      - name: door_is_locked         # the robot found the door locked
        effects: [locked(d)]
  RequestUnlock:
    parameters: {d: door, r: room}
    preconditions: [robot_at(r), door_side(d, r), locked(d)]
    effects: [not locked(d)]
    duration: 3
    cost: 8
  Relocalize:
    parameters: {}
    preconditions: [not localized]
    effects: [localized]
    duration: 2
    cost: 1
initial: [robot_at(office), localized,
          corridor(hall_a, hall_b), corridor(hall_b, hall_a),
          door_between(office_door, office, hall_a), door_between(office_door, hall_a, office),
          door_between(lab_door_a, hall_a, lab), door_between(lab_door_a, lab, hall_a),
          door_between(lab_door_b, hall_b, lab), door_between(lab_door_b, lab, hall_b),
          door_side(office_door, office), door_side(office_door, hall_a),
          door_side(lab_door_a, hall_a), door_side(lab_door_a, lab),
          door_side(lab_door_b, hall_b), door_side(lab_door_b, lab)]
goal: [robot_at(lab)]
contingencies:
  - name: relocalize
    when: [not localized]
    achieve: [localized]
disturbances:
  - name: someone_closes_door
    parameters: {d: door}
    preconditions: [door_open(d)]
    effects: [not door_open(d)]
  - name: crowd_blocks_lidar
    preconditions: [localized]
    effects: [not localized]
verify: {from: init, failures: declared, disturbances: declared}
