# Drone inspection: a quadcopter takes off from its base, inspects three wind turbines,
# flies back and lands on its pad.
#
#   base -- turbine_1 -- turbine_2 -- turbine_3 -- base      (a ring of flight legs)
#
# Bad weather: a gust drains the battery (disturbance; contingency `swap_battery`: fly home
# on the reserve, land and swap the battery, then continue the mission); GNSS drops out
# (disturbance; contingency `relocalize`: hover and relocalise visually before flying on,
# which may fail for lack of features); the camera takes blurry images (Inspect fails).
# Inspecting needs a charged battery; flying home works on the reserve.
domain: drone_inspection
types: [site]
objects:
  site: [base, turbine_1, turbine_2, turbine_3]
predicates:
  drone_at: {s: site}
  flying: {}
  landed: {}
  battery_ok: {}
  localized: {}
  inspected: {s: site}
  leg: {from: site, to: site}    # static: a flight leg
  pad: {s: site}                 # static: a landing pad with a battery station
  turbine: {s: site}             # static: something to inspect
skills:
  TakeOff:
    parameters: {s: site}
    preconditions: [drone_at(s), landed, battery_ok]
    effects: [flying, not landed]
    duration: 1
    cost: 1
  Land:
    parameters: {s: site}
    preconditions: [drone_at(s), flying, pad(s)]
    effects: [landed, not flying]
    duration: 1
    cost: 1
  FlyTo:
    parameters: {from: site, to: site}
    preconditions: [drone_at(from), flying, localized, leg(from, to)]
    effects: [drone_at(to), not drone_at(from)]
    duration: 3
    cost: 3
  Inspect:
    parameters: {s: site}
    preconditions: [drone_at(s), turbine(s), flying, localized, battery_ok]
    effects: [inspected(s)]
    duration: 2
    cost: 1
    failures:
      - name: blurry_images
        effects: []
  SwapBattery:
    parameters: {s: site}
    preconditions: [drone_at(s), pad(s), landed, not battery_ok]
    effects: [battery_ok]
    duration: 2
    cost: 2
  Relocalize:
    parameters: {}
    preconditions: [not localized]
    effects: [localized]
    duration: 2
    cost: 1
    failures:
      - name: too_few_features
        effects: []
initial: [drone_at(base), landed, battery_ok, localized, pad(base),
          turbine(turbine_1), turbine(turbine_2), turbine(turbine_3),
          leg(base, turbine_1), leg(turbine_1, base), leg(turbine_1, turbine_2),
          leg(turbine_2, turbine_1), leg(turbine_2, turbine_3), leg(turbine_3, turbine_2),
          leg(turbine_3, base), leg(base, turbine_3)]
goal: [inspected(turbine_1), inspected(turbine_2), inspected(turbine_3), drone_at(base), landed]
contingencies:
  - name: relocalize
    when: [not localized]
    achieve: [localized]
  - name: swap_battery
    when: [not battery_ok]
    achieve: [battery_ok]
disturbances:
  - name: gust_drains_battery
    preconditions: [battery_ok, flying]
    effects: [not battery_ok]
  - name: gnss_dropout
    preconditions: [localized, flying]
    effects: [not localized]
verify: {from: init, failures: declared, disturbances: declared}
