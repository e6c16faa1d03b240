# Two rooms joined by a door: a handful of world states, for brute-force checks.
# The robot must get from room_a to room_b; the door may be closed and opening it may fail;
# someone may close the door again; the light may go off (contingency: switch it on).
domain: two_rooms
types: [room]
objects:
  room: [room_a, room_b]
predicates:
  robot_at: {r: room}
  door_open: {}
  light_on: {}
skills:
  GoThrough:
    parameters: {from: room, to: room}
    preconditions: [robot_at(from), door_open, light_on]
    effects: [robot_at(to), not robot_at(from)]
    duration: 2
    cost: 2
  OpenDoor:
    parameters: {}
    preconditions: [not door_open]
    effects: [door_open]
    duration: 1
    cost: 1
    failures:
      - name: handle_slipped
        effects: []
  SwitchOnLight:
    parameters: {}
    preconditions: [not light_on]
    effects: [light_on]
    duration: 0
    cost: 1
initial: [robot_at(room_a), light_on]
goal: [robot_at(room_b)]
contingencies:
  - name: lights
    when: [not light_on]
    achieve: [light_on]
disturbances:
  - name: someone_closes_door
    preconditions: [door_open]
    effects: [not door_open]
  - name: light_timer_expires
    preconditions: [light_on]
    effects: [not light_on]
verify: {from: init, failures: declared, disturbances: declared}
