# Pick and place: the running example of Dortmans & Punter, "Behavior Trees for Smart Robots".
#
# A mobile robot moves to a box, picks it, moves to the goal location and places it there.
# Bad weather covered here (the paper's list, step 3 of the method):
#   - the box is not at the pick-up place: a person moves it from the origin to the shelf,
#     so the robot has to fetch it from wherever it is now;
#   - the grasp fails (Pick's declared failure `grasp_missed`);
#   - the robot loses the box while carrying it (disturbance `robot_drops_box`);
#   - the battery runs low (disturbance `battery_drains`, contingency `recharge` with a
#     Charge skill at the charger);
#   - someone else brings the box to the goal (disturbance `colleague_delivers_box`): the
#     tree must then simply succeed.
# A low battery still leaves enough reserve to drive (MoveTo does not need battery_ok), but
# the arm (Pick, Place) does not work on a low battery.
domain: pick_and_place
types: [location, object]
objects:
  location: [origin, shelf, goal, charger]
  object: [box]
predicates:
  robot_at: {l: location}
  object_at: {o: object, l: location}
  holding: {o: object}
  hand_empty: {}
  battery_ok: {}
  path: {from: location, to: location}      # static: the robot can drive from `from` to `to`
  pickup_spot: {l: location}                # static: where people put boxes down
skills:
  MoveTo:
    parameters: {from: location, to: location}
    preconditions: [robot_at(from), path(from, to)]
    effects: [robot_at(to), not robot_at(from)]
    duration: 3
    cost: 2
  Pick:
    parameters: {o: object, l: location}
    preconditions: [robot_at(l), object_at(o, l), hand_empty, battery_ok]
    effects: [holding(o), not object_at(o, l), not hand_empty]
    duration: 2
    cost: 1
    failures:
      - name: grasp_missed            # the gripper closes on nothing; the box stays put
        effects: []
  Place:
    parameters: {o: object, l: location}
    preconditions: [robot_at(l), holding(o), battery_ok]
    effects: [object_at(o, l), hand_empty, not holding(o)]
    duration: 1
    cost: 1
  Charge:
    parameters: {}
    preconditions: [robot_at(charger), not battery_ok]
    effects: [battery_ok]
    duration: 3
    cost: 3
initial: [robot_at(origin), object_at(box, origin), hand_empty, battery_ok,
          path(origin, shelf), path(origin, goal), path(origin, charger),
          path(shelf, origin), path(shelf, goal), path(shelf, charger),
          path(goal, origin), path(goal, shelf), path(goal, charger),
          path(charger, origin), path(charger, shelf), path(charger, goal),
          pickup_spot(origin), pickup_spot(shelf)]
goal: [object_at(box, goal)]
contingencies:
  - name: recharge
    when: [not battery_ok]
    achieve: [battery_ok]
disturbances:
  - name: person_moves_box_to_shelf
    parameters: {o: object}
    preconditions: [object_at(o, origin)]
    effects: [not object_at(o, origin), object_at(o, shelf)]
  - name: robot_drops_box
    parameters: {o: object, l: location}
    preconditions: [holding(o), robot_at(l)]
    effects: [not holding(o), hand_empty, object_at(o, l)]
  - name: colleague_delivers_box
    parameters: {o: object, l: location}
    preconditions: [object_at(o, l), pickup_spot(l)]
    effects: [not object_at(o, l), object_at(o, goal)]
  - name: battery_drains
    preconditions: [battery_ok]
    effects: [not battery_ok]
verify: {from: init, failures: declared, disturbances: declared}
