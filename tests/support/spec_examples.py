"""Spec texts shared by the foundation tests (spec loaders, grounding, UP bridge)."""
import dataclasses

from btsynth.domain.model import Spec

# docs/design.md §3's example, exactly as written there.
DESIGN_EXAMPLE = """\
domain: pick_and_place
types: [location, object]            # optional: `subtype: parent` maps are allowed too
objects:
  location: [origin, goal, charger]
  object: [box]
predicates:
  robot_at: {l: location}
  object_at: {o: object, l: location}
  holding: {o: object}
  hand_empty: {}
  battery_ok: {}
skills:
  MoveTo:
    parameters: {from: location, to: location}
    preconditions: [robot_at(from), battery_ok]
    effects: [robot_at(to), not robot_at(from)]
    duration: 3                      # ticks in simulation, default 1
    cost: 2                          # for cost-ordered synthesis, default 1
  Pick:
    parameters: {o: object, l: location}
    preconditions: [robot_at(l), object_at(o, l), hand_empty]
    effects: [holding(o), not object_at(o, l), not hand_empty]
    failures:                        # optional outcomes besides success
      - name: grasp_missed           # FAILURE, no change
        effects: []
  # Place, Charge ...
initial: [robot_at(origin), object_at(box, origin), hand_empty, battery_ok]
goal: [object_at(box, goal)]
contingencies:                        # step 4 of the method: reactive, before the plan
  - name: recharge
    when: [not battery_ok]
    achieve: [battery_ok]
disturbances:                         # external agents, applied between ticks
  - name: human_takes_box
    parameters: {o: object, l: location}
    preconditions: [object_at(o, l)]
    effects: [not object_at(o, l), object_at(o, origin)]
  - name: battery_drains
    effects: [not battery_ok]
"""

# The example completed with Place and Charge, so that the goal is reachable.
PICK_AND_PLACE = DESIGN_EXAMPLE.replace("  # Place, Charge ...\n", """\
  Place:
    parameters: {o: object, l: location}
    preconditions: [robot_at(l), holding(o)]
    effects: [object_at(o, l), hand_empty, not holding(o)]
  Charge:
    preconditions: [robot_at(charger)]
    effects: [battery_ok]
""")

# A small well-formed spec that error tests mutate line by line.
#   line 1: domain ... line 13: goal
SMALL = """\
domain: small
types: [room, item]
objects:
  room: [a, b]
  item: [cup]
predicates:
  at: {r: room}
  has: {i: item, r: room}
skills:
  Go:
    parameters: {x: room, y: room}
    preconditions: [at(x)]
    effects: [at(y), not at(x)]
initial: [at(a), has(cup, a)]
goal: [at(b)]
"""


def blocksworld_yaml(n: int) -> str:
    """Blocksworld with n blocks as a YAML spec (all on the table; goal: a tower)."""
    blocks = [f"b{i}" for i in range(n)]
    initial = [f"ontable({b})" for b in blocks] + [f"clear({b})" for b in blocks] + ["handempty"]
    goal = [f"on({blocks[i]}, {blocks[i + 1]})" for i in range(n - 1)]
    return f"""\
domain: blocksworld
types: [block]
objects:
  block: [{', '.join(blocks)}]
predicates:
  on: {{x: block, y: block}}
  ontable: {{x: block}}
  clear: {{x: block}}
  handempty: {{}}
  holding: {{x: block}}
skills:
  pick_up:
    parameters: {{x: block}}
    preconditions: [clear(x), ontable(x), handempty]
    effects: [not ontable(x), not clear(x), not handempty, holding(x)]
  put_down:
    parameters: {{x: block}}
    preconditions: [holding(x)]
    effects: [not holding(x), clear(x), handempty, ontable(x)]
  stack:
    parameters: {{x: block, y: block}}
    preconditions: [holding(x), clear(y), not =(x, y)]
    effects: [not holding(x), not clear(y), clear(x), handempty, on(x, y)]
  unstack:
    parameters: {{x: block, y: block}}
    preconditions: [on(x, y), clear(x), handempty, not =(x, y)]
    effects: [holding(x), clear(y), not clear(x), not handempty, not on(x, y)]
initial: [{', '.join(initial)}]
goal: [{', '.join(goal)}]
"""


