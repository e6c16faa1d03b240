# Office delivery, written as a classical PDDL domain and problem (domains/pddl/delivery/)
# with the robotics annotations added on top in YAML: durations, costs, what can go wrong,
# and the reactive contingency.
#
# The robot takes a letter and a parcel from the mail room to two offices.
# Bad weather: a grasp misses; the package slips out of the gripper while driving (it lands
# in the room the robot is in); the battery runs low (contingency `recharge`: drive to the
# charging station and recharge before going on; driving works on the reserve, the arm does
# not); a colleague carries a package from the mail room to office A.
pddl: {domain: pddl/delivery/domain.pddl, problem: pddl/delivery/two_packages.pddl}
skills:
  drive: {duration: 2, cost: 2}
  pick-up:
    duration: 2
    cost: 1
    failures:
      - name: grasp_missed
        effects: []
  drop: {duration: 1, cost: 1}
  recharge: {duration: 3, cost: 3}
contingencies:
  - name: recharge
    when: [not charged]
    achieve: [charged]
disturbances:
  - name: package_slips
    parameters: {p: package, r: room}
    preconditions: [carrying(p), robot-at(r)]
    effects: [not carrying(p), hand-free, pkg-at(p, r)]
  - name: colleague_takes_package_to_office_a
    parameters: {p: package}
    preconditions: [pkg-at(p, mailroom)]
    effects: [not pkg-at(p, mailroom), pkg-at(p, office-a)]
  - name: battery_drains
    preconditions: [charged]
    effects: [not charged]
verify: {from: init, failures: declared, disturbances: declared}
