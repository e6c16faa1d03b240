# Warehouse order picking: a mobile manipulator collects three items of an order from two
# shelves, brings them to the packing station and packs them into the order's box.
#
# Bad weather: a grasp can miss; an item can slip out of the gripper while driving (it
# lands where the robot is and must be picked up again); a stock clerk re-shelves an item
# from shelf A to shelf B; packing can fail because the label printer jams; the battery
# runs low (contingency `recharge` at the dock). Driving works on the reserve; the arm
# needs a charged battery.
domain: warehouse
types: [location, item]
objects:
  location: [dock, shelf_a, shelf_b, packing]
  item: [gear, motor, sensor]
predicates:
  robot_at: {l: location}
  item_at: {i: item, l: location}
  holding: {i: item}
  gripper_free: {}
  packed: {i: item}
  battery_ok: {}
  aisle: {from: location, to: location}     # static: drivable connection
  station: {l: location}                    # static: the packing station
skills:
  Drive:
    parameters: {from: location, to: location}
    preconditions: [robot_at(from), aisle(from, to)]
    effects: [robot_at(to), not robot_at(from)]
    duration: 2
    cost: 2
  Pick:
    parameters: {i: item, l: location}
    preconditions: [robot_at(l), item_at(i, l), gripper_free, battery_ok]
    effects: [holding(i), not item_at(i, l), not gripper_free]
    duration: 2
    cost: 1
    failures:
      - name: grasp_missed
        effects: []
  Place:
    parameters: {i: item, l: location}
    preconditions: [robot_at(l), holding(i), battery_ok]
    effects: [item_at(i, l), gripper_free, not holding(i)]
    duration: 1
    cost: 1
  Pack:
    parameters: {i: item, l: location}
    preconditions: [robot_at(l), station(l), item_at(i, l), battery_ok]
    effects: [packed(i), not item_at(i, l)]
    duration: 2
    cost: 1
    failures:
      - name: label_printer_jammed
        effects: []
  Recharge:
    parameters: {}
    preconditions: [robot_at(dock), not battery_ok]
    effects: [battery_ok]
    duration: 3
    cost: 3
initial: [robot_at(dock), gripper_free, battery_ok,
          item_at(gear, shelf_a), item_at(motor, shelf_a), item_at(sensor, shelf_b),
          aisle(dock, shelf_a), aisle(shelf_a, dock), aisle(dock, packing), aisle(packing, dock),
          aisle(shelf_a, shelf_b), aisle(shelf_b, shelf_a),
          aisle(shelf_a, packing), aisle(packing, shelf_a),
          aisle(shelf_b, packing), aisle(packing, shelf_b),
          station(packing)]
goal: [packed(gear), packed(motor), packed(sensor)]
contingencies:
  - name: recharge
    when: [not battery_ok]
    achieve: [battery_ok]
disturbances:
  - name: item_slips_from_gripper
    parameters: {i: item, l: location}
    preconditions: [holding(i), robot_at(l)]
    effects: [not holding(i), gripper_free, item_at(i, l)]
  - name: clerk_reshelves_item
    parameters: {i: item}
    preconditions: [item_at(i, shelf_a)]
    effects: [not item_at(i, shelf_a), item_at(i, shelf_b)]
  - name: battery_drains
    preconditions: [battery_ok]
    effects: [not battery_ok]
verify: {from: init, failures: declared, disturbances: declared}