def plain(spec: Spec) -> Spec:
    """The spec without what PDDL cannot say: failure outcomes and disturbances."""
    return dataclasses.replace(spec, disturbances=(), contingencies=(),
                               skills=tuple(dataclasses.replace(s, failures=())
                                            for s in spec.skills))


# A vase is fetched from the shelf; if it slips from the gripper it breaks, and nothing can
# bring it back: every state after that is unrecoverable.
FRAGILE = """\
domain: fragile_delivery
types: [location, object]
objects:
  location: [shelf, table]
  object: [vase]
predicates:
  robot_at: {l: location}
  object_at: {o: object, l: location}
  holding: {o: object}
  hand_empty: {}
  path: {from: location, to: location}
skills:
  MoveTo:
    parameters: {from: location, to: location}
    preconditions: [robot_at(from), path(from, to)]
    effects: [robot_at(to), not robot_at(from)]
  Pick:
    parameters: {o: object, l: location}
    preconditions: [robot_at(l), object_at(o, l), hand_empty]
    effects: [holding(o), not object_at(o, l), not hand_empty]
    failures:
      - name: grasp_missed
        effects: []
  Place:
    parameters: {o: object, l: location}
    preconditions: [robot_at(l), holding(o)]
    effects: [object_at(o, l), hand_empty, not holding(o)]
initial: [robot_at(table), object_at(vase, shelf), hand_empty, path(shelf, table),
          path(table, shelf)]
goal: [object_at(vase, table)]
disturbances:
  - name: vase_slips_and_breaks
    parameters: {o: object}
    preconditions: [holding(o)]
    effects: [not holding(o), hand_empty]
verify: {from: init, failures: declared, disturbances: declared}
"""


# The robot must reach the dock. A low battery triggers a recharge at the charger, behind a
# door that a disturbance may close for good: with a low battery and a closed door the goal is
# still reachable (driving needs no battery), but the recovery can never achieve battery_ok.
STRANDED = """\
domain: stranded
predicates:
  at_home: {}
  at_dock: {}
  at_charger: {}
  battery_ok: {}
  door_open: {}
skills:
  GoDock:
    preconditions: [at_home]
    effects: [at_dock, not at_home]
  GoCharger:
    preconditions: [at_home, door_open]
    effects: [at_charger, not at_home]
  GoHome:
    preconditions: [at_charger]
    effects: [at_home, not at_charger]
  Charge:
    preconditions: [at_charger]
    effects: [battery_ok]
initial: [at_home, battery_ok, door_open]
goal: [at_dock]
contingencies:
  - name: recharge
    when: [not battery_ok]
    achieve: [battery_ok]
disturbances:
  - name: battery_drains
    preconditions: [battery_ok]
    effects: [not battery_ok]
  - name: door_jams
    preconditions: [door_open]
    effects: [not door_open]
"""


# A small typed PDDL pair with constants, equality and a negative goal (the PDDL reader's
# and exporter's tests)
HALL_DOMAIN = """\
(define (domain hall)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types place - object room - place)
  (:constants dock - place)
  (:predicates (at ?p - place) (open ?r - room))
  (:action go
    :parameters (?from - place ?to - place)
    :precondition (and (at ?from) (not (= ?from ?to)))
    :effect (and (at ?to) (not (at ?from))))
  (:action shut
    :parameters (?r - room)
    :precondition (and (at dock) (open ?r))
    :effect (not (open ?r))))
"""
HALL_PROBLEM = """\
(define (problem hall-1) (:domain hall)
  (:objects r1 r2 - room)
  (:init (at dock) (open r1))
  (:goal (and (at r2) (not (open r1)))))
"""


# A skill without effects (the PDDL export writes `:effect (and)`, planning leaves it out)
NO_EFFECT = """\
domain: waiting
predicates:
  done: {}
skills:
  wait:
    effects: []
  finish:
    effects: [done]
initial: []
goal: [done]
"""
