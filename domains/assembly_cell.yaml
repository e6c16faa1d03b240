# Assembly cell: a robot arm with a tool changer assembles a housing from a base and a cover.
#
# The arm mounts the gripper, takes the base from its part feeder and puts it in the
# fixture, takes the cover from the cover feeder and sets it on the base, changes to the
# screwdriver and fastens the cover. It must leave the cell with the gripper mounted, ready
# for the next job.
# Bad weather: a part feeder runs empty (disturbance; contingencies `refill_base_feeder` and
# `refill_cover_feeder`: wait until the operator has refilled it); a grasp misses; the cover
# is set down misaligned and falls onto the work table, from where it must be picked again;
# vibration knocks an unfastened cover off the base; a tool does not lock on the changer;
# a screw cross-threads. A part taken out of order can be put down on the work table.
domain: assembly_cell
types: [tool, part]
objects:
  tool: [gripper, screwdriver]
  part: [base, cover]
predicates:
  mounted: {t: tool}
  no_tool: {}
  hand_empty: {}
  holding: {p: part}
  stocked: {p: part}             # the part's feeder has parts
  to_fetch: {p: part}            # the part has not been taken from its feeder yet
  on_table: {p: part}
  in_fixture: {p: part}
  on_top: {top: part, bottom: part}
  fastened: {top: part, bottom: part}
  fits_fixture: {p: part}        # static
  mates: {top: part, bottom: part}   # static
skills:
  Unmount:
    parameters: {t: tool}
    preconditions: [mounted(t), hand_empty]
    effects: [no_tool, not mounted(t)]
    duration: 1
    cost: 1
  Mount:
    parameters: {t: tool}
    preconditions: [no_tool]
    effects: [mounted(t), not no_tool]
    duration: 2
    cost: 2
    failures:
      - name: tool_not_locked
        effects: []
  PickFromFeeder:
    parameters: {p: part}
    preconditions: [mounted(gripper), hand_empty, to_fetch(p), stocked(p)]
    effects: [holding(p), not hand_empty, not to_fetch(p)]
    duration: 2
    cost: 1
    failures:
      - name: grasp_missed
        effects: []
  PickFromTable:
    parameters: {p: part}
    preconditions: [mounted(gripper), hand_empty, on_table(p)]
    effects: [holding(p), not hand_empty, not on_table(p)]
    duration: 2
    cost: 2
    failures:
      - name: grasp_missed
        effects: []
  PlaceInFixture:
    parameters: {p: part}
    preconditions: [holding(p), fits_fixture(p)]
    effects: [in_fixture(p), hand_empty, not holding(p)]
    duration: 1
    cost: 1
  PutOnTable:
    parameters: {p: part}
    preconditions: [holding(p)]
    effects: [on_table(p), hand_empty, not holding(p)]
    duration: 1
    cost: 1
  PlaceOn:
    parameters: {top: part, bottom: part}
    preconditions: [holding(top), in_fixture(bottom), mates(top, bottom)]
    effects: [on_top(top, bottom), hand_empty, not holding(top)]
    duration: 2
    cost: 1
    failures:
      - name: misaligned               # the cover slides off onto the work table
        effects: [on_table(top), hand_empty, not holding(top)]
  Fasten:
    parameters: {top: part, bottom: part}
    preconditions: [mounted(screwdriver), on_top(top, bottom)]
    effects: [fastened(top, bottom)]
    duration: 3
    cost: 2
    failures:
      - name: cross_threaded
        effects: []
  WaitForRefill:
    parameters: {p: part}
    preconditions: [not stocked(p)]
    effects: [stocked(p)]
    duration: 3
    cost: 4
initial: [mounted(screwdriver), hand_empty, stocked(base), stocked(cover),
          to_fetch(base), to_fetch(cover), fits_fixture(base), mates(cover, base)]
goal: [fastened(cover, base), mounted(gripper)]
contingencies:
  - name: refill_base_feeder
    when: [not stocked(base)]
    achieve: [stocked(base)]
  - name: refill_cover_feeder
    when: [not stocked(cover)]
    achieve: [stocked(cover)]
disturbances:
  - name: feeder_runs_empty
    parameters: {p: part}
    preconditions: [stocked(p)]
    effects: [not stocked(p)]
  - name: vibration_knocks_off
    parameters: {top: part, bottom: part}
    preconditions: [on_top(top, bottom), not fastened(top, bottom)]
    effects: [not on_top(top, bottom), on_table(top)]
verify: {from: init, failures: declared, disturbances: declared}
