# The classic conflict of naive PPA chaining. Place's preconditions are listed with
# robot_at(l) before holding(o): a backchained tree that achieves them left to right drives
# to the goal first, then drives back to pick the box (undoing robot_at(goal)), then drives
# to the goal again, and so on for ever. A correct synthesis must order or guard the
# subgoals (PA-BT raises the priority of the conflicting one) so that the box is held first.
domain: conflict
types: [location, object]
objects:
  location: [origin, goal]
  object: [box]
predicates:
  robot_at: {l: location}
  object_at: {o: object, l: location}
  holding: {o: object}
  hand_empty: {}
skills:
  MoveTo:
    parameters: {from: location, to: location}
    preconditions: [robot_at(from)]
    effects: [robot_at(to), not robot_at(from)]
    duration: 2
    cost: 2
  Pick:
    parameters: {o: object, l: location}
    preconditions: [robot_at(l), object_at(o, l), hand_empty]
    effects: [holding(o), not object_at(o, l), not hand_empty]
  Place:
    parameters: {o: object, l: location}
    preconditions: [robot_at(l), holding(o)]
    effects: [object_at(o, l), hand_empty, not holding(o)]
initial: [robot_at(origin), object_at(box, origin), hand_empty]
goal: [object_at(box, goal)]
verify: {from: init, failures: none, disturbances: none}
