# Unsolvable: the only door is locked and no skill unlocks it. Every atom of the goal is
# added by some skill (so a relaxation that ignores negative preconditions would call it
# solvable), but OpenDoor needs `not locked` and nothing ever deletes `locked`.
domain: unsolvable
types: [room]
objects:
  room: [inside, outside]
predicates:
  robot_at: {r: room}
  door_open: {}
  locked: {}
skills:
  GoThrough:
    parameters: {from: room, to: room}
    preconditions: [robot_at(from), door_open]
    effects: [robot_at(to), not robot_at(from)]
  OpenDoor:
    parameters: {}
    preconditions: [not door_open, not locked]
    effects: [door_open]
  Lock:
    parameters: {}
    preconditions: [not door_open, not locked]
    effects: [locked]
initial: [robot_at(inside), locked]
goal: [robot_at(outside)]
